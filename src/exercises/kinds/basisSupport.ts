/**
 * The support [a, b] of one basis function f_i (numbered from 0, as on "Basis Functions"): where
 * it is not zero, typed as its two ends. The kernel computes it (`support`); the worked solution
 * reads it off locality the other way round: p_(i+1) acts on the spans from β_i to β_(i+D+1).
 */
import { sub } from "../../figures/knotAxis.js";
import { formatFraction, fractionTex } from "../../figures/fraction.js";
import { dimension, distinctKnots, support } from "../../kernel/index.js";
import { readTypedList, type Read } from "../answers.js";
import type { Exercise } from "../exercise.js";
import { knotParams, knotsTex, listTex, randomKnots, type KnotProblem } from "../problems.js";
import { fName, pName } from "./names.js";
import { knotPicture } from "./knotPicture.js";

export interface SupportProblem extends KnotProblem {
  /** Which basis function (0-based). */
  readonly i: number;
}

/** Two numbers, the left end first: "1 3", "[1, 3]", "1/2, 2". */
function readEnds(text: string): Read<number[]> {
  const list = readTypedList(text, "two ends of the support");
  if (!list.ok) return list;
  if (list.value.length !== 2) {
    return {
      ok: false,
      message:
        `That is ${list.value.length} number${list.value.length === 1 ? "" : "s"}; give two, the left end and the ` +
        "right end, such as 1/2 3.",
    };
  }
  return { ok: true, value: list.value.map((v) => v.value) };
}

const near = (x: number, y: number) => Math.abs(x - y) <= 1e-9 * Math.max(1, Math.abs(y));
const sameEnds = (a: readonly number[], b: readonly number[]) => near(a[0]!, b[0]!) && near(a[1]!, b[1]!);

/** The knot vector padded by one more end knot each side (β₀ = β₁, β_(m+1) = β_m): its entry j is β_j. */
const padded = (knots: readonly number[]): number[] => [knots[0]!, ...knots, knots[knots.length - 1]!];

/** β_j with the ends held: below 0 the first knot, past m + 1 the last. */
const betaAt = (knots: readonly number[], j: number): number => {
  const U = padded(knots);
  return U[Math.max(0, Math.min(U.length - 1, j))]!;
};

export const basisSupportExercise: Exercise<SupportProblem, number[]> = {
  id: "basis-support",
  name: "The support of a basis function",
  generate(random) {
    const problem = randomKnots(random, { degrees: [1, 2, 3], interior: [2, 3] });
    return { ...problem, i: random.int(0, dimension(problem.knots, problem.degree) - 1) };
  },
  question: (p) =>
    `For $D = ${p.degree}$ and $\\beta = ${knotsTex(p.knots)}$, what is the support $[a, b]$ of $f_{${p.i}}$ ` +
    "(numbered from $f_0$), outside which it is zero?",
  answer: {
    type: "typed",
    label: "[a, b] =",
    format: "the two ends, such as 1/2 3",
    read: readEnds,
    write: (ends) => ends.map(formatFraction).join(" "),
  },
  solve: (p) => support(p.knots, p.degree, p.i),
  check(p, answer) {
    const right = support(p.knots, p.degree, p.i);
    const f = fName(p.i);
    const D = p.degree;
    const given = `[${answer.map(formatFraction).join(", ")}]`;
    if (sameEnds(answer, right)) {
      return {
        correct: true,
        message: `Yes: ${f} is positive on (${right.map(formatFraction).join(", ")}) and zero elsewhere.`,
      };
    }
    const [a, b] = [answer[0]!, answer[1]!];
    if (a > b) {
      return {
        correct: false,
        message: sameEnds([b, a], right)
          ? "Those are the two ends, the wrong way round: give the left end first."
          : `You have ${given}: the left end comes first, and it is the smaller.`,
      };
    }
    const values = distinctKnots(p.knots, p.degree);
    const stray = answer.find((v) => !values.some((k) => near(v, k)));
    if (stray !== undefined) {
      return {
        correct: false,
        message:
          `${formatFraction(stray)} is not a knot of β: a support begins and ends at knots, because a basis ` +
          "function is one polynomial on each span between them.",
      };
    }
    const n = dimension(p.knots, p.degree);
    for (const j of [p.i - 1, p.i + 1]) {
      if (j < 0 || j >= n || !sameEnds(answer, support(p.knots, p.degree, j))) continue;
      return {
        correct: false,
        message:
          `You have ${given}: that is the support of ${fName(j)}. The basis functions are numbered from f₀, the ` +
          `one of p₁: ${f} belongs to ${pName(p.i + 1)}.`,
      };
    }
    const i = p.i;
    const short = [
      [betaAt(p.knots, i), betaAt(p.knots, i + D)],
      [betaAt(p.knots, i + 1), betaAt(p.knots, i + D + 1)],
    ];
    const long = [
      [betaAt(p.knots, i - 1), betaAt(p.knots, i + D + 1)],
      [betaAt(p.knots, i), betaAt(p.knots, i + D + 2)],
    ];
    const rule =
      `fᵢ is zero outside [βᵢ, βᵢ₊${sub(D + 1)}], here with i = ${i}, D = ${D}: count the knots from β₁, a repeated ` +
      "knot each time (past an end, take the end knot)";
    if (short.some((s) => sameEnds(answer, s))) {
      return {
        correct: false,
        message:
          `You have ${given}: one knot short. A basis function of degree ${D} reaches over D + 2 = ${D + 2} ` +
          `knots, repeated ones counted: ${rule}.`,
      };
    }
    if (long.some((s) => sameEnds(answer, s))) {
      return {
        correct: false,
        message:
          `You have ${given}: one knot too many. A basis function of degree ${D} reaches over D + 2 = ${D + 2} ` +
          `knots, repeated ones counted: ${rule}.`,
      };
    }
    const leftRight = near(a, right[0]);
    const rightRight = near(b, right[1]);
    return {
      correct: false,
      message:
        (leftRight
          ? `The left end of ${given} is right, the right end is not`
          : rightRight
            ? `The right end of ${given} is right, the left end is not`
            : `Neither end of ${given} is right`) + `: ${rule}.`,
    };
  },
  hint: (p) =>
    `$f_{${p.i}}$ is the basis function of $p_{${p.i + 1}}$. Use locality the other way round: for ` +
    "$\\beta_k \\le t < \\beta_{k+1}$ the points $p_{k-D+1}, \\dots, p_{k+1}$ act. For which spans is " +
    `$p_{${p.i + 1}}$ among them?`,
  solution(p) {
    const D = p.degree;
    const i = p.i;
    const j = i + 1;
    const m = p.knots.length;
    const [a, b] = support(p.knots, p.degree, i);
    const from = i < 1 ? `\\beta_1` : `\\beta_{${i}}`;
    const to = i + D + 1 > m ? `\\beta_{${m}}` : `\\beta_{${i + D + 1}}`;
    const ends = [
      ...(i < 1 ? ["there is no $\\beta_0$: take the end knot $\\beta_1$"] : []),
      ...(i + D + 1 > m ? [`there is no $\\beta_{${i + D + 1}}$: take the end knot $\\beta_{${m}}$`] : []),
    ];
    const ks = D === 1 ? `${j - 1}, ${j}` : `${j - 1}, \\dots, ${j + D - 1}`;
    const acting = D === 1 ? "p_k, p_{k+1}" : `p_{k-${D - 1}}, \\dots, p_{k+1}`;
    return [
      `$f_{${i}}$ is the basis function of $p_{${j}}$ (they are numbered from $f_0$). Number the knots: ` +
        `$\\beta_1, \\dots, \\beta_{${m}} = ${listTex(p.knots)}$.`,
      `Locality: on $[\\beta_k, \\beta_{k+1})$ the points $${acting}$ act, so $p_{${j}}$ acts ` +
        `for $k = ${ks}$: from $\\beta_{${j - 1}}$ to $\\beta_{${j + D}}$, over $D + 2 = ${D + 2}$ knots` +
        `${ends.length > 0 ? ` (${ends.join("; ")})` : ""}.`,
      `That is from $${from} = ${fractionTex(a)}$ to $${to} = ${fractionTex(b)}$: the support of $f_{${i}}$ is ` +
        `$[${fractionTex(a)}, ${fractionTex(b)}]$. It is positive on $(${fractionTex(a)}, ${fractionTex(b)})$ and ` +
        "zero elsewhere.",
    ];
  },
  showMe: (p) => ({
    title: "Basis Functions: any knot vector",
    step: 0,
    params: knotParams(p),
    label: `Point at ${fName(p.i)} on “Basis Functions: any knot vector”`,
  }),
  figure: (host, p) => knotPicture(host, p),
  perturb(p, answer, random) {
    const values = distinctKnots(p.knots, p.degree);
    const at = answer.map((v) => values.findIndex((k) => near(v, k)));
    const [l, r] = [at[0]!, at[1]!];
    const options: number[][] = [];
    if (l > 0) options.push([values[l - 1]!, values[r]!]);
    if (l + 1 < r) options.push([values[l + 1]!, values[r]!], [values[l]!, values[r - 1]!]);
    if (r + 1 < values.length) options.push([values[l]!, values[r + 1]!]);
    return random.pick(options);
  },
};
