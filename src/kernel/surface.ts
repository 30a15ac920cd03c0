import { refusal } from "./errors.js";
import { formatNumber as fmt } from "./format.js";
import { checkKnots } from "./knots.js";
import { checkSpline, guarded } from "./prepared.js";
import type { SplineProblem } from "./problems.js";
import type { Point, Spline } from "./types.js";

/**
 * A tensor-product B-spline surface in the lecture's convention, in both directions: a degree-Du
 * knot vector in u and a degree-Dv knot vector in v (each with end multiplicity exactly its degree),
 * and a net of nV rows of nU control points each, nU = mU - Du + 1 and nV = mV - Dv + 1.
 * `points[j][i]` is the control point of u-index i in row j: row j, read along u, is the control
 * polygon of a curve in u; column i, read down the rows, is one in v.
 *
 *   S(u, v) = sum_j sum_i N_i(u) M_j(v) points[j][i]
 *
 * Surfaces are values: the kernel never mutates one. Build a new surface when the net changes.
 */
export interface Surface {
  degreeU: number;
  degreeV: number;
  knotsU: readonly number[];
  knotsV: readonly number[];
  points: readonly (readonly Point[])[];
}

/** The two parameter directions of a surface. */
export type Direction = "u" | "v";

/** Row j of the net as a curve in u (the control points are the surface's own arrays, not copied). */
export function rowCurve(surface: Surface, j: number): Spline {
  return { degree: surface.degreeU, knots: surface.knotsU, points: surface.points[j]! };
}

/** Column i of the net as a curve in v. */
export function columnCurve(surface: Surface, i: number): Spline {
  return { degree: surface.degreeV, knots: surface.knotsV, points: surface.points.map((row) => row[i]!) };
}

/** The net with rows and columns exchanged: the surface as seen with u and v swapped. */
export function transposed(surface: Surface): Surface {
  const rows = surface.points;
  const nU = rows[0]?.length ?? 0;
  return {
    degreeU: surface.degreeV,
    degreeV: surface.degreeU,
    knotsU: surface.knotsV,
    knotsV: surface.knotsU,
    points: Array.from({ length: nU }, (_, i) => rows.map((row) => row[i]!)),
  };
}

/** The dimension count of a tensor-product space: the product of the two curve spaces. */
export interface SurfaceDimension {
  /** dim V(knotsU) = mU - Du + 1: the control points of a row. */
  u: number;
  /** dim V(knotsV) = mV - Dv + 1: the rows. */
  v: number;
  /** u * v: the control points of the net, one basis function N_i(u) M_j(v) each. */
  total: number;
}

/**
 * dim of the tensor-product space V(knotsU) x V(knotsV): (mU - Du + 1)(mV - Dv + 1), one basis function
 * N_i(u) M_j(v) per pair. It throws a SplineError, naming the direction, when a knot vector is not valid.
 */
export function surfaceDimension(
  knotsU: readonly number[],
  degreeU: number,
  knotsV: readonly number[],
  degreeV: number,
): SurfaceDimension {
  const problem = knotProblem(knotsU, degreeU, "u") ?? knotProblem(knotsV, degreeV, "v");
  if (problem !== null) throw refusal(problem);
  const u = knotsU.length - degreeU + 1;
  const v = knotsV.length - degreeV + 1;
  return { u, v, total: u * v };
}

/** The first problem of one direction's knot vector, its message naming the direction; null when valid. */
function knotProblem(knots: unknown, degree: unknown, direction: Direction): SplineProblem | null {
  const problems = checkKnots(knots, degree);
  if (problems.length === 0) return null;
  const code = problems.every((p) => p.code === "invalid-degree") ? "invalid-degree" : "invalid-knots";
  return {
    code,
    index: null,
    message: `In ${direction}: ${problems.map((p) => p.message).join(" ")}`,
    knotProblems: problems,
  };
}

/**
 * Everything wrong with `surface` as a tensor-product surface of the lecture: [] when it is valid. Each
 * message says what to change, naming the direction (u or v) or the row and point (counted from 1).
 * It never throws, whatever it is given; the surface functions refuse a surface with its first problem.
 */
export function checkSurface(surface: unknown): SplineProblem[] {
  return guarded(() => examineSurface(surface));
}

/** checkSurface's checks: the two knot vectors, the net's shape, then each row as a curve in u. */
function examineSurface(surface: unknown): SplineProblem[] {
  if (typeof surface !== "object" || surface === null) {
    return [{ code: "invalid-spline", index: null, message: NOT_A_SURFACE }];
  }
  const { degreeU, degreeV, knotsU, knotsV, points } = surface as Partial<Record<keyof Surface, unknown>>;
  const problems: SplineProblem[] = [];
  const inU = knotProblem(knotsU, degreeU, "u");
  const inV = knotProblem(knotsV, degreeV, "v");
  if (inU !== null) problems.push(inU);
  if (inV !== null) problems.push(inV);
  if (!Array.isArray(points)) {
    problems.push({
      code: "invalid-spline",
      index: null,
      message: "The control net must be a list of rows, each a list of points.",
    });
    return problems;
  }
  const rows = points as unknown[];
  if (inV === null) {
    const nV = (knotsV as number[]).length - (degreeV as number) + 1;
    if (rows.length !== nV) {
      problems.push({
        code: "point-count",
        index: null,
        message:
          `The knot vector in v has ${(knotsV as number[]).length} entries of degree ${fmt(degreeV)}, so the net ` +
          `has ${nV} rows (m - D + 1), but ${rows.length} were given.`,
      });
    }
  }
  if (inU !== null) return problems;
  let dim = -1;
  for (let j = 0; j < rows.length; j++) {
    const row: unknown = rows[j];
    const curve = { degree: degreeU, knots: knotsU, points: row };
    for (const p of checkSpline(curve)) {
      problems.push({ ...p, message: `Row ${j + 1} of the net: ${p.message}` });
    }
    const first: unknown = Array.isArray(row) ? row[0] : undefined;
    if (!Array.isArray(first)) continue;
    if (dim < 0) dim = first.length;
    else if (first.length !== dim) {
      problems.push({
        code: "point-dimension",
        index: null,
        message:
          "All control points must have the same number of coordinates: " +
          `row 1 has ${dim}, row ${j + 1} has ${first.length}.`,
      });
    }
  }
  return problems;
}

const NOT_A_SURFACE =
  "A surface is an object with degreeU, degreeV, knotsU, knotsV and a net of control points (a list of rows).";

/** Surfaces found valid: a surface is a value, so a second look at the same object is O(1). */
const valid = new WeakSet<object>();

/** Throws a SplineError with the first problem of `surface`, if it has one. */
export function assertSurface(surface: Surface): void {
  if (typeof surface === "object" && surface !== null && valid.has(surface)) return;
  const problem = checkSurface(surface)[0];
  if (problem !== undefined) throw refusal(problem);
  valid.add(surface);
}

/** The first problem of parameter u (or v) of a valid surface, naming it; null when it is in the domain. */
export function surfaceParameterProblem(surface: Surface, direction: Direction, t: unknown): SplineProblem | null {
  const knots = direction === "u" ? surface.knotsU : surface.knotsV;
  const frame = { a: knots[0]!, b: knots[knots.length - 1]! };
  if (typeof t !== "number" || !Number.isFinite(t)) {
    return {
      code: "parameter-not-finite",
      index: null,
      message: `The parameter ${direction} is ${fmt(t)}; it must be a finite number.`,
    };
  }
  if (t < frame.a || t > frame.b) {
    return {
      code: "parameter-out-of-domain",
      index: null,
      message:
        `The parameter ${direction} = ${fmt(t)} lies outside the surface's ${direction}-domain ` +
        `[${fmt(frame.a)}, ${fmt(frame.b)}].`,
    };
  }
  return null;
}
