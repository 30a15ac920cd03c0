import { assertKnots, runsOf } from "./knots.js";

/** An interior breakpoint of a knot vector and what it means for the spaces of the lecture. */
export interface Breakpoint {
  /** The breakpoint alpha. */
  value: number;
  /** 0-based position of its first occurrence in the knot vector. */
  index: number;
  /** How often it occurs in the knot vector. */
  multiplicity: number;
  /** The lecture's defect d: the multiplicity. The pieces meet with derivatives 0..D-d equal. */
  defect: number;
  /** The continuity C^k left at the breakpoint: k = D - d. */
  continuity: number;
}

/** The interior breakpoints of a valid knot vector, left to right. */
export function breakpoints(knots: readonly number[], degree: number): Breakpoint[] {
  const runs = runsOf(assertKnots(knots, degree));
  return runs.slice(1, -1).map((run) => ({
    value: run.value,
    index: run.index,
    multiplicity: run.multiplicity,
    defect: run.multiplicity,
    continuity: degree - run.multiplicity,
  }));
}

/** The distinct knot values alpha_1 < ... < alpha_k of a valid knot vector. */
export function distinctKnots(knots: readonly number[], degree: number): number[] {
  return runsOf(assertKnots(knots, degree)).map((run) => run.value);
}
