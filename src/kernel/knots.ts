import { domainTooNarrow, KNOT_LIMIT, knotOutOfRange, MIN_DOMAIN_WIDTH } from "./bounds.js";
import { refusal, SplineError } from "./errors.js";
import { floats, readList } from "./util.js";
import { formatApart, formatNumber as fmt, formatTimes } from "./format.js";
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
 * value larger than the first. So that every function computes with it in floating point, its knots
 * lie within -1e150..1e150 ("out-of-range") and its first and last knot at least 1e-300 apart
 * ("too-close"); see bounds.ts. With `{ ends: "at-most-D" }` (see KnotOptions) the ends may occur
 * fewer than D times, and the domain [b_D, b_(m-D+1)] takes the place of [b_1, b_m] in these rules.
 * It never throws, whatever it is given.
 */
export function checkKnots(knots: unknown, degree: unknown, options?: KnotOptions): KnotProblem[] {
  return inspectKnots(knots, degree, options).problems;
}

/**
 * Which ends a knot vector may have. "exactly-D" (the default) is the lecture's rule: the first and
 * the last value occur exactly D times, and the domain is [b_1, b_m]. "at-most-D" is the general
 * form (floating, unclamped and periodic ends): no value occurs more than D times, there are at
 * least 2D knots, and the domain [b_D, b_(m-D+1)] (see `splineDomain`) is not empty. Knots outside
 * the domain only shape the basis functions at its ends. The lecture drops the textbook's outermost
 * knot at each end; de Boor's algorithm never reads it on the domain, so no value stands in for it.
 */
export interface KnotOptions {
  ends?: KnotEnds;
}

export type KnotEnds = "exactly-D" | "at-most-D";

/** The ends rule of `options`, or null when it is not one (an unreadable options object included). */
function endsOf(options: unknown): KnotEnds | null {
  try {
    if (options === undefined) return "exactly-D";
    if (typeof options !== "object" || options === null) return null;
    const ends: unknown = (options as KnotOptions).ends;
    if (ends === undefined) return "exactly-D";
    return ends === "exactly-D" || ends === "at-most-D" ? ends : null;
  } catch {
    return null;
  }
}

function endsProblem(options: unknown): KnotProblem {
  let given: unknown = options;
  try {
    if (typeof options === "object" && options !== null) given = (options as KnotOptions).ends;
  } catch {
    given = "an unreadable object";
  }
  return {
    code: "invalid-ends",
    index: null,
    message:
      `The ends of a knot vector are "exactly-D" (the lecture's) or "at-most-D" (the general form); ` +
      `they were given as ${fmt(given)}.`,
  };
}

/** What `checkKnots` found, and the knots as read (once each), to compute with when valid. */
export interface KnotInspection {
  problems: KnotProblem[];
  /** The knots as read; for a valid vector read by the quick path, null (they are U[1 .. m]). */
  list: number[] | null;
  /** For a valid vector read by the quick path: the knots padded (U[0] = b_1, U[m+1] = b_m). */
  U: Float64Array | null;
}

const UNREADABLE_KNOTS: KnotProblem = {
  code: "unreadable",
  index: null,
  message: "The knot vector could not be read as a list of numbers.",
};

/**
 * What `checkKnots` finds, and the knots as read, once each: a plain array of knots is read straight
 * into the padded vector and checked in the same pass; on any doubt (or for anything else) every
 * check runs, on the entries as read.
 */
export function inspectKnots(knots: unknown, degree: unknown, options?: unknown): KnotInspection {
  const problems = degreeProblems(degree);
  const ends = endsOf(options);
  if (ends === null) problems.push(endsProblem(options));
  try {
    if (problems.length === 0 && ends === "exactly-D" && Array.isArray(knots)) {
      const read = readPadded(knots, degree as number);
      if (read instanceof Float64Array && paddedValid) return { problems, list: null, U: read };
      if (read !== null) {
        const list = read instanceof Float64Array ? Array.from(read.subarray(1, read.length - 1)) : read;
        findProblems(list, degree, problems, ends ?? "exactly-D");
        return { problems, list: list as number[], U: null };
      }
    }
    const list = readList(knots);
    if (list === null) {
      problems.push({ code: "not-a-list", index: null, message: "The knot vector must be a list of numbers." });
      return { problems, list: [], U: null };
    }
    findProblems(list, degree, problems, ends ?? "exactly-D");
    return { problems, list: list as number[], U: null };
  } catch {
    return { problems: [...problems, UNREADABLE_KNOTS], list: [], U: null };
  }
}

/**
 * The knot vectors of the last KNOT_RING splines found valid: a plain array of knots, its degree and
 * the padded copy the kernel read. A new spline on the same knots (a drag makes one on every pointer
 * move) has its knots compared with that copy, not checked again.
 */
const KNOT_RING = 8;
const ringKnots = new Array<unknown>(KNOT_RING).fill(null);
const ringDegrees = new Array<unknown>(KNOT_RING).fill(0);
const ringPadded = new Array<Float64Array>(KNOT_RING).fill(new Float64Array(0));
let ringNext = 0;
let ringLast = 0;

/**
 * `inspectKnots` of a spline's knots (the lecture's ends), which remembers the knot vectors it found
 * valid lately. A plain array among them is read entry by entry and compared with the kernel's copy
 * (each entry read once, as ever; comparing costs less than checking): the same numbers are the
 * same valid vector. An array edited since is inspected anew, from what was read (nothing is read
 * twice).
 */
export function inspectSplineKnots(knots: unknown, degree: unknown): KnotInspection {
  if (!Array.isArray(knots)) return inspectKnots(knots, degree);
  let r = ringLast;
  if (ringKnots[r] !== knots || ringDegrees[r] !== degree) r = ringKnots.indexOf(knots);
  if (r < 0 || ringDegrees[r] !== degree) {
    const inspection = inspectKnots(knots, degree);
    if (inspection.U !== null && inspection.problems.length === 0) {
      ringKnots[ringNext] = knots;
      ringDegrees[ringNext] = degree;
      ringPadded[ringNext] = inspection.U;
      ringLast = ringNext;
      ringNext = (ringNext + 1) % KNOT_RING;
    }
    return inspection;
  }
  let read: unknown[];
  try {
    const V = ringPadded[r]!;
    const m: unknown = knots.length;
    let i = 0;
    if (m === V.length - 2) {
      for (; i < m; i++) {
        const x: unknown = knots[i];
        const v = V[i + 1]!;
        // The same number, -0 told from 0.
        if (x !== v || (x === 0 && 1 / x !== 1 / v)) {
          read = Array.from(V.subarray(1, i + 1));
          read.push(x);
          for (let j = i + 1; j < m; j++) read.push(knots[j]);
          const inspection = inspectKnots(read, degree);
          // Edited, and valid still: the next spline on it compares with what it holds now.
          if (inspection.U !== null && inspection.problems.length === 0) ringPadded[r] = inspection.U;
          return inspection;
        }
      }
      ringLast = r;
      return { problems: [], list: null, U: V };
    }
    // Another length: read it whole, once, and look at that.
    // (A length that is no length, from a Proxy: what inspectKnots says of it, without reading it again.)
    if (!(typeof m === "number" && Number.isSafeInteger(m) && m >= 0)) return inspectKnots({ length: m }, degree);
    read = [];
    for (let j = 0; j < m; j++) read.push(knots[j]);
  } catch {
    return { problems: [UNREADABLE_KNOTS], list: [], U: null };
  }
  return inspectKnots(read, degree);
}

/** Whether the vector that `readPadded` read last is valid. */
let paddedValid = false;

/**
 * The entries of an array read once each: into U[1 .. m] of a padded vector (U[0] = U[1], U[m+1] =
 * U[m]) while they are numbers, as they are (a plain list) from the first that is not one on; null
 * when its length is not a length (as `readList` would say). It sets `paddedValid` to whether they
 * form a valid degree-D knot vector: true means `findProblems` would find nothing.
 */
function readPadded(knots: readonly unknown[], D: number): Float64Array | unknown[] | null {
  const m: unknown = knots.length;
  if (typeof m !== "number" || !Number.isSafeInteger(m) || m < 0) return null;
  paddedValid = false;
  const U = floats(m + 2);
  let ok = m >= 2 * D;
  let prev = -Infinity;
  let run = 0;
  let firstRun = 0;
  const limit = KNOT_LIMIT;
  for (let i = 0; i < m; i++) {
    const x = knots[i];
    if (typeof x !== "number") {
      // Not a number: the rest is read as it is, for findProblems to name.
      const list: unknown[] = Array.from(U.subarray(1, i + 1));
      list.push(x);
      for (let j = i + 1; j < m; j++) list.push(knots[j]);
      return list;
    }
    U[i + 1] = x;
    // NaN and the infinities fail the range test.
    if (!(x >= -limit && x <= limit)) ok = false;
    else if (x === prev) {
      if (++run > D) ok = false;
    } else {
      if (x < prev) ok = false;
      if (firstRun === 0) firstRun = run;
      run = 1;
      prev = x;
    }
  }
  if (m > 0) {
    U[0] = U[1]!;
    U[m + 1] = U[m]!;
  }
  // firstRun is still 0 after a single run (an empty domain).
  paddedValid = ok && firstRun === D && run === D && U[m]! - U[1]! >= MIN_DOMAIN_WIDTH;
  return U;
}

function isDegree(degree: unknown): degree is number {
  return typeof degree === "number" && Number.isInteger(degree) && degree >= 1;
}

function degreeProblems(degree: unknown): KnotProblem[] {
  if (isDegree(degree)) return [];
  return [
    {
      code: "invalid-degree",
      index: null,
      message: `The degree must be a whole number, at least 1; it is ${fmt(degree)}.`,
    },
  ];
}

/** Why entry i of a list of knots is not a knot, or null when it is one. */
function entryProblem(i: number, x: unknown): KnotProblem | null {
  if (typeof x !== "number" || Number.isNaN(x)) {
    return { code: "not-a-number", index: i, message: `Knot ${i + 1} (${fmt(x)}) is not a number.` };
  }
  if (!Number.isFinite(x)) {
    return { code: "not-finite", index: i, message: `Knot ${i + 1} is ${fmt(x)}; knots must be finite numbers.` };
  }
  if (x > KNOT_LIMIT || x < -KNOT_LIMIT) return knotOutOfRange(i, x);
  return null;
}

function findProblems(knots: readonly unknown[], degree: unknown, problems: KnotProblem[], ends: KnotEnds): void {
  const degreeOk = isDegree(degree);
  const m = knots.length;
  if (m === 0) {
    const need = degreeOk ? ` A degree-${degree} knot vector needs at least ${2 * degree} entries.` : "";
    problems.push({ code: "empty", index: null, message: `The knot vector is empty.${need}` });
    return;
  }

  let entriesOk = true;
  for (let i = 0; i < m; i++) {
    const problem = entryProblem(i, knots[i]);
    if (problem !== null) {
      entriesOk = false;
      problems.push(problem);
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
  if (!entriesOk || !ordered || !degreeOk) return;

  const D = degree;
  const runs = runsOf(knots as readonly number[]);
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
    return;
  }
  if (ends === "at-most-D") {
    domainProblems(knots as readonly number[], D, problems);
    return;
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
  if (last.value - first.value < MIN_DOMAIN_WIDTH) problems.push(domainTooNarrow(last.index, first.value, last.value));
}

/** The general form's rule: at least 2D knots, and a domain [b_D, b_(m-D+1)] that is not empty. */
function domainProblems(knots: readonly number[], D: number, problems: KnotProblem[]): void {
  const m = knots.length;
  if (m < 2 * D) {
    problems.push({
      code: "too-short",
      index: null,
      message:
        `A degree-${D} knot vector needs at least ${2 * D} knots (2D), so that its domain ` +
        `[b_${D}, b_(m-${D}+1)] is not empty; it has ${m}: add ${2 * D - m} more.`,
    });
    return;
  }
  const a = knots[D - 1]!;
  const b = knots[m - D]!;
  const ends = `knot ${D} (${formatApart(a, [b])}) and knot ${m - D + 1} (${formatApart(b, [a])})`;
  if (a === b) {
    problems.push({
      code: "empty-domain",
      index: m - D,
      message:
        `The domain [b_${D}, b_${m - D + 1}] is empty: ${ends} are equal; ` +
        `make knot ${m - D + 1} larger than knot ${D}.`,
    });
  } else if (b - a < MIN_DOMAIN_WIDTH) {
    problems.push({
      code: "too-close",
      index: m - D,
      message:
        `The ends of the domain, ${ends}, are too close to tell apart in floating point: ` +
        `they must lie at least ${fmt(MIN_DOMAIN_WIDTH)} apart.`,
    });
  }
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

/**
 * The knots, as read once, of a valid degree-`degree` knot vector; otherwise it throws a SplineError
 * listing every problem. Compute with the list it returns, not with `knots` itself.
 */
export function assertKnots(knots: readonly number[], degree: number, options?: KnotOptions): readonly number[] {
  const { problems, list, U } = inspectKnots(knots, degree, options);
  if (problems.length > 0) throw refusal(knotsProblem(problems));
  return list ?? Array.from(U!.subarray(1, U!.length - 1));
}

/**
 * The entries of a list of finite numbers, read once each; otherwise it throws a SplineError
 * ("invalid-knots") that names every entry that is not one.
 */
function assertNumbers(knots: unknown): readonly number[] {
  let problems: KnotProblem[];
  let list: unknown[] | null = null;
  try {
    list = readList(knots);
    problems =
      list === null
        ? [{ code: "not-a-list", index: null, message: "The knot vector must be a list of numbers." }]
        : list.flatMap((x, i) => {
            const p = entryProblem(i, x);
            return p === null || p.code === "out-of-range" ? [] : [p];
          });
  } catch {
    problems = [
      { code: "unreadable", index: null, message: "The knot vector could not be read as a list of numbers." },
    ];
  }
  if (problems.length > 0) throw refusal(knotsProblem(problems));
  return list as number[];
}

/**
 * The runs of equal values of a knot vector (a list of finite numbers, sorted as knots are), in
 * order. It throws a SplineError for anything else.
 */
export function knotRuns(knots: readonly number[]): KnotRun[] {
  return runsOf(assertNumbers(knots));
}

/** `knotRuns` of a list already known to hold finite numbers. */
export function runsOf(knots: readonly number[]): KnotRun[] {
  const runs: KnotRun[] = [];
  for (let i = 0; i < knots.length; i++) {
    const last = runs[runs.length - 1];
    if (last !== undefined && knots[i] === last.value) last.multiplicity++;
    else runs.push({ value: knots[i]!, index: i, multiplicity: 1 });
  }
  return runs;
}

/** How often the finite number `t` occurs in `knots`, a list of finite numbers. */
export function multiplicity(knots: readonly number[], t: number): number {
  const list = assertNumbers(knots);
  if (typeof t !== "number" || !Number.isFinite(t)) {
    throw new SplineError("parameter-not-finite", `The value t is ${fmt(t)}; it must be a finite number.`);
  }
  return countOf(list, t);
}

/** `multiplicity` for a list already known to hold finite numbers. */
export function countOf(knots: readonly number[], t: number): number {
  let count = 0;
  for (const k of knots) if (k === t) count++;
  return count;
}
