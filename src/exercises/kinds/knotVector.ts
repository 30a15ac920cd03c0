/**
 * The knot vector of a described space: degree D, the interval [a, b], and the breakpoints with the
 * continuity C^k of the pieces at each. The student types the knot vector in the lecture's
 * convention (each end D times, a breakpoint of defect d = D − k d times); the kernel reads it
 * (checkKnots, breakpoints) and it is compared feature by feature with the description.
 */
import { breakpoints, checkKnots, dimension, knotRuns, type KnotRun } from "../../kernel/index.js";
import { formatFraction, fractionTex as ft } from "../../figures/fraction.js";
import { sup } from "../../figures/knotAxis.js";
import { readTypedList } from "../answers.js";
import type { Exercise, Verdict } from "../exercise.js";
import { knotParams, knotsTex, randomKnots } from "../problems.js";
import { spacePicture } from "./spacePicture.js";

/** A breakpoint of a described space: where the pieces meet, and how smoothly (C^k). */
export interface DescribedBreak {
  readonly at: number;
  readonly continuity: number;
}

/** The splines of degree D on [a, b] whose pieces meet C^k at each breakpoint (and nowhere else inside). */
export interface SpaceProblem {
  readonly degree: number;
  readonly domain: readonly [number, number];
  readonly breaks: readonly DescribedBreak[];
}

/** The description of the space V(knots), as the kernel reads the knot vector. */
export function describedSpace(knots: readonly number[], degree: number): SpaceProblem {
  return {
    degree,
    domain: [knots[0]!, knots[knots.length - 1]!],
    breaks: breakpoints(knots, degree).map((b) => ({ at: b.value, continuity: b.continuity })),
  };
}

/** The knot vector of a described space, in the lecture's convention. */
export function knotsOf(p: SpaceProblem): number[] {
  const D = p.degree;
  const copies = (v: number, n: number) => Array.from({ length: n }, () => v);
  return [
    ...copies(p.domain[0], D),
    ...p.breaks.flatMap((b) => copies(b.at, D - b.continuity)),
    ...copies(p.domain[1], D),
  ];
}

const f = formatFraction;
const C = (k: number) => `C${sup(k)}`;
const TIMES = ["once", "twice", "three times", "four times", "five times", "six times"];
const times = (n: number) => TIMES[n - 1] ?? `${n} times`;
/** "1 (C²), 2 (C⁰) and 4 (C¹)" in TeX. */
const breaksTex = (p: SpaceProblem) => listWords(p.breaks.map((b) => `$C^{${b.continuity}}$ at $${ft(b.at)}$`));

function listWords(items: readonly string[]): string {
  if (items.length <= 1) return items.join("");
  return `${items.slice(0, -1).join(", ")} and ${items[items.length - 1]!}`;
}

/** Whether two knots are the same number (the student's are read from text). */
const same = (x: number, y: number) => Math.abs(x - y) <= 1e-9 * Math.max(1, Math.abs(y));

export const knotVectorExercise: Exercise<SpaceProblem, number[]> = {
  id: "knot-vector",
  name: "The knot vector of a space",
  generate(random) {
    const { knots, degree } = randomKnots(random, { degrees: [2, 3, 3], interior: [1, 3], halves: random.chance(0.3) });
    return describedSpace(knots, degree);
  },
  question: (p) =>
    `Write the knot vector $\\beta$ of the splines of degree $D = ${p.degree}$ on ` +
    `$[${ft(p.domain[0])}, ${ft(p.domain[1])}]$ that are ${breaksTex(p)}, with no other breakpoint.`,
  answer: {
    type: "typed",
    label: "β =",
    format: "the knots in order, such as 1 1 5/2 9 9",
    read(text) {
      const read = readTypedList(text, "knots");
      return read.ok ? { ok: true, value: read.value.map((t) => t.value) } : read;
    },
    write: (knots) => knots.map(f).join(", "),
  },
  solve: (p) => knotsOf(p),
  check: (p, answer) => checkVector(p, answer),
  hint: (p) =>
    `In the lecture each end occurs $D = ${p.degree}$ times. A knot inside that occurs $d$ times leaves ` +
    "$C^{D - d}$ there.",
  solution(p) {
    const D = p.degree;
    const [a, b] = p.domain;
    const knots = knotsOf(p);
    // The kernel's reading of the vector, for the last line.
    const read = breakpoints(knots, D);
    return [
      `The degree is $D = ${D}$, so each end occurs $${D}$ times: $${ft(a)}$ at the start and $${ft(b)}$ at the end.`,
      "Inside, where the pieces meet $C^k$ the defect is $d = D - k$, and the knot occurs $d$ times: " +
        listWords(
          p.breaks.map(
            (br) =>
              `$${ft(br.at)}$ ($C^{${br.continuity}}$): $${D} - ${br.continuity} = ${D - br.continuity}$ ` +
              (D - br.continuity === 1 ? "time" : "times"),
          ),
        ) +
        ".",
      `So $\\beta = ${knotsTex(knots)}$, of length $m = ${knots.length}$; read back, its breakpoints are ` +
        listWords(read.map((r) => `$${ft(r.value)}$ with $C^{${r.continuity}}$`)) +
        ` (and $\\dim V(\\beta) = ${dimension(knots, D)}$).`,
    ];
  },
  showMe: (p) => ({
    title: "Knot Vector",
    step: 3,
    params: knotParams({ knots: knotsOf(p), degree: p.degree }),
    label: "See its breakpoints read on “Knot Vector”",
  }),
  figure: (host, p) => spacePicture(host, p),
  perturb(p, answer, random) {
    const interior = p.breaks.map((b) => b.at);
    const which = random.int(0, 4);
    const at = random.pick(interior);
    const i = answer.indexOf(at);
    if (which === 0) return [...answer.slice(0, i), at, ...answer.slice(i)];
    if (which === 1) return [...answer.slice(0, i), ...answer.slice(i + 1)];
    if (which === 2) return [answer[0]!, ...answer];
    if (which === 3) return answer.slice(0, answer.length - 1);
    // A breakpoint moved by a half (all its copies): the space has no breakpoint there.
    return answer.map((k) => (k === at ? at + (random.chance(0.5) ? 0.5 : -0.5) : k));
  },
};

/** A typed vector against the described space: first as a knot vector, then end by end, breakpoint by breakpoint. */
export function checkVector(p: SpaceProblem, answer: readonly number[]): Verdict {
  const D = p.degree;
  const [a, b] = p.domain;
  const no = (message: string): Verdict => ({ correct: false, message });
  const finite = answer.every((k) => Number.isFinite(k));
  const sorted = finite && answer.every((k, i) => i === 0 || k >= answer[i - 1]!);
  const runs: KnotRun[] = sorted ? knotRuns(answer) : [];
  // The books' convention (each end D + 1 times) is the most common slip: say so before anything else.
  const first = runs[0];
  const last = runs[runs.length - 1];
  if (first !== undefined && last !== undefined && runs.length > 1) {
    const extra = [first, last].filter((r) => same(r.value, r === first ? a : b) && r.multiplicity === D + 1);
    if (extra.length > 0) {
      return no(
        `Your vector has ${f(extra[0]!.value)} ${times(D + 1)} at ${extra[0] === first ? "the start" : "the end"}: ` +
          `in the lecture each end occurs D = ${D} times, not D + 1.`,
      );
    }
  }
  const problems = checkKnots(answer, D);
  if (problems.length > 0) {
    const why = problems.map((q) => q.message).join(" ");
    return no(`That is not a knot vector of degree ${D}: ${why.charAt(0).toLowerCase()}${why.slice(1)}`);
  }
  if (!same(first!.value, a)) {
    return no(
      `Your vector starts at ${f(first!.value)}; the splines live on [${f(a)}, ${f(b)}], so it starts with ` +
        `${f(a)}, ${times(D)}.`,
    );
  }
  if (!same(last!.value, b)) {
    return no(
      `Your vector ends at ${f(last!.value)}; the splines live on [${f(a)}, ${f(b)}], so it ends with ` +
        `${f(b)}, ${times(D)}.`,
    );
  }
  const yours = breakpoints(answer, D);
  for (const want of p.breaks) {
    const have = yours.find((y) => same(y.value, want.at));
    const d = D - want.continuity;
    if (have === undefined) {
      return no(
        `Your vector has no knot ${f(want.at)} inside, yet the pieces meet there (${C(want.continuity)}): ` +
          `the knot ${f(want.at)} must occur ${times(d)}.`,
      );
    }
    if (have.continuity !== want.continuity) {
      const swapped = have.multiplicity === want.continuity && want.continuity !== d ? ` (d = D − k, not k)` : "";
      return no(
        `At ${f(want.at)} your vector is ${C(have.continuity)} (multiplicity ${have.multiplicity}), the space ` +
          `asks ${C(want.continuity)}: the knot ${f(want.at)} must occur ${times(d)}${swapped}.`,
      );
    }
  }
  const stray = yours.find((y) => !p.breaks.some((want) => same(y.value, want.at)));
  if (stray !== undefined) {
    return no(
      `Your vector has a breakpoint at ${f(stray.value)}, where the space has none: the pieces join there ` +
        `only if ${f(stray.value)} is a knot. Take it out.`,
    );
  }
  return {
    correct: true,
    message:
      `Yes: ${f(a)} and ${f(b)} ${times(D)} each, and inside ` +
      listWords(yours.map((y) => `${f(y.value)} ${times(y.multiplicity)} (${C(y.continuity)})`)) +
      ".",
  };
}
