import type { KnotProblem, SplineErrorCode, SplineProblem } from "./problems.js";

export type { SplineErrorCode } from "./problems.js";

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

/** The SplineError that refuses a request for `problem`: its code, its message, its knot problems. */
export function refusal(problem: SplineProblem): SplineError {
  return new SplineError(problem.code, problem.message, problem.knotProblems ?? []);
}
