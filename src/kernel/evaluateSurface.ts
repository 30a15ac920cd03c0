import { refusal } from "./errors.js";
import { evaluate } from "./evaluate.js";
import { evaluateByInsertion, type InsertionEvaluation } from "./evaluateByInsertion.js";
import { evaluateMany } from "./evaluateMany.js";
import { guarded } from "./prepared.js";
import type { SplineProblem } from "./problems.js";
import { assertSurface, checkSurface, rowCurve, surfaceParameterProblem, type Surface } from "./surface.js";
import type { Spline } from "./types.js";

/**
 * S(u, v) as "curves of curves": evaluate each row of the net at u (a curve in u), which gives one
 * point per row; these are the control points of a curve in v, the isoparametric curve at u; evaluate
 * it at v. u ranges over the u-domain and v over the v-domain, both ends included.
 */
export function evaluateSurface(surface: Surface, u: number, v: number): number[] {
  assertParameters(surface, u, v);
  return evaluate(columnAt(surface, u), v);
}

/** The curve in v through the net's rows evaluated at u: its control points are the rows' values. */
export function columnAt(surface: Surface, u: number): Spline {
  const points = surface.points.map((_, j) => evaluate(rowCurve(surface, j), u));
  return { degree: surface.degreeV, knots: surface.knotsV, points };
}

/** "Curves of curves", with every intermediate step, for a figure to draw them one at a time. */
export interface SurfaceEvaluation {
  /** S(u, v), equal to `evaluateSurface(surface, u, v)`. */
  value: number[];
  /** Row j of the net evaluated at u by the lecture's de Boor (insert u until its multiplicity is Du). */
  rows: InsertionEvaluation[];
  /** The curve in v whose control points are the rows' values: the isoparametric curve at u. */
  column: Spline;
  /** That curve evaluated at v, again by insertion. */
  columnEvaluation: InsertionEvaluation;
}

/**
 * The lecture's evaluation in two directions: each row by `evaluateByInsertion` at u, then the
 * column of their values at v. The value agrees with `evaluateSurface` to rounding.
 */
export function evaluateSurfaceByCurves(surface: Surface, u: number, v: number): SurfaceEvaluation {
  assertParameters(surface, u, v);
  const rows = surface.points.map((_, j) => evaluateByInsertion(rowCurve(surface, j), u));
  const column: Spline = { degree: surface.degreeV, knots: surface.knotsV, points: rows.map((r) => r.value) };
  const columnEvaluation = evaluateByInsertion(column, v);
  return { value: columnEvaluation.value, rows, column, columnEvaluation };
}

/**
 * S on a grid: result[b][a] = S(us[a], vs[b]). Each row is evaluated once at all the us, then each
 * column of values once at all the vs: (nV + |us|) curve evaluations in all.
 */
export function surfaceGrid(surface: Surface, us: readonly number[], vs: readonly number[]): number[][][] {
  assertSurface(surface);
  for (const u of us) throwIf(surfaceParameterProblem(surface, "u", u));
  for (const v of vs) throwIf(surfaceParameterProblem(surface, "v", v));
  const dim = surface.points[0]![0]!.length;
  const rowValues = surface.points.map((_, j) => evaluateMany(rowCurve(surface, j), us));
  const grid = vs.map(() => new Array<number[]>(us.length));
  us.forEach((_, a) => {
    const points = rowValues.map((flat) => Array.from(flat.subarray(a * dim, a * dim + dim)));
    const flat = evaluateMany({ degree: surface.degreeV, knots: surface.knotsV, points }, vs);
    vs.forEach((_, b) => (grid[b]![a] = Array.from(flat.subarray(b * dim, b * dim + dim))));
  });
  return grid;
}

/**
 * Everything wrong with `surface`, u and v for `evaluateSurface(surface, u, v)`: [] exactly when it
 * returns a value, otherwise the first problem is the one it throws. It never throws.
 */
export function checkSurfaceParameters(surface: unknown, u: unknown, v: unknown): SplineProblem[] {
  return guarded(() => {
    const problems = checkSurface(surface);
    if (problems.length > 0) return problems;
    const s = surface as Surface;
    return [surfaceParameterProblem(s, "u", u), surfaceParameterProblem(s, "v", v)].filter(
      (p): p is SplineProblem => p !== null,
    );
  });
}

function assertParameters(surface: Surface, u: number, v: number): void {
  assertSurface(surface);
  throwIf(surfaceParameterProblem(surface, "u", u));
  throwIf(surfaceParameterProblem(surface, "v", v));
}

function throwIf(problem: SplineProblem | null): void {
  if (problem !== null) throw refusal(problem);
}
