/** A point of any dimension: 1 for the values of a function, 2 or 3 for curves. */
export type Point = readonly number[];

/**
 * A B-spline in the lecture's convention: a degree-D knot vector b_1 <= ... <= b_m whose first D
 * and last D entries are equal (end multiplicity exactly D, not D + 1) and in which no entry occurs
 * more than D times. It carries n = m - D + 1 control points, one per Greville abscissa. Knots and
 * coordinates lie within -1e150..1e150 and the domain is at least 1e-300 wide (see bounds.ts).
 *
 * Splines are values: the kernel never mutates one, and it may remember what it learnt about a
 * spline object (validation, its Bezier pieces) for as long as that object lives. Build a new
 * spline, rather than editing the arrays of one in place, when the knots or points change.
 */
export interface Spline {
  degree: number;
  knots: readonly number[];
  points: readonly Point[];
}
