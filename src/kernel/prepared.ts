import { SplineError } from "./errors.js";
import { isListLike } from "./util.js";
import { assertKnots } from "./knots.js";
import { formatApart, formatNumber as fmt } from "./format.js";
import type { Spline } from "./types.js";

/**
 * What the kernel learns about a spline once, on its first use: it is valid, and its data as flat
 * arrays. `U` is the knot vector padded to the textbook convention (first and last knot once more,
 * length m + 2 = n + D + 1), so the algorithms below read as in The NURBS Book; the padding entries
 * U[0] and U[m+1] are never used by any of them.
 */
export interface Prepared {
  readonly degree: number;
  /** Number of control points, m - D + 1. */
  readonly n: number;
  /** Dimension of the points. */
  readonly dim: number;
  readonly U: Float64Array;
  /** Control points, coordinates interleaved: point i is P[i*dim .. i*dim+dim-1]. */
  readonly P: Float64Array;
  /** The domain [b_1, b_m]. */
  readonly a: number;
  readonly b: number;
  /** Filled in by the first evaluateMany: the spline's Bezier pieces. */
  pieces?: PowerPieces;
}

/**
 * Bezier pieces: with power, segment s is sum_j coef[s][j] u^j with u = (t - start[s]) * scale[s];
 * without, coef holds each segment's D + 1 Bezier points, for de Casteljau.
 */
export interface PowerPieces {
  readonly power: boolean;
  readonly count: number;
  readonly start: Float64Array;
  readonly end: Float64Array;
  readonly scale: Float64Array;
  /** coef[((s * (D+1)) + j) * dim + c] */
  readonly coef: Float64Array;
}

interface CacheEntry {
  degree: number;
  knots: readonly number[];
  points: readonly unknown[];
  prepared: Prepared;
}

const cache = new WeakMap<object, CacheEntry>();

/** Validates a spline once and returns its flat form; later calls on the same object are O(1). */
export function prepare(spline: Spline): Prepared {
  if (typeof spline !== "object" || spline === null) {
    throw new SplineError("invalid-spline", "A spline needs a degree, a knot vector and control points.");
  }
  const hit = cache.get(spline);
  if (hit !== undefined && hit.degree === spline.degree && hit.knots === spline.knots && hit.points === spline.points) {
    return hit.prepared;
  }
  const prepared = prepareUncached(spline);
  cache.set(spline, { degree: spline.degree, knots: spline.knots, points: spline.points, prepared });
  return prepared;
}

function prepareUncached(spline: Spline): Prepared {
  const { degree, knots, points } = spline;
  assertKnots(knots, degree);
  const m = knots.length;
  const n = m - degree + 1;
  if (!Array.isArray(points)) {
    throw new SplineError("invalid-spline", "The control points must be a list of points.");
  }
  if (points.length !== n) {
    throw new SplineError(
      "point-count",
      `A degree-${degree} knot vector of length ${m} carries ${n} control points (m - D + 1 = ${m} - ${degree} + 1), but ${points.length} were given.`,
    );
  }
  const first: unknown = points[0];
  if (!isListLike(first) || first.length < 1) {
    throw new SplineError("point-dimension", "Control point 1 must be a list of at least one coordinate.");
  }
  const dim = first.length;
  const P = new Float64Array(n * dim);
  for (let i = 0; i < n; i++) {
    const p: unknown = points[i];
    if (!isListLike(p) || p.length !== dim) {
      const len = isListLike(p) ? p.length : 0;
      throw new SplineError(
        "point-dimension",
        `All control points must have the same number of coordinates: point 1 has ${dim}, point ${i + 1} has ${len}.`,
      );
    }
    for (let c = 0; c < dim; c++) {
      const x: unknown = p[c];
      if (typeof x !== "number" || !Number.isFinite(x)) {
        throw new SplineError(
          "point-not-finite",
          `Coordinate ${c + 1} of control point ${i + 1} is ${fmt(x)}; it must be a finite number.`,
        );
      }
      P[i * dim + c] = x;
    }
  }
  const U = new Float64Array(m + 2);
  U[0] = knots[0]!;
  for (let i = 0; i < m; i++) U[i + 1] = knots[i]!;
  U[m + 1] = knots[m - 1]!;
  return { degree, n, dim, U, P, a: knots[0]!, b: knots[m - 1]! };
}

/** Throws unless t is a number in the domain [a, b]. */
export function assertParameter(prep: Prepared, t: number, what = "t"): void {
  if (typeof t !== "number" || !Number.isFinite(t)) {
    throw new SplineError("parameter-not-finite", `The parameter ${what} is ${fmt(t)}; it must be a finite number.`);
  }
  if (t < prep.a || t > prep.b) {
    throw new SplineError(
      "parameter-out-of-domain",
      `The parameter ${what} = ${formatApart(t, [prep.a, prep.b])} lies outside the spline's domain [${fmt(prep.a)}, ${fmt(prep.b)}].`,
    );
  }
}

/**
 * The knot span of t in the padded vector: the largest k in [D, n-1] with U[k] <= t. So at an
 * interior knot the span to its right is chosen, and at the right end the last non-empty span.
 * A binary search: O(log m).
 */
export function findSpan(prep: Prepared, t: number): number {
  const { U, degree, n } = prep;
  let lo = degree;
  let hi = n - 1;
  if (t >= U[hi]!) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if (U[mid]! <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}

/** A point of the flat array as a fresh number[]. */
export function pointAt(P: Float64Array, i: number, dim: number): number[] {
  const out = new Array<number>(dim);
  for (let c = 0; c < dim; c++) out[c] = P[i * dim + c]!;
  return out;
}
