/**
 * The control values and points the slides start from (the lecture's pictures are lost; these
 * are chosen to show each idea clearly). A slide that shares a picture with another takes it here.
 */
import type { XY } from "../figures/xy.js";
import { bezierKnots } from "./knots.js";
import type { Spline } from "../kernel/index.js";

/** Control values over Gr(O), for the slides on O (pages 10, 16, 17). */
export const O_VALUES: readonly number[] = [0.5, 2.6, 0.8, 2.9, 1.3];
/** Control values over Gr(B), for Evaluation (page 19). */
export const B_VALUES: readonly number[] = [0.4, 2.2, 0.6, 2.9, 1.0, 2.6, 1.4];
/** Control values on [0,0,1,2,2] (pages 9, 21, 23). */
export const SMALL_VALUES: readonly number[] = [0.4, 2.4, 0.6, 1.8];

/** Pages 4 and 5: degree 3 on [0, 3], defect 2 at 1 (C¹) and 1 at 2 (C²). */
export const PIECEWISE_KNOTS: readonly number[] = [0, 0, 0, 1, 1, 2, 3, 3, 3];
/** The knot vector of pages 4 and 5. */
export const PIECEWISE: { readonly knots: readonly number[]; readonly degree: number } = {
  knots: PIECEWISE_KNOTS,
  degree: 3,
};
export const PIECEWISE_VALUES: readonly number[] = [0.6, 2.6, 1.2, 2.8, 0.4, 1.6, 2.4];

/**
 * Control values of a Bézier function of degree n, for Greville Abscissa (page 12): low and high in
 * turn, so that the polygon over the points i/n stands apart from its curve.
 */
export function bezierValues(n: number): number[] {
  return Array.from({ length: n + 1 }, (_, i) =>
    i % 2 === 0 ? 0.3 + 0.15 * ((i / 2) % 2) : 0.95 - 0.12 * (((i - 1) / 2) % 2),
  );
}

/** The cubic Bézier polygon of Re-Cap and The de Casteljau procedure (pages 13, 14). */
export const RECAP_POINTS: readonly XY[] = [
  [0.5, 0.5],
  [1.5, 3.5],
  [5.5, 3.6],
  [7.5, 0.7],
];

/** The Bézier curve of some points: the degree n spline on [0 (n times), 1 (n times)]. */
export function bezierSpline(points: readonly XY[]): Spline {
  return { degree: points.length - 1, knots: bezierKnots(points.length - 1), points };
}
