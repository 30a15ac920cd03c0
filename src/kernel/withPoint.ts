import { coordinateProblem } from "./bounds.js";
import { segmentsOnSpans, spanBezierInto } from "./bezier.js";
import { refusal } from "./errors.js";
import { updatePieces } from "./evaluateMany.js";
import { formatNumber as fmt } from "./format.js";
import { examine, guarded, madeSplineFrom, pointAt, prepareWithKnots, withPoints, type Prepared } from "./prepared.js";
import type { SplineProblem } from "./problems.js";
import type { Point, Spline } from "./types.js";
import { floats, isListLike, readList } from "./util.js";

/**
 * The spline with control point i (0-based) moved to `point`, everything else as it was: what a
 * figure draws while a point is dragged. The kernel knows the new spline from the old one, so it
 * checks only the new point, and of the old spline's Bezier pieces (when it has computed them, for
 * toBezier or evaluateMany) it recomputes only the D + 1 on point i's support: a move costs O(D)
 * pieces, not O(n). The new spline's knots are the old spline's knots array itself; its points are
 * fresh arrays (O(n) numbers copied, no checks). The old spline hands its pieces on: should it be
 * used again, it computes them anew.
 */
export function withPoint(spline: Spline, i: number, point: Point): Spline {
  const { prepared: prep, knots } = prepareWithKnots(spline);
  const read = readPoint(prep, i, point);
  if (!Array.isArray(read)) throw refusal(read);
  const { degree: p, n, dim } = prep;
  const P = floats(prep.P.length);
  P.set(prep.P);
  for (let c = 0; c < dim; c++) P[i * dim + c] = read[c]!;
  const points = new Array<Point>(n);
  for (let j = 0; j < n; j++) points[j] = pointAt(P, j, dim);
  const moved = withPoints(prep, P);
  const bz = prep.bezier;
  if (bz !== undefined) {
    // Point i is active on the spans i .. i + D: only their segments change.
    const [first, end] = segmentsOnSpans(bz, i, i + p);
    for (let s = first; s < end; s++) spanBezierInto(moved, bz.spans[s]!, bz.points, s * (p + 1) * dim);
    moved.bezier = bz;
    prep.bezier = undefined;
    const pieces = prep.pieces;
    if (pieces !== undefined) {
      updatePieces(pieces, bz.points, p, dim, first, end);
      moved.pieces = pieces;
      prep.pieces = undefined;
    }
  }
  return madeSplineFrom(p, knots as readonly number[], points, moved);
}

/**
 * Everything wrong with `spline`, i and `point` for `withPoint(spline, i, point)`: [] exactly when
 * it returns, otherwise the first problem is the one it throws. It never throws.
 */
export function checkWithPoint(spline: unknown, i: unknown, point: unknown): SplineProblem[] {
  return guarded(() => {
    const { problems, prepared } = examine(spline);
    if (prepared === null) return [...problems];
    const read = readPoint(prepared, i, point);
    return Array.isArray(read) ? [] : [read];
  });
}

/** The coordinates of `point`, read once each, when i and point can replace control point i; else why not. */
function readPoint(prep: Prepared, i: unknown, point: unknown): number[] | SplineProblem {
  const { n, dim } = prep;
  if (typeof i !== "number" || !Number.isInteger(i) || i < 0 || i >= n) {
    return {
      code: "point-count",
      index: null,
      message: `There is no control point ${fmt(i)}: this spline has ${n}, numbered 0 to ${n - 1}.`,
    };
  }
  let list: unknown[] | null;
  try {
    list = isListLike(point) ? readList(point) : null;
  } catch {
    list = null;
  }
  if (list === null || list.length !== dim) {
    return {
      code: "point-dimension",
      index: i,
      message:
        `The new control point ${i + 1} must be a list of ${dim} coordinates, as the others are; ` +
        `it is ${list === null ? fmt(point) : `a list of ${list.length}`}.`,
    };
  }
  for (let c = 0; c < dim; c++) {
    const problem = coordinateProblem(i, c, list[c]);
    if (problem !== null) return problem;
  }
  return list as number[];
}
