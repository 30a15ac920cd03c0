import { refusal, SplineError } from "./errors.js";
import { columnAt } from "./evaluateSurface.js";
import { evaluateMany } from "./evaluateMany.js";
import { formatNumber as fmt } from "./format.js";
import { assertSurface, surfaceParameterProblem, transposed, type Direction, type Surface } from "./surface.js";
import type { Spline } from "./types.js";

/** One isoparametric curve of a surface: one parameter held fixed, the other running over its domain. */
export interface Isoline {
  /** The parameter held fixed: "u" for the curve v -> S(u0, v), "v" for u -> S(u, v0). */
  fixed: Direction;
  /** Its value u0 (or v0). */
  value: number;
  /**
   * The isoline as a B-spline curve of the other direction: its control points are the net's rows (for
   * fixed u) or columns (for fixed v) evaluated at the fixed value.
   */
  curve: Spline;
  /** The curve at `samples` evenly spaced parameters, both ends included. */
  points: number[][];
}

/**
 * The isoparametric curves at the given values of u and of v, each as a B-spline curve and as
 * `samples` points (at least 2). Curves at fixed u first, in the order given, then those at fixed v.
 */
export function surfaceIsolines(
  surface: Surface,
  values: { u?: readonly number[]; v?: readonly number[] },
  samples = 32,
): Isoline[] {
  assertSurface(surface);
  if (!(Number.isInteger(samples) && samples >= 2 && samples <= 100000)) {
    throw new SplineError(
      "invalid-parameters",
      `The number of samples per isoline must be a whole number from 2 to 100000; it is ${fmt(samples)}.`,
    );
  }
  const lines: Isoline[] = [];
  const flipped = (values.v ?? []).length > 0 ? transposed(surface) : null;
  for (const u of values.u ?? []) lines.push(isoline(surface, "u", u, samples));
  for (const v of values.v ?? []) lines.push(isoline(flipped!, "v", v, samples, surface));
  return lines;
}

/** The isoline at `value` of the parameter of `surface` named u (of `original`, where it is named `fixed`). */
function isoline(surface: Surface, fixed: Direction, value: number, samples: number, original = surface): Isoline {
  const problem = surfaceParameterProblem(original, fixed, value);
  if (problem !== null) throw refusal(problem);
  const curve = columnAt(surface, value);
  const knots = curve.knots;
  const [a, b] = [knots[0]!, knots[knots.length - 1]!];
  const ts = Array.from({ length: samples }, (_, i) => (i === samples - 1 ? b : a + ((b - a) * i) / (samples - 1)));
  const flat = evaluateMany(curve, ts);
  const dim = curve.points[0]!.length;
  const points = ts.map((_, i) => Array.from(flat.subarray(i * dim, i * dim + dim)));
  return { fixed, value, curve, points };
}
