import type { XY } from "../figures/controlPolygon.js";
import { knotEditor, type KnotVectorValue } from "../figures/knotEditor.js";
import { breakpoints, decouple, deCasteljau, evaluateMany, type Spline } from "../kernel/index.js";
import { EXAMPLES } from "./08-knot-vector.js";

export const DECOUPLE_DEFAULT: KnotVectorValue = { knots: [0, 0, 0, 1, 2, 2, 4, 4, 4], degree: 3 };

/** Control points for a knot vector: spread along the figure, up and down. */
export function pointsFor(n: number): XY[] {
  return Array.from({ length: n }, (_, i): XY => [
    0.5 + (7 * i) / Math.max(1, n - 1),
    i % 2 === 0 ? 0.9 + 0.25 * (i % 3) : 3.1 - 0.2 * (i % 3),
  ]);
}

export function splineFor(v: KnotVectorValue): Spline {
  return { degree: v.degree, knots: v.knots, points: pointsFor(v.knots.length - v.degree + 1) };
}

/** How many more times each interior knot must be inserted to reach multiplicity D. */
export function plan(v: KnotVectorValue): { value: number; has: number; more: number }[] {
  return breakpoints(v.knots, v.degree).map((b) => ({
    value: b.value,
    has: b.multiplicity,
    more: v.degree - b.multiplicity,
  }));
}

/** Each Bezier piece checked against the spline: de Casteljau on its points against evaluateMany. */
export function checkPieces(spline: Spline): number {
  const { segments } = decouple(spline);
  let worst = 0;
  for (const seg of segments) {
    const [a, b] = seg.interval;
    const ss = Array.from({ length: 21 }, (_, i) => i / 20);
    const ts = ss.map((s) => Math.min(b, a + s * (b - a)));
    const v = evaluateMany(spline, ts);
    ss.forEach((s, i) => {
      const p = deCasteljau(seg.points, s).value;
      worst = Math.max(worst, Math.hypot(p[0]! - v[2 * i]!, p[1]! - v[2 * i + 1]!));
    });
  }
  return worst;
}

/** The knot editor these slides share the look of, with the lecture's examples. */
export function decouplingEditor(onChange: (v: KnotVectorValue) => void) {
  return knotEditor({
    initial: DECOUPLE_DEFAULT,
    examples: EXAMPLES.filter((e) => e.name !== "D (as printed)"),
    onChange,
  });
}
