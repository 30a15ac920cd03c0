import { SplineError } from "./errors.js";
import { formatNumber as fmt } from "./format.js";
import { isListLike } from "./util.js";
import type { Point } from "./types.js";

/** de Casteljau's construction: every level of interpolation, and the point it ends in. */
export interface DeCasteljau {
  /** The point of the Bezier curve at s. */
  value: number[];
  /** levels[0] is the control polygon (n + 1 points), levels[r] has n + 1 - r points, the last one. */
  levels: number[][][];
  /** The number of interpolations between two points that it took: n(n+1)/2 for n + 1 points. */
  interpolations: number;
}

/** The Bezier curve of `points` at s in [0, 1], by repeated linear interpolation. */
export function deCasteljau(points: readonly Point[], s: number): DeCasteljau {
  if (!isListLike(points) || points.length === 0) {
    throw new SplineError("no-points", "A Bezier curve needs at least one control point.");
  }
  if (typeof s !== "number" || !Number.isFinite(s)) {
    throw new SplineError("parameter-not-finite", `The parameter s is ${fmt(s)}; it must be a finite number.`);
  }
  if (s < 0 || s > 1) {
    throw new SplineError("parameter-out-of-domain", `The parameter s = ${fmt(s)} lies outside [0, 1].`);
  }
  const dim = isListLike(points[0]) ? points[0].length : 0;
  Array.from(points).forEach((p, i) => {
    if (!isListLike(p) || p.length !== dim || dim === 0) {
      throw new SplineError(
        "point-dimension",
        "All control points must have the same number of coordinates: " +
          `point 1 has ${dim}, point ${i + 1} has ${isListLike(p) ? p.length : 0}.`,
      );
    }
    Array.from(p as ArrayLike<unknown>).forEach((x, c) => {
      if (typeof x !== "number" || !Number.isFinite(x)) {
        throw new SplineError(
          "point-not-finite",
          `Coordinate ${c + 1} of control point ${i + 1} is ${fmt(x)}; it must be a finite number.`,
        );
      }
    });
  });
  const levels: number[][][] = [Array.from(points, (p) => Array.from(p))];
  let interpolations = 0;
  for (let r = 1; r < points.length; r++) {
    const prev = levels[r - 1]!;
    const next: number[][] = [];
    for (let i = 0; i + 1 < prev.length; i++) {
      next.push(prev[i]!.map((x, c) => (1 - s) * x + s * prev[i + 1]![c]!));
      interpolations++;
    }
    levels.push(next);
  }
  return { value: [...levels[levels.length - 1]![0]!], levels, interpolations };
}
