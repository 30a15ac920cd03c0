/**
 * The kinds of problem the kernel reports, as plain data: what `checkKnots`, `checkSpline`,
 * `checkParameter` and `checkInsertion` return, and what a SplineError carries. Types only.
 */

/** Machine-readable kinds of problem that `checkKnots` reports. */
export type KnotProblemCode =
  | "not-a-list"
  | "invalid-degree"
  | "empty"
  | "not-a-number"
  | "not-finite"
  | "decreasing"
  | "too-many"
  | "start-multiplicity"
  | "end-multiplicity"
  | "empty-domain"
  | "out-of-range"
  | "too-close"
  | "too-short"
  | "invalid-ends"
  | "unreadable";

/** One thing wrong with a knot vector. */
export interface KnotProblem {
  code: KnotProblemCode;
  /** The 0-based position in the knot vector where it applies; null when it concerns the whole. */
  index: number | null;
  /** What is wrong, in words a student can act on. Knot positions are counted from 1, as b_1..b_m. */
  message: string;
}

/** Machine-readable reasons why the kernel refused a request. */
export type SplineErrorCode =
  | "invalid-knots"
  | "invalid-degree"
  | "invalid-spline"
  | "point-count"
  | "point-dimension"
  | "point-not-finite"
  | "point-out-of-range"
  | "parameter-not-finite"
  | "parameter-out-of-domain"
  | "multiplicity-full"
  | "invalid-order"
  | "invalid-parameters"
  | "invalid-output"
  | "not-representable"
  | "no-points"
  | "invalid-levels";

/**
 * One reason why the kernel would refuse a spline, or a parameter on it: the `code` and `message`
 * of the SplineError it would throw for it.
 */
export interface SplineProblem {
  code: SplineErrorCode;
  /**
   * The 0-based control point it concerns (point-dimension, point-not-finite, point-out-of-range),
   * or the 0-based parameter of `checkParameters`; null otherwise.
   */
  index: number | null;
  /** What is wrong and what to change, in words a student can act on; points are counted from 1. */
  message: string;
  /** For invalid-knots and invalid-degree: every problem `checkKnots` found, which `message` joins. */
  knotProblems?: readonly KnotProblem[];
}
