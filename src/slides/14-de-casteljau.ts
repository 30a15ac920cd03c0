import { number } from "../deck/codecs.js";
import { defineSlide } from "../deck/slide.js";
import { fixed, formatFraction } from "../figures/fraction.js";
import { casteljauLevels } from "../figures/casteljauLevels.js";
import { planeFigure } from "../figures/planeFigure.js";
import { parameterSlider } from "../figures/parameterSlider.js";
import { r2 } from "../figures/frame.js";
import { xy, xys, type XY } from "../figures/xy.js";
import { groups } from "../figures/groups.js";
import { sub } from "../figures/knotAxis.js";
import type { ScaleLinear } from "d3-scale";
import type { Point } from "../kernel/index.js";
import { deCasteljau } from "../kernel/index.js";
import { RECAP_POINTS, bezierSpline, planePoints } from "../lecture/index.js";
import { block, para } from "./layout.js";

/**
 * Where the name of f(t) goes, in pixels (its centre): of sixteen places around the point, the one
 * farthest from the curve, the polygon and every level's lines, so that it sits on none of them.
 */
function valueLabel(
  p: readonly XY[],
  t: number,
  x: ScaleLinear<number, number>,
  y: ScaleLinear<number, number>,
  text: string,
): XY {
  const px = (q: Point): XY => [x(q[0] ?? 0), y(q[1] ?? 0)];
  const dc = deCasteljau(p, t);
  const v = px(dc.value);
  const lines: XY[] = Array.from({ length: 101 }, (_, k) => px(deCasteljau(p, k / 100).value));
  for (const level of dc.levels.map((l) => l.map(px)))
    for (let j = 0; j + 1 < level.length; j++)
      for (let s = 0; s <= 20; s++) {
        const [a, b] = [level[j]!, level[j + 1]!];
        lines.push([a[0] + ((b[0] - a[0]) * s) / 20, a[1] + ((b[1] - a[1]) * s) / 20]);
      }
  // The label's box, about its size in the largest labels (a phone's, 22 units to the em).
  const [w, h] = [text.length * 0.6 * 22, 26];
  const clearance = (c: XY) =>
    Math.min(
      ...lines.map((q) =>
        Math.hypot(Math.max(0, Math.abs(q[0] - c[0]) - w / 2), Math.max(0, Math.abs(q[1] - c[1]) - h / 2)),
      ),
    );
  let best: XY = [v[0], v[1] - 30];
  let score = -1;
  for (let k = 0; k < 16; k++) {
    const [cx, cy] = [Math.cos((k * Math.PI) / 8), Math.sin((k * Math.PI) / 8)];
    const d = 14 + Math.abs(cx) * (w / 2) + Math.abs(cy) * (h / 2);
    const c: XY = [v[0] + cx * d, v[1] + cy * d];
    const sc = clearance(c);
    if (sc > score + 0.5) [best, score] = [c, sc];
  }
  return [r2(best[0]), r2(best[1])];
}

/** The steps, one per level of interpolation. */
const LEVELS = ["The first level", "The second level", "The third level: f(t)"] as const;

export const deCasteljauSlide = defineSlide({
  title: "The de Casteljau procedure",
  pages: "14",
  notes: `
    Evaluation of the cubic Bézier curve at $t$ by repeated interpolation, level by level. It starts at $t =
    0.4$ on the same polygon as the Re-Cap.

    Steps: "The first level": 3 points, each on an edge of the polygon. "The second level": 2 points on the
    edges between those. "The third level: f(t)": one point, drawn larger, the value $f(t)$; the status line
    gives it and the count, 6 interpolations. Drag $t$ and the levels replay; drag the points too.

    Ask the room: how many interpolations for 4 control points, and for $n + 1$? Answer: 3 + 2 + 1 = 6, and in
    general $n(n+1)/2$, which is the cost on the page "An Issue".

    Misconception: the ratio. The new point between $p_i$ and $p_{i+1}$ is $(1 - t) p_i + t p_{i+1}$: at $t =
    0.4$ it lies nearer to $p_i$, not nearer to $p_{i+1}$. Remind the room that every level is a convex
    combination of the one above: this is why the curve stays in the convex hull, the property the B-spline will
    inherit.
  `,
  steps: LEVELS,
  state: {
    t: number({ what: "the parameter t", initial: 0.4, min: 0, max: 1 }),
    p: planePoints(RECAP_POINTS, { what: "the control points" }),
  },
  layout: { columns: "even", dense: true },
  build({ text, figure, set, setAndReplay, state }) {
    para(
      text,
      "To evaluate the Bézier curve at $t$: interpolate between each two neighbours of the polygon in the ratio " +
        "$t : 1-t$, then between the new points, and so on, until one point is left. That point is $f(t)$.",
    );
    const status = para(text, "", { className: "eval-status" });
    para(
      text,
      "With $n + 1$ control points this takes $n(n+1)/2$ interpolations: " +
        `here ${deCasteljau(RECAP_POINTS, 0).interpolations}. Drag $t$, the points, or step through the levels.`,
      { className: "caption" },
    );
    const slider = parameterSlider(text, { value: 0.4, onInput: (t) => setAndReplay({ t }) });
    const fig = planeFigure(figure, {
      height: 540,
      layers: ["levels"],
      over: ["value"],
      samplesPerSpan: 80,
      margin: { top: 30, right: 30, bottom: 30, left: 30 },
      name: (i) => `p${i}`,
      points: { textOf: (i) => `p${sub(i)}` },
      onMove(i, to) {
        const p = state().p.map((q, j): XY => (j === i ? to : q));
        message.textContent = set({ p }) ?? "";
      },
    });
    const f = fig.frame;
    const levelsOf = casteljauLevels(f.layer("levels"), { x: f.x, y: f.y, r: 5, final: 8 });
    const message = block(figure, "p", { className: "knot-message", role: "status" });

    return ({ t, p }, step) => {
      slider.set(t);
      fig.draw(bezierSpline(p));
      const dc = deCasteljau(p, t);
      // levels[0] is the polygon; each step shows one more level of interpolated points.
      const shown = LEVELS.filter((name) => step.from(name)).length;
      const levels = dc.levels.slice(1, shown + 1).map((l) => xys(l));
      const last = levels.length - 1;
      // The level of one point is the last: that point, f(t), is drawn larger.
      levelsOf.draw(levels);
      // The last point is f(t): its name beside it, off the curve (across the last level's segment,
      // on the side away from the polygon, which the curve bends towards).
      const name = `f(${formatFraction(t)})`;
      const named = step.from("The third level: f(t)") ? [valueLabel(p, t, f.x, f.y, name)] : [];
      groups(f.layer("value"), "value-name", named, (g) => g.append("text").attr("class", "point-label"))
        .select("text")
        .attr("x", (d) => d[0])
        .attr("y", (d) => d[1])
        .attr("text-anchor", "middle")
        .attr("dominant-baseline", "central")
        .text(name);
      const made = levels.reduce((s, l) => s + l.length, 0);
      const value = xy(dc.value);
      status.textContent = step.before("The first level")
        ? `t = ${formatFraction(t)}: ${p.length} control points, ${dc.levels.length - 1} levels to go.`
        : step.before("The third level: f(t)")
          ? `Level ${shown}: ${levels[last]!.length} points, ${made} interpolations so far.`
          : `Level ${shown}: one point, f(${formatFraction(t)}) = (${fixed(value[0])}, ${fixed(value[1])}), ` +
            `after ${dc.interpolations} interpolations.`;
      f.describe(`de Casteljau's construction on a cubic at t = ${formatFraction(t)}: ${status.textContent}`);
    };
  },
});
