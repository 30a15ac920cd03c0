import { assertParameter, findSpan, prepare, type Prepared } from "./prepared.js";
import type { Spline } from "./types.js";

/**
 * f(t) by de Boor's algorithm, touching only the D + 1 control points active on t's knot span.
 * t ranges over [b_1, b_m], both ends included; at the right end the value is the last control
 * point. After the first call on a spline, the cost is a binary search plus O(D^2) per coordinate.
 */
export function evaluate(spline: Spline, t: number): number[] {
  const prep = prepare(spline);
  assertParameter(prep, t);
  const out = new Array<number>(prep.dim);
  const d = deBoorTriangle(prep, findSpan(prep, t), null, t);
  const at = prep.degree * prep.dim;
  for (let c = 0; c < prep.dim; c++) out[c] = d[at + c]!;
  return out;
}

/**
 * The blossom of the piece on knot span k at the D arguments us: de Boor's triangle with argument
 * us[r-1] at level r. With every argument t it is f(t); with D - j arguments U[k] and j arguments
 * U[k+1] it is the j-th Bezier control point of the piece.
 */
export function blossomInto(prep: Prepared, k: number, us: ArrayLike<number>, out: Float64Array, offset: number): void {
  const d = deBoorTriangle(prep, k, us, 0);
  const at = prep.degree * prep.dim;
  for (let c = 0; c < prep.dim; c++) out[offset + c] = d[at + c]!;
}

let scratch = new Float64Array(64);

/**
 * De Boor's triangle on span k over the D + 1 active points, in a scratch buffer that the next call
 * overwrites; the result is at [D*dim, D*dim + dim). Level r uses the argument us[r-1], or t when
 * us is null.
 */
function deBoorTriangle(prep: Prepared, k: number, us: ArrayLike<number> | null, t: number): Float64Array {
  const { degree: p, dim, U, P } = prep;
  const size = (p + 1) * dim;
  if (scratch.length < size) scratch = new Float64Array(size * 2);
  const d = scratch;
  const base = (k - p) * dim;
  for (let j = 0; j < size; j++) d[j] = P[base + j]!;
  for (let r = 1; r <= p; r++) {
    const u = us === null ? t : us[r - 1]!;
    for (let j = p; j >= r; j--) {
      const i = j + k - p;
      const alpha = (u - U[i]!) / (U[i + p + 1 - r]! - U[i]!);
      const beta = 1 - alpha;
      for (let c = 0; c < dim; c++) d[j * dim + c] = beta * d[(j - 1) * dim + c]! + alpha * d[j * dim + c]!;
    }
  }
  return d;
}
