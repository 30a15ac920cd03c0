import { defineSlide } from "../deck/slide.js";
import { fixed, formatFraction } from "../figures/fraction.js";
import { casteljauLevels } from "../figures/casteljauLevels.js";
import { insertionLayer } from "../figures/insertionLayer.js";
import { keepPlaced, placeLabel } from "../figures/labelSpot.js";
import type { Frame } from "../figures/frame.js";
import { groups } from "../figures/groups.js";
import { planeFigure } from "../figures/planeFigure.js";
import { parameterSlider } from "../figures/parameterSlider.js";
import { xy, xys, type XY } from "../figures/xy.js";
import { deCasteljau, evaluateByInsertion } from "../kernel/index.js";
import { agreement, bezierSpline, parameterState, planePoints } from "../lecture/index.js";
import { block, columns, para } from "./layout.js";

/** A cubic Bézier polygon: on S = [0,0,0,1,1,1] its four points are the B-spline's. */
const POINTS: readonly XY[] = [
  [0.4, 0.6],
  [1.6, 3.4],
  [5.6, 3.6],
  [7.4, 0.8],
];
/** The two figures' titles: the text and the captions name the figures by them, not by where they are. */
const BY_INSERTION = "By knot insertion";
const BY_CASTELJAU = "By de Casteljau's construction";
/** One step per insertion of t, each one level of de Casteljau's construction. */
const INSERTIONS = [
  "Insert t once: de Casteljau's first level",
  "Insert t twice: the second level",
  "Insert t three times: the point",
] as const;

export const bezierCase = defineSlide({
  title: "The Bézier Case",
  pages: "20",
  notes: `
    On S = [0,0,0,1,1,1] the evaluation by insertion ("By knot insertion") and de Casteljau's construction ("By
    de Casteljau's construction") side by side, on the same four points. $t$ starts at 0.35.

    Steps: "Insert t once: de Casteljau's first level": the insertion makes 3 new points, de Casteljau's first
    level has 3, and the caption compares them. "Insert t twice: the second level": 2 and 2. "Insert t three
    times: the point": one point, $f(t)$, named on both figures. Drag $t$ or a point and step again.

    Ask the room: why do they agree? Answer: on S every Greville abscissa is $i/3$ and the new $\\eta$ falls
    between two neighbours in the ratio $t : 1 - t$, so insertion interpolates each edge at $t$, which is
    exactly de Casteljau's rule.

    Also ask: at $t = 0$, how many insertions? None: 0 already occurs 3 times, $D$ of them, and $f(0) = p_1$.

    Misconception: de Boor's algorithm is not a different method that happens to give the same curve. On the
    Bézier knot vector it is de Casteljau, step for step; in general it is de Casteljau with unequal weights
    taken from the knots.
  `,
  steps: INSERTIONS,
  state: {
    t: parameterState(bezierSpline(POINTS), 0.35),
    p: planePoints(POINTS),
  },
  layout: { dense: true },
  build({ root, set, setAndReplay, state }) {
    const intro = block(root, "div");
    para(
      intro,
      "On $S = [0,0,0,1,1,1]$ the evaluation by knot insertion and de Casteljau's construction make the same " +
        "points, level by level. Drag t or the points.",
    );
    const compare = para(intro, "", { className: "caption" });
    const { text: left, figure: right } = columns(root, "even");
    const shape = { width: 600, height: 340, samplesPerSpan: 80, layers: ["work"], over: ["value"] } as const;
    para(left, BY_INSERTION, { tag: "h3", className: "caption" }).classList.add("figure-title");
    para(right, BY_CASTELJAU, { tag: "h3", className: "caption" }).classList.add("figure-title");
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
    const levelsOf = casteljauLevels(fr.frame.layer("work"), { x: fr.frame.x, y: fr.frame.y, r: 6 });
    const slider = parameterSlider(intro, {
      value: state().t,
      onInput(t) {
        message.textContent = setAndReplay({ t }) ?? "";
      },
    });
    const message = block(intro, "p", { className: "state-message", role: "status" });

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
      levelsOf.draw(levels);
      // The last level's one point is f(t): named on both figures, on the side of the curve away from the polygon.
      const last = reached === INSERTIONS.length;
      const at = xy(dc.value);
      const side = dc.levels[1]!.map(xy);
      const away: XY = [
        at[0] - side.reduce((a, q) => a + q[0], 0) / side.length,
        at[1] - side.reduce((a, q) => a + q[1], 0) / side.length,
      ];
      const after = ins === null ? [] : xys(ins.spline.points);
      nameValue(fl.frame, last, at, away, after);
      nameValue(fr.frame, last, at, away, []);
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
      const named = last ? `, the point f(t) named` : "";
      fl.frame.describe(
        `${BY_INSERTION} on [0,0,0,1,1,1] at t = ${formatFraction(t)}, ` +
          `after ${k} insertion${k === 1 ? "" : "s"}${named}.`,
      );
      fr.frame.describe(
        `${BY_CASTELJAU} at t = ${formatFraction(t)}, ${reached} level${reached === 1 ? "" : "s"} shown${named}.`,
      );
    };
  },
});

/**
 * Names the point f(t) (at, in the plane) on a figure, or nothing (shown false): placed off the curve, the
 * lines and the points, best in the direction `away` (in the plane). `moving`: points of an insertion still
 * sliding into place, in the way where they end.
 */
function nameValue(f: Frame, shown: boolean, at: XY, away: XY, moving: readonly XY[]): void {
  const spot: XY = [f.x(at[0]), f.y(at[1])];
  const [dx, dy] = [f.x(at[0] + away[0]) - spot[0], f.y(at[1] + away[1]) - spot[1]];
  const length = Math.hypot(dx, dy);
  const prefer: XY = length > 1e-9 ? [dx / length, dy / length] : [0, 1];
  const names = groups(f.layer("value"), "value-name", shown ? [at] : [], (g) =>
    g.append("text").attr("class", "point-label"),
  )
    .select<SVGTextElement>("text")
    .text("f(t)");
  keepPlaced(f.svg.node(), "value-name", () =>
    names.each(function () {
      placeLabel(this, spot, {
        prefer,
        clear: 10,
        skipCircle: (c) => c.closest(".new-points") !== null,
        points: moving.map((q): [XY, number] => [[f.x(q[0]), f.y(q[1])], 6]),
      });
    }),
  );
}
