/**
 * The Bézier points of one piece after decoupling, on the spline the Decoupling slides draw for a
 * knot vector (src/lecture/decoupling.ts splineFor: its control points spread along the figure, up
 * and down), so that Show me shows exactly this problem. Only the heights (y-coordinates) are
 * asked: knot insertion treats each coordinate alike. Typed as a list; the kernel decouples
 * (`decouple`), and the worked solution inserts the piece's two ends until each occurs D times.
 */
import { axes } from "../../figures/axes.js";
import { formatFraction, fractionTex } from "../../figures/fraction.js";
import { r2 } from "../../figures/frame.js";
import { planeFigure } from "../../figures/planeFigure.js";
import { decouple, evaluateMany, insertKnot, multiplicity, type Insertion, type Spline } from "../../kernel/index.js";
import { splineFor } from "../../lecture/decoupling.js";
import { coarseMessage, compare, readTypedList, type Typed } from "../answers.js";
import type { Exercise } from "../exercise.js";
import { knotParams, knotsTex, randomKnots, type KnotProblem } from "../problems.js";
import type { Random } from "../random.js";
import { decimal, often, ordinals, pList, pName, range, times } from "./names.js";

export interface BezierProblem extends KnotProblem {
  /** Which piece, from the left (0-based). */
  readonly piece: number;
}

const exact = (value: number): Typed => ({ value, text: decimal(value), decimals: null });

/** The spline of the Decoupling slides for this knot vector. */
const splineOf = (p: KnotProblem): Spline => splineFor({ knots: p.knots, degree: p.degree });

/** The heights of the spline's control points. */
const heights = (p: KnotProblem): number[] => splineOf(p).points.map((q) => q[1]!);

/** Every piece after decoupling: its interval and the heights of its D + 1 Bézier points. */
const pieces = (p: KnotProblem) =>
  decouple(splineOf(p)).segments.map((s) => ({ interval: s.interval, heights: s.points.map((q) => q[1]!) }));

/** How many more times each end of the piece must be inserted to occur D times (0 at an end of β). */
function plan(p: BezierProblem): { at: number; more: number }[] {
  const [a, b] = pieces(p)[p.piece]!.interval;
  const [first, last] = [p.knots[0]!, p.knots[p.knots.length - 1]!];
  return [a, b].map((at) => ({ at, more: at === first || at === last ? 0 : p.degree - multiplicity(p.knots, at) }));
}

/** The control points (1-based) that act on the piece: p_(i−D+1) .. p_(i+1) for β_i = a < β_(i+1). */
function actingOn(p: BezierProblem): number[] {
  const [a] = pieces(p)[p.piece]!.interval;
  const i = p.knots.filter((k) => k <= a).length;
  return range(i - p.degree + 1, i + 1);
}

/**
 * A piece needing one or two insertions (three or four are long by hand), on a knot vector of
 * degree 2 or 3 whose interior knots all need inserting.
 */
function generate(random: Random): BezierProblem {
  let problem: BezierProblem | null = null;
  for (let tries = 0; tries < 20; tries++) {
    const v = randomKnots(random, { degrees: [2, 2, 3], interior: [1, 2], maxMultiplicity: (d) => d - 1 });
    problem = { ...v, piece: random.int(0, pieces(v).length - 1) };
    const total = plan(problem).reduce((s, e) => s + e.more, 0);
    if (total >= 1 && total <= 2) return problem;
  }
  return problem!;
}

/** The insertions of the worked solution: each end of the piece inside β, until it occurs D times. */
function insertions(p: BezierProblem): Insertion[] {
  const steps: Insertion[] = [];
  let spline = splineOf(p);
  for (const { at, more } of plan(p)) {
    for (let r = 0; r < more; r++) {
      const step = insertKnot(spline, at);
      steps.push(step);
      spline = step.spline;
    }
  }
  return steps;
}

/**
 * The heights of the piece's Bézier points by the worked solution's insertions (the kernel's weights),
 * each new height (1 − w) · left + w · right, or, with `swap`, w · left + (1 − w) · right: the
 * typical mistake of a weight taken from the wrong side. Read off the last polygon, from the point at
 * the piece's left end (the first of its D equal knots) on.
 */
export function byInsertion(p: BezierProblem, swap = false): number[] {
  let h = heights(p);
  let knots: readonly number[] = p.knots;
  for (const step of insertions(p)) {
    const before = h;
    h = step.weights.map((w) =>
      w.left === w.right
        ? before[w.left]!
        : swap
          ? w.weight * before[w.left]! + (1 - w.weight) * before[w.right]!
          : (1 - w.weight) * before[w.left]! + w.weight * before[w.right]!,
    );
    knots = step.spline.knots;
  }
  const from = knots.indexOf(pieces(p)[p.piece]!.interval[0]);
  return h.slice(from, from + p.degree + 1);
}

const matches = (answer: readonly Typed[], values: readonly number[]) =>
  answer.length === values.length && answer.every((t, j) => compare(t, values[j]!) === "equal");

export const bezierPointsExercise: Exercise<BezierProblem, Typed[]> = {
  id: "bezier-points",
  name: "The Bézier points of one piece",
  generate,
  question(p) {
    const [a, b] = pieces(p)[p.piece]!.interval;
    const h = heights(p);
    return (
      `On the spline of the Decoupling slides for $D = ${p.degree}$, $\\beta = ${knotsTex(p.knots)}$, the points ` +
      `$p_1, \\dots, p_{${h.length}}$ have the heights $${heightsTex(h)}$. Decouple it: what are the heights of ` +
      `the Bézier points of its piece on $[${fractionTex(a)}, ${fractionTex(b)}]$, from left to right?`
    );
  },
  answer: {
    type: "typed",
    label: "Heights:",
    format: "heights, such as 1.5 2.25 3",
    read: (text) => readTypedList(text, "heights"),
    write: (answer) => answer.map((t) => t.text).join(" "),
  },
  solve: (p) => pieces(p)[p.piece]!.heights.map(exact),
  check(p, answer) {
    const all = pieces(p);
    const { interval, heights: right } = all[p.piece]!;
    const [a, b] = interval.map(formatFraction);
    const D = p.degree;
    if (answer.length !== D + 1) {
      return {
        correct: false,
        message:
          `A Bézier piece of degree ${D} has D + 1 = ${D + 1} points; you gave ${answer.length} ` +
          `height${answer.length === 1 ? "" : "s"}.`,
      };
    }
    const match = answer.map((t, j) => compare(t, right[j]!));
    if (match.every((m) => m === "equal")) {
      return {
        correct: true,
        message:
          `Yes: these are the Bézier points of the piece on [${a}, ${b}]; the first and the last are on the ` +
          `curve, at t = ${a} and t = ${b}.`,
      };
    }
    if (match.every((m) => m !== "different")) {
      const j = match.indexOf("coarse");
      return { correct: false, message: `The ${ordinals([j + 1])} height: ${coarseMessage(answer[j]!, right[j]!)}` };
    }
    const own = actingOn(p);
    const ends = plan(p).filter((e) => e.more > 0);
    const inserted = ends.map((e) => `${formatFraction(e.at)} ${often(e.more)} more`).join(" and ");
    if (
      matches(
        answer,
        own.map((j) => heights(p)[j - 1]!),
      )
    ) {
      return {
        correct: false,
        message:
          `Those are the heights of ${pList(own)}, the spline's own points on [${a}, ${b}]. Decoupling first ` +
          `inserts ${inserted}, until ${ends.length === 1 ? "it occurs" : "each occurs"} D = ${D} times, and ` +
          "that moves the points near the ends.",
      };
    }
    if (matches(answer, [...right].reverse())) {
      return {
        correct: false,
        message: `Those are the right heights in the reverse order: start with the point at t = ${a}, the left end.`,
      };
    }
    const other = all.findIndex((s, k) => k !== p.piece && matches(answer, s.heights));
    if (other >= 0) {
      const [c, d] = all[other]!.interval.map(formatFraction);
      return {
        correct: false,
        message: `Those are the Bézier points of the piece on [${c}, ${d}]; this question asks for [${a}, ${b}].`,
      };
    }
    const mirror = byInsertion(p, true);
    if (mirror.some((v, k) => Math.abs(v - right[k]!) > 1e-9) && matches(answer, mirror)) {
      return {
        correct: false,
        message:
          "A weight is taken from the wrong side: each new point of an insertion is (1 − w) · left + w · right, " +
          "where w is how far the new abscissa lies from the left one towards the right one, as on “The Knot " +
          "Insertion”.",
      };
    }
    const wrong = match.flatMap((m, j) => (m === "different" ? [j] : []));
    const [first, last] = [p.knots[0]!, p.knots[p.knots.length - 1]!];
    const j = wrong[0]!;
    const at = j === 0 ? interval[0] : j === D ? interval[1] : null;
    let look: string;
    if (at === null) {
      look =
        `The inner points come from inserting ${inserted}: redo the weights of each insertion, ` +
        "(1 − w) · left + w · right, as on “The Knot Insertion”.";
    } else if (at === first || at === last) {
      const q = at === first ? 1 : heights(p).length;
      look =
        `The ${at === first ? "first" : "last"} Bézier point is ${pName(q)} itself: the spline ` +
        `${at === first ? "starts" : "ends"} at its ${at === first ? "first" : "last"} control point.`;
    } else {
      look =
        `The ${j === 0 ? "first" : "last"} Bézier point is on the curve, at t = ${formatFraction(at)}: the point ` +
        `that the last insertion of ${formatFraction(at)} makes, once it occurs D = ${D} times.`;
    }
    return {
      correct: false,
      message:
        (wrong.length === D + 1
          ? "None of the heights is right. "
          : `The ${ordinals(wrong.map((k) => k + 1))} ${wrong.length === 1 ? "height is" : "heights are"} not ` +
            "right. ") + look,
    };
  },
  hint: (p) =>
    `Only the piece's two ends matter: insert each end inside $\\beta$ until it occurs $D = ${p.degree}$ times. ` +
    `Then the $D + 1 = ${p.degree + 1}$ points from one end of the piece to the other are its Bézier points. ` +
    "Insertion treats each coordinate alike: the heights alone will do.",
  solution(p) {
    const { interval, heights: right } = pieces(p)[p.piece]!;
    const [a, b] = interval.map(fractionTex);
    const own = actingOn(p);
    const h = heights(p);
    const lines = [
      `On $[${a}, ${b}]$ the control points that act are $${own.map((j) => `p_{${j}}`).join(", ")}$, at the ` +
        `heights $${heightsTex(own.map((j) => h[j - 1]!))}$.`,
    ];
    let before = h;
    for (const step of insertions(p)) {
      const after = step.spline.points.map((q) => q[1]!);
      const made = step.weights.filter((w) => w.left !== w.right && w.weight > 0 && w.weight < 1);
      lines.push(
        `Insert $${fractionTex(step.t)}$ (it then occurs ${times(step.multiplicityAfter)}): ` +
          made
            .map(
              (w) =>
                `$${fractionTex(1 - w.weight)} \\cdot ${decimal(before[w.left]!)} + ${fractionTex(w.weight)} \\cdot ` +
                `${decimal(before[w.right]!)} = ${decimal(after[w.index]!)}$`,
            )
            .join("; ") +
          ".",
      );
      before = after;
    }
    lines.push(
      `Now each end of the piece inside $\\beta$ occurs $D = ${p.degree}$ times, and the piece's Bézier points ` +
        `are the ${p.degree + 1} points from $t = ${a}$ to $t = ${b}$: heights $${heightsTex(right)}$.`,
    );
    return lines;
  },
  showMe: (p) => ({
    title: "Decoupling: the Bézier pieces",
    step: 1,
    params: knotParams(p),
    label: "See the pieces on “Decoupling: the Bézier pieces”",
  }),
  figure: (host, p) => bezierPicture(host, p),
  perturb(_p, answer, random) {
    const j = random.int(0, answer.length - 1);
    const shift = random.pick([-0.25, -0.1, 0.1, 0.25]);
    return answer.map((t, k) => (k === j ? exact(t.value + shift) : t));
  },
};

/** A list of heights, as decimals (also as TeX). */
function heightsTex(values: readonly number[]): string {
  return values.map(decimal).join(", ");
}

/** The spline with its control points named, the piece asked about drawn thick, its ends ringed. */
function bezierPicture(host: HTMLElement, p: BezierProblem): void {
  const spline = splineOf(p);
  const [a, b] = pieces(p)[p.piece]!.interval;
  const fig = planeFigure(host, {
    readonly: true,
    // Low enough that the worked solution fits under it on the stage.
    width: 620,
    height: 230,
    // The points of every such spline lie between 0.9 and 3.1 in height, from 0.5 to 7.5 across.
    box: { x: [0, 8], y: [0.45, 3.55] },
    // Room on the left for the heights' scale.
    margin: { top: 14, right: 12, bottom: 14, left: 48 },
    under: ["axes", "piece"],
    over: ["ends"],
  });
  const f = fig.frame;
  axes(f.layer("axes"), { x: f.x, y: f.y, xTicks: [], yTicks: [1, 2, 3], yLabel: "height" }).draw();
  fig.draw(spline, { points: { textOf: (i) => pName(i + 1) } });
  const ts = Array.from({ length: 61 }, (_, k) => a + ((b - a) * k) / 60);
  const v = evaluateMany(spline, ts);
  const d = ts.map((_, k) => `${k === 0 ? "M" : "L"}${r2(f.x(v[2 * k]!))},${r2(f.y(v[2 * k + 1]!))}`).join("");
  f.layer("piece").append("path").attr("class", "exercise-piece").attr("d", d);
  const ends = [0, ts.length - 1].map((k) => [v[2 * k]!, v[2 * k + 1]!] as const);
  f.layer("ends")
    .selectAll("circle")
    .data(ends)
    .join("circle")
    .attr("class", "exercise-piece-end")
    .attr("r", 12)
    .attr("cx", (q) => r2(f.x(q[0])))
    .attr("cy", (q) => r2(f.y(q[1])));
  f.describe(
    `The spline of the Decoupling slides on [${p.knots.map(formatFraction).join(", ")}], degree ${p.degree}, with ` +
      `its control points ${pList(range(1, spline.points.length))}; the piece on [${formatFraction(a)}, ` +
      `${formatFraction(b)}] is drawn thick, its two ends ringed.`,
  );
}
