import { insertKnot, type Insertion } from "./insert.js";
import { countOf } from "./knots.js";
import { assertParameter, pointAt, prepare } from "./prepared.js";
import type { Spline } from "./types.js";

/** The lecture's evaluation, with every intermediate polygon. */
export interface InsertionEvaluation {
  /** f(t), equal to `evaluate(spline, t)`. */
  value: number[];
  /** One insertion of t per step: D minus the multiplicity t had, so none at either end. */
  steps: Insertion[];
  /** The spline after the last insertion, in which t has multiplicity D. */
  spline: Spline;
  /** 0-based index of the control point that is f(t): t is now its Greville abscissa. */
  index: number;
  /** How often t occurred in the knot vector at the start. */
  multiplicityBefore: number;
}

/**
 * The lecture's algorithm ("Evaluation"): insert t until its multiplicity is D, each time
 * recomputing the Greville abscissae and interpolating a new polygon; then t is a Greville
 * abscissa and f(t) is read off the polygon. This is de Boor's algorithm, drawn step by step.
 */
export function evaluateByInsertion(spline: Spline, t: number): InsertionEvaluation {
  const prep = prepare(spline);
  assertParameter(prep, t);
  const D = prep.degree;
  const multiplicityBefore = countOf(prep.knots, t);
  const steps: Insertion[] = [];
  let current = spline;
  for (let s = multiplicityBefore; s < D; s++) {
    const step = insertKnot(current, t);
    steps.push(step);
    current = step.spline;
  }
  // Read off the kernel's own copy: the last insertion's points, or the spline's as first read.
  const last = steps[steps.length - 1];
  const index = (last === undefined ? prep.knots : last.spline.knots).indexOf(t);
  const value = last === undefined ? pointAt(prep.P, index, prep.dim) : [...last.spline.points[index]!];
  return { value, steps, spline: current, index, multiplicityBefore };
}
