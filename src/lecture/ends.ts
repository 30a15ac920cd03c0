/** The data of the slides on end conditions (beyond the lecture): one polygon, its knot vectors. Pure. */
import type { XY } from "../figures/xy.js";

/** Seven control points, open at the bottom: under each end condition the same polygon. */
export const END_POINTS: readonly XY[] = [
  [2.4, 0.5],
  [0.6, 1.2],
  [0.9, 3.3],
  [3.4, 3.7],
  [6.4, 3.5],
  [7.4, 1.6],
  [5.6, 0.4],
];

/** The degree of the end-condition slides: cubic, as most of the lecture's examples. */
export const END_DEGREE = 3;

/**
 * The knot vector of END_POINTS with uniform interior knots 1, 2, 3 and the domain [0, 4], whose
 * start b_D = 0 occurs `start` times and whose end b_(m-D+1) = 4 occurs `end` times (1 to D): the
 * knots before the domain's start are spaced by 1 down from it, as far as they are not equal to it,
 * and likewise after its end. With both D: the lecture's [0,0,0,1,2,3,4,4,4]; with both 1: the
 * uniform (floating) [-2,-1,0,1,2,3,4,5,6].
 */
export function endKnots(start: number, end: number, n = END_POINTS.length, D = END_DEGREE): number[] {
  const m = n + D - 1;
  const last = m - 2 * D + 1;
  return Array.from({ length: m }, (_, j) => {
    const i = j + 1;
    if (i <= D) return Math.min(0, i - 1 - D + start);
    if (i >= m - D + 1) return Math.max(last, i - (m - D + 1) - end + 1 + last);
    return i - D;
  });
}
