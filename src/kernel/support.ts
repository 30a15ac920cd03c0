import { assertKnots } from "./knots.js";
import { SplineError } from "./errors.js";

/**
 * The support [a, b] of the basis function f_i (0-based i) of a valid knot vector: where it is
 * not zero, and so the only part of the curve that control point i moves. In the padded knot
 * vector U it is [U[i], U[i + D + 1]].
 */
export function support(knots: readonly number[], degree: number, i: number): [number, number] {
  assertKnots(knots, degree);
  const n = knots.length - degree + 1;
  if (!Number.isInteger(i) || i < 0 || i >= n) {
    throw new SplineError(
      "point-count",
      `There is no basis function ${i}: this knot vector has ${n}, numbered 0 to ${n - 1}.`,
    );
  }
  const m = knots.length;
  const U = (j: number) => knots[Math.min(m - 1, Math.max(0, j - 1))]!;
  return [U(i), U(i + degree + 1)];
}
