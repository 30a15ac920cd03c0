import { refusal } from "./errors.js";
import { assertKnots, checkKnots, countOf, knotsProblem, type KnotOptions } from "./knots.js";
import { checkSpline, guarded } from "./prepared.js";
import type { SplineProblem } from "./problems.js";
import type { Spline } from "./types.js";

/**
 * The domain of a degree-D knot vector b_1 .. b_m: the interval [b_D, b_(m-D+1)] on which its
 * n = m - D + 1 basis functions sum to 1, so on which the curve is defined. With the lecture's
 * ends (the first and the last value D times) it is [b_1, b_m].
 */
export interface SplineDomain {
  from: number;
  to: number;
  /** The knots that bound it, counted from 1 as b_1 .. b_m: D and m - D + 1. */
  fromKnot: number;
  toKnot: number;
  /** How often `from` and `to` occur in the knot vector: D at an end that is clamped. */
  multiplicity: readonly [number, number];
}

/**
 * The domain [b_D, b_(m-D+1)] of a valid knot vector, in the lecture's form or (with
 * `{ ends: "at-most-D" }`) the general one; otherwise it throws a SplineError listing every problem.
 */
export function splineDomain(knots: readonly number[], degree: number, options?: KnotOptions): SplineDomain {
  const list = assertKnots(knots, degree, options);
  const m = list.length;
  const from = list[degree - 1]!;
  const to = list[m - degree]!;
  return { from, to, fromKnot: degree, toKnot: m - degree + 1, multiplicity: [countOf(list, from), countOf(list, to)] };
}

/**
 * Everything wrong with `spline` as a spline of the general form: its knots follow
 * `{ ends: "at-most-D" }` (see KnotOptions) and it has m - D + 1 control points, all of one
 * dimension, with finite coordinates. [] when it is valid; it never throws. The points are checked
 * as `checkSpline` checks them, with the same messages.
 */
export function checkUnclamped(spline: unknown): SplineProblem[] {
  return guarded(() => {
    if (typeof spline !== "object" || spline === null) return checkSpline(spline);
    const { degree, knots, points } = spline as Partial<Record<keyof Spline, unknown>>;
    const problems = checkKnots(knots, degree, { ends: "at-most-D" });
    const m = Array.isArray(knots) ? knots.length : 0;
    // The points against a knot vector of the lecture with the same degree and length (m >= 2D).
    const standIn = problems.length === 0 ? lectureKnots(degree as number, m) : knots;
    const pointProblems = checkSpline({ degree, knots: standIn, points }).filter(
      (p) => p.code !== "invalid-knots" && p.code !== "invalid-degree",
    );
    return problems.length === 0 ? pointProblems : [knotsProblem(problems), ...pointProblems];
  });
}

/** [0 (D times), 1, 2, ..., m - 2D + 1 (D times)]: a knot vector of the lecture of length m >= 2D. */
function lectureKnots(D: number, m: number): number[] {
  return Array.from({ length: m }, (_, i) => Math.min(Math.max(i - D + 1, 0), m - 2 * D + 1));
}

/** What clamping did at one end of the domain. */
export interface EndClamping {
  /** The end of the domain, b_D or b_(m-D+1). */
  at: number;
  /** How often it occurred before, and how often it was inserted to occur D times. */
  multiplicity: number;
  inserted: number;
  /** How many knots (and as many control points) lay beyond it and were dropped. */
  dropped: number;
}

/** A spline of the general form, and the same curve written in the lecture's form. */
export interface Clamping {
  /** The same curve on the same domain, with ends of multiplicity exactly D. */
  spline: Spline;
  domain: SplineDomain;
  start: EndClamping;
  end: EndClamping;
}

/**
 * The same curve in the lecture's form: each end of the domain [b_D, b_(m-D+1)] inserted until it
 * occurs D times (knot insertion, as on the lecture's slide 17), then the knots beyond it and the
 * control points whose basis functions live only there dropped. The curve does not change on the
 * domain (up to rounding), and every function of the kernel then applies: evaluate, evaluateMany,
 * derivativeAt, toBezier. The new first and last control points are the curve's ends. A spline
 * already in the lecture's form comes back with the same knots and points (copies). It throws a
 * SplineError with the first problem `checkUnclamped` finds.
 */
export function clampEnds(spline: Spline): Clamping {
  const problems = checkUnclamped(spline);
  if (problems.length > 0) throw refusal(problems[0]!);
  const D = spline.degree;
  const domain = splineDomain(spline.knots, D, { ends: "at-most-D" });
  let knots = spline.knots.slice();
  let points = spline.points.map((p) => p.slice());
  const start = clampStart(knots, points, D);
  // The other end is the first of the reversed curve: knots negated and reversed, points reversed.
  knots = start.knots.map((x) => -x).reverse();
  points = start.points.reverse();
  const end = clampStart(knots, points, D);
  return {
    spline: { degree: D, knots: end.knots.map((x) => -x).reverse(), points: end.points.reverse() },
    domain,
    start: start.clamping,
    end: { ...end.clamping, at: -end.clamping.at },
  };
}

/**
 * Clamps the start of the domain, b_D: inserted until it occurs D times (Boehm's insertion on the
 * knots b_1 .. b_m, which never reads a knot beyond them), then the knots before its run and as
 * many points dropped. `knots` and `points` are the function's own copies.
 */
function clampStart(
  knots: number[],
  points: number[][],
  D: number,
): { knots: number[]; points: number[][]; clamping: EndClamping } {
  const a = knots[D - 1]!;
  const multiplicity = countOf(knots, a);
  for (let r = multiplicity; r < D; r++) {
    // With u_i = knots[i - 1] (the textbook's indices) and points P_0 .. P_(n-1): a lies in the span
    // [u_k, u_(k+1)), k the last index of its run; the new points are Q_i = (1 - α) P_(i-1) + α P_i,
    // α = (a - u_i) / (u_(i+D) - u_i), for i = k - D + 1 .. k.
    const k = knots.lastIndexOf(a) + 1;
    const q: number[][] = [];
    for (let i = k - D + 1; i <= k; i++) {
      const u = knots[i - 1]!;
      const alpha = (a - u) / (knots[i + D - 1]! - u);
      q.push(points[i - 1]!.map((x, c) => (1 - alpha) * x + alpha * points[i]![c]!));
    }
    points.splice(k - D + 1, D - 1, ...q);
    knots.splice(k, 0, a);
  }
  const dropped = knots.indexOf(a);
  return {
    knots: knots.slice(dropped),
    points: points.slice(dropped),
    clamping: { at: a, multiplicity, inserted: Math.max(0, D - multiplicity), dropped },
  };
}
