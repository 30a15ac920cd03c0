import { assertKnots } from "./knots.js";

/**
 * The Greville abscissae xi_i = (b_i + ... + b_{i+D-1}) / D, i = 1..m-D+1, of a valid knot vector:
 * one per control point, increasing, the first and last knots among them. The sums are finite:
 * D knots of at most 1e150 in magnitude.
 */
export function greville(knots: readonly number[], degree: number): number[] {
  return grevilleUnchecked(assertKnots(knots, degree), degree);
}

/** `greville` for a knot vector already known to be valid. */
export function grevilleUnchecked(knots: ArrayLike<number>, degree: number): number[] {
  const n = knots.length - degree + 1;
  const xi = new Array<number>(n);
  for (let i = 0; i < n; i++) {
    let sum = 0;
    for (let j = i; j < i + degree; j++) sum += knots[j]!;
    xi[i] = sum / degree;
  }
  return xi;
}
