import { notRepresentable } from "./bounds.js";
import { bezierOf } from "./bezier.js";
import { refusal, SplineError } from "./errors.js";
import { formatNumber as fmt } from "./format.js";
import { examine, prepare } from "./prepared.js";
import type { Spline } from "./types.js";
import { binomial, readList } from "./util.js";

/** One polynomial piece of a spline in powers of t: value(t) = sum_j coefficients[j] t^j. */
export interface PolynomialPiece {
  interval: [number, number];
  /** coefficients[j] is the (vector) coefficient of t^j, j = 0..D. */
  coefficients: number[][];
}

/**
 * A Bezier segment of a decoupled spline, as a spline of its own on [a, b]: degree D, D + 1 points.
 * It refuses, with the SplineError that `evaluate` would throw, what is not a valid spline.
 */
export function segmentSpline(
  degree: number,
  interval: readonly [number, number],
  points: readonly (readonly number[])[],
): Spline {
  if (typeof degree !== "number" || !Number.isInteger(degree) || degree < 1) {
    throw new SplineError("invalid-degree", `The degree must be a whole number, at least 1; it is ${fmt(degree)}.`);
  }
  let ends: unknown[] | null = null;
  let count = -1;
  try {
    ends = readList(interval);
    count = Array.isArray(points) ? points.length : -1;
  } catch {
    ends = null;
  }
  if (ends === null || ends.length !== 2) {
    throw new SplineError("invalid-knots", "The interval of a segment must be a list of two numbers [a, b].");
  }
  if (count !== degree + 1) {
    const given = count < 0 ? "no list of them was" : `${count} ${count === 1 ? "was" : "were"}`;
    throw new SplineError(
      "point-count",
      `A Bézier segment of degree ${degree} has ${degree + 1} control points, but ${given} given.`,
    );
  }
  const [a, b] = ends as [number, number];
  const spline: Spline = {
    degree,
    knots: [...Array<number>(degree).fill(a), ...Array<number>(degree).fill(b)],
    points,
  };
  const { problems } = examine(spline);
  if (problems.length > 0) throw refusal(problems[0]!);
  return spline;
}

/**
 * The pieces p_1, ..., p_{k-1} of a spline as polynomials in t, the way the lecture writes them
 * (p_1 = a_0 + a_1 t + a_2 t^2, ...). On [a, b] with Bezier points B_0..B_D the piece is
 * sum_k C(D, k) (Delta^k B)_0 s^k in s = (t - a) / (b - a) = t / (b - a) - a / (b - a); Horner's
 * rule in s gives its coefficients d_j in powers of t / (b - a), and c_j = d_j / (b - a)^j.
 * Well conditioned for the lecture's small knot values; for large |t| or close knots prefer
 * `toBezier`. It refuses, with code "not-representable", a piece whose coefficients floating point
 * cannot hold: one beyond 1.8e308, or one below 2.2e-308 (where it loses its digits) whose term
 * c_j t^j still matters on the interval.
 */
export function polynomialPieces(spline: Spline): PolynomialPiece[] {
  const prep = prepare(spline);
  const { degree: D, dim } = prep;
  const bz = bezierOf(prep);
  const pieces: PolynomialPiece[] = [];
  const diff = new Float64Array((D + 1) * dim);
  for (let s = 0; s < bz.count; s++) {
    const a = bz.start[s]!;
    const b = bz.end[s]!;
    const width = b - a;
    for (let x = 0, from = s * (D + 1) * dim; x < (D + 1) * dim; x++) diff[x] = bz.points[from + x]!;
    // e[k] = C(D, k) (Delta^k B)_0, the coefficient of s^k.
    const e: number[][] = [];
    for (let k = 0; k <= D; k++) {
      const ck = binomial(D, k);
      e.push(Array.from(diff.subarray(0, dim), (x) => ck * x));
      for (let i = 0; i < (D - k) * dim; i++) diff[i] = diff[i + dim]! - diff[i]!;
    }
    // s = tau + beta with tau = t / width: Q = e_D, then Q = Q (tau + beta) + e_k, in powers of tau.
    const beta = -a / width;
    let d: number[][] = [e[D]!];
    for (let k = D - 1; k >= 0; k--) {
      d = Array.from({ length: d.length + 1 }, (_, j) =>
        Array.from({ length: dim }, (_, c) => {
          const constant = j < d.length ? beta * d[j]![c]! : 0;
          const shifted = j > 0 ? d[j - 1]![c]! : 0;
          return constant + shifted + (j === 0 ? e[k]![c]! : 0);
        }),
      );
    }
    const coefficients = d.map((dj, j) =>
      dj.map((x) => {
        let y = x;
        for (let r = 0; r < j; r++) y /= width;
        return y;
      }),
    );
    if (!representable(d, coefficients, a, b)) {
      throw refusal(notRepresentable.piece(a, b));
    }
    pieces.push({ interval: [a, b], coefficients });
  }
  return pieces;
}

/** The smallest normal number, and the smallest positive one: below MIN_NORMAL digits are lost. */
const MIN_NORMAL = 2 ** -1022;
const MIN_VALUE = 2 ** -1074;

/**
 * Whether the coefficients c_j = d_j / width^j can stand for the piece on [a, b]: all finite, and
 * the rounding error of every c_j that fell below MIN_NORMAL (where it has fewer digits), times
 * |t|^j, within the rounding of the whole: of the sum of all terms' sizes |d_j| (|t| / width)^j,
 * or of MIN_NORMAL (1 + |t| / width)^D, the error that tiny control points have in any case.
 */
function representable(d: number[][], c: number[][], a: number, b: number): boolean {
  const width = b - a;
  const T = Math.max(Math.abs(a), Math.abs(b));
  const ratio = T / width;
  const D = d.length - 1;
  const size = d.map((dj, j) => dj.map((x) => Math.abs(x) * ratio ** j));
  const total = size.flat().reduce((x, y) => x + y, 0);
  if (!Number.isFinite(total) || !c.every((cj) => cj.every(Number.isFinite))) return false;
  const noise = 1e-15 * total + MIN_NORMAL * (1 + ratio) ** D;
  // A division whose result is below MIN_NORMAL is off by at most MIN_VALUE / 2, and the errors of
  // d_j, if it is that small too, grow by 1 / width with each division when width < 1.
  const lift = T * Math.max(1, 1 / width);
  return c.every((cj, j) =>
    cj.every((x, i) => d[j]![i] === 0 || Math.abs(x) >= MIN_NORMAL || (D + 1 + j) * MIN_VALUE * lift ** j <= noise),
  );
}
