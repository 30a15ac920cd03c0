import type { KnotProblem } from "./knots.js";

/** Machine-readable reasons why the kernel refused a request. */
export type SplineErrorCode =
  | "invalid-knots"
  | "invalid-degree"
  | "invalid-spline"
  | "point-count"
  | "point-dimension"
  | "point-not-finite"
  | "parameter-not-finite"
  | "parameter-out-of-domain"
  | "multiplicity-full"
  | "invalid-order"
  | "no-points";

/** Every refusal of the kernel: a clear message for a person, a `code` for a program. */
export class SplineError extends Error {
  readonly code: SplineErrorCode;
  /** For `invalid-knots`: every problem `checkKnots` found. */
  readonly problems: readonly KnotProblem[];

  constructor(code: SplineErrorCode, message: string, problems: readonly KnotProblem[] = []) {
    super(message);
    this.name = "SplineError";
    this.code = code;
    this.problems = problems;
  }
}
