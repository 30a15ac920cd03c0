import { number } from "../deck/codecs.js";
import { defineSlide } from "../deck/slide.js";
import { fixed, formatFraction } from "../figures/fraction.js";
import { casteljauLevels } from "../figures/casteljauLevels.js";
import { planeFigure } from "../figures/planeFigure.js";
import { parameterSlider } from "../figures/parameterSlider.js";
import { xy, xys, type XY } from "../figures/xy.js";
import { deCasteljau } from "../kernel/index.js";
import { RECAP_POINTS, bezierSpline, planePoints } from "../lecture/index.js";
import { block, para } from "./layout.js";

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
      height: 440,
      layers: ["levels"],
      samplesPerSpan: 80,
      name: (i) => `p${i}`,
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
