import { assertParameter, findSpan, prepareKnots, type Prepared } from "./prepared.js";

/** A list of n zeros whose entries are doubles: copying it is one block copy, and writing a value into it is direct. */
const zerosFor = new WeakMap<Prepared, number[]>();

function zeros(prep: Prepared): number[] {
  let z = zerosFor.get(prep);
  if (z === undefined) {
    z = [];
    for (let i = 0; i < prep.n; i++) z.push(0.5);
    z.fill(0);
    zerosFor.set(prep, z);
  }
  return z;
}

let lastPrep: Prepared | null = null;
let lastZeros: number[] = [];

/**
 * The values at t of all n = m - D + 1 basis functions f_1..f_n of the knot vector: f_i is the
 * curve of the unit control polygon with 1 in place i. They are non-negative and sum to 1. The
 * knot vector is checked once per knots array and degree, as a spline is once per spline object.
 */
export function basis(knots: readonly number[], degree: number, t: number): number[] {
  const prep = prepareKnots(knots, degree);
  if (!(typeof t === "number" && t >= prep.a && t <= prep.b)) assertParameter(prep, t);
  const k = findSpan(prep, t);
  if (prep !== lastPrep) {
    lastZeros = zeros(prep);
    lastPrep = prep;
  }
  const values = lastZeros.slice();
  const local = basisFunsAt(prep, k, t);
  for (let j = 0; j <= prep.degree; j++) values[k - prep.degree + j] = local[j]!;
  return values;
}

let N = new Float64Array(16);
let left = new Float64Array(16);
let right = new Float64Array(16);

/**
 * The D + 1 basis functions that do not vanish on span k, at t (The NURBS Book, A2.2), with each
 * step's two weights formed as ratios right / (right + left) and left / (right + left), both in
 * [0, 1], so that a knot span as narrow as floating point allows cannot overflow them. In a scratch
 * buffer that the next call overwrites.
 */
export function basisFunsAt(prep: Prepared, k: number, t: number): Float64Array {
  const { degree: p, U } = prep;
  if (N.length < p + 1) {
    N = new Float64Array(2 * p + 2);
    left = new Float64Array(2 * p + 2);
    right = new Float64Array(2 * p + 2);
  }
  N[0] = 1;
  for (let j = 1; j <= p; j++) {
    left[j] = t - U[k + 1 - j]!;
    right[j] = U[k + j]! - t;
    let saved = 0;
    for (let r = 0; r < j; r++) {
      const width = right[r + 1]! + left[j - r]!;
      const value = N[r]!;
      N[r] = saved + value * (right[r + 1]! / width);
      saved = value * (left[j - r]! / width);
    }
    N[j] = saved;
  }
  return N;
}
