import { toBezier } from "./bezier.js";
import { derivativeAt } from "./derivative.js";
import type { Spline } from "./types.js";
import { binomial } from "./util.js";

/** One polynomial piece of a spline in powers of t: value(t) = sum_j coefficients[j] t^j. */
export interface PolynomialPiece {
  interval: [number, number];
  /** coefficients[j] is the (vector) coefficient of t^j, j = 0..D. */
  coefficients: number[][];
}

/** A Bezier segment of a decoupled spline, as a spline of its own on [a, b]. */
export function segmentSpline(
  degree: number,
  interval: readonly [number, number],
  points: readonly (readonly number[])[],
): Spline {
  const [a, b] = interval;
  return { degree, knots: [...Array<number>(degree).fill(a), ...Array<number>(degree).fill(b)], points };
}

/**
 * The pieces p_1, ..., p_{k-1} of a spline as polynomials in t, the way the lecture writes them
 * (p_1 = a_0 + a_1 t + a_2 t^2, ...): Taylor coefficients at each piece's left end, shifted to
 * powers of t. Well conditioned for the lecture's small knot values; for large |t| prefer
 * `toBezier`.
 */
export function polynomialPieces(spline: Spline): PolynomialPiece[] {
  const D = spline.degree;
  return toBezier(spline).map(({ interval, points }) => {
    const piece = segmentSpline(D, interval, points);
    const a = interval[0];
    const dim = points[0]!.length;
    // Taylor coefficients at a: c_k = p^(k)(a) / k!
    const taylor: number[][] = [];
    let factorial = 1;
    for (let k = 0; k <= D; k++) {
      if (k > 0) factorial *= k;
      taylor.push(derivativeAt(piece, a, k).map((v) => v / factorial));
    }
    // sum_k c_k (t - a)^k = sum_j t^j sum_{k>=j} c_k C(k, j) (-a)^(k-j)
    const coefficients: number[][] = [];
    for (let j = 0; j <= D; j++) {
      const cj = new Array<number>(dim).fill(0);
      for (let k = j; k <= D; k++) {
        const w = binomial(k, j) * (-a) ** (k - j);
        for (let c = 0; c < dim; c++) cj[c] = cj[c]! + w * taylor[k]![c]!;
      }
      coefficients.push(cj);
    }
    return { interval, coefficients };
  });
}
