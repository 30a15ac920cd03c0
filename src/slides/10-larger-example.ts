import { numbers } from "../deck/codecs.js";
import { defineSlide } from "../deck/slide.js";
import { formatFraction } from "../figures/fraction.js";
import { frame, r2 } from "../figures/frame.js";
import { functionFigure } from "../figures/functionFigure.js";
import { insertField } from "../figures/insertField.js";
import { knotAxis } from "../figures/knotAxis.js";
import { checkInsertion, dimension, evaluateMany, insertKnot, type Spline } from "../kernel/index.js";
import { A, B, O, O_VALUES, addedKnots, agreement, functionSpline } from "../lecture/index.js";
import { block, para, paras, toolbar } from "./layout.js";

const base = functionSpline(O, O_VALUES);
const [low, high] = [O.knots[0]!, O.knots[O.knots.length - 1]!];
/** The lecture's chain: O, then A = O + 2, then B = A + 1. */
const LECTURE = [...addedKnots(O.knots, A.knots)!, ...addedKnots(A.knots, B.knots)!];
/** Figures on this page with a hollow band (each mask needs its own id). */
let ghosts = 0;
/** The most knots a reader's chain may insert into O (the link's `ins` holds at most this many). */
const MAX_INSERTIONS = 12;

/** The splines O, O + ts[0], O + ts[0] + ts[1], ...: the knots must be insertable one after another. */
function chainOf(ts: readonly number[]): Spline[] {
  const splines = [base];
  for (const t of ts) splines.push(insertKnot(splines[splines.length - 1]!, t).spline);
  return splines;
}

/** Why the knots cannot be inserted into O one after another, or null when they can. */
function chainProblem(ts: readonly number[]): string | null {
  let s = base;
  for (const t of ts) {
    const problem = checkInsertion(s, t)[0];
    if (problem !== undefined) return `cannot be inserted into O one after another: ${problem.message}`;
    s = insertKnot(s, t).spline;
  }
  return null;
}

/**
 * The lecture's name of a knot vector of the chain: O, A or B when it is that knot vector, however
 * it was reached (1 then 2 gives B as 2 then 1 does: the same space, the same control values).
 */
function nameOf(knots: readonly number[]): string {
  const same = (k: readonly number[]) => k.length === knots.length && k.every((x, i) => x === knots[i]);
  return [O, A, B].find((named) => same(named.knots))?.name ?? "";
}

export const largerExample = defineSlide({
  title: "Pictorially, a larger example",
  pages: "10",
  notes: `
    Knot insertion as a way of counting: start from O = [0,0,0,2,4,4,4] and a function in $V(O)$, insert knots
    one at a time, and watch the table of knot vectors, lengths and dimensions.

    Steps: "Insert 2: O becomes A": length 8, dim 6. "Insert 1: A becomes B": length 9, dim 7. Each row adds one
    control value, while the graph stays inside the faint wide band of the first graph. "dim V = length − D + 1"
    states the lecture's conclusion. Click the knot axis, or type a knot, to make your own chain; Reset brings
    back the lecture's.

    Ask the room: after inserting 2 into O, is the function still the same function? Answer: yes, the graph does
    not move: it is the same function, now written in the bigger space $V(A)$ with one more control value.

    Misconception: inserting a knot does not change the curve, it changes the space. The dimension belongs to
    the space, not to the function: O has 5 control values, B has 7, and the function drawn is identical. That
    is also why $\\dim V = m - D + 1$ follows: every insertion adds 1 to both sides.
  `,
  steps: ["Insert 2: O becomes A", "Insert 1: A becomes B", "dim V = length − D + 1"],
  state: {
    ins: numbers({
      exact: true,
      what: "the inserted knots",
      initial: [],
      length: [0, MAX_INSERTIONS],
      min: low,
      max: high,
      open: true,
      digits: 6,
      refine: chainProblem,
    }),
  },
  layout: { columns: "even", dense: true },
  build({ text, figure, set }) {
    const intro = para(
      text,
      "Start from $V(O)$, $O = [0,0,0,2,4,4,4]$, and a function in it. Insert knots one at a time; click the " +
        "knot axis to insert one where you like.",
    );
    // The reader's own chain takes the place of the introduction, which asked for it.
    const yours = para(text, "", { className: "caption" });
    // A long chain of the reader's scrolls inside its box, the latest row in view.
    const box = block(text, "div", { className: "insert-table-box" });
    const table = block(box, "table", { className: "insert-table" });
    paras(text, [
      [
        "Each insertion adds exactly one control point, and the function stays the same: the same function, now " +
          "written in a space with one more dimension.",
        "Insert 2: O becomes A",
      ],
      [
        "Thus by an insertion of a knot, the dimension increases by exactly 1. It is easy to show now that " +
          "$\\dim V(A) = \\mathrm{length}(A) - D + 1$.",
        "dim V = length − D + 1",
      ],
    ]);

    const fig = functionFigure(figure, {
      width: 620,
      height: 390,
      yDomain: [-0.5, 3.5],
      // The knots are named on the knot axis under the graph; α names over it would crowd a long chain.
      breakLabels: false,
      readonly: true,
      under: ["ghost"],
    });
    // The first graph as a hollow band, two grey rails with the page between them: the graph after each
    // insertion runs inside it, its colours and dashes on the page as everywhere else.
    const ghostLayer = fig.frame.layer("ghost");
    const hollow = `ghost-hollow-${++ghosts}`;
    const mask = ghostLayer
      .append("mask")
      .attr("id", hollow)
      .attr("maskUnits", "userSpaceOnUse")
      .attr("x", 0)
      .attr("y", 0)
      .attr("width", fig.frame.width)
      .attr("height", fig.frame.height);
    mask.append("rect").attr("width", fig.frame.width).attr("height", fig.frame.height).attr("fill", "white");
    const inside = mask.append("path").attr("class", "ghost-inside");
    const ghost = ghostLayer.append("path").attr("class", "ghost-graph").attr("mask", `url(#${hollow})`);
    const axisFrame = frame(figure, {
      width: 620,
      height: 70,
      x: [low, high],
      y: [0, 1],
      label: "The knot axis: click it to insert a knot",
      layers: ["axis"],
      margin: { top: 8, right: 16, bottom: 8, left: 40 },
    });
    /** The knots inserted into O that the table shows now: the lecture's up to this step, or the reader's. */
    let shown: readonly number[] = [];
    /** Inserts t after the knots shown: the reader's chain starts from what is on screen. */
    const insert = (t: number): string | null => {
      const last = chainOf(shown)[shown.length]!;
      const problem = checkInsertion(last, t)[0]?.message ?? null;
      if (problem !== null) return problem;
      if (shown.length >= MAX_INSERTIONS) {
        return `At most ${MAX_INSERTIONS} knots can be inserted here; Reset starts again from O.`;
      }
      return set({ ins: [...shown, t] });
    };
    const axis = knotAxis(axisFrame.layer("axis"), {
      x: axisFrame.x,
      baseline: 44,
      onPick: (t) => {
        // Each refusal beside what caused it: a click's under the axis, a typed knot's under its field.
        field.clear();
        message.textContent = insert(Math.round(t * 20) / 20) ?? "";
      },
    });
    const tools = toolbar(figure, []);
    const field = insertField(tools, (t) => {
      message.textContent = "";
      return insert(t);
    });
    const message = block(figure, "p", { className: "knot-message", role: "status" });
    const samples = Array.from({ length: 161 }, (_, i) => low + ((high - low) * i) / 160);
    const before = evaluateMany(base, samples);

    return ({ ins }, step, how) => {
      // A link or Reset set the chain: a refusal from before it is old news.
      if (how.cause === "load") {
        message.textContent = "";
        field.clear();
      }
      const lectures = step.from("Insert 1: A becomes B") ? 2 : step.from("Insert 2: O becomes A") ? 1 : 0;
      // The reader's chain, once there is one, stands alone: the steps no longer add the lecture's rows to it.
      shown = ins.length > 0 ? ins : LECTURE.slice(0, lectures);
      const splines = chainOf(shown);
      const current = splines[splines.length - 1]!;
      fig.draw(current);
      // The first function, as drawn before any insertion (the figure's scales are set by its draw).
      const first = samples
        .map((t, i) => `${i === 0 ? "M" : "L"}${r2(fig.frame.x(t))},${r2(fig.frame.y(before[i]!))}`)
        .join("");
      ghost.attr("d", first);
      inside.attr("d", first);
      axis.draw(current.knots, current.degree);
      const after = evaluateMany(current, samples);
      let gap = 0;
      for (let i = 0; i < samples.length; i++) gap = Math.max(gap, Math.abs(after[i]! - before[i]!));
      const rows = splines.map((s, i) => {
        const added = i === 0 ? "" : `+ ${formatFraction(shown[i - 1]!)}`;
        const latest = i > 0 && i === splines.length - 1 ? "new" : "";
        return (
          `<tr class="${latest}"><td>${nameOf(s.knots)}</td><td>${added}</td>` +
          `<td class="knots">[${s.knots.map(formatFraction).join(",")}]</td><td>${s.knots.length}</td>` +
          `<td>${dimension(s.knots, s.degree)}</td></tr>`
        );
      });
      table.innerHTML =
        `<thead><tr><th scope="col"></th><th scope="col">added</th><th scope="col">knot vector</th>` +
        `<th scope="col">length</th><th scope="col">dim V</th></tr></thead><tbody>${rows.join("")}</tbody>`;
      yours.textContent =
        ins.length === 0
          ? ""
          : `These are your insertions into O, ${ins.length} of at most ${MAX_INSERTIONS}; the steps leave ` +
            `them as they are. Reset brings back the lecture's: ${LECTURE.map(formatFraction).join(", then ")}.`;
      yours.hidden = ins.length === 0;
      intro.hidden = !yours.hidden;
      box.scrollTop = box.scrollHeight;
      const n = splines.length - 1;
      fig.frame.describe(
        `A cubic spline function after ${n} insertion${n === 1 ? "" : "s"}: knot vector ` +
          `[${current.knots.map(formatFraction).join(", ")}], ${current.points.length} control values; ` +
          `compared with the first at ${samples.length} points it is ${agreement(gap)}.`,
      );
    };
  },
});
