import { greville, type Point, type Spline } from "../kernel/index.js";

/**
 * A point of a figure in math units, (x, y): the one point type of src/figures. It is a kernel
 * `Point` too (a read-only list of numbers), so it goes into a `Spline` as it is.
 */
export type XY = readonly [number, number];

/** The kernel's point (its first two coordinates) as a figure's point. */
export function xy(p: Point): XY {
  return [p[0] ?? 0, p[1] ?? 0];
}

/** A figure's point as a kernel point (a fresh array). */
export function fromXY(p: XY): Point {
  return [p[0], p[1]];
}

/** A plane spline's control points (or any kernel points) as figure points. */
export function xys(points: readonly Point[]): XY[] {
  return points.map(xy);
}

/** The control polygon of a spline function (points of dimension 1) as drawn: (ξᵢ, pᵢ). */
export function overGreville(spline: Spline): XY[] {
  const xi = greville(spline.knots, spline.degree);
  return spline.points.map((p, i): XY => [xi[i]!, p[0]!]);
}
