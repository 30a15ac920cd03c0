/**
 * The spline kernel: pure functions on B-splines in the lecture's convention (end multiplicity
 * D, n = m - D + 1 control points). No DOM, no D3, no KaTeX. This file is its public surface.
 * Every function either returns finite numbers or throws a SplineError, whatever it is given; the
 * bounds that make this so are in bounds.ts. Beyond the lecture, knot vectors of the general form
 * (ends of multiplicity at most D, the domain [b_D, b_(m-D+1)]: `checkKnots(k, D, { ends: "at-most-D" })`,
 * `splineDomain`) are written in the lecture's form by `clampEnds`, and closed curves built by
 * `periodicSpline` (ends.ts, periodic.ts).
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
export { deBoorTable, type DeBoorCell, type DeBoorTable } from "./deBoorTable.js";
export { derivativeAt } from "./derivative.js";
export { basis } from "./basis.js";
export { toBezier, decouple, type BezierSegment, type Decoupling } from "./bezier.js";
export { withPoint, checkWithPoint } from "./withPoint.js";
export { deCasteljau, type DeCasteljau } from "./deCasteljau.js";
export { polynomialPieces, segmentSpline, type PolynomialPiece } from "./polynomials.js";
export {
  checkSurface,
  surfaceDimension,
  rowCurve,
  columnCurve,
  transposed,
  type Surface,
  type Direction,
  type SurfaceDimension,
} from "./surface.js";
export {
  evaluateSurface,
  evaluateSurfaceByCurves,
  surfaceGrid,
  checkSurfaceParameters,
  type SurfaceEvaluation,
} from "./evaluateSurface.js";
export { surfaceIsolines, type Isoline } from "./surfaceIsolines.js";
export { insertSurfaceKnot, checkSurfaceInsertion, type SurfaceInsertion } from "./surfaceInsert.js";
export { decoupleSurface, type BezierPatch, type SurfaceDecoupling } from "./surfaceDecouple.js";
export type { KnotEnds, KnotOptions } from "./knots.js";
export { splineDomain, checkUnclamped, clampEnds, type SplineDomain, type Clamping, type EndClamping } from "./ends.js";
export { periodicSpline, checkPeriodic, type PeriodicSpline } from "./periodic.js";
export {
  MAX_LEVELS,
  MAX_SUBDIVISION_POINTS,
  checkSubdivide,
  cornerCut,
  laneRiesenfeld,
  polygonDistance,
  refine,
  spanMidpoints,
  subdivide,
  type Cut,
  type PolygonDistance,
  type SubdivisionLevel,
} from "./subdivide.js";
