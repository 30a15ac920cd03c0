/** A spline function from its control values. Pure. */
import type { Spline } from "../kernel/index.js";

/** The spline function on a knot vector with these control values (points of dimension 1). */
export function functionSpline(
  on: { readonly knots: readonly number[]; readonly degree: number },
  values: readonly number[],
): Spline {
  return { degree: on.degree, knots: on.knots, points: values.map((v) => [v]) };
}
