import { refusal } from "./errors.js";
import { formatNumber as fmt, formatTimes } from "./format.js";
import { grevilleUnchecked } from "./greville.js";
import { multiplicity } from "./knots.js";
import { examine, findSpan, guarded, parameterProblem, prepare, pointAt, type KnotFrame } from "./prepared.js";
import type { SplineProblem } from "./problems.js";
import type { Point, Spline } from "./types.js";

/**
 * How one new control point q_i (0-based i) arose: eta_i = (1 - weight) xi_left + weight xi_right
 * in the old Greville abscissae, and q_i = (1 - weight) p_left + weight p_right with the same
 * weight. When eta_i equals an old abscissa, left === right and weight === 0: q_i is a copy.
 */
export interface InsertionWeight {
  /** 0-based index of q in the new polygon. */
  index: number;
  left: number;
  right: number;
  weight: number;
  /** The new Greville abscissa eta_i. */
  eta: number;
}

/** One knot insertion, with the construction a figure needs to animate it. */
export interface Insertion {
  /** The new spline: the same curve, one more knot and one more control point. */
  spline: Spline;
  /** The inserted knot. */
  t: number;
  /** 0-based position of t in the new knot vector (after any equal knots already there). */
  position: number;
  /** Multiplicity of t before and after. */
  multiplicityBefore: number;
  multiplicityAfter: number;
  /** Gr of the old and of the new knot vector. */
  grevilleBefore: number[];
  grevilleAfter: number[];
  /** One entry per new control point, in order. */
  weights: InsertionWeight[];
  /** 0-based indices [first, last] of the new points that are true combinations (0 < weight). */
  changed: [number, number] | null;
}

/** How the messages about t name it. */
const NEW_KNOT = "of the new knot";

/**
 * Inserts the knot t once, as the lecture does: compute Gr of the new knot vector (one more
 * abscissa), write each new abscissa as a convex combination of two adjacent old ones, and apply
 * the same weights to the control points (Boehm's algorithm). The curve is unchanged; the input
 * is not mutated. t must lie inside the domain and occur fewer than D times.
 */
export function insertKnot(spline: Spline, t: number): Insertion {
  const prep = prepare(spline);
  const problem = insertionProblem(prep, t);
  if (problem !== null) throw refusal(problem);
  const { degree: p, n, dim, U, P } = prep;
  const before = multiplicity(spline.knots, t);
  const k = findSpan(prep, t);
  const knots = [...spline.knots];
  knots.splice(k, 0, t);
  const grevilleBefore = grevilleUnchecked(spline.knots, p);
  const grevilleAfter = grevilleUnchecked(knots, p);

  const points: Point[] = [];
  const weights: InsertionWeight[] = [];
  let first = -1;
  let last = -1;
  for (let i = 0; i <= n; i++) {
    if (i <= k - p) {
      points.push(pointAt(P, i, dim));
      weights.push({ index: i, left: i, right: i, weight: 0, eta: grevilleAfter[i]! });
    } else if (i > k) {
      points.push(pointAt(P, i - 1, dim));
      weights.push({ index: i, left: i - 1, right: i - 1, weight: 0, eta: grevilleAfter[i]! });
    } else {
      const alpha = (t - U[i]!) / (U[i + p]! - U[i]!);
      if (alpha === 0) {
        points.push(pointAt(P, i - 1, dim));
        weights.push({ index: i, left: i - 1, right: i - 1, weight: 0, eta: grevilleAfter[i]! });
        continue;
      }
      const q = new Array<number>(dim);
      for (let c = 0; c < dim; c++) q[c] = (1 - alpha) * P[(i - 1) * dim + c]! + alpha * P[i * dim + c]!;
      points.push(q);
      weights.push({ index: i, left: i - 1, right: i, weight: alpha, eta: grevilleAfter[i]! });
      if (first < 0) first = i;
      last = i;
    }
  }
  return {
    spline: { degree: p, knots, points },
    t,
    position: k,
    multiplicityBefore: before,
    multiplicityAfter: before + 1,
    grevilleBefore,
    grevilleAfter,
    weights,
    changed: first < 0 ? null : [first, last],
  };
}

/**
 * Everything wrong with `spline` and t for `insertKnot(spline, t)`: [] exactly when it succeeds,
 * otherwise the first problem is the one it throws. t must be a finite number in the domain that
 * occurs fewer than D times. It never throws, whatever it is given.
 */
export function checkInsertion(spline: unknown, t: unknown): SplineProblem[] {
  return guarded(() => {
    const { problems, frame } = examine(spline);
    const problem = frame === null ? parameterProblem(null, t, NEW_KNOT) : insertionProblem(frame, t);
    return problem === null ? [...problems] : [...problems, problem];
  });
}

/** Why t cannot be inserted into a knot vector with this frame, or null when it can. */
function insertionProblem(frame: KnotFrame, t: unknown): SplineProblem | null {
  const problem = parameterProblem(frame, t, NEW_KNOT);
  if (problem !== null || typeof t !== "number") return problem;
  const { degree: D, knots, a, b } = frame;
  const before = multiplicity(knots, t);
  if (before < D) return null;
  const where = t === a || t === b ? "an end of the domain" : "already a knot";
  return {
    code: "multiplicity-full",
    index: null,
    message:
      `${fmt(t)} is ${where} and occurs ${formatTimes(before)}, ` +
      `the most a degree-${D} knot vector allows; it cannot be inserted again.`,
  };
}
