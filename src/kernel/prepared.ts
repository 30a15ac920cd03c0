import { refusal } from "./errors.js";
import { isListLike } from "./util.js";
import { checkKnots, knotsProblem } from "./knots.js";
import { formatApart, formatNumber as fmt } from "./format.js";
import type { SplineProblem } from "./problems.js";
import type { Spline } from "./types.js";

/** A valid knot vector with its degree and domain [a, b]: all that parameters are checked against. */
export interface KnotFrame {
  readonly degree: number;
  readonly knots: readonly number[];
  /** The domain [b_1, b_m]. */
  readonly a: number;
  readonly b: number;
}

/**
 * What the kernel learns about a spline once, on its first use: it is valid, and its data as flat
 * arrays. `U` is the knot vector padded to the textbook convention (first and last knot once more,
 * length m + 2 = n + D + 1), so the algorithms below read as in The NURBS Book; the padding entries
 * U[0] and U[m+1] are never used by any of them.
 */
export interface Prepared extends KnotFrame {
  /** Number of control points, m - D + 1. */
  readonly n: number;
  /** Dimension of the points. */
  readonly dim: number;
  readonly U: Float64Array;
  /** Control points, coordinates interleaved: point i is P[i*dim .. i*dim+dim-1]. */
  readonly P: Float64Array;
  /** Filled in by the first evaluateMany: the spline's Bezier pieces. */
  pieces?: PowerPieces;
}

/**
 * Bezier pieces: with power, segment s is sum_j coef[s][j] u^j with u = (t - start[s]) * scale[s];
 * without, coef holds each segment's D + 1 Bezier points, for de Casteljau.
 */
export interface PowerPieces {
  readonly power: boolean;
  readonly count: number;
  readonly start: Float64Array;
  readonly end: Float64Array;
  readonly scale: Float64Array;
  /** coef[((s * (D+1)) + j) * dim + c] */
  readonly coef: Float64Array;
}

/** What the kernel found on looking at a spline. */
export interface Examination {
  /** Everything wrong with it, in the order the kernel checks; the first is the one it throws. */
  readonly problems: readonly SplineProblem[];
  /** Its degree, knots and domain when these are valid, even if its points are not. */
  readonly frame: KnotFrame | null;
  /** Its flat form when the whole spline is valid. */
  readonly prepared: Prepared | null;
}

interface CacheEntry {
  degree: unknown;
  knots: unknown;
  points: unknown;
  examination: Examination;
}

const cache = new WeakMap<object, CacheEntry>();

const NOT_A_SPLINE = "A spline needs a degree, a knot vector and control points.";
const UNREADABLE = "The spline could not be read as a degree, a knot vector and control points.";

/** Validates a spline once and returns its flat form; later calls on the same object are O(1). */
export function prepare(spline: Spline): Prepared {
  const { prepared, problems } = examine(spline);
  if (prepared === null) throw refusal(problems[0]!);
  return prepared;
}

/**
 * Everything wrong with `spline` as a spline of the lecture: [] when it is valid. It never throws,
 * whatever it is given; `evaluate`, `insertKnot` and the rest refuse a spline with the first problem.
 */
export function checkSpline(spline: unknown): SplineProblem[] {
  return guarded(() => [...examine(spline).problems]);
}

/**
 * Everything wrong with `spline` and the parameter t for `evaluate(spline, t)`: [] exactly when it
 * returns a value, otherwise the first problem is the one it throws. It never throws.
 */
export function checkParameter(spline: unknown, t: unknown): SplineProblem[] {
  return guarded(() => {
    const { problems, frame } = examine(spline);
    const problem = parameterProblem(frame, t);
    return problem === null ? [...problems] : [...problems, problem];
  });
}

/**
 * The problems `check` lists, or that the spline is unreadable if listing them threw after all (a
 * Proxy that answered the first look but not a second one).
 */
export function guarded(check: () => SplineProblem[]): SplineProblem[] {
  try {
    return check();
  } catch {
    return [unreadable()];
  }
}

function unreadable(): SplineProblem {
  return { code: "invalid-spline", index: null, message: UNREADABLE };
}

/**
 * Looks at a spline once: its problems, and its flat form if it has none. Valid splines are
 * remembered, so that a second look at the same object is O(1). It never throws.
 */
export function examine(spline: unknown): Examination {
  try {
    if (typeof spline !== "object" || spline === null) {
      return {
        problems: [{ code: "invalid-spline", index: null, message: NOT_A_SPLINE }],
        frame: null,
        prepared: null,
      };
    }
    const { degree, knots, points } = spline as Partial<Record<keyof Spline, unknown>>;
    const hit = cache.get(spline);
    if (hit !== undefined && hit.degree === degree && hit.knots === knots && hit.points === points) {
      return hit.examination;
    }
    const examination = examineParts(degree, knots, points);
    if (examination.prepared !== null) cache.set(spline, { degree, knots, points, examination });
    return examination;
  } catch {
    return { problems: [unreadable()], frame: null, prepared: null };
  }
}

/** The checks, in the order the kernel has always made them, each problem listed, not thrown. */
function examineParts(degree: unknown, knots: unknown, points: unknown): Examination {
  const problems: SplineProblem[] = [];
  let frame: KnotFrame | null = null;
  const knotProblems = checkKnots(knots, degree);
  if (knotProblems.length > 0) {
    problems.push(knotsProblem(knotProblems));
  } else {
    const U = knots as readonly number[];
    frame = { degree: degree as number, knots: U, a: U[0]!, b: U[U.length - 1]! };
  }
  if (!Array.isArray(points)) {
    problems.push({ code: "invalid-spline", index: null, message: "The control points must be a list of points." });
    return { problems, frame, prepared: null };
  }
  const n = frame === null ? -1 : frame.knots.length - frame.degree + 1;
  if (frame !== null && points.length !== n) {
    const { degree: D, knots: U } = frame;
    const m = U.length;
    problems.push({
      code: "point-count",
      index: null,
      message:
        `A degree-${D} knot vector of length ${m} carries ${n} control points (m - D + 1 = ${m} - ${D} + 1), ` +
        `but ${points.length} were given.`,
    });
  }
  if (points.length === 0) return { problems, frame, prepared: null };

  const first: unknown = points[0];
  if (!isListLike(first) || first.length < 1) {
    problems.push({
      code: "point-dimension",
      index: 0,
      message: "Control point 1 must be a list of at least one coordinate.",
    });
    return { problems, frame, prepared: null };
  }
  const dim = first.length;
  const P = problems.length === 0 ? new Float64Array(n * dim) : null;
  for (let i = 0; i < points.length; i++) {
    const p: unknown = points[i];
    if (!isListLike(p) || p.length !== dim) {
      const len = isListLike(p) ? p.length : 0;
      problems.push({
        code: "point-dimension",
        index: i,
        message:
          "All control points must have the same number of coordinates: " +
          `point 1 has ${dim}, point ${i + 1} has ${len}.`,
      });
      continue;
    }
    for (let c = 0; c < dim; c++) {
      const x: unknown = p[c];
      if (typeof x !== "number" || !Number.isFinite(x)) {
        problems.push({
          code: "point-not-finite",
          index: i,
          message: `Coordinate ${c + 1} of control point ${i + 1} is ${fmt(x)}; it must be a finite number.`,
        });
      } else if (P !== null) {
        P[i * dim + c] = x;
      }
    }
  }
  if (frame === null || P === null || problems.length > 0) return { problems, frame, prepared: null };

  const { degree: D, knots: K, a, b } = frame;
  const m = K.length;
  const U = new Float64Array(m + 2);
  U[0] = a;
  for (let i = 0; i < m; i++) U[i + 1] = K[i]!;
  U[m + 1] = b;
  return { problems, frame, prepared: { degree: D, knots: K, n, dim, U, P, a, b } };
}

/**
 * Why t cannot be a parameter of a spline with this frame, or null when it can: it must be a finite
 * number and, when the frame is known, lie in the domain [a, b]. `what` names t in the message.
 */
export function parameterProblem(frame: KnotFrame | null, t: unknown, what = "t"): SplineProblem | null {
  if (typeof t !== "number" || !Number.isFinite(t)) {
    return {
      code: "parameter-not-finite",
      index: null,
      message: `The parameter ${what} is ${fmt(t)}; it must be a finite number.`,
    };
  }
  if (frame !== null && (t < frame.a || t > frame.b)) {
    const { a, b } = frame;
    return {
      code: "parameter-out-of-domain",
      index: null,
      message:
        `The parameter ${what} = ${formatApart(t, [a, b])} ` +
        `lies outside the spline's domain [${fmt(a)}, ${fmt(b)}].`,
    };
  }
  return null;
}

/** Throws unless t is a number in the domain [a, b]. */
export function assertParameter(prep: Prepared, t: number, what = "t"): void {
  const problem = parameterProblem(prep, t, what);
  if (problem !== null) throw refusal(problem);
}

/**
 * The knot span of t in the padded vector: the largest k in [D, n-1] with U[k] <= t. So at an
 * interior knot the span to its right is chosen, and at the right end the last non-empty span.
 * A binary search: O(log m).
 */
export function findSpan(prep: Prepared, t: number): number {
  const { U, degree, n } = prep;
  let lo = degree;
  let hi = n - 1;
  if (t >= U[hi]!) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if (U[mid]! <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}

/** A point of the flat array as a fresh number[]. */
export function pointAt(P: Float64Array, i: number, dim: number): number[] {
  const out = new Array<number>(dim);
  for (let c = 0; c < dim; c++) out[c] = P[i * dim + c]!;
  return out;
}
