import { number, points } from "../deck/codecs.js";
import { defineSlide } from "../deck/slide.js";
import { fixed, formatFraction } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
import { insertionLayer } from "../figures/insertionLayer.js";
import { PLANE_BOX, planeFigure } from "../figures/planeFigure.js";
import { rangeInput } from "../figures/rangeInput.js";
import { xy, xys, type XY } from "../figures/xy.js";
import { checkParameter, deCasteljau, evaluateByInsertion } from "../kernel/index.js";
import { agreement, bezierSpline } from "../lecture/index.js";
import { columns, para } from "./layout.js";

/** A cubic Bézier polygon: on S = [0,0,0,1,1,1] its four points are the B-spline's. */
const POINTS: readonly XY[] = [
  [0.4, 0.6],
  [1.6, 3.4],
  [5.6, 3.6],
  [7.4, 0.8],
];
/** One step per insertion of t, each one level of de Casteljau's construction. */
const INSERTIONS = [
  "Insert t once: de Casteljau's first level",
  "Insert t twice: the second level",
  "Insert t three times: the point",
] as const;

export const bezierCase = defineSlide({
  title: "The Bezier Case",
  pages: "20",
  steps: INSERTIONS,
  state: {
    t: number({
      what: "the parameter t",
      initial: 0.35,
      min: 0,
      max: 1,
      refine: (t) => checkParameter(bezierSpline(POINTS), t)[0]?.message ?? null,
    }),
    p: points({ what: "the control polygon", initial: POINTS, box: PLANE_BOX }),
  },
  build({ root, set, state, replay }) {
    root.classList.add("dense");
    const intro = document.createElement("div");
    root.append(intro);
    para(
      intro,
      "On $S = [0,0,0,1,1,1]$ the evaluation by knot insertion (left) and de Casteljau's construction (right) " +
        "make the same points, level by level. Drag t or the points.",
    );
    const compare = para(intro, "");
    compare.classList.add("caption");
    const { text: left, figure: right } = columns(root, "even");
    const shape = { width: 600, height: 340, samplesPerSpan: 80, layers: ["work"] } as const;
    const message = document.createElement("p");
    message.className = "state-message";
    message.setAttribute("role", "status");
    // Both figures show the same points; only the left one takes them in the tab order.
    const fl = planeFigure(left, {
      ...shape,
      name: (i) => `control point ${i + 1}`,
      onMove(i, to) {
        message.textContent = set({ p: state().p.map((q, j) => (j === i ? to : q)) }) ?? "";
      },
    });
    const fr = planeFigure(right, { ...shape, readonly: true });
    const insertion = insertionLayer(fl.frame.layer("work"), { x: fl.frame.x, y: fl.frame.y, labels: false });
    const slider = rangeInput(intro, {
      label: "t",
      min: 0,
      max: 1,
      step: 0.01,
      value: state().t,
      onInput(t) {
        const problem = set({ t });
        message.textContent = problem ?? "";
        if (problem === null) replay();
      },
    });
    intro.append(message);

    return ({ t, p }, step, how) => {
      const s = bezierSpline(p);
      fl.draw(s);
      fr.draw(s);
      slider.set(t);
      const run = evaluateByInsertion(s, t);
      const dc = deCasteljau(p, t);
      // The insertions the steps have reached (none are needed at an end of [0, 1]).
      const reached = INSERTIONS.filter((name) => step.from(name)).length;
      const k = Math.min(reached, run.steps.length);
      const ins = k === 0 ? null : run.steps[k - 1]!;
      const before = k <= 1 ? p : xys(run.steps[k - 2]!.spline.points);
      insertion.draw(ins === null ? null : { before, after: xys(ins.spline.points), weights: ins.weights }, how.ms);
      // de Casteljau's levels up to this step, each level's points.
      const levels = dc.levels.slice(1, reached + 1).map((l) => l.map(xy));
      const fx = fr.frame.x;
      const fy = fr.frame.y;
      const lv = fr.frame
        .layer("work")
        .selectAll<SVGGElement, XY[]>("g.level")
        .data(levels)
        .join((e) => {
          const g = e.append("g").attr("class", "level");
          g.append("polyline");
          return g;
        });
      lv.select("polyline").attr("points", (l) => l.map((q) => `${r2(fx(q[0]))},${r2(fy(q[1]))}`).join(" "));
      lv.selectAll<SVGCircleElement, XY>("circle")
        .data((l) => l)
        .join("circle")
        .attr("r", 6)
        .attr("cx", (q) => r2(fx(q[0])))
        .attr("cy", (q) => r2(fy(q[1])));
      if (ins === null) {
        compare.textContent =
          `t = ${formatFraction(t)}. Step through: each insertion of t makes the points of one level ` +
          "of de Casteljau's construction.";
      } else {
        // The points that insertion k made, against de Casteljau's level k.
        const made = ins.weights.filter((w) => w.left !== w.right).map((w) => xy(ins.spline.points[w.index]!));
        const level = dc.levels[k]!.map(xy);
        const gap = Math.max(...level.map((q, i) => Math.hypot(q[0] - made[i]![0], q[1] - made[i]![1])));
        const value = xy(run.value);
        compare.textContent =
          `Insertion ${k} made ${made.length} new point${made.length === 1 ? "" : "s"}; ` +
          `de Casteljau's level ${k} has ${level.length}. They are ${agreement(gap)}.` +
          (level.length === 1 ? ` The last is f(t) = (${fixed(value[0])}, ${fixed(value[1])}).` : "");
      }
      fl.frame.describe(
        `Evaluation by insertion on [0,0,0,1,1,1] at t = ${formatFraction(t)}, ` +
          `after ${k} insertion${k === 1 ? "" : "s"}.`,
      );
      fr.frame.describe(
        `de Casteljau's construction at s = ${formatFraction(t)}, ${reached} level${reached === 1 ? "" : "s"} shown.`,
      );
    };
  },
});
