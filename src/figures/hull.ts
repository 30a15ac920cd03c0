import { polygonHull } from "d3-polygon";
import type { XY } from "./xy.js";

/**
 * The convex hull of a few points, as a polygon to draw (d3-polygon's polygonHull). Fewer than
 * three points are their own hull: a point, or a segment.
 */
export function convexHull(points: readonly XY[]): XY[] {
  return polygonHull(points.map(([x, y]): [number, number] => [x, y])) ?? [...points];
}
