import { refusal } from "./errors.js";
import { isListLike } from "./util.js";
import { formatNumber as fmt, formatTimes } from "./format.js";
import type { KnotProblem, SplineProblem } from "./problems.js";

export type { KnotProblem, KnotProblemCode } from "./problems.js";

/** A run of equal knots: its value, where it starts (0-based) and how often it occurs. */
export interface KnotRun {
  value: number;
  index: number;
  multiplicity: number;
}

/**
 * Everything wrong with `knots` as a degree-`degree` knot vector of the lecture: [] when it is
 * valid. A valid vector has a whole degree D >= 1, finite numbers that never decrease, its first
 * value exactly D times and its last value exactly D times, no value more than D times, and a last
 * value larger than the first.
 * It never throws, whatever it is given.
 */
export function checkKnots(knots: unknown, degree: unknown): KnotProblem[] {
  try {
    return findProblems(knots, degree);
  } catch {
    return [{ code: "unreadable", index: null, message: "The knot vector could not be read as a list of numbers." }];
  }
}

function findProblems(knots: unknown, degree: unknown): KnotProblem[] {
  const problems: KnotProblem[] = [];
  const degreeOk = typeof degree === "number" && Number.isInteger(degree) && degree >= 1;
  if (!degreeOk) {
    problems.push({
      code: "invalid-degree",
      index: null,
      message: `The degree must be a whole number, at least 1; it is ${fmt(degree)}.`,
    });
  }
  if (!isListLike(knots)) {
    problems.push({ code: "not-a-list", index: null, message: "The knot vector must be a list of numbers." });
    return problems;
  }
  const m = knots.length;
  if (m === 0) {
    const need = degreeOk ? ` A degree-${degree} knot vector needs at least ${2 * degree} entries.` : "";
    problems.push({ code: "empty", index: null, message: `The knot vector is empty.${need}` });
    return problems;
  }

  let entriesOk = true;
  for (let i = 0; i < m; i++) {
    const x: unknown = knots[i];
    if (typeof x !== "number" || Number.isNaN(x)) {
      entriesOk = false;
      problems.push({ code: "not-a-number", index: i, message: `Knot ${i + 1} (${fmt(x)}) is not a number.` });
    } else if (!Number.isFinite(x)) {
      entriesOk = false;
      problems.push({
        code: "not-finite",
        index: i,
        message: `Knot ${i + 1} is ${fmt(x)}; knots must be finite numbers.`,
      });
    }
  }

  let ordered = true;
  for (let i = 1; i < m; i++) {
    const prev: unknown = knots[i - 1];
    const x: unknown = knots[i];
    if (isFiniteNumber(prev) && isFiniteNumber(x) && x < prev) {
      ordered = false;
      problems.push({
        code: "decreasing",
        index: i,
        message: `Knot ${i + 1} (${fmt(x)}) is smaller than knot ${i} (${fmt(prev)}); knots must never decrease.`,
      });
    }
  }
  if (!entriesOk || !ordered || !degreeOk) return problems;

  const D = degree;
  const runs = knotRuns(knots as readonly number[]);
  for (const run of runs) {
    if (run.multiplicity > D) {
      problems.push({
        code: "too-many",
        index: run.index,
        message:
          `Knot ${run.index + 1} (${fmt(run.value)}) occurs ${run.multiplicity} times; ` +
          `a degree-${D} knot vector allows at most ${D}.`,
      });
    }
  }
  if (runs.length === 1) {
    problems.push({
      code: "empty-domain",
      index: null,
      message:
        `All knots are equal (${fmt(runs[0]!.value)}), so the spline would live on an empty interval; ` +
        "the last knot must be larger than the first.",
    });
    return problems;
  }
  const first = runs[0]!;
  const last = runs[runs.length - 1]!;
  if (first.multiplicity < D) {
    problems.push({
      code: "start-multiplicity",
      index: 0,
      message:
        `The first knot (${fmt(first.value)}) occurs ${formatTimes(first.multiplicity)}; ` +
        `a degree-${D} knot vector starts with it exactly ${D} times.`,
    });
  }
  if (last.multiplicity < D) {
    problems.push({
      code: "end-multiplicity",
      index: last.index,
      message:
        `The last knot (${fmt(last.value)}) occurs ${formatTimes(last.multiplicity)}; ` +
        `a degree-${D} knot vector ends with it exactly ${D} times.`,
    });
  }
  return problems;
}

function isFiniteNumber(x: unknown): x is number {
  return typeof x === "number" && Number.isFinite(x);
}

/**
 * What `checkKnots` found, as one problem of a spline: "invalid-degree" when only the degree is
 * wrong, else "invalid-knots"; its message is every knot problem's message in order.
 */
export function knotsProblem(problems: readonly KnotProblem[]): SplineProblem {
  const code = problems.every((p) => p.code === "invalid-degree") ? "invalid-degree" : "invalid-knots";
  return { code, index: null, message: problems.map((p) => p.message).join(" "), knotProblems: problems };
}

/** Throws a SplineError listing every problem unless `knots` is a valid degree-`degree` knot vector. */
export function assertKnots(knots: readonly number[], degree: number): void {
  const problems = checkKnots(knots, degree);
  if (problems.length > 0) throw refusal(knotsProblem(problems));
}

/** The runs of equal values of a sorted knot vector, in order. */
export function knotRuns(knots: readonly number[]): KnotRun[] {
  const runs: KnotRun[] = [];
  for (let i = 0; i < knots.length; i++) {
    const last = runs[runs.length - 1];
    if (last !== undefined && knots[i] === last.value) last.multiplicity++;
    else runs.push({ value: knots[i]!, index: i, multiplicity: 1 });
  }
  return runs;
}

/** How often `t` occurs in `knots`. */
export function multiplicity(knots: readonly number[], t: number): number {
  let count = 0;
  for (const k of knots) if (k === t) count++;
  return count;
}
