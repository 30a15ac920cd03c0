import { choice } from "../deck/codecs.js";
import { defineSlide } from "../deck/slide.js";
import { marksOf, polylineOf, subdivisionLevels } from "../figures/subdivisionLevels.js";
import { planeFigure } from "../figures/planeFigure.js";
import { sub } from "../figures/knotAxis.js";
import type { XY } from "../figures/xy.js";
import { laneRiesenfeld, subdivide, type Point, type Spline, type SubdivisionLevel } from "../kernel/index.js";
import { agreement, planePoints } from "../lecture/index.js";
import { block, para } from "./layout.js";

/** Seven control points in the plane; the degree decides the knots. */
const POINTS: readonly XY[] = [
  [0.4, 0.6],
  [1.2, 3.2],
  [3.0, 3.6],
  [4.0, 1.0],
  [5.4, 0.8],
  [6.4, 3.2],
  [7.6, 2.0],
];
const DEGREES = [2, 3, 4] as const;
const LEVELS = ["Double, then average D times: level 1", "Level 2", "Level 3"] as const;
const AGAINST = "Against the insertions";
/** Evenly spaced knots with the lecture's ends for n points of degree D: [0 (D times), 1, ..., L (D times)]. */
const knotsFor = (D: number, n: number): number[] => {
  const L = n - D;
  return [...Array<number>(D).fill(0), ...Array.from({ length: L - 1 }, (_, i) => i + 1), ...Array<number>(D).fill(L)];
};
const gapOf = (a: Point, b: Point) => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!);
/** Lane and Riesenfeld's rule applied to the level before: its points, and which of them the insertions make too. */
function compare(before: SubdivisionLevel, level: SubdivisionLevel, D: number) {
  const { rounds } = laneRiesenfeld(before.spline.points, D);
  const made = rounds[D - 1]!;
  const ends = 2 * (D - 1);
  let inner = 0;
  let gap = 0;
  for (let i = ends; i < made.length - ends; i++) {
    inner++;
    gap = Math.max(gap, gapOf(made[i]!, level.spline.points[i]!));
  }
  return { rounds, made, inner, gap };
}

/** How many copies of the slide were built: each names its radio buttons apart. */
let copies = 0;

export const laneRiesenfeldSlide = defineSlide({
  title: "Subdivision: Lane and Riesenfeld",
  pages: "",
  notes: `
    Lane and Riesenfeld (1980) for any degree $D$: double every point, then $D$ times replace the polygon by
    the midpoints of its legs. For $D = 2$ that is Chaikin's cut at 1/4 and 3/4. The curve: 7 points, evenly
    spaced knots with the lecture's ends, degree 3 to start with (choose 2, 3 or 4).

    Steps: "Double, then average D times: level 1" draws the rounds of averaging (thin) and the new polygon.
    "Level 2" and "Level 3" do it again: the table shows the points (2n − D for n), the distance to the curve,
    and the ratio to the level before. "Against the insertions": the polygons are the insertions of every
    midpoint (the rings are Lane and Riesenfeld's points): they agree everywhere except the first and last
    $2(D - 1)$ points, where the lecture's end knots (multiplicity $D$) are not evenly spaced.

    Ask the room: why do the ends differ? Answer: the rule of averaging is knot insertion for evenly spaced
    knots; at a knot of multiplicity $D$ the spacing is zero, and insertion (the page "The Knot Insertion")
    takes its weights from the knots.

    Misconception: "higher degree, faster convergence". Each level still only quarters the distance.
  `,
  steps: [...LEVELS, AGAINST],
  state: {
    d: choice({ what: "the degree", initial: 3, options: DEGREES }),
    p: planePoints(POINTS),
  },
  layout: { columns: "even", dense: true },
  build({ text, figure, set, state, linkTo }) {
    para(
      text,
      "For degree $D$: double every point, then $D$ times take the midpoints of the legs. That is one level: " +
        "twice the spans, and the polygon closer to the curve.",
    );
    const controls = block(text, "div", { className: "defect-controls degree-controls", role: "radiogroup" });
    const caption = document.createElement("span");
    caption.textContent = "degree D =";
    // One name per copy of the slide (the presenter's and the overview's are copies too).
    caption.id = `defect-${1000 + ++copies}`;
    controls.setAttribute("aria-labelledby", caption.id);
    controls.append(caption);
    const radios = DEGREES.map((d) => {
      const label = document.createElement("label");
      const radio = document.createElement("input");
      radio.type = "radio";
      radio.name = caption.id;
      radio.value = String(d);
      radio.addEventListener("change", () => {
        message.textContent = set({ d }) ?? "";
      });
      label.append(radio, ` ${d}`);
      controls.append(" ", label);
      return { d, radio };
    });
    const message = block(text, "p", { className: "state-message", role: "status" });
    const table = block(text, "table", { className: "levels-table" });
    const against = para(text, "", { className: "caption", from: AGAINST });
    against.classList.add("subdivision-same");
    // The page by its title, as a link: a slide's number changes when slides come in before it.
    const insertion = document.createElement("a");
    insertion.href = linkTo("The Knot Insertion");
    insertion.textContent = "The Knot Insertion";

    const fig = planeFigure(figure, {
      height: 380,
      layers: ["older", "rounds", "level", "cuts"],
      onMove(i, to) {
        dragMessage.textContent = set({ p: state().p.map((q, j) => (j === i ? to : q)) }) ?? "";
      },
      name: (i) => `p${i + 1}`,
    });
    const f = fig.frame;
    const drawn = subdivisionLevels(f);
    const dragMessage = block(figure, "p", { className: "state-message", role: "status" });
    const status = para(figure, "", { className: "caption" });
    status.classList.add("subdivision-status");

    return ({ d, p }, step) => {
      for (const r of radios) r.radio.checked = r.d === d;
      const s: Spline = { degree: d, knots: knotsFor(d, p.length), points: p };
      const levels = subdivide(s, LEVELS.length);
      const reached = LEVELS.filter((name) => step.from(name)).length;
      const last = step.from(AGAINST);
      const shown = last ? LEVELS.length : reached;
      const level = levels[shown]!;
      fig.draw(s, { points: { textOf: (i) => `p${sub(i + 1)}`, classOf: () => (shown > 0 ? "idle-point" : null) } });
      const c = shown === 0 ? null : compare(levels[shown - 1]!, level, d);
      // The rounds of averaging before the last, thin; the new polygon; Lane and Riesenfeld's points as rings.
      f.layer("rounds")
        .selectAll("polyline")
        .data(c === null || last ? [] : c.rounds.slice(0, -1))
        .join("polyline")
        .attr("class", "lr-round")
        .attr("points", (q) => polylineOf(f, q));
      drawn.draw({
        older: levels.slice(1, shown).map((l) => l.spline.points),
        current: shown === 0 ? null : level.spline.points,
        marks: [
          ...(shown === 0 ? [] : marksOf(level.spline.points, false)),
          ...(c === null || !last ? [] : marksOf(c.made, true)),
        ],
      });

      const rows = levels.slice(0, Math.max(reached, last ? LEVELS.length : 0) + 1);
      table.innerHTML =
        '<thead><tr><th scope="col">level</th><th scope="col">points</th><th scope="col">distance</th>' +
        `<th scope="col">ratio</th>${last ? '<th scope="col">by the rule</th>' : ""}</tr></thead><tbody>` +
        rows
          .map((l, i) => {
            const ratio = i === 0 ? "" : (l.distance.distance / rows[i - 1]!.distance.distance).toFixed(3);
            const rule = i === 0 || !last ? "" : `${compare(rows[i - 1]!, l, d).inner} of ${l.spline.points.length}`;
            return (
              `<tr${i === shown ? ' class="shown"' : ""}><td>${l.level}</td><td>${l.spline.points.length}</td>` +
              `<td>${l.distance.distance.toFixed(4)}</td><td>${ratio}</td>${last ? `<td>${rule}</td>` : ""}</tr>`
            );
          })
          .join("") +
        "</tbody>";
      const ends = 2 * (d - 1);
      if (c === null) against.replaceChildren();
      else
        against.replaceChildren(
          "The polygons are the insertions of every midpoint (as in ",
          insertion,
          `). Away from the ends, Lane and Riesenfeld's ${c.inner} points of level ${shown} and the inserted ` +
            `ones are ${agreement(c.gap)}; the first and last ${ends} differ: there the end knots, of ` +
            `multiplicity ${d}, are not evenly spaced, and the insertions take other weights from them.`,
        );
      status.textContent =
        shown === 0
          ? `Degree ${d}, knots [${s.knots.join(",")}], ${p.length} control points. Drag a point.`
          : `Level ${shown}: ${level.spline.points.length} points, ${d} rounds of averaging after doubling; ` +
            `the polygon is ${level.distance.distance.toFixed(4)} from the curve, ` +
            `${(level.distance.distance / levels[shown - 1]!.distance.distance).toFixed(3)} times as far as ` +
            "before.";
      f.describe(`A degree-${d} curve with its control polygon. ${status.textContent}`);
    };
  },
});
