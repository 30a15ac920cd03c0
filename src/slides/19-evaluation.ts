import { defineSlide } from "../deck/slide.js";
import { snapValue } from "../figures/constrain.js";
import { fixed, formatFraction } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
import { functionFigure } from "../figures/functionFigure.js";
import { groups } from "../figures/groups.js";
import { insertionLayer } from "../figures/insertionLayer.js";
import { keepPlaced, placeLabel } from "../figures/labelSpot.js";
import { sub } from "../figures/knotAxis.js";
import { parameterMarker } from "../figures/parameterMarker.js";
import { overGreville } from "../figures/xy.js";
import { evaluate, evaluateByInsertion, greville, multiplicity } from "../kernel/index.js";
import { B, B_VALUES, functionSpline, parameterState } from "../lecture/index.js";
import { block, bullets, para } from "./layout.js";

/** The knot vector A the algorithm starts from: the lecture's B, a cubic with defect 1 at 1 and 2 at 2. */
const spline = functionSpline(B, B_VALUES);
/** One step per insertion of t: at most D of them. */
const INSERTIONS = ["Insert t: the first time", "Insert t: the second time", "Insert t: the third time"] as const;
const ORDINAL = ["first", "second", "third"];
const times = (n: number): string => (n === 1 ? "once" : n === 2 ? "twice" : `${n} times`);

export const evaluation = defineSlide({
  title: "Evaluation",
  pages: "19",
  notes: `
    De Boor's algorithm in the lecture's words: insert $t$ until its multiplicity is $D$, then read $f(t)$ off
    the polygon. The knot vector A of the algorithm is the lecture's B = [0,0,0,1,2,2,4,4,4] with 7 control
    values; $t$ starts at 3.

    Steps: "Compute Gr(A)" marks the 7 abscissae. "Insert t: the first time", "Insert t: the second time",
    "Insert t: the third time" each insert 3 and draw the new polygon over the faded older ones. "Read f(t) off
    the polygon": 3 is now the Greville abscissa $\\xi_7$, so $f(3) = q_7 = 1.808$, the same as direct
    evaluation. Drag the marker to another $t$ and the steps replay.

    Ask the room: how many insertions at $t = 2$, and at $t = 0$? Answer: 2 already occurs twice, so $D - 2 =
    1$; 0 occurs 3 times, so none: it is already a Greville abscissa.

    Misconception: "insert $t$ $D$ times" has an "or" in the lecture: until the multiplicity of $t$ becomes $D$.
    A knot already present needs fewer insertions; the steps that are not needed say so.
  `,
  steps: ["Compute Gr(A)", ...INSERTIONS, "Read f(t) off the polygon"],
  state: {
    t: parameterState(spline, 3),
  },
  layout: { columns: "even", dense: true },
  build({ text, figure, setAndReplay, linkTo }) {
    para(text, "Inputs: the knot vector $A$, the control polygon on $Gr(A)$, the parameter $t$. Output: $f(t)$.");
    const start = para(
      text,
      "$A$ is the knot vector the algorithm works on: it starts as the lecture's " +
        `$B = [${B.knots.join(",")}]$ (not the $A$ of `,
      { className: "caption" },
    );
    // The page by its title, as a link: a slide's number changes when slides come in before it.
    const knotVector = document.createElement("a");
    knotVector.href = linkTo("Knot Vector");
    knotVector.textContent = "Knot Vector";
    start.append(knotVector, ") and gains a knot at each insertion.");
    const inserting = bullets(
      text,
      [
        "Compute $Gr(A)$ and store it.",
        "Insert $t$ into $A$ $D$ times, or till the multiplicity of $t$ becomes $D$: each time add $t$, " +
          "re-compute the Greville abscissae and interpolate to get the new control polygon.",
        "Now $t$ is a Greville abscissa. Read off the value at $t$ as $f(t)$.",
      ],
      { ordered: true, className: "algorithm" },
    )[1]!;

    // Under the plot, room for the marker t and its name.
    const margin = { top: 14, right: 16, bottom: 50, left: 40 };
    const fig = functionFigure(figure, {
      width: 640,
      height: 400,
      yDomain: [-0.8, 3.5],
      breakLabels: false,
      margin,
      readonly: true,
      layers: ["history", "insertion", "greville", "marker", "answer"],
    });
    const f = fig.frame;
    // The weights of each insertion are not written on the figure: three new points close together.
    const insertion = insertionLayer(f.layer("insertion"), { x: f.x, y: f.y, labels: false });
    const message = block(figure, "p", { className: "state-message", role: "status" });
    const status = para(figure, "", { className: "eval-status" });
    const why = para(figure, "", { className: "caption", from: INSERTIONS[0] });
    why.classList.add("eval-why");
    para(figure, "This is de Boor's algorithm. Drag $t$, or play the steps.", { className: "caption" });
    const bottom = f.height - margin.bottom;
    const marker = parameterMarker(f.layer("marker"), {
      x: f.x,
      baseline: bottom,
      top: 14,
      snap: (v) => snapValue(v, 0.05),
      onMove(t) {
        message.textContent = setAndReplay({ t }) ?? "";
      },
    });

    return ({ t }, step, how) => {
      const run = evaluateByInsertion(spline, t);
      const needed = run.steps.length;
      // The insertions the steps have reached, and the one the current step makes (if t needs it).
      const reached = INSERTIONS.filter((name) => step.from(name)).length;
      const now = INSERTIONS.findIndex((name) => step.is(name));
      const done = Math.min(reached, needed);
      const polygons = [spline, ...run.steps.map((s) => s.spline)];
      const current = polygons[done]!;
      const making = now >= 0 && now < needed ? run.steps[now]! : null;
      const reading = step.from("Read f(t) off the polygon");
      fig.draw(current, { visible: { polygon: making === null } });
      marker.draw(t);
      // Every intermediate polygon so far, dashed under the current one.
      const history = polygons.slice(0, done).map((s, i) => ({ i, points: overGreville(s) }));
      f.layer("history")
        .selectAll<SVGPolylineElement, (typeof history)[number]>("polyline")
        .data(history)
        .join("polyline")
        .attr("class", "history-polygon")
        .attr("points", (h) => h.points.map((p) => `${r2(f.x(p[0]))},${r2(f.y(p[1]))}`).join(" "));
      insertion.draw(
        making === null
          ? null
          : { before: overGreville(polygons[now]!), after: overGreville(making.spline), weights: making.weights },
        how.ms,
      );
      // The Greville abscissae of the polygon on screen, named where they are the point: when Gr(A) is
      // computed, and where t has become one.
      const xi = step.from("Compute Gr(A)") ? greville(current.knots, current.degree) : [];
      const named = (i: number) => step.is("Compute Gr(A)") || (reading && i === run.index);
      const marks = groups(f.layer("greville"), "greville-mark", xi, (g) => {
        g.append("path");
        g.append("text").attr("class", "greville-label").attr("text-anchor", "middle").attr("dy", "-0.35em");
      });
      marks.select("path").attr("d", (x) => `M${r2(f.x(x))},${bottom} l-5,9 l10,0 z`);
      marks
        .select("text")
        .attr("x", (x) => r2(f.x(x)))
        .attr("y", bottom)
        .text((_x, i) => (named(i) ? `ξ${sub(i + 1)}` : ""));
      const answer = reading ? [{ x: t, y: run.value[0]!, name: `q${sub(run.index + 1)}` }] : [];
      const read = groups(f.layer("answer"), "answer", answer, (g) => {
        g.append("circle").attr("class", "value").attr("r", 8);
        g.append("text").attr("class", "point-label");
      });
      read
        .select("circle")
        .attr("cx", (d) => r2(f.x(d.x)))
        .attr("cy", (d) => r2(f.y(d.y)));
      // The value read off is the point qᵢ over t: named as the text names it, where nothing is in the way.
      const names = read.select<SVGTextElement>("text").text((d) => d.name);
      keepPlaced(f.svg.node(), "read-off", () =>
        names.each(function (d) {
          placeLabel(this, [f.x(d.x), f.y(d.y)], { prefer: [0, -1], clear: 11 });
        }),
      );
      const m = run.multiplicityBefore;
      why.textContent =
        `t = ${formatFraction(t)} occurs ${m === 0 ? "nowhere" : times(m)} in B = [${B.knots.join(",")}], ` +
        `so it takes D − ${m} = ${needed} insertion${needed === 1 ? "" : "s"}` +
        `${m === spline.degree ? ": t is already a Greville abscissa" : ""}.`;
      inserting.classList.toggle("active", now >= 0);
      if (step.before("Compute Gr(A)"))
        status.textContent = `A = B, a cubic with ${spline.points.length} control values; t = ${formatFraction(t)}.`;
      else if (step.is("Compute Gr(A)")) {
        status.textContent =
          `Gr(A) = {${greville(spline.knots, spline.degree).map(formatFraction).join(", ")}}: ` +
          `${spline.points.length} control points.`;
      } else if (now >= 0) {
        const after = polygons[Math.min(now + 1, needed)]!;
        status.textContent =
          now < needed
            ? `Insert t the ${ORDINAL[now]} time: A has ${after.knots.length} knots, ` +
              `t occurs ${times(multiplicity(after.knots, t))}, ${after.points.length} control points.`
            : `No ${ORDINAL[now]} insertion: t already occurs ${times(multiplicity(after.knots, t))}, which is D.`;
      } else {
        status.textContent =
          `t = ${formatFraction(t)} is now the Greville abscissa ξ${sub(run.index + 1)}, ` +
          `so f(t) = q${sub(run.index + 1)} = ${fixed(run.value[0]!)}. ` +
          `Computed directly from the control values of B, ` +
          `f(${formatFraction(t)}) = ${fixed(evaluate(spline, t)[0]!)}.`;
      }
      f.describe(`${status.textContent} ${why.textContent}`);
    };
  },
});
