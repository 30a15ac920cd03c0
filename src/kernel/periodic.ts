import { refusal } from "./errors.js";
import { checkUnclamped, splineDomain, type SplineDomain } from "./ends.js";
import { formatNumber as fmt } from "./format.js";
import { guarded } from "./prepared.js";
import type { SplineProblem } from "./problems.js";
import type { Point, Spline } from "./types.js";

/** A closed curve: the spline of the general form that `periodicSpline` builds, and how. */
export interface PeriodicSpline {
  /** Uniform knots b_i = i - D (i = 1 .. N + 2D - 1) and the N points followed by the first D again. */
  spline: Spline;
  /** [0, N]: one unit per control point; f(0) = f(N). */
  domain: SplineDomain;
  /** For each point of the wrapped polygon, the (0-based) index of the given point it is. */
  wrapped: readonly number[];
  /** N, the number of distinct control points: the curve repeats with this period. */
  period: number;
}

/**
 * The closed (periodic) B-spline of degree D through the polygon p_1 .. p_N, closed: the points
 * wrapped as p_1 .. p_N, p_1 .. p_D (n = N + D points, the first D repeated) on the uniform knots
 * b_i = i - D, i = 1 .. m = N + 2D - 1, of the general form (ends "at-most-D": the domain is
 * [b_D, b_(m-D+1)] = [0, N]). Every knot has multiplicity 1 and the knots near each end of the
 * domain are spaced as near the other, so the curve is a polynomial of degree D on each unit span,
 * C^(D-1) everywhere, and at the seam f^(r)(0) = f^(r)(N) for r = 0 .. D-1: a closed curve with no
 * visible joint. `clampEnds(result.spline)` writes it in the lecture's form, for evaluation. The
 * points are not changed (the wrapped ones are copies). It throws a SplineError with the first
 * problem `checkPeriodic` finds.
 */
export function periodicSpline(points: readonly Point[], degree: number): PeriodicSpline {
  const problems = checkPeriodic(points, degree);
  if (problems.length > 0) throw refusal(problems[0]!);
  const N = points.length;
  const D = degree;
  const wrapped = Array.from({ length: N + D }, (_, i) => i % N);
  const knots = Array.from({ length: N + 2 * D - 1 }, (_, i) => i + 1 - D);
  const spline: Spline = { degree: D, knots, points: wrapped.map((j) => points[j]!.slice()) };
  return { spline, domain: splineDomain(knots, D, { ends: "at-most-D" }), wrapped, period: N };
}

/**
 * Everything wrong with a polygon and a degree for `periodicSpline`: [] when it can close them. The
 * degree is a whole number, at least 1; there are at least D points (the first D are repeated) and
 * at least 2; the points are as `checkSpline` wants them. It never throws.
 */
export function checkPeriodic(points: unknown, degree: unknown): SplineProblem[] {
  return guarded(() => {
    if (typeof degree !== "number" || !Number.isInteger(degree) || degree < 1) {
      return [
        {
          code: "invalid-degree",
          index: null,
          message: `The degree must be a whole number, at least 1; it is ${fmt(degree)}.`,
        },
      ];
    }
    if (!Array.isArray(points)) {
      return [{ code: "invalid-spline", index: null, message: "The control points must be a list of points." }];
    }
    const N = points.length;
    const least = Math.max(2, degree);
    if (N < least) {
      return [
        {
          code: "point-count",
          index: null,
          message:
            `A closed curve of degree ${degree} repeats its first ${degree} point${degree === 1 ? "" : "s"}, ` +
            `so it needs at least ${least} control points; it has ${N}: add ${least - N}.`,
        },
      ];
    }
    const wrapped = Array.from({ length: N + degree }, (_, i) => points[i % N] as unknown);
    const knots = Array.from({ length: N + 2 * degree - 1 }, (_, i) => i + 1 - degree);
    // A problem of a repeated point is one of the point it repeats, which comes first.
    return checkUnclamped({ degree, knots, points: wrapped }).filter((p) => p.index === null || p.index < N);
  });
}
