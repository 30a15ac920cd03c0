import { defineSlide } from "../deck/slide.js";
import { formatFraction } from "../figures/fraction.js";
import { marksOf, subdivisionLevels } from "../figures/subdivisionLevels.js";
import { knotAxis, sub } from "../figures/knotAxis.js";
import { knotFrame } from "../figures/knotFrame.js";
import { planeFigure } from "../figures/planeFigure.js";
import type { XY } from "../figures/xy.js";
import { cornerCut, subdivide, type Spline } from "../kernel/index.js";
import { agreement, planePoints } from "../lecture/index.js";
import { block, para } from "./layout.js";

/** Seven control points in the plane, for a quadratic with evenly spaced knots. */
const POINTS: readonly XY[] = [
  [0.4, 0.6],
  [1.2, 3.2],
  [3.0, 3.6],
  [4.0, 1.0],
  [5.4, 0.8],
  [6.4, 3.2],
  [7.6, 2.0],
];
const DEGREE = 2;
/** [0, 0, 1, 2, ..., L, L]: evenly spaced knots with the lecture's ends, one more point than spans plus one. */
const KNOTS: readonly number[] = (() => {
  const L = POINTS.length - DEGREE;
  return [0, 0, ...Array.from({ length: L - 1 }, (_, i) => i + 1), L, L];
})();
const LEVELS = ["Cut every corner: level 1", "Cut again: level 2", "And again: level 3"] as const;
const AS_INSERTION = "The same as inserting every midpoint";
const spline = (p: readonly XY[]): Spline => ({ degree: DEGREE, knots: KNOTS, points: p });

export const chaikin = defineSlide({
  title: "Subdivision: Corner Cutting",
  pages: "",
  notes: `
    Chaikin's corner cutting (1974) is knot insertion in disguise. The curve is the quadratic with evenly spaced
    knots [0,0,1,2,3,4,5,5] and 7 control points in the plane.

    Steps: "Cut every corner: level 1" keeps the points at 1/4 and 3/4 of each leg (the end legs, with the
    lecture's ends, at their middle): 12 points. "Cut again: level 2" and "And again: level 3" give 22 and 42.
    Read the table: the number of spans doubles, and the distance from the polygon to the curve is divided
    by 4 each time. "The same as inserting every midpoint" inserts 1/2, 3/2, ..., 9/2 with the lecture's
    knot insertion (the page "The Knot Insertion"): the same 12 points. Drag a control point: all levels follow.

    Ask the room: why does the distance shrink four times and not two? Answer: the polygon is within a
    constant times $h^2$ of the curve, $h$ the knot spacing; halving $h$ quarters $h^2$.

    Misconception: "the polygon becomes the curve". Never at a finite level: it converges to it, and the
    curve itself never changes under insertion; only its description gets finer.
  `,
  steps: [...LEVELS, AS_INSERTION],
  state: {
    p: planePoints(POINTS),
  },
  layout: { columns: "even", dense: true },
  build({ text, figure, set, state, linkTo }) {
    para(
      text,
      "Chaikin (1974): cut every corner of the polygon. On every leg keep the points at $\\tfrac14$ and " +
        "$\\tfrac34$ of its length. With the lecture's ends (the curve starts at $p_1$), the end points stay and " +
        "the two end legs are cut at their middle.",
    );
    const table = block(text, "table", { className: "levels-table" });
    para(
      text,
      "Distance: the farthest a point of the polygon is from the point of the curve over its Greville abscissa.",
      { className: "caption" },
    );
    const same = para(text, "", { className: "caption", from: AS_INSERTION });
    same.classList.add("subdivision-same");
    // The page by its title, as a link: a slide's number changes when slides come in before it.
    const insertion = document.createElement("a");
    insertion.href = linkTo("The Knot Insertion");
    insertion.textContent = "The Knot Insertion";

    const message = block(figure, "p", { className: "state-message", role: "status" });
    const fig = planeFigure(figure, {
      height: 360,
      layers: ["older", "level", "cuts"],
      onMove(i, to) {
        message.textContent = set({ p: state().p.map((q, j) => (j === i ? to : q)) }) ?? "";
      },
      name: (i) => `p${i + 1}`,
    });
    const f = fig.frame;
    const drawn = subdivisionLevels(f);
    // The knots of the level shown, every value written while there is room for them; then those of level 0.
    const k = knotFrame(figure, { height: 70, layers: ["named", "dots"] });
    const named = knotAxis(k.layer("named"), { x: k.x, baseline: 26 });
    const sparse = knotAxis(k.layer("dots"), { x: k.x, baseline: 26 });
    const original = new Set(KNOTS);
    const status = para(figure, "", { className: "caption" });
    status.classList.add("subdivision-status");

    return ({ p }, step) => {
      const s = spline(p);
      const reached = LEVELS.filter((name) => step.from(name)).length;
      const asInsertion = step.from(AS_INSERTION);
      const levels = subdivide(s, LEVELS.length);
      // At the last step the figure is back at level 1, as the insertions make it.
      const shown = asInsertion ? 1 : reached;
      const level = levels[shown]!;
      fig.draw(s, { points: { textOf: (i) => `p${sub(i + 1)}`, classOf: () => (shown > 0 ? "idle-point" : null) } });
      // The polygons of the levels before, dashed; the level shown, with its points: the cut points
      // (corner cutting of the level before) and, at the last step, a ring round each the insertions make.
      const cut = shown === 0 ? [] : cornerCut(levels[shown - 1]!.spline.points).points;
      drawn.draw({
        older: levels.slice(1, shown).map((l) => l.spline.points),
        current: shown === 0 ? null : level.spline.points,
        marks: [...marksOf(cut, false), ...(asInsertion ? marksOf(level.spline.points, true) : [])],
      });

      // The knots of the level shown: their number doubles with each level.
      k.x.domain([KNOTS[0]!, KNOTS[KNOTS.length - 1]!]);
      const roomy = level.spline.knots.length <= 16;
      k.show("named", roomy);
      k.show("dots", !roomy);
      // Both drawn, one shown: the same markup however the step was reached.
      named.draw(level.spline.knots, DEGREE);
      sparse.draw(level.spline.knots, DEGREE, { labelled: (v) => original.has(v) });
      k.describe(`The knots of level ${shown}: [${level.spline.knots.map(formatFraction).join(", ")}].`);

      // The table: one row per level reached, its points, its distance, and the ratio to the level before.
      const rows = levels.slice(0, Math.max(reached, asInsertion ? LEVELS.length : 0) + 1);
      table.innerHTML =
        '<thead><tr><th scope="col">level</th><th scope="col">points</th><th scope="col">spans</th>' +
        '<th scope="col">distance</th><th scope="col">ratio</th></tr></thead><tbody>' +
        rows
          .map((l, i) => {
            const spans = l.spline.points.length - DEGREE;
            const ratio = i === 0 ? "" : (l.distance.distance / rows[i - 1]!.distance.distance).toFixed(3);
            return (
              `<tr${i === shown ? ' class="shown"' : ""}><td>${l.level}</td><td>${l.spline.points.length}</td>` +
              `<td>${spans}</td><td>${l.distance.distance.toFixed(4)}</td><td>${ratio}</td></tr>`
            );
          })
          .join("") +
        "</tbody>";

      const first = levels[1]!;
      const cutGap = Math.max(
        ...cornerCut(p).points.map((q, i) =>
          Math.hypot(q[0]! - first.spline.points[i]![0]!, q[1]! - first.spline.points[i]![1]!),
        ),
      );
      same.replaceChildren(
        `Insert the middle of every span, ${first.inserted.map(formatFraction).join(", ")}, one after the other, ` +
          "as in ",
        insertion,
        `: the ${first.spline.points.length} new control points and the ` +
          `${cornerCut(p).points.length} points of the corner cutting are ${agreement(cutGap)}.`,
      );
      status.textContent =
        shown === 0
          ? `A quadratic with evenly spaced knots [${KNOTS.join(",")}] and ${p.length} control points. ` +
            "Drag a point."
          : `Level ${shown}: ${level.spline.points.length} points, ${level.spline.knots.length} knots; ` +
            `the polygon is ${level.distance.distance.toFixed(4)} from the curve.`;
      f.describe(
        `The quadratic curve with its control polygon${shown > 0 ? ` and the polygon of level ${shown}` : ""}. ` +
          status.textContent,
      );
    };
  },
});
