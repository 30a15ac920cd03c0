/**
 * How many insertions de Boor's algorithm makes at t: D minus how often t occurs already (none where
 * t occurs D times, at either end). Typed as a whole number; the truth is the number of steps of the
 * kernel's evaluateByInsertion. Drawn on the lecture's B, the spline of "Evaluation", with a random t
 * (often a knot of B, the interesting case): Show me opens it with this t.
 */
import { writeNumber } from "../../deck/codecs.js";
import { formatFraction, fractionTex } from "../../figures/fraction.js";
import { distinctKnots, evaluateByInsertion, multiplicity, type InsertionEvaluation } from "../../kernel/index.js";
import { B, B_VALUES, functionSpline } from "../../lecture/index.js";
import { readWhole } from "../answers.js";
import type { Exercise } from "../exercise.js";
import { knotsTex } from "../problems.js";
import { gridInside, insertions, knotsWithT, times } from "./insertionCommon.js";

export interface InsertionsNeededProblem {
  /** Where f is evaluated. */
  readonly t: number;
}

const D = B.degree;
const spline = functionSpline(B, B_VALUES);
const KNOTS = distinctKnots(B.knots, B.degree);
/** Parameters that are not knots of B: halves, thirds and quarters inside it. */
const OTHERS = gridInside(KNOTS[0]!, KNOTS[KNOTS.length - 1]!, [2, 3, 4]).filter((t) => !KNOTS.includes(t));

const run = (p: InsertionsNeededProblem): InsertionEvaluation => evaluateByInsertion(spline, p.t);
const tOf = (p: InsertionsNeededProblem): string => formatFraction(p.t);
const bText = `B = [${B.knots.join(",")}]`;

export const insertionsNeededExercise: Exercise<InsertionsNeededProblem, number> = {
  id: "insertions-needed",
  name: "How many insertions at t",
  generate: (random) => ({ t: random.chance(0.45) ? random.pick(KNOTS) : random.pick(OTHERS) }),
  question: (p) =>
    `De Boor's algorithm evaluates the cubic spline on $B = ${knotsTex(B.knots)}$ at $t = ${fractionTex(p.t)}$. ` +
    "How many times does it insert $t$?",
  answer: {
    type: "typed",
    label: "Insertions:",
    format: "a whole number",
    read: (text) => readWhole(text),
    write: (n) => String(n),
  },
  solve: (p) => run(p).steps.length,
  check(p, n) {
    const right = run(p).steps.length;
    const m = multiplicity(B.knots, p.t);
    const t = tOf(p);
    if (n === right) {
      return {
        correct: true,
        message:
          m === 0
            ? `Yes: ${t} is not a knot of B, so de Boor inserts it D = ${D} times.`
            : m === D
              ? `Yes: ${t} already occurs ${times(m)} in B: no insertion, f(${t}) is the control value over it.`
              : `Yes: ${t} already occurs ${times(m)} in B, so it takes D − ${m} = ${insertions(right)} to make ` +
                `it occur ${D} times.`,
      };
    }
    const wrong = (message: string) => ({ correct: false, message });
    if (n < 0) return wrong("A number of insertions is never below 0: count how often t occurs in B.");
    if (n > D) return wrong(`De Boor never inserts t more than D = ${D} times: once t occurs ${D} times, it stops.`);
    if (m > 0 && n === D) {
      return wrong(
        `You have ${n}, as for a t that is not a knot. But ${t} is already a knot of B: t is inserted only until ` +
          `it occurs D = ${D} times. Count how often ${t} occurs in ${bText}.`,
      );
    }
    if (m > 0 && n === m) {
      return wrong(
        `You have ${n}, how often ${t} occurs in B already. The insertions are the ones still missing: t must ` +
          `occur D = ${D} times when de Boor reads f(t) off.`,
      );
    }
    if (m === 0) {
      return wrong(
        `${t} is not a knot of B: it occurs nowhere yet, and de Boor inserts it until it occurs D = ${D} times.`,
      );
    }
    if (n === right + 1) {
      return wrong(
        `You have ${n}: one too many. After the insertions ${t} occurs D = ${D} times, not ${D + 1}: count how ` +
          `often it occurs in ${bText}.`,
      );
    }
    if (n === right - 1) {
      return wrong(
        `You have ${n}: one too few. After the insertions ${t} must occur D = ${D} times: count how often it ` +
          `occurs in ${bText}.`,
      );
    }
    return wrong(
      `Count how often ${t} occurs in ${bText}; de Boor inserts t until it occurs D = ${D} times, ` + "and no more.",
    );
  },
  hint: () =>
    "De Boor inserts $t$ until it occurs $D$ times in the knot vector: then $t$ is a Greville abscissa and " +
    "$f(t)$ is read off the polygon. A $t$ that is a knot already needs fewer insertions.",
  solution(p) {
    const r = run(p);
    const m = r.multiplicityBefore;
    const n = r.steps.length;
    const k = r.index + 1;
    return [
      `$t = ${fractionTex(p.t)}$ occurs ${m === 0 ? "nowhere" : times(m)} in $B = ${knotsTex(B.knots)}$: its ` +
        `multiplicity is ${m}.`,
      `De Boor inserts $t$ until it occurs $D = ${D}$ times: $${D} - ${m} = ${n}$, so ${insertions(n)}.`,
      n === 0
        ? `$t$ is already the Greville abscissa $\\xi_{${k}}$ of $B$: $f(t)$ is the control value $p_{${k}}$ over it.`
        : `After them the knot vector is $${knotsTex(r.spline.knots)}$, and $t$ is its Greville abscissa ` +
          `$\\xi_{${k}}$: $f(t) = q_{${k}}$.`,
    ];
  },
  showMe: (p) => ({
    title: "Evaluation",
    step: 2,
    params: { t: writeNumber(p.t) },
    label: "Show me on “Evaluation”",
  }),
  figure: (host, p) =>
    knotsWithT(host, {
      knots: B.knots,
      degree: B.degree,
      t: p.t,
      caption: `The knot vector ${bText} on an axis, each knot a stack of dots, and t = ${tOf(p)} marked over it.`,
    }),
  perturb: (_p, answer, random) => random.pick([0, 1, 2, 3, 4].filter((n) => n !== answer)),
};
