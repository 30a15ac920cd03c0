import { pathRound } from "d3-path";
import type { Point } from "../kernel/index.js";

/** Math to pixels along one axis (a d3 linear scale is one). */
export type Scale = (v: number) => number;

/** Pixel coordinates in paths are rounded to 0.01, as everywhere in the figures (see r2). */
const DIGITS = 2;

/**
 * One SVG path through Bezier pieces laid end to end (each starts where the previous ended), each
 * drawn exactly: a cubic as C, a quadratic as Q, a line as L. The scales are affine, so mapping
 * the control points maps the curve. Pieces of degree above 3 have no SVG command: use polylinePath.
 */
export function bezierPath(pieces: readonly { points: readonly Point[] }[], x: Scale, y: Scale): string {
  const p = pathRound(DIGITS);
  const X = (q: Point) => x(q[0]!);
  const Y = (q: Point) => y(q[1]!);
  pieces.forEach(({ points: b }, k) => {
    const first = b[0]!;
    if (k === 0) p.moveTo(X(first), Y(first));
    const last = b[b.length - 1]!;
    switch (b.length) {
      case 1:
        break;
      case 2:
        p.lineTo(X(last), Y(last));
        break;
      case 3:
        p.quadraticCurveTo(X(b[1]!), Y(b[1]!), X(last), Y(last));
        break;
      case 4:
        p.bezierCurveTo(X(b[1]!), Y(b[1]!), X(b[2]!), Y(b[2]!), X(last), Y(last));
        break;
      default:
        throw new RangeError(`A Bézier piece of degree ${b.length - 1} has no SVG command; sample it instead.`);
    }
  });
  return p.toString();
}

/** One SVG path through `count` points, point i at pixels (px(i), py(i)): M, then L to each next one. */
export function polylinePath(count: number, px: (i: number) => number, py: (i: number) => number): string {
  const p = pathRound(DIGITS);
  for (let i = 0; i < count; i++) {
    if (i === 0) p.moveTo(px(0), py(0));
    else p.lineTo(px(i), py(i));
  }
  return p.toString();
}
