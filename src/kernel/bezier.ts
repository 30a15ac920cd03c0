import { blossomInto } from "./evaluate.js";
import { insertKnot, type Insertion } from "./insert.js";
import { knotRuns } from "./knots.js";
import { prepare, type Prepared } from "./prepared.js";
import type { Point, Spline } from "./types.js";

/** One Bezier piece of a decoupled spline: its knot interval and its D + 1 control points. */
export interface BezierSegment {
  interval: [number, number];
  points: Point[];
}

/**
 * The decoupling: the spline with every interior knot raised to multiplicity D, read off as one
 * Bezier curve per non-empty knot interval, D + 1 points each, in order. On interval [a, b] the
 * spline is the Bezier curve of those points in s = (t - a) / (b - a).
 */
export function toBezier(spline: Spline): BezierSegment[] {
  const prep = prepare(spline);
  const { degree: p, dim } = prep;
  const flat = bezierPoints(prep);
  const segments: BezierSegment[] = [];
  for (let s = 0; s < flat.count; s++) {
    const points: Point[] = [];
    for (let j = 0; j <= p; j++) {
      const base = (s * (p + 1) + j) * dim;
      points.push(Array.from(flat.points.subarray(base, base + dim)));
    }
    segments.push({ interval: [flat.start[s]!, flat.end[s]!], points });
  }
  return segments;
}

/** The Bezier control points of every non-empty span, flat: ((s * (D+1)) + j) * dim + c. */
export interface FlatBezier {
  count: number;
  start: Float64Array;
  end: Float64Array;
  points: Float64Array;
}

/**
 * Bezier points of all spans in O(n D^3): the j-th point of the piece on [U[k], U[k+1]] is its
 * blossom at (U[k] D - j times, U[k+1] j times), which is where inserting U[k] and U[k+1] until
 * multiplicity D leaves it.
 */
export function bezierPoints(prep: Prepared): FlatBezier {
  const { degree: p, n, dim, U } = prep;
  const spans: number[] = [];
  for (let k = p; k <= n - 1; k++) if (U[k]! < U[k + 1]!) spans.push(k);
  const count = spans.length;
  const start = new Float64Array(count);
  const end = new Float64Array(count);
  const points = new Float64Array(count * (p + 1) * dim);
  const args = new Float64Array(p);
  spans.forEach((k, s) => {
    const a = U[k]!;
    const b = U[k + 1]!;
    start[s] = a;
    end[s] = b;
    for (let j = 0; j <= p; j++) {
      for (let r = 0; r < p; r++) args[r] = r < p - j ? a : b;
      blossomInto(prep, k, args, points, (s * (p + 1) + j) * dim);
    }
  });
  return { count, start, end, points };
}

/** The decoupling done the lecture's way, one knot insertion at a time. */
export interface Decoupling {
  /** Every insertion, in order: each interior knot, left to right, until its multiplicity is D. */
  steps: Insertion[];
  /** The spline after the last step: every interior knot has multiplicity D. */
  spline: Spline;
  /** Its polygon read off as Bezier segments, as `toBezier` returns them. */
  segments: BezierSegment[];
}

/**
 * "For the knot vector, insert each knot so that its multiplicity becomes D. Now read off the
 * control points for each segment." Each step is an `insertKnot` with its trace, for animation.
 * The segments agree with `toBezier`.
 */
export function decouple(spline: Spline): Decoupling {
  prepare(spline);
  const D = spline.degree;
  const steps: Insertion[] = [];
  let current = spline;
  for (const run of knotRuns(spline.knots).slice(1, -1)) {
    for (let s = run.multiplicity; s < D; s++) {
      const step = insertKnot(current, run.value);
      steps.push(step);
      current = step.spline;
    }
  }
  const segments: BezierSegment[] = [];
  const runs = knotRuns(current.knots);
  for (let s = 0; s + 1 < runs.length; s++) {
    segments.push({
      interval: [runs[s]!.value, runs[s + 1]!.value],
      points: current.points.slice(s * D, s * D + D + 1).map((q) => [...q]),
    });
  }
  return { steps, spline: current, segments };
}
