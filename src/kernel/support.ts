import { SplineError } from "./errors.js";
import { formatNumber as fmt } from "./format.js";
import { prepareKnots } from "./prepared.js";

/**
 * The support [a, b] of the basis function f_i (0-based i) of a valid knot vector: where it is
 * not zero, and so the only part of the curve that control point i moves. In the padded knot
 * vector U it is [U[i], U[i + D + 1]]. The knot vector is checked once per knots array and degree.
 */
export function support(knots: readonly number[], degree: number, i: number): [number, number] {
  const { U, n } = prepareKnots(knots, degree);
  if (typeof i !== "number" || !Number.isInteger(i) || i < 0 || i >= n) {
    throw new SplineError(
      "point-count",
      `There is no basis function ${fmt(i)}: this knot vector has ${n}, numbered 0 to ${n - 1}.`,
    );
  }
  return [U[i]!, U[i + degree + 1]!];
}
