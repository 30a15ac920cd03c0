import { planeFigure } from "../figures/planeFigure.js";
import type { XY } from "../figures/controlPolygon.js";
import { rangeInput } from "../figures/rangeInput.js";
import { fixed, formatFraction } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
import type { SlideSpec } from "../deck/types.js";
import { deCasteljau } from "../kernel/index.js";
import { bezierKnots } from "./12-greville-abscissa.js";
import { columns, links, numberLink, para, pointsLink, reveal } from "./layout.js";

const POINTS: XY[] = [
  [0.5, 0.5],
  [1.5, 3.5],
  [5.5, 3.6],
  [7.5, 0.7],
];

export const deCasteljauSlide: SlideSpec = {
  title: "The de Casteljau procedure",
  pages: "14",
  steps: ["The first level", "The second level", "The third level: f(t)"],
  build(root, ctx) {
    const { text, figure } = columns(root, "even");
    root.classList.add("dense");
    para(
      text,
      "To evaluate the Bézier curve at $t$: interpolate between each two neighbours of the polygon in the ratio $t : 1-t$, then between the new points, and so on, until one point is left. That point is $f(t)$.",
    );
    const status = para(text, "");
    status.classList.add("eval-status");
    para(
      text,
      `With $n + 1$ control points this takes $n(n+1)/2$ interpolations: here ${deCasteljau(POINTS, 0).interpolations}. Drag $t$, the points, or step through the levels.`,
    ).classList.add("caption");
    let t = 0.4;
    const slider = rangeInput(text, {
      label: "t",
      min: 0,
      max: 1,
      step: 0.01,
      value: t,
      onInput(v) {
        t = v;
        draw();
        ctx.replay();
      },
      onChange: () => ctx.stateChanged(),
    });
    let step = 0;
    let points = POINTS.map((p) => [...p] as XY);
    const {
      frame: f,
      curve,
      polygon,
    } = planeFigure(figure, {
      height: 440,
      layers: ["levels"],
      samplesPerSpan: 80,
      name: (i) => `p${i}`,
      onMove(i, to) {
        points = points.map((p, j) => (j === i ? to : p));
        draw();
      },
      onEnd: () => ctx.stateChanged(),
    });

    function draw(): void {
      slider.set(t);
      curve.draw({ degree: 3, knots: bezierKnots(3), points });
      polygon.draw(points);
      const dc = deCasteljau(points, t);
      const levels = dc.levels.slice(1, step + 1).map((l, k) => ({ l, k }));
      const lv = f
        .layer("levels")
        .selectAll<SVGGElement, (typeof levels)[number]>("g.level")
        .data(levels)
        .join((e) => {
          const g = e.append("g").attr("class", "level");
          g.append("polyline");
          return g;
        });
      lv.classed("final", (d) => d.l.length === 1);
      lv.select("polyline").attr("points", (d) => d.l.map((p) => `${r2(f.x(p[0]!))},${r2(f.y(p[1]!))}`).join(" "));
      lv.selectAll<SVGCircleElement, number[]>("circle")
        .data((d) => d.l)
        .join("circle")
        .attr("r", (p) => (dc.levels[dc.levels.length - 1]![0] === p ? 8 : 5))
        .attr("cx", (p) => r2(f.x(p[0]!)))
        .attr("cy", (p) => r2(f.y(p[1]!)));
      const made = dc.levels.slice(1, step + 1).reduce((s, l) => s + l.length, 0);
      status.textContent =
        step === 0
          ? `t = ${formatFraction(t)}: ${points.length} control points, ${dc.levels.length - 1} levels to go.`
          : step < dc.levels.length - 1
            ? `Level ${step}: ${dc.levels[step]!.length} points, ${made} interpolations so far.`
            : `Level ${step}: one point, f(${formatFraction(t)}) = (${fixed(dc.value[0]!)}, ${fixed(dc.value[1]!)}), after ${dc.interpolations} interpolations.`;
      f.describe(`de Casteljau's construction on a cubic at t = ${formatFraction(t)}: ${status.textContent}`);
    }

    return {
      show(k) {
        step = k;
        reveal(root, k);
        draw();
      },
      ...links(
        numberLink(
          "t",
          () => t,
          (v) => (t = v),
          { initial: 0.4, min: 0, max: 1, what: "t" },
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
