import { notRepresentable } from "./bounds.js";
import { refusal, SplineError } from "./errors.js";
import { formatNumber as fmt } from "./format.js";
import { assertParameter, findSpan, prepare, rowAt, type Prepared } from "./prepared.js";
import type { Spline } from "./types.js";

let scratch = new Float64Array(64);

/**
 * The derivative of the given order of f at t. At an interior knot it is the right-hand derivative
 * (the piece to the right of the knot), at the right end the left-hand one. Orders above the
 * degree give the zero vector; order 0 gives f(t). Across a knot span of width h the derivative of
 * order q can reach |p| (2D / h)^q: when it is not a finite number, it refuses with code
 * "not-representable" (checked once per call).
 *
 * On t's span it takes the D + 1 active control points, forms the control points of the q-th
 * derivative from them (q levels of differences, each divided by the width of knots that contains
 * the span and multiplied by its factor D - r + 1 right away, so that no level overflows when the
 * derivative itself is finite: D! alone is infinite from D = 171 on) and evaluates that spline of
 * degree D - q by de Boor's algorithm. O(D^2) per coordinate, nothing allocated but the result.
 */
export function derivativeAt(spline: Spline, t: number, order: number): number[] {
  const prep = prepare(spline);
  if (!(typeof t === "number" && t >= prep.a && t <= prep.b)) assertParameter(prep, t);
  if (typeof order !== "number" || !Number.isInteger(order) || order < 0) {
    throw new SplineError(
      "invalid-order",
      `The order of a derivative must be a whole number, 0 or more; it is ${fmt(order)}.`,
    );
  }
  const { degree: p, dim, U, P } = prep;
  if (order > p) return new Array<number>(dim).fill(0);
  const k = findSpan(prep, t);
  if (dim === 2 && p === 3 && order === 1) return cubicTangent(prep, k, t);
  if (dim === 2) return derivative2(prep, k, t, order);
  const size = (p + 1) * dim;
  if (scratch.length < size) scratch = new Float64Array(2 * size);
  const d = scratch;
  const base = (k - p) * dim;
  for (let j = 0; j < size; j++) d[j] = P[base + j]!;
  // Level r: d_j = (D - r + 1) (d_j - d_(j-1)) / (U[i + D + 1 - r] - U[i]), i = k - D + j, j = D .. r.
  for (let r = 1; r <= order; r++) {
    const f = p - r + 1;
    for (let j = p; j >= r; j--) {
      const i = j + k - p;
      const width = U[i + p + 1 - r]! - U[i]!;
      for (let c = 0; c < dim; c++) d[j * dim + c] = (f * (d[j * dim + c]! - d[(j - 1) * dim + c]!)) / width;
    }
  }
  // De Boor on d_order .. d_D, a spline of degree D - order on the same knots.
  const q = p - order;
  for (let r = 1; r <= q; r++) {
    for (let j = p; j >= order + r; j--) {
      const i = j + k - p;
      const alpha = (t - U[i]!) / (U[i + q + 1 - r]! - U[i]!);
      const beta = 1 - alpha;
      for (let c = 0; c < dim; c++) d[j * dim + c] = beta * d[(j - 1) * dim + c]! + alpha * d[j * dim + c]!;
    }
  }
  const out = rowAt(d, p * dim, dim);
  for (let c = 0; c < dim; c++) if (!Number.isFinite(out[c])) throw refusal(notRepresentable.derivative(order, t));
  return out;
}

let xs = new Float64Array(8);
let ys = new Float64Array(8);

/** `derivativeAt` in the plane, the common case: the same steps on two scratch rows of numbers. */
function derivative2(prep: Prepared, k: number, t: number, order: number): number[] {
  const { degree: p, U, P } = prep;
  if (xs.length < p + 1) {
    xs = new Float64Array(2 * p + 2);
    ys = new Float64Array(2 * p + 2);
  }
  const X = xs;
  const Y = ys;
  const base = k - p;
  if (order === 0) {
    for (let j = 0; j <= p; j++) {
      X[j] = P[2 * (base + j)]!;
      Y[j] = P[2 * (base + j) + 1]!;
    }
  } else {
    // The first level of differences straight from the control points.
    for (let j = p; j >= 1; j--) {
      const i = j + base;
      const width = U[i + p]! - U[i]!;
      X[j] = (p * (P[2 * i]! - P[2 * i - 2]!)) / width;
      Y[j] = (p * (P[2 * i + 1]! - P[2 * i - 1]!)) / width;
    }
  }
  for (let r = 2; r <= order; r++) {
    const f = p - r + 1;
    for (let j = p; j >= r; j--) {
      const i = j + base;
      const width = U[i + p + 1 - r]! - U[i]!;
      X[j] = (f * (X[j]! - X[j - 1]!)) / width;
      Y[j] = (f * (Y[j]! - Y[j - 1]!)) / width;
    }
  }
  const q = p - order;
  for (let r = 1; r <= q; r++) {
    for (let j = p; j >= order + r; j--) {
      const i = j + base;
      const alpha = (t - U[i]!) / (U[i + q + 1 - r]! - U[i]!);
      const beta = 1 - alpha;
      X[j] = beta * X[j - 1]! + alpha * X[j]!;
      Y[j] = beta * Y[j - 1]! + alpha * Y[j]!;
    }
  }
  const x = X[p]!;
  const y = Y[p]!;
  // x - x is 0 for a finite x, NaN for NaN and the infinities.
  if (x - x !== 0 || y - y !== 0) throw refusal(notRepresentable.derivative(order, t));
  return [x, y];
}

/**
 * The first derivative of a cubic plane curve, the lecture's common case: derivative2's steps for
 * D = 3 and order 1 written out (the same operations in the same order, so the same numbers), on
 * the span's knots U[k-2 .. k+3] and points P_(k-3) .. P_k.
 */
function cubicTangent(prep: Prepared, k: number, t: number): number[] {
  const { U, P } = prep;
  const o = 2 * (k - 3);
  const u0 = U[k - 2]!;
  const u1 = U[k - 1]!;
  const u2 = U[k]!;
  const u3 = U[k + 1]!;
  const u4 = U[k + 2]!;
  const u5 = U[k + 3]!;
  // The control points of the derivative: 3 (P_i - P_(i-1)) / (U[i+3] - U[i]).
  const x1 = (3 * (P[o + 2]! - P[o]!)) / (u3 - u0);
  const y1 = (3 * (P[o + 3]! - P[o + 1]!)) / (u3 - u0);
  const x2 = (3 * (P[o + 4]! - P[o + 2]!)) / (u4 - u1);
  const y2 = (3 * (P[o + 5]! - P[o + 3]!)) / (u4 - u1);
  const x3 = (3 * (P[o + 6]! - P[o + 4]!)) / (u5 - u2);
  const y3 = (3 * (P[o + 7]! - P[o + 5]!)) / (u5 - u2);
  // De Boor on them, degree 2.
  const a3 = (t - u2) / (u4 - u2);
  const a2 = (t - u1) / (u3 - u1);
  const x3b = (1 - a3) * x2 + a3 * x3;
  const y3b = (1 - a3) * y2 + a3 * y3;
  const x2b = (1 - a2) * x1 + a2 * x2;
  const y2b = (1 - a2) * y1 + a2 * y2;
  const a = (t - u2) / (u3 - u2);
  const x = (1 - a) * x2b + a * x3b;
  const y = (1 - a) * y2b + a * y3b;
  if (x - x !== 0 || y - y !== 0) throw refusal(notRepresentable.derivative(1, t));
  return [x, y];
}
