import { SplineError } from "./errors.js";
import { formatNumber as fmt } from "./format.js";
import { assertParameter, findSpan, prepare, type Prepared } from "./prepared.js";
import type { Spline } from "./types.js";

/**
 * The derivative of the given order of f at t. At an interior knot it is the right-hand derivative
 * (the piece to the right of the knot), at the right end the left-hand one. Orders above the
 * degree give the zero vector; order 0 gives f(t).
 */
export function derivativeAt(spline: Spline, t: number, order: number): number[] {
  const prep = prepare(spline);
  assertParameter(prep, t);
  if (typeof order !== "number" || !Number.isInteger(order) || order < 0) {
    throw new SplineError(
      "invalid-order",
      `The order of a derivative must be a whole number, 0 or more; it is ${fmt(order)}.`,
    );
  }
  const { degree: p, dim, P } = prep;
  const out = new Array<number>(dim).fill(0);
  if (order > p) return out;
  const k = findSpan(prep, t);
  const ders = basisDerivativesAt(prep, k, t, order)[order]!;
  for (let j = 0; j <= p; j++) {
    const w = ders[j]!;
    const base = (k - p + j) * dim;
    for (let c = 0; c < dim; c++) out[c] = out[c]! + w * P[base + c]!;
  }
  return out;
}

/**
 * ders[q][j] = the q-th derivative at t of the j-th basis function that is active on span k,
 * for q = 0..order (The NURBS Book, A2.3).
 */
export function basisDerivativesAt(prep: Prepared, k: number, t: number, order: number): number[][] {
  const { degree: p, U } = prep;
  const ndu: number[][] = Array.from({ length: p + 1 }, () => new Array<number>(p + 1).fill(0));
  const left = new Array<number>(p + 1).fill(0);
  const right = new Array<number>(p + 1).fill(0);
  ndu[0]![0] = 1;
  for (let j = 1; j <= p; j++) {
    left[j] = t - U[k + 1 - j]!;
    right[j] = U[k + j]! - t;
    let saved = 0;
    for (let r = 0; r < j; r++) {
      ndu[j]![r] = right[r + 1]! + left[j - r]!;
      const temp = ndu[r]![j - 1]! / ndu[j]![r]!;
      ndu[r]![j] = saved + right[r + 1]! * temp;
      saved = left[j - r]! * temp;
    }
    ndu[j]![j] = saved;
  }
  const ders: number[][] = Array.from({ length: order + 1 }, () => new Array<number>(p + 1).fill(0));
  for (let j = 0; j <= p; j++) ders[0]![j] = ndu[j]![p]!;
  const a: number[][] = [new Array<number>(p + 1).fill(0), new Array<number>(p + 1).fill(0)];
  for (let r = 0; r <= p; r++) {
    let s1 = 0;
    let s2 = 1;
    a[0]![0] = 1;
    for (let q = 1; q <= order; q++) {
      let d = 0;
      const rk = r - q;
      const pk = p - q;
      const A1 = a[s1]!;
      const A2 = a[s2]!;
      if (r >= q) {
        A2[0] = A1[0]! / ndu[pk + 1]![rk]!;
        d = A2[0] * ndu[rk]![pk]!;
      }
      const j1 = rk >= -1 ? 1 : -rk;
      const j2 = r - 1 <= pk ? q - 1 : p - r;
      for (let j = j1; j <= j2; j++) {
        A2[j] = (A1[j]! - A1[j - 1]!) / ndu[pk + 1]![rk + j]!;
        d += A2[j]! * ndu[rk + j]![pk]!;
      }
      if (r <= pk) {
        A2[q] = -A1[q - 1]! / ndu[pk + 1]![r]!;
        d += A2[q]! * ndu[r]![pk]!;
      }
      ders[q]![r] = d;
      s1 = 1 - s1;
      s2 = 1 - s2;
    }
  }
  let factor = p;
  for (let q = 1; q <= order; q++) {
    for (let j = 0; j <= p; j++) ders[q]![j]! *= factor;
    factor *= p - q;
  }
  return ders;
}
