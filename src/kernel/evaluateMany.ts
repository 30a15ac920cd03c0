import { bezierOf } from "./bezier.js";
import { refusal, SplineError } from "./errors.js";
import { formatApart, formatNumber as fmt } from "./format.js";
import { examine, guarded, prepare, type KnotFrame, type PowerPieces, type Prepared } from "./prepared.js";
import type { SplineProblem } from "./problems.js";
import { binomial, floats, isListLike, typedArrayName } from "./util.js";
import type { Spline } from "./types.js";

/**
 * f at every parameter of ts, as one Float64Array with the coordinates interleaved:
 * f(ts[i]) is out[i*dim .. i*dim+dim-1]. Values agree with `evaluate`. Pass `into` to have the
 * values written into a Float64Array of your own (at least ts.length * dim long, not sharing memory
 * with ts) and returned. ts is an array or a typed array; every parameter must be a finite number
 * (of type number) in the domain. `checkParameters` lists what it would refuse.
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
  try {
    const N = parameterCount(ts);
    if (N === null) throw refusal(parametersProblem(ts)!);
    const problem = outputProblem(into, N, prep.dim, ts);
    if (problem !== null) throw refusal(problem);
    const out = into ?? new Float64Array(N * prep.dim);
    evaluateInto(prep, pieces, ts, N, out);
    return out;
  } catch (e) {
    // A Proxy or a getter among the parameters that throws when read.
    if (e instanceof SplineError) throw e;
    throw refusal(UNREADABLE);
  }
}

/**
 * Everything wrong with `spline`, ts and into for `evaluateMany(spline, ts, into)`: [] exactly when
 * it returns, otherwise the first problem is the one it throws (a parameter's problem has the
 * parameter's 0-based position as its index). It never throws.
 */
export function checkParameters(spline: unknown, ts: unknown, into?: unknown): SplineProblem[] {
  return guarded(() => {
    const { problems, frame, prepared } = examine(spline);
    const list = [...problems];
    const N = parameterCount(ts);
    if (N === null) return [...list, parametersProblem(ts)!];
    const output = prepared === null ? outputTypeProblem(into, ts) : outputProblem(into, N, prepared.dim, ts);
    if (output !== null) list.push(output);
    const values = ts as ArrayLike<unknown>;
    for (let i = 0; i < N; i++) {
      const problem = parameterAt(frame, values[i], i);
      if (problem !== null) list.push(problem);
    }
    return list;
  });
}

const UNREADABLE: SplineProblem = {
  code: "invalid-parameters",
  index: null,
  message: "The parameters could not be read as a list of numbers.",
};

/** How many parameters ts holds, or null when it is not an array or a typed array. */
function parameterCount(ts: unknown): number | null {
  if (!isListLike(ts)) return null;
  const N: unknown = ts.length;
  return typeof N === "number" && Number.isSafeInteger(N) && N >= 0 ? N : null;
}

function parametersProblem(ts: unknown): SplineProblem | null {
  if (parameterCount(ts) !== null) return null;
  return {
    code: "invalid-parameters",
    index: null,
    message: `The parameters must be a list of numbers (an array or a typed array); they are ${fmt(ts)}.`,
  };
}

/** Why `into` cannot take the values, whatever their number, or null when it can (or is undefined). */
function outputTypeProblem(into: unknown, ts: unknown): SplineProblem | null {
  if (into === undefined) return null;
  const name = typedArrayName(into);
  if (name !== "Float64Array") {
    const given = name === null ? fmt(into) : `${article(name)} ${name}`;
    return { code: "invalid-output", index: null, message: `The output array must be a Float64Array; it is ${given}.` };
  }
  const out = into as Float64Array;
  if (typedArrayName(ts) !== null) {
    const view = ts as ArrayBufferView;
    const overlap =
      view.buffer === out.buffer &&
      view.byteOffset < out.byteOffset + out.byteLength &&
      out.byteOffset < view.byteOffset + view.byteLength;
    if (overlap) {
      return {
        code: "invalid-output",
        index: null,
        message: "The output array shares its memory with the parameters; pass a Float64Array of its own.",
      };
    }
  }
  return null;
}

/** "an Int8Array", "a Uint8Array", "a Float32Array". */
function article(name: string): string {
  return name.startsWith("I") ? "an" : "a";
}

/** Why `into` cannot take N points of dimension dim, or null when it can (or is undefined). */
function outputProblem(into: unknown, N: number, dim: number, ts: unknown): SplineProblem | null {
  const problem = outputTypeProblem(into, ts);
  if (problem !== null || into === undefined) return problem;
  const out = into as Float64Array;
  if (out.length >= N * dim) return null;
  return {
    code: "invalid-output",
    index: null,
    message: `The output array holds ${out.length} numbers; ${N} points of dimension ${dim} need ${N * dim}.`,
  };
}

/** Why parameter i (0-based) cannot be evaluated on a spline with this frame, or null. */
function parameterAt(frame: KnotFrame | null, t: unknown, i: number): SplineProblem | null {
  if (typeof t !== "number" || !Number.isFinite(t)) {
    return {
      code: "parameter-not-finite",
      index: i,
      message: `Parameter ${i + 1} is ${fmt(t)}; it must be a finite number.`,
    };
  }
  if (frame === null || (t >= frame.a && t <= frame.b)) return null;
  const { a, b } = frame;
  return {
    code: "parameter-out-of-domain",
    index: i,
    message: `Parameter ${i + 1} (${formatApart(t, [a, b])}) lies outside the spline's domain [${fmt(a)}, ${fmt(b)}].`,
  };
}

/** The values at ts[0..N) into out: the loop of `evaluateMany`, which checks each parameter as it goes. */
function evaluateInto(prep: Prepared, pieces: PowerPieces, ts: ArrayLike<number>, N: number, out: Float64Array): void {
  const { degree: p, dim, a, b } = prep;
  const { count, start, end, scale, coef, power } = pieces;
  const stride = (p + 1) * dim;
  let s = 0;
  let i = 0;
  while (i < N) {
    let t = ts[i]!;
    if (typeof t !== "number" || !(t >= a && t <= b)) throw refusal(parameterAt(prep, t, i)!);
    if (t < start[s]! || t >= end[s]!) s = locate(start, count, t);
    // Every following parameter that falls in the same piece reuses its constants.
    const st = start[s]!;
    const sc = scale[s]!;
    const hi = s === count - 1 ? Infinity : end[s]!;
    const base = s * stride;
    if (sc === 0) {
      // A piece so narrow that 1 / width overflows (under 5.6e-309 wide): u by a division instead.
      pieceInto(coef, base, p, dim, power, (t - st) / (end[s]! - st), out, i * dim);
      i++;
      continue;
    }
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
    } while (typeof t === "number" && t >= st && t < hi && t <= b);
  }
}

/** One piece at its local parameter u, into out[o ..]: Horner's rule on the power form, or de Casteljau. */
function pieceInto(
  coef: Float64Array,
  base: number,
  p: number,
  dim: number,
  power: boolean,
  u: number,
  out: Float64Array,
  o: number,
): void {
  if (!power) {
    deCasteljauInto(coef, base, p, dim, u, out, o);
    return;
  }
  for (let c = 0; c < dim; c++) {
    let k = base + p * dim + c;
    let acc = coef[k]!;
    for (let j = p; j > 0; j--) {
      k -= dim;
      acc = acc * u + coef[k]!;
    }
    out[o + c] = acc;
  }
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

/**
 * Each Bezier piece sum_i B_i C(D,i) s^i (1-s)^(D-i) in power form sum_j c_j s^j, with
 * c_j = C(D,j) sum_{i<=j} (-1)^(j-i) C(j,i) B_i.
 */
function powerPieces(prep: Prepared): PowerPieces {
  const { degree: p, dim } = prep;
  const bz = bezierOf(prep);
  const scale = floats(bz.count);
  for (let s = 0; s < bz.count; s++) {
    // An interval so narrow that 1 / width overflows (under 5.6e-309 wide) has scale 0: see evaluateInto.
    const inverse = 1 / (bz.end[s]! - bz.start[s]!);
    scale[s] = Number.isFinite(inverse) ? inverse : 0;
  }
  if (p > POWER_FORM_MAX_DEGREE) {
    return { count: bz.count, start: bz.start, end: bz.end, scale, coef: bz.points, power: false };
  }
  const coef = floats(bz.count * (p + 1) * dim);
  const pieces = { count: bz.count, start: bz.start, end: bz.end, scale, coef, power: true };
  powerFormInto(pieces, bz.points, p, dim, 0, bz.count);
  return pieces;
}

/** The power form of segments first .. end - 1 from their Bezier points (see powerPieces). */
function powerFormInto(
  pieces: PowerPieces,
  points: Float64Array,
  p: number,
  dim: number,
  first: number,
  end: number,
): void {
  const M = powerMatrix(p);
  const { coef } = pieces;
  const stride = (p + 1) * dim;
  for (let s = first; s < end; s++) {
    const base = s * stride;
    for (let j = 0; j <= p; j++) {
      for (let c = 0; c < dim; c++) {
        let sum = 0;
        for (let i = 0; i <= j; i++) sum += M[j * (p + 1) + i]! * points[base + i * dim + c]!;
        coef[base + j * dim + c] = sum;
      }
    }
  }
}

/**
 * After `withPoint` changed the Bezier points of segments first .. end - 1 (in place, in the arrays
 * that `pieces` shares with the new spline's Bezier points), the power form of those segments.
 */
export function updatePieces(
  pieces: PowerPieces,
  points: Float64Array,
  p: number,
  dim: number,
  first: number,
  end: number,
): void {
  if (pieces.power) powerFormInto(pieces, points, p, dim, first, end);
}

const powerMatrices = new Map<number, Float64Array>();

/** M[j][i] = C(D,j) (-1)^(j-i) C(j,i), whole numbers (exact up to degree 6): c_j = sum_i M[j][i] B_i. */
function powerMatrix(p: number): Float64Array {
  let M = powerMatrices.get(p);
  if (M === undefined) {
    M = new Float64Array((p + 1) * (p + 1));
    for (let j = 0; j <= p; j++) {
      for (let i = 0; i <= j; i++) M[j * (p + 1) + i] = binomial(p, j) * ((j - i) % 2 === 0 ? 1 : -1) * binomial(j, i);
    }
    powerMatrices.set(p, M);
  }
  return M;
}
