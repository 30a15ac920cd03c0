import { controlPolygon, type XY } from "../figures/controlPolygon.js";
import { curveLayer } from "../figures/curve.js";
import { rangeInput } from "../figures/rangeInput.js";
import { fixed, formatFraction } from "../figures/fraction.js";
import { frame, r2, type Frame } from "../figures/frame.js";
import { insertionLayer } from "../figures/insertionLayer.js";
import type { SlideSpec } from "../deck/types.js";
import { deCasteljau, evaluateByInsertion, type Spline } from "../kernel/index.js";
import { columns, links, numberLink, para, pointsLink, reveal } from "./layout.js";

const S = [0, 0, 0, 1, 1, 1];
const POINTS: XY[] = [
  [0.4, 0.6],
  [1.6, 3.4],
  [5.6, 3.6],
  [7.4, 0.8],
];

export const bezierCase: SlideSpec = {
  title: "The Bezier Case",
  pages: "20",
  steps: [
    "Insert t once: de Casteljau's first level",
    "Insert t twice: the second level",
    "Insert t three times: the point",
  ],
  build(root, ctx) {
    root.classList.add("dense");
    const intro = document.createElement("div");
    root.append(intro);
    para(
      intro,
      "On $S = [0,0,0,1,1,1]$ the evaluation by knot insertion (left) and de Casteljau's construction (right) make the same points, level by level. Drag t or the points.",
    );
    const compare = para(intro, "");
    compare.classList.add("caption");
    const { text: left, figure: right } = columns(root, "even");
    let points = POINTS.map((p) => [...p] as XY);
    let t = 0.35;
    let step = 0;
    const make = (parent: HTMLElement, label: string): Frame => {
      const f = frame(parent, {
        width: 600,
        height: 340,
        x: [0, 8],
        y: [0, 4],
        label,
        layers: ["curve", "work", "polygon", "marks"],
        margin: { top: 10, right: 10, bottom: 10, left: 10 },
      });
      return f;
    };
    const fl = make(left, "knot insertion");
    const fr = make(right, "de Casteljau");
    const spline = (): Spline => ({ degree: 3, knots: S, points });
    const curves = [
      curveLayer(fl.layer("curve"), { x: fl.x, y: fl.y, samplesPerSpan: 80 }),
      curveLayer(fr.layer("curve"), { x: fr.x, y: fr.y, samplesPerSpan: 80 }),
    ];
    const insertion = insertionLayer(fl.layer("work"), { x: fl.x, y: fl.y, labels: false });
    // Both figures show the same points; only the left one takes them in the tab order.
    const polygons = [fl, fr].map((f, k) =>
      controlPolygon(f.layer("polygon"), {
        x: f.x,
        y: f.y,
        readonly: k === 1,
        clamp: { x: [0, 8], y: [0, 4] },
        label: (i, p) => `control point ${i + 1} at (${p[0].toFixed(2)}, ${p[1].toFixed(2)})`,
        onMove(i, to) {
          points = points.map((p, j) => (j === i ? to : p));
          draw(0);
        },
        onEnd: () => ctx.stateChanged(),
      }),
    );
    const slider = rangeInput(intro, {
      label: "t",
      min: 0,
      max: 1,
      step: 0.01,
      value: t,
      onInput(v) {
        t = v;
        draw(0);
        ctx.replay();
      },
      onChange: () => ctx.stateChanged(),
    });

    function draw(ms: number): void {
      const s = spline();
      curves.forEach((c) => c.draw(s));
      polygons.forEach((p) => p.draw(points));
      slider.set(t);
      const run = evaluateByInsertion(s, t);
      const dc = deCasteljau(points, t);
      const k = Math.min(step, run.steps.length);
      const before =
        k === 0 ? null : k === 1 ? points : (run.steps[k - 2]!.spline.points.map((p) => [p[0]!, p[1]!]) as XY[]);
      const ins = k === 0 ? null : run.steps[k - 1]!;
      insertion.draw(
        ins === null
          ? null
          : { before: before!, after: ins.spline.points.map((p) => [p[0]!, p[1]!] as XY), weights: ins.weights },
        ms,
      );
      // de Casteljau's levels up to this step, each level's points.
      const levels = dc.levels.slice(1, step + 1);
      const lv = fr
        .layer("work")
        .selectAll<SVGGElement, number[][]>("g.level")
        .data(levels)
        .join((e) => {
          const g = e.append("g").attr("class", "level");
          g.append("polyline");
          return g;
        });
      lv.select("polyline").attr("points", (l) => l.map((p) => `${r2(fr.x(p[0]!))},${r2(fr.y(p[1]!))}`).join(" "));
      lv.selectAll<SVGCircleElement, number[]>("circle")
        .data((l) => l)
        .join("circle")
        .attr("r", 6)
        .attr("cx", (p) => r2(fr.x(p[0]!)))
        .attr("cy", (p) => r2(fr.y(p[1]!)));
      if (k === 0)
        compare.textContent = `t = ${formatFraction(t)}. Step through: each insertion of t makes the points of one level of de Casteljau's construction.`;
      else {
        // The points that insertion k made, against de Casteljau's level k.
        const made = ins!.weights.filter((w) => w.left !== w.right).map((w) => ins!.spline.points[w.index]!);
        const level = dc.levels[k]!;
        const gap = Math.max(...level.map((p, i) => Math.hypot(p[0]! - made[i]![0]!, p[1]! - made[i]![1]!)));
        compare.textContent = `Insertion ${k} made ${made.length} new point${made.length === 1 ? "" : "s"}; de Casteljau's level ${k} has ${level.length}. They differ by at most ${gap === 0 ? "0" : gap.toExponential(1)}.${k === 3 ? ` The last is f(t) = (${fixed(run.value[0]!)}, ${fixed(run.value[1]!)}).` : ""}`;
      }
      fl.describe(
        `Evaluation by insertion on [0,0,0,1,1,1] at t = ${formatFraction(t)}, after ${k} insertion${k === 1 ? "" : "s"}.`,
      );
      fr.describe(
        `de Casteljau's construction at s = ${formatFraction(t)}, ${step} level${step === 1 ? "" : "s"} shown.`,
      );
    }

    return {
      show(k, animate) {
        step = k;
        reveal(root, k);
        draw(animate ? ctx.duration() : 0);
      },
      ...links(
        numberLink(
          "t",
          () => t,
          (v) => (t = v),
          { initial: 0.35, min: 0, max: 1, what: "t" },
        ),
        pointsLink(
          () => points,
          (p) => (points = p),
          POINTS,
        ),
      ),
    };
  },
};
