import type { XY } from "../figures/controlPolygon.js";
import { fixed, formatFraction } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
import { functionFigure } from "../figures/functionFigure.js";
import { insertionLayer } from "../figures/insertionLayer.js";
import { sub } from "../figures/knotAxis.js";
import { parameterMarker } from "../figures/parameterMarker.js";
import type { SlideSpec } from "../deck/types.js";
import { evaluate, evaluateByInsertion, greville, multiplicity, type Spline } from "../kernel/index.js";
import { columns, numberLink, para, reveal } from "./layout.js";

export const EVAL_KNOTS = [0, 0, 0, 1, 2, 2, 4, 4, 4];
const VALUES = [0.4, 2.2, 0.6, 2.9, 1.0, 2.6, 1.4];
const T = 3;
const ORDINAL = ["first", "second", "third"];
const times = (n: number): string => (n === 1 ? "once" : n === 2 ? "twice" : `${n} times`);

/** A polygon as drawn over its Greville abscissae. */
export const overGreville = (s: Spline): XY[] => {
  const xi = greville(s.knots, s.degree);
  return s.points.map((p, i) => [xi[i]!, p[0]!]);
};

export const evaluation: SlideSpec = {
  title: "Evaluation",
  pages: "19",
  steps: [
    "Compute Gr(A)",
    "Insert t: the first time",
    "Insert t: the second time",
    "Insert t: the third time",
    "Read f(t) off the polygon",
  ],
  build(root, ctx) {
    const { text, figure } = columns(root, "even");
    root.classList.add("dense");
    para(text, "Inputs: the knot vector $A$, the control polygon on $Gr(A)$, the parameter $t$. Output: $f(t)$.");
    const algo = document.createElement("ol");
    algo.className = "algorithm";
    text.append(algo);
    para(algo, "Compute $Gr(A)$ and store it.", 0, "li");
    const li2 = para(
      algo,
      "Insert $t$ into $A$ $D$ times, or till the multiplicity of $t$ becomes $D$: each time add $t$, re-compute the Greville abscissae and interpolate to get the new control polygon.",
      0,
      "li",
    );
    para(algo, "Now $t$ is a Greville abscissa. Read off the value at $t$ as $f(t)$.", 0, "li");
    const status = para(text, "");
    status.classList.add("eval-status");
    const why = para(text, "");
    why.classList.add("caption");
    para(text, "This is de Boor's algorithm. Drag t, or play the steps.").classList.add("caption");

    let t = T;
    let step = 0;
    const spline: Spline = { degree: 3, knots: EVAL_KNOTS, points: VALUES.map((v) => [v]) };
    const fig = functionFigure(figure, {
      width: 640,
      height: 440,
      yDomain: [-0.5, 3.5],
      readonly: true,
      onChange: () => {},
      layers: ["history", "insertion", "greville", "marker", "answer"],
    });
    const f = fig.frame;
    const insertion = insertionLayer(f.layer("insertion"), { x: f.x, y: f.y });
    const marker = parameterMarker(f.layer("marker"), {
      x: f.x,
      baseline: f.height - 26,
      top: 14,
      snap: (v) => Math.round(v * 20) / 20,
      onMove(v) {
        t = v;
        draw(0);
        ctx.replay();
      },
      onEnd: () => ctx.stateChanged(),
    });

    function draw(ms: number): void {
      const run = evaluateByInsertion(spline, t);
      const needed = run.steps.length;
      const done = Math.max(0, Math.min(step - 1, needed));
      const polygons = [spline, ...run.steps.map((s) => s.spline)];
      const currentSpline = polygons[done]!;
      fig.draw(currentSpline);
      marker.draw(t);
      // Every intermediate polygon so far, the older ones fainter.
      const history = polygons.slice(0, done).map((s, i) => ({ i, points: overGreville(s) }));
      f.layer("history")
        .selectAll<SVGPolylineElement, (typeof history)[number]>("polyline")
        .data(history)
        .join("polyline")
        .attr("class", "history-polygon")
        .attr("opacity", (h) => 0.25 + (0.5 * (h.i + 1)) / Math.max(1, done))
        .attr("points", (h) => h.points.map((p) => `${r2(f.x(p[0]))},${r2(f.y(p[1]))}`).join(" "));
      const inserting = step >= 2 && step <= 4 && step - 1 <= needed ? run.steps[step - 2]! : null;
      insertion.draw(
        inserting === null
          ? null
          : {
              before: overGreville(polygons[step - 2]!),
              after: overGreville(inserting.spline),
              weights: inserting.weights,
            },
        ms,
      );
      fig.frame.svg.classed("hide-polygon", step >= 2 && step <= 4 && inserting !== null);
      // The Greville abscissae of the polygon on screen.
      const xi = step >= 1 ? greville(currentSpline.knots, spline.degree) : [];
      f.layer("greville")
        .selectAll<SVGPathElement, number>("path")
        .data(xi)
        .join("path")
        .attr("class", "greville-mark")
        .attr("d", (x) => `M${r2(f.x(x))},${f.height - 26} l-5,9 l10,0 z`);
      const answer = step >= 5 ? [{ x: t, y: run.value[0]! }] : [];
      f.layer("answer")
        .selectAll<SVGCircleElement, { x: number; y: number }>("circle")
        .data(answer)
        .join("circle")
        .attr("class", "value")
        .attr("r", 8)
        .attr("cx", (d) => r2(f.x(d.x)))
        .attr("cy", (d) => r2(f.y(d.y)));
      const m = multiplicity(EVAL_KNOTS, t);
      why.textContent = `t = ${formatFraction(t)} occurs ${m === 0 ? "nowhere" : times(m)} in A = [${EVAL_KNOTS.join(",")}], so it takes D − ${m} = ${needed} insertion${needed === 1 ? "" : "s"}${m === spline.degree ? ": t is already a Greville abscissa" : ""}.`;
      li2.classList.toggle("active", step >= 2 && step <= 4);
      if (step === 0) status.textContent = `A cubic on A; t = ${formatFraction(t)}.`;
      else if (step === 1)
        status.textContent = `Gr(A) = {${greville(EVAL_KNOTS, spline.degree).map(formatFraction).join(", ")}}: ${polygons[0]!.points.length} control points.`;
      else if (step <= 4) {
        const k = step - 1;
        status.textContent =
          k <= needed
            ? `Insert t the ${ORDINAL[k - 1]} time: A has ${polygons[k]!.knots.length} knots, t occurs ${times(multiplicity(polygons[k]!.knots, t))}, ${polygons[k]!.points.length} control points.`
            : `No ${ORDINAL[k - 1]} insertion: t already occurs ${times(multiplicity(polygons[needed]!.knots, t))}, which is D.`;
      } else {
        status.textContent = `t = ${formatFraction(t)} is now the Greville abscissa ξ${sub(run.index + 1)}, so f(t) = q${sub(run.index + 1)} = ${fixed(run.value[0]!)} (evaluate gives ${fixed(evaluate(spline, t)[0]!)}).`;
      }
      f.describe(`${status.textContent} ${why.textContent}`);
    }

    return {
      show(k, animate) {
        step = k;
        reveal(root, k);
        draw(animate ? ctx.duration() : 0);
      },
      ...numberLink(
        "t",
        () => t,
        (v) => (t = v),
        { initial: T, min: 0, max: 4, what: "t" },
      ),
    };
  },
};
