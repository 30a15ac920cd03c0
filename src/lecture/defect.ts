/**
 * The picture of "Defect" (page 6): two cubics p_1 on [0, 1] and p_2 on [1, 2] meeting at
 * α₂ = 1 with a chosen defect d. Pure; the slide draws it and the tests check it.
 */
import { insertKnot, type Spline } from "../kernel/index.js";

/** The degree D of the picture. */
export const DEFECT_DEGREE = 3;
/** The breakpoint α₂ where p_1 and p_2 meet. */
export const DEFECT_AT = 1;
/** p_1 (and, at defect 0, p_2 too): the cubic on [0, 2] with these Bézier control values. */
export const DEFECT_BASE: readonly number[] = [0.6, 2.9, 0.4, 2.2];
/** How far p_2's free control values stand from where p_1 would put them, by default. */
export const DEFECT_OFFSETS: readonly number[] = [-1.6, 1.2, -1.0];

/**
 * The spline with defect d at α₂: the cubic of DEFECT_BASE with α₂ inserted d times (the same
 * curve), then its last d control values moved by `offsets`: those are p_2's free coefficients.
 */
export function defectSpline(d: number, offsets: readonly number[]): Spline {
  const D = DEFECT_DEGREE;
  let spline: Spline = { degree: D, knots: [0, 0, 0, 2, 2, 2], points: DEFECT_BASE.map((v) => [v]) };
  for (let i = 0; i < d; i++) spline = insertKnot(spline, DEFECT_AT).spline;
  return { ...spline, points: spline.points.map((p, i) => (i > D ? [p[0]! + (offsets[i - D - 1] ?? 0)] : [...p])) };
}
