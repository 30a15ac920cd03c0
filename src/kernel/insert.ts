import { refusal } from "./errors.js";
import { formatNumber as fmt, formatTimes } from "./format.js";
import { countOf } from "./knots.js";
import {
  examine,
  findSpan,
  guarded,
  madeSpline,
  parameterProblem,
  pointAt,
  preparedFrom,
  prepare,
  type KnotFrame,
  type Prepared,
} from "./prepared.js";
import type { SplineProblem } from "./problems.js";
import { floats } from "./util.js";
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

/**
 * One knot insertion, with the construction a figure needs to animate it. The construction
 * (`grevilleBefore`, `grevilleAfter`, `weights`; and a decoupling step's `spline`) is read through
 * getters of the result's class, computed when read, which a spread or a JSON copy leaves out: read
 * them by name.
 */
export interface Insertion {
  /** The new spline: the same curve, one more knot and one more control point. */
  readonly spline: Spline;
  /** The inserted knot. */
  readonly t: number;
  /** 0-based position of t in the new knot vector (after any equal knots already there). */
  readonly position: number;
  /** Multiplicity of t before and after. */
  readonly multiplicityBefore: number;
  readonly multiplicityAfter: number;
  /** Gr of the old and of the new knot vector. */
  readonly grevilleBefore: number[];
  readonly grevilleAfter: number[];
  /** One entry per new control point, in order. */
  readonly weights: InsertionWeight[];
  /** 0-based indices [first, last] of the new points that are true combinations (0 < weight). */
  readonly changed: [number, number] | null;
}

/** How the messages about t name it. */
const NEW_KNOT = "of the new knot";

/**
 * Inserts the knot t once, as the lecture does: compute Gr of the new knot vector (one more
 * abscissa), write each new abscissa as a convex combination of two adjacent old ones, and apply
 * the same weights to the control points (Boehm's algorithm). The curve is unchanged; the input
 * is not mutated. t must lie inside the domain and occur fewer than D times.
 *
 * The new spline is built at once, O(n), its points all new arrays; the construction
 * (`grevilleBefore`, `grevilleAfter`, `weights`) when first read, then kept. The kernel knows the
 * new spline to be valid: it does not check it again when it is used.
 */
export function insertKnot(spline: Spline, t: number): Insertion {
  return insertInto(prepare(spline), t);
}

/** insertKnot on a spline whose flat form the kernel has. */
function insertInto(prep: Prepared, t: number): Insertion {
  const { degree: p, n, dim, U, P } = prep;
  // t's span k (U[k] <= t < U[k+1]) and how often t occurs already: the knots equal to it end at k.
  let k = -1;
  let before = 0;
  if (typeof t === "number" && t > prep.a && t < prep.b) {
    k = findSpan(prep, t);
    while (before < p && U[k - before] === t) before++;
  }
  if (k < 0 || before >= p) throw refusal(insertionProblem(prep, t)!);

  const knots = knotsWith(U, k, t);
  // The points off the D new ones k - p + 1 .. k: fresh arrays.
  const points = new Array<Point>(n + 1);
  if (dim === 2) {
    for (let i = 0; i <= k - p; i++) points[i] = [P[2 * i]!, P[2 * i + 1]!];
    for (let i = k + 1; i <= n; i++) points[i] = [P[2 * i - 2]!, P[2 * i - 1]!];
  } else {
    for (let i = 0; i <= k - p; i++) points[i] = pointAt(P, i, dim);
    for (let i = k + 1; i <= n; i++) points[i] = pointAt(P, i - 1, dim);
  }
  return finish(prep, k, t, before, knots, points);
}

/**
 * The rest of an insertion at span k: the D new points k - p + 1 .. k (the others are in `points`
 * already), their weights, the new spline and the result, an InsertionResult that makes the
 * construction when it is read.
 */
function finish(prep: Prepared, k: number, t: number, before: number, knots: number[], points: Point[]): Insertion {
  const { degree: p, dim, U, P } = prep;
  const alphas = new Array<number>(p);
  let first = -1;
  let last = -1;
  for (let i = k - p + 1; i <= k; i++) {
    const alpha = insertionWeight(U, p, i, t);
    alphas[i - (k - p + 1)] = alpha;
    if (dim === 2) {
      const x = P[2 * i - 2]!;
      const y = P[2 * i - 1]!;
      if (alpha === 0) {
        points[i] = [x, y];
        continue;
      }
      points[i] = [(1 - alpha) * x + alpha * P[2 * i]!, (1 - alpha) * y + alpha * P[2 * i + 1]!];
    } else {
      if (alpha === 0) {
        points[i] = pointAt(P, i - 1, dim);
        continue;
      }
      const q = new Array<number>(dim);
      for (let c = 0; c < dim; c++) q[c] = (1 - alpha) * P[(i - 1) * dim + c]! + alpha * P[i * dim + c]!;
      points[i] = q;
    }
    if (first < 0) first = i;
    last = i;
  }

  const next = madeSpline(p, knots, points, () => inserted(prep, k, t, alphas));
  return new InsertionResult(next, t, k, before, first < 0 ? null : [first, last], prep, alphas);
}

/** Gr of the knots of `prep`, computed once per spline and kept (the kernel's copy: hand out a slice). */
function grevilleOf(prep: Prepared): readonly number[] {
  return (prep.greville ??= grevilleOfKnots(prep.U, prep.degree));
}

/**
 * The Greville abscissae of the knots of the padded vector U (b_1 .. b_m at U[1 .. m]): each sum of
 * D knots taken in order, from 0, as `grevilleUnchecked` takes it, so the same numbers.
 */
function grevilleOfKnots(U: Float64Array, p: number): number[] {
  const n = U.length - 1 - p;
  const xi = new Array<number>(n);
  for (let i = 0; i < n; i++) {
    let sum = 0;
    for (let j = i + 1; j <= i + p; j++) sum += U[j]!;
    xi[i] = sum / p;
  }
  return xi;
}

/**
 * Gr of the padded vector U with t inserted at position k, from Gr of U itself (`before`): the
 * abscissae off the D new ones are sums of the same knots in the same order, so the same numbers
 * as summing the new vector's knots anew; only the D around k are summed.
 */
function grevilleAfterInsertion(before: readonly number[], U: Float64Array, k: number, t: number, p: number): number[] {
  const n = before.length;
  const xi = new Array<number>(n + 1);
  for (let i = 0; i <= k - p; i++) xi[i] = before[i]!;
  for (let i = k - p + 1; i <= k; i++) {
    let sum = 0;
    for (let j = i; j < i + p; j++) sum += j < k ? U[j + 1]! : j === k ? t : U[j]!;
    xi[i] = sum / p;
  }
  for (let i = k + 1; i <= n; i++) xi[i] = before[i - 1]!;
  return xi;
}

/** The knots of the padded vector U (b_1 .. b_m at U[1 .. m]) with t inserted at position k, as a plain list. */
function knotsWith(U: Float64Array, k: number, t: number): number[] {
  const m = U.length - 2;
  const knots = new Array<number>(m + 1);
  for (let i = 0; i < k; i++) knots[i] = U[i + 1]!;
  knots[k] = t;
  for (let i = k; i < m; i++) knots[i + 1] = U[i + 1]!;
  return knots;
}

/**
 * The Insertion that insertKnot returns: plain data, and the construction (grevilleBefore,
 * grevilleAfter, weights) as getters of the class, which compute it when first read and then keep
 * it. A getter of the class costs nothing until it is read, where a getter defined on each object
 * cost some 80 ns (three: about half of an insertion at n = 100, twice one at n = 10). So a spread,
 * a JSON copy or structuredClone of an insertion leaves the construction out: read it by name.
 */
class InsertionResult implements Insertion {
  readonly spline: Spline;
  readonly t: number;
  readonly position: number;
  readonly multiplicityBefore: number;
  readonly multiplicityAfter: number;
  readonly changed: [number, number] | null;
  // The kernel's own copies of what the construction needs (the public lists are the caller's).
  readonly #prep: Prepared;
  readonly #alphas: readonly number[];
  #before: number[] | null = null;
  #after: number[] | null = null;
  #weights: InsertionWeight[] | null = null;

  constructor(
    spline: Spline,
    t: number,
    position: number,
    multiplicityBefore: number,
    changed: [number, number] | null,
    prep: Prepared,
    alphas: readonly number[],
  ) {
    this.spline = spline;
    this.t = t;
    this.position = position;
    this.multiplicityBefore = multiplicityBefore;
    this.multiplicityAfter = multiplicityBefore + 1;
    this.changed = changed;
    this.#prep = prep;
    this.#alphas = alphas;
  }

  get grevilleBefore(): number[] {
    return (this.#before ??= grevilleOf(this.#prep).slice());
  }

  get grevilleAfter(): number[] {
    // From the kernel's own abscissae, not from grevilleBefore: that list is the caller's once read.
    const prep = this.#prep;
    return (this.#after ??= grevilleAfterInsertion(grevilleOf(prep), prep.U, this.position, this.t, prep.degree));
  }

  get weights(): InsertionWeight[] {
    return (this.#weights ??= insertionWeights(this.grevilleAfter, this.position, this.#prep.degree, this.#alphas));
  }
}

/** The flat form of the spline that inserting t at span k makes, with the insertion's weights, from the old one's. */
function inserted(prep: Prepared, k: number, t: number, alphas: readonly number[]): Prepared {
  const { degree: p, n, dim, U, P } = prep;
  const knots = knotsWith(U, k, t);
  const Q = floats((n + 1) * dim);
  for (let x = 0; x < (k - p + 1) * dim; x++) Q[x] = P[x]!;
  for (let i = k - p + 1; i <= k; i++) {
    const alpha = alphas[i - (k - p + 1)]!;
    for (let c = 0; c < dim; c++) {
      const x = P[(i - 1) * dim + c]!;
      Q[i * dim + c] = alpha === 0 ? x : (1 - alpha) * x + alpha * P[i * dim + c]!;
    }
  }
  for (let x = k * dim; x < n * dim; x++) Q[x + dim] = P[x]!;
  return preparedFrom(p, knots, Q, dim);
}

/**
 * The weights of an insertion at span k with the D weights `alphas` of points k - D + 1 .. k, one
 * entry per new control point, with the new Greville abscissae eta.
 */
export function insertionWeights(
  eta: readonly number[],
  k: number,
  p: number,
  alphas: ArrayLike<number>,
): InsertionWeight[] {
  const len = eta.length;
  const weights = new Array<InsertionWeight>(len);
  // Copies up to k - p, the D combinations, then copies again: three runs, no test per entry.
  const start = Math.max(0, Math.min(len, k - p + 1));
  const end = Math.max(start, Math.min(len, k + 1));
  for (let i = 0; i < start; i++) weights[i] = { index: i, left: i, right: i, weight: 0, eta: eta[i]! };
  for (let i = start; i < end; i++) {
    const alpha = alphas[i - (k - p + 1)]!;
    weights[i] =
      alpha === 0
        ? { index: i, left: i - 1, right: i - 1, weight: 0, eta: eta[i]! }
        : { index: i, left: i - 1, right: i, weight: alpha, eta: eta[i]! };
  }
  for (let i = end; i < len; i++) weights[i] = { index: i, left: i - 1, right: i - 1, weight: 0, eta: eta[i]! };
  return weights;
}

/**
 * The weight of new control point i when t is inserted into the padded knot vector U of degree p:
 * q_i = (1 - weight) p_(i-1) + weight p_i. A ratio of two differences of knots, in [0, 1].
 */
export function insertionWeight(U: ArrayLike<number>, p: number, i: number, t: number): number {
  return (t - U[i]!) / (U[i + p]! - U[i]!);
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
  const before = countOf(knots, t);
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
