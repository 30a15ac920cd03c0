import { coordinateProblem } from "./bounds.js";
import { refusal, SplineError } from "./errors.js";
import { formatNumber as fmt } from "./format.js";
import { readList } from "./util.js";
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

/**
 * The Bezier curve of `points` at s in [0, 1], by repeated linear interpolation. Coordinates lie
 * within -1e150..1e150, as a spline's do, so that no interpolation overflows.
 */
export function deCasteljau(points: readonly Point[], s: number): DeCasteljau {
  const polygon = readPolygon(points, () => {
    if (typeof s !== "number" || !Number.isFinite(s)) {
      throw new SplineError("parameter-not-finite", `The parameter s is ${fmt(s)}; it must be a finite number.`);
    }
    if (s < 0 || s > 1) {
      throw new SplineError("parameter-out-of-domain", `The parameter s = ${fmt(s)} lies outside [0, 1].`);
    }
  });
  const levels: number[][][] = [polygon];
  let interpolations = 0;
  for (let r = 1; r < polygon.length; r++) {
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

/**
 * The control points as read once each (fresh arrays), or a SplineError for the first thing wrong:
 * no points, then what `checkS` throws, then the points' dimensions and coordinates.
 */
function readPolygon(points: unknown, checkS: () => void): number[][] {
  let polygon: number[][];
  try {
    const list = readList(points);
    if (list === null || list.length === 0) {
      throw new SplineError("no-points", "A Bézier curve needs at least one control point.");
    }
    checkS();
    const rows = list.map(readList);
    const dim = rows[0]?.length ?? 0;
    rows.forEach((p, i) => {
      if (p === null || p.length !== dim || dim === 0) {
        throw new SplineError(
          "point-dimension",
          "All control points must have the same number of coordinates: " +
            `point 1 has ${dim}, point ${i + 1} has ${p === null ? 0 : p.length}.`,
        );
      }
      p.forEach((x, c) => {
        const problem = coordinateProblem(i, c, x);
        if (problem !== null) throw refusal(problem);
      });
    });
    polygon = rows as number[][];
  } catch (e) {
    if (e instanceof SplineError) throw e;
    throw new SplineError("invalid-spline", "The control points could not be read as a list of points.");
  }
  return polygon;
}
