/** The model the three Decoupling slides share (pages 25 to 27): their knot vector, points and checks. Pure. */
import type { KnotVector } from "../deck/codecs.js";
import { xy, xys, type XY } from "../figures/xy.js";
import { breakpoints, decouple, deCasteljau, evaluateMany, type Spline } from "../kernel/index.js";
import { B, VALID_EXAMPLES } from "./index.js";
import { knotState } from "./knotState.js";

/** The lecture's B = [0,0,0,1,2,2,4,4,4]: two interior knots, one of them already twice. */
export const DECOUPLE_DEFAULT: KnotVector = { knots: B.knots, degree: B.degree };

/** The knot vector a Decoupling slide decouples, in its link as knots=...&degree=... */
export const DECOUPLE_KNOTS = knotState(DECOUPLE_DEFAULT);

/** The examples its field offers: the lecture's valid knot vectors. */
export const DECOUPLE_EXAMPLES = VALID_EXAMPLES;

/** Control points for a knot vector: spread along the figure, up and down. */
export function pointsFor(n: number): XY[] {
  return Array.from({ length: n }, (_, i): XY => [
    0.5 + (7 * i) / Math.max(1, n - 1),
    i % 2 === 0 ? 0.9 + 0.25 * (i % 3) : 3.1 - 0.2 * (i % 3),
  ]);
}

export function splineFor(v: KnotVector): Spline {
  return { degree: v.degree, knots: v.knots, points: pointsFor(v.knots.length - v.degree + 1) };
}

/** How many more times each interior knot must be inserted to reach multiplicity D. */
export function plan(v: KnotVector): { value: number; has: number; more: number }[] {
  return breakpoints(v.knots, v.degree).map((b) => ({
    value: b.value,
    has: b.multiplicity,
    more: v.degree - b.multiplicity,
  }));
}

/** The point at s in [0, 1] of the Bézier curve on `points`, by de Casteljau. */
export const bezierPoint = (points: readonly XY[], s: number): XY => xy(deCasteljau(points, s).value);

/** Parameters per piece at which checkPieces compares. */
export const CHECKS_PER_PIECE = 21;

/**
 * Each Bézier piece checked against the spline: de Casteljau on its points against evaluateMany,
 * at CHECKS_PER_PIECE parameters per piece. The largest distance between the two.
 */
export function checkPieces(spline: Spline): number {
  const { segments } = decouple(spline);
  let worst = 0;
  for (const seg of segments) {
    const [a, b] = seg.interval;
    const ss = Array.from({ length: CHECKS_PER_PIECE }, (_, i) => i / (CHECKS_PER_PIECE - 1));
    const ts = ss.map((s) => Math.min(b, a + s * (b - a)));
    const v = evaluateMany(spline, ts);
    const points = xys(seg.points);
    ss.forEach((s, i) => {
      const [x, y] = bezierPoint(points, s);
      worst = Math.max(worst, Math.hypot(x - v[2 * i]!, y - v[2 * i + 1]!));
    });
  }
  return worst;
}
