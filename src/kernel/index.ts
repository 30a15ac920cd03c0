/**
 * The spline kernel: pure functions on B-splines in the lecture's convention (end multiplicity
 * D, n = m - D + 1 control points). No DOM, no D3, no KaTeX. This file is its public surface.
 * Every function either returns finite numbers or throws a SplineError, whatever it is given; the
 * bounds that make this so are in bounds.ts.
 */
export type { Point, Spline } from "./types.js";
export { SplineError } from "./errors.js";
export { KNOT_LIMIT, COORDINATE_LIMIT, MIN_DOMAIN_WIDTH } from "./bounds.js";
export type { KnotProblem, KnotProblemCode, SplineErrorCode, SplineProblem } from "./problems.js";
export { checkKnots, knotRuns, multiplicity, type KnotRun } from "./knots.js";
export { checkSpline, checkParameter } from "./prepared.js";
export { breakpoints, distinctKnots, type Breakpoint } from "./breakpoints.js";
export {
  dimension,
  countDimension,
  monomialDerivativeRow,
  type DimensionCount,
  type Piece,
  type Junction,
  type Relation,
} from "./dimension.js";
export { greville } from "./greville.js";
export { support } from "./support.js";
export { insertKnot, checkInsertion, type Insertion, type InsertionWeight } from "./insert.js";
export { evaluate } from "./evaluate.js";
export { evaluateMany, checkParameters } from "./evaluateMany.js";
export { evaluateByInsertion, type InsertionEvaluation } from "./evaluateByInsertion.js";
export { derivativeAt } from "./derivative.js";
export { basis } from "./basis.js";
export { toBezier, decouple, type BezierSegment, type Decoupling } from "./bezier.js";
export { withPoint, checkWithPoint } from "./withPoint.js";
export { deCasteljau, type DeCasteljau } from "./deCasteljau.js";
export { polynomialPieces, segmentSpline, type PolynomialPiece } from "./polynomials.js";
