import { assertParameter, findSpan, prepare, rowAt, type Prepared } from "./prepared.js";
import type { Spline } from "./types.js";

/**
 * f(t) by de Boor's algorithm, touching only the D + 1 control points active on t's knot span.
 * t ranges over [b_1, b_m], both ends included; at the right end the value is the last control
 * point. After the first call on a spline, the cost is a binary search plus O(D^2) per coordinate.
 */
export function evaluate(spline: Spline, t: number): number[] {
  const prep = prepare(spline);
  if (!(typeof t === "number" && t >= prep.a && t <= prep.b)) assertParameter(prep, t);
  const k = findSpan(prep, t);
  if (prep.dim === 2) return prep.degree === 3 ? cubicPoint(prep, k, t) : deBoor2(prep, k, t);
  const d = deBoorTriangle(prep, k, t);
  return rowAt(d, prep.degree * prep.dim, prep.dim);
}

/**
 * A cubic plane curve, the lecture's common case: deBoor2's steps for D = 3 written out (the same
 * operations in the same order, so the same numbers), on the span's knots U[k-2 .. k+3] and points
 * P_(k-3) .. P_k.
 */
function cubicPoint(prep: Prepared, k: number, t: number): number[] {
  const { U, P } = prep;
  const o = 2 * (k - 3);
  const u0 = U[k - 2]!;
  const u1 = U[k - 1]!;
  const u2 = U[k]!;
  const u3 = U[k + 1]!;
  const u4 = U[k + 2]!;
  const u5 = U[k + 3]!;
  let a = (t - u2) / (u5 - u2);
  const x3 = (1 - a) * P[o + 4]! + a * P[o + 6]!;
  const y3 = (1 - a) * P[o + 5]! + a * P[o + 7]!;
  a = (t - u1) / (u4 - u1);
  const x2 = (1 - a) * P[o + 2]! + a * P[o + 4]!;
  const y2 = (1 - a) * P[o + 3]! + a * P[o + 5]!;
  a = (t - u0) / (u3 - u0);
  const x1 = (1 - a) * P[o]! + a * P[o + 2]!;
  const y1 = (1 - a) * P[o + 1]! + a * P[o + 3]!;
  a = (t - u2) / (u4 - u2);
  const x3b = (1 - a) * x2 + a * x3;
  const y3b = (1 - a) * y2 + a * y3;
  a = (t - u1) / (u3 - u1);
  const x2b = (1 - a) * x1 + a * x2;
  const y2b = (1 - a) * y1 + a * y2;
  a = (t - u2) / (u3 - u2);
  return [(1 - a) * x2b + a * x3b, (1 - a) * y2b + a * y3b];
}

let xs = new Float64Array(8);
let ys = new Float64Array(8);

/** de Boor in the plane: the first level straight from the control points, the rest in two scratch rows. */
function deBoor2(prep: Prepared, k: number, t: number): number[] {
  const { degree: p, U, P } = prep;
  if (p === 1) {
    const alpha = (t - U[k]!) / (U[k + 1]! - U[k]!);
    const o = 2 * (k - 1);
    return [(1 - alpha) * P[o]! + alpha * P[o + 2]!, (1 - alpha) * P[o + 1]! + alpha * P[o + 3]!];
  }
  if (xs.length < p + 1) {
    xs = new Float64Array(2 * p + 2);
    ys = new Float64Array(2 * p + 2);
  }
  const X = xs;
  const Y = ys;
  const base = k - p;
  for (let j = p; j >= 1; j--) {
    const i = j + base;
    const alpha = (t - U[i]!) / (U[i + p]! - U[i]!);
    const beta = 1 - alpha;
    X[j] = beta * P[2 * i - 2]! + alpha * P[2 * i]!;
    Y[j] = beta * P[2 * i - 1]! + alpha * P[2 * i + 1]!;
  }
  for (let r = 2; r <= p; r++) {
    for (let j = p; j >= r; j--) {
      const i = j + base;
      const alpha = (t - U[i]!) / (U[i + p + 1 - r]! - U[i]!);
      const beta = 1 - alpha;
      X[j] = beta * X[j - 1]! + alpha * X[j]!;
      Y[j] = beta * Y[j - 1]! + alpha * Y[j]!;
    }
  }
  return [X[p]!, Y[p]!];
}

let scratch = new Float64Array(64);

/**
 * De Boor's triangle at t on span k over the D + 1 active points, in a scratch buffer that the next
 * call overwrites; the result is at [D*dim, D*dim + dim).
 */
function deBoorTriangle(prep: Prepared, k: number, t: number): Float64Array {
  const { degree: p, dim, U, P } = prep;
  const size = (p + 1) * dim;
  if (scratch.length < size) scratch = new Float64Array(size * 2);
  const d = scratch;
  const base = (k - p) * dim;
  for (let j = 0; j < size; j++) d[j] = P[base + j]!;
  if (dim === 2) {
    // The plane, the common case: both coordinates in one pass.
    for (let r = 1; r <= p; r++) {
      for (let j = p; j >= r; j--) {
        const i = j + k - p;
        const alpha = (t - U[i]!) / (U[i + p + 1 - r]! - U[i]!);
        const beta = 1 - alpha;
        d[2 * j] = beta * d[2 * j - 2]! + alpha * d[2 * j]!;
        d[2 * j + 1] = beta * d[2 * j - 1]! + alpha * d[2 * j + 1]!;
      }
    }
    return d;
  }
  for (let r = 1; r <= p; r++) {
    for (let j = p; j >= r; j--) {
      const i = j + k - p;
      const alpha = (t - U[i]!) / (U[i + p + 1 - r]! - U[i]!);
      const beta = 1 - alpha;
      for (let c = 0; c < dim; c++) d[j * dim + c] = beta * d[(j - 1) * dim + c]! + alpha * d[j * dim + c]!;
    }
  }
  return d;
}
