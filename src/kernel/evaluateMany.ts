import { bezierPoints } from "./bezier.js";
import { SplineError } from "./errors.js";
import { formatApart, formatNumber as fmt } from "./format.js";
import { prepare, type PowerPieces, type Prepared } from "./prepared.js";
import { binomial } from "./util.js";
import type { Spline } from "./types.js";

/**
 * f at every parameter of ts, as one Float64Array with the coordinates interleaved:
 * f(ts[i]) is out[i*dim .. i*dim+dim-1]. Values agree with `evaluate`. Pass `into` to have the
 * values written into an array of your own (at least ts.length * dim long) and returned.
 *
 * It decouples the spline into its Bezier pieces once (the lecture's "Decoupling", O(n D^3)),
 * writes each in powers of its local parameter, and then costs D multiply-adds per coordinate and
 * point. Sorted parameters walk from piece to piece; unsorted ones fall back to a binary search.
 * Above degree POWER_FORM_MAX_DEGREE the power form loses digits (its coefficients grow like
 * binomials and cancel), so those pieces are evaluated by de Casteljau on their Bezier points.
 */
export function evaluateMany(spline: Spline, ts: ArrayLike<number>, into?: Float64Array): Float64Array {
  const prep = prepare(spline);
  const pieces = prep.pieces ?? (prep.pieces = powerPieces(prep));
  const { degree: p, dim, a, b } = prep;
  const { count, start, end, scale, coef, power } = pieces;
  const N = ts.length;
  if (into !== undefined && into.length < N * dim) {
    throw new SplineError(
      "invalid-spline",
      `The output array holds ${into.length} numbers; ${N} points of dimension ${dim} need ${N * dim}.`,
    );
  }
  const out = into ?? new Float64Array(N * dim);
  const stride = (p + 1) * dim;
  let s = 0;
  let i = 0;
  while (i < N) {
    let t = ts[i]!;
    if (!(t >= a && t <= b)) throw badParameter(t, i, a, b);
    if (t < start[s]! || t >= end[s]!) s = locate(start, count, t);
    // Every following parameter that falls in the same piece reuses its constants.
    const st = start[s]!;
    const sc = scale[s]!;
    const hi = s === count - 1 ? Infinity : end[s]!;
    const base = s * stride;
    do {
      const u = (t - st) * sc;
      const o = i * dim;
      if (!power) deCasteljauInto(coef, base, p, dim, u, out, o);
      else if (dim === 2) {
        // The plane, the common case: both coordinates in one pass of Horner's rule.
        let k = base + 2 * p;
        let x = coef[k]!;
        let y = coef[k + 1]!;
        for (let j = p; j > 0; j--) {
          k -= 2;
          x = x * u + coef[k]!;
          y = y * u + coef[k + 1]!;
        }
        out[o] = x;
        out[o + 1] = y;
      } else
        for (let c = 0; c < dim; c++) {
          let k = base + p * dim + c;
          let acc = coef[k]!;
          for (let j = p; j > 0; j--) {
            k -= dim;
            acc = acc * u + coef[k]!;
          }
          out[o + c] = acc;
        }
      if (++i === N) break;
      t = ts[i]!;
    } while (t >= st && t < hi && t <= b);
  }
  return out;
}

/** Above this degree evaluateMany uses de Casteljau, not the power form (see the tests' fixtures). */
export const POWER_FORM_MAX_DEGREE = 6;

let scratch = new Float64Array(64);

/** de Casteljau on the Bezier points at points[base ..], written to out[o ..]. */
function deCasteljauInto(
  points: Float64Array,
  base: number,
  p: number,
  dim: number,
  u: number,
  out: Float64Array,
  o: number,
): void {
  const size = (p + 1) * dim;
  if (scratch.length < size) scratch = new Float64Array(2 * size);
  const d = scratch;
  for (let j = 0; j < size; j++) d[j] = points[base + j]!;
  const v = 1 - u;
  for (let r = 1; r <= p; r++) {
    for (let j = 0; j <= (p - r) * dim + dim - 1; j++) d[j] = v * d[j]! + u * d[j + dim]!;
  }
  for (let c = 0; c < dim; c++) out[o + c] = d[c]!;
}

/** The last piece whose start is <= t. */
function locate(start: Float64Array, count: number, t: number): number {
  let lo = 0;
  let hi = count - 1;
  if (t >= start[hi]!) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if (start[mid]! <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}

function badParameter(t: number, i: number, a: number, b: number): SplineError {
  if (typeof t !== "number" || !Number.isFinite(t)) {
    return new SplineError("parameter-not-finite", `Parameter ${i + 1} is ${fmt(t)}; it must be a finite number.`);
  }
  return new SplineError(
    "parameter-out-of-domain",
    `Parameter ${i + 1} (${formatApart(t, [a, b])}) lies outside the spline's domain [${fmt(a)}, ${fmt(b)}].`,
  );
}

/**
 * Each Bezier piece sum_i B_i C(D,i) s^i (1-s)^(D-i) in power form sum_j c_j s^j, with
 * c_j = C(D,j) sum_{i<=j} (-1)^(j-i) C(j,i) B_i.
 */
function powerPieces(prep: Prepared): PowerPieces {
  const { degree: p, dim } = prep;
  const bz = bezierPoints(prep);
  if (p > POWER_FORM_MAX_DEGREE) {
    const scale = bz.start.map((a, s) => {
      const inverse = 1 / (bz.end[s]! - a);
      return Number.isFinite(inverse) ? inverse : 0;
    });
    return { count: bz.count, start: bz.start, end: bz.end, scale, coef: bz.points, power: false };
  }
  const stride = (p + 1) * dim;
  const coef = new Float64Array(bz.count * stride);
  const scale = new Float64Array(bz.count);
  for (let s = 0; s < bz.count; s++) {
    // An interval so narrow that 1 / width overflows (widths near 1e-308) is read at its start.
    const inverse = 1 / (bz.end[s]! - bz.start[s]!);
    scale[s] = Number.isFinite(inverse) ? inverse : 0;
    const base = s * stride;
    for (let j = 0; j <= p; j++) {
      const cj = binomial(p, j);
      for (let c = 0; c < dim; c++) {
        let sum = 0;
        for (let i = 0; i <= j; i++) {
          const sign = (j - i) % 2 === 0 ? 1 : -1;
          sum += sign * binomial(j, i) * bz.points[base + i * dim + c]!;
        }
        coef[base + j * dim + c] = cj * sum;
      }
    }
  }
  return { count: bz.count, start: bz.start, end: bz.end, scale, coef, power: true };
}
