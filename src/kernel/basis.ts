import { assertParameter, findSpan, prepare, type Prepared } from "./prepared.js";
import type { Point } from "./types.js";

const knotSplines = new WeakMap<readonly number[], Map<number, Prepared>>();

/** A prepared spline for a knot vector alone (points unused), cached per knots array and degree. */
function prepareKnots(knots: readonly number[], degree: number): Prepared {
  let byDegree = knotSplines.get(knots);
  if (byDegree === undefined) {
    byDegree = new Map();
    if (typeof knots === "object" && knots !== null) knotSplines.set(knots, byDegree);
  }
  let prep = byDegree.get(degree);
  if (prep === undefined) {
    const n = Array.isArray(knots) ? knots.length - degree + 1 : 0;
    const points: Point[] = Array.from({ length: Math.max(n, 0) }, () => [0]);
    prep = prepare({ degree, knots, points });
    byDegree.set(degree, prep);
  }
  return prep;
}

/**
 * The values at t of all n = m - D + 1 basis functions f_1..f_n of the knot vector: f_i is the
 * curve of the unit control polygon with 1 in place i. They are non-negative and sum to 1.
 */
export function basis(knots: readonly number[], degree: number, t: number): number[] {
  const prep = prepareKnots(knots, degree);
  assertParameter(prep, t);
  const k = findSpan(prep, t);
  const values = new Array<number>(prep.n).fill(0);
  const local = basisFunsAt(prep, k, t);
  for (let j = 0; j <= degree; j++) values[k - degree + j] = local[j]!;
  return values;
}

/** The D + 1 basis functions that do not vanish on span k, at t (The NURBS Book, A2.2). */
export function basisFunsAt(prep: Prepared, k: number, t: number): number[] {
  const { degree: p, U } = prep;
  const N = new Array<number>(p + 1).fill(0);
  const left = new Array<number>(p + 1).fill(0);
  const right = new Array<number>(p + 1).fill(0);
  N[0] = 1;
  for (let j = 1; j <= p; j++) {
    left[j] = t - U[k + 1 - j]!;
    right[j] = U[k + j]! - t;
    let saved = 0;
    for (let r = 0; r < j; r++) {
      const temp = N[r]! / (right[r + 1]! + left[j - r]!);
      N[r] = saved + right[r + 1]! * temp;
      saved = left[j - r]! * temp;
    }
    N[j] = saved;
  }
  return N;
}
