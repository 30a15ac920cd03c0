/**
 * Gr(β): the Greville abscissae ξ_i = (β_i + ... + β_(i+D−1)) / D, i = 1 .. m − D + 1, typed as a
 * list of fractions (or decimals, correctly rounded). The kernel's greville gives them, and its
 * windows of other widths (grevilleUnchecked) recognize the typical mistakes: averaging D + 1
 * knots, or D − 1; starting at the second window or stopping before the last; sums not divided.
 */
import { greville } from "../../kernel/index.js";
import { grevilleUnchecked } from "../../kernel/greville.js";
import { formatFraction, fractionTex as ft } from "../../figures/fraction.js";
import { sub } from "../../figures/knotAxis.js";
import { coarseMessage, compare, readTypedList, written, type Typed } from "../answers.js";
import type { Exercise, Verdict } from "../exercise.js";
import { knotParams, knotsTex, listTex, randomKnots, type KnotProblem } from "../problems.js";
import type { Random } from "../random.js";
import { knotPicture } from "./knotPicture.js";

const f = formatFraction;
const xiName = (i: number) => `ξ${sub(i + 1)}`;
const exact = (v: number): Typed => ({ value: v, text: written(v), decimals: null });

/** Whether every typed number equals the value in its place (exact, or correctly rounded). */
const matches = (typed: readonly Typed[], values: readonly number[]) =>
  typed.length === values.length && typed.every((t, i) => compare(t, values[i]!) === "equal");

function listWords(items: readonly string[]): string {
  if (items.length <= 1) return items.join("");
  return `${items.slice(0, -1).join(", ")} and ${items[items.length - 1]!}`;
}

/** Knots i .. i + D − 1 (0-based i) in words: "β₃ and β₄ (1 and 2)". */
function window(p: KnotProblem, i: number): string {
  const idx = Array.from({ length: p.degree }, (_, j) => i + j);
  return `${listWords(idx.map((j) => `β${sub(j + 1)}`))} ` + `(${listWords(idx.map((j) => f(p.knots[j]!)))})`;
}

export const grevilleExercise: Exercise<KnotProblem, Typed[]> = {
  id: "greville",
  name: "The Greville abscissae Gr(β)",
  generate(random: Random) {
    // Few enough windows to average by hand: at most 9.
    const degree = random.pick([2, 3]);
    return randomKnots(random, {
      degrees: [degree],
      interior: degree === 2 ? [1, 3] : [1, 2],
      maxMultiplicity: () => 2,
    });
  },
  question: (p) =>
    `Write $Gr(\\beta)$, the Greville abscissae $\\xi_1, \\xi_2, \\ldots$ in order, for the degree ` +
    `$D = ${p.degree}$ and $\\beta = ${knotsTex(p.knots)}$.`,
  answer: {
    type: "typed",
    label: "Gr(β) =",
    format: "fractions or decimals in order, such as 0, 1/3, 2.5",
    read: (text) => readTypedList(text, "Greville abscissae"),
    write: (xi) => xi.map((t) => t.text).join(", "),
  },
  solve: (p) => greville(p.knots, p.degree).map(exact),
  check: (p, typed) => checkGreville(p, typed),
  hint: (p) =>
    `Slide a window of $D = ${p.degree}$ consecutive knots along $\\beta$, one knot at a time; each ` +
    "window's average is one $\\xi_i$. How many windows fit?",
  solution(p) {
    const D = p.degree;
    const m = p.knots.length;
    const xi = greville(p.knots, D);
    const each = xi.map((v, i) => {
      const sum = p.knots
        .slice(i, i + D)
        .map(f)
        .join(" + ");
      return `$\\xi_{${i + 1}} = (${sum})/${D} = ${listTex([v])}$`;
    });
    return [
      `A window of $D = ${D}$ consecutive knots fits $m - D + 1 = ${m} - ${D} + 1 = ${xi.length}$ times in ` +
        `$\\beta$: one abscissa per control point.`,
      `${each.join(", ")}.`,
      `So $Gr(\\beta) = \\{${listTex(xi)}\\}$: it starts at the first knot, $${ft(xi[0]!)}$, and ends at the ` +
        `last, $${ft(xi[xi.length - 1]!)}$.`,
    ];
  },
  showMe: (p) => ({
    title: "The General Case",
    step: 2,
    params: knotParams(p),
    label: "Slide the windows on “The General Case”",
  }),
  figure: (host, p) =>
    knotPicture(host, p, {
      caption: `The knot vector ${p.knots.map(f).join(", ")} on an axis, each knot a stack of dots.`,
    }),
  perturb(p, answer, random) {
    const D = p.degree;
    const xi = answer.map((t) => t.value);
    const which = random.int(0, 4);
    if (which === 0) return grevilleUnchecked(p.knots, D + 1).map(exact);
    if (which === 1) return xi.slice(1).map(exact);
    if (which === 2) return [...xi, xi[xi.length - 1]!].map(exact);
    if (which === 3) return xi.map((v) => v * D).map(exact);
    // One entry off by 1/D, inside.
    const i = random.int(1, Math.max(1, xi.length - 2));
    return xi.map((v, j) => (j === i ? v + (random.chance(0.5) ? 1 : -1) / D : v)).map(exact);
  },
};

/** The typed abscissae against the kernel's, naming the mistake when it is a typical one. */
export function checkGreville(p: KnotProblem, typed: readonly Typed[]): Verdict {
  const D = p.degree;
  const m = p.knots.length;
  const xi = greville(p.knots, D);
  const n = xi.length;
  const no = (message: string): Verdict => ({ correct: false, message });
  const count = `There must be m − D + 1 = ${m} − ${D} + 1 = ${n} of them, one per window of ${D} consecutive knots`;
  if (matches(typed, xi)) {
    return {
      correct: true,
      message: `Yes: the ${n} averages of ${D} consecutive knots, from ${f(xi[0]!)} to ${f(xi[n - 1]!)}.`,
    };
  }
  if (matches(typed, grevilleUnchecked(p.knots, D + 1))) {
    return no(`You have averaged D + 1 = ${D + 1} knots at a time; each ξ averages D = ${D}. ${count}.`);
  }
  if (matches(typed, p.knots)) {
    return no(`You have written the knots themselves; each ξ averages ${D} consecutive knots. ${count}.`);
  }
  if (D > 1 && matches(typed, grevilleUnchecked(p.knots, D - 1))) {
    return no(`You have averaged D − 1 = ${D - 1} knots at a time; each ξ averages D = ${D}. ${count}.`);
  }
  if (matches(typed, xi.slice(1))) {
    return no(`You have started at the second window: ξ₁ averages the first ${D} knots, ${window(p, 0)}. ${count}.`);
  }
  if (matches(typed, xi.slice(0, -1))) {
    return no(
      `You have stopped one window early: the last one, ${xiName(n - 1)}, averages the last ${D} knots, ` +
        `${window(p, n - 1)}. ${count}.`,
    );
  }
  if (
    matches(
      typed,
      xi.map((v) => v * D),
    )
  ) {
    return no(`You have added the ${D} knots of each window: divide each sum by D = ${D}, for their average.`);
  }
  if (typed.length !== n) {
    return no(`You have ${typed.length} number${typed.length === 1 ? "" : "s"}. ${count}.`);
  }
  const sorted = [...typed].sort((x, y) => x.value - y.value);
  if (matches(sorted, xi)) {
    return no(`Those are the right numbers, but not in order: ξ₁ is the first window's, ${xiName(n - 1)} the last's.`);
  }
  const i = typed.findIndex((t, j) => compare(t, xi[j]!) !== "equal");
  const t = typed[i]!;
  if (compare(t, xi[i]!) === "coarse") return no(`${xiName(i)}: ${coarseMessage(t, xi[i]!)}`);
  return no(`Your ${xiName(i)} = ${t.text} is not right: it averages ${window(p, i)}. Look at that window again.`);
}
