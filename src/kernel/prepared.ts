import type { FlatBezier } from "./bezier.js";
import { COORDINATE_LIMIT, coordinateProblem } from "./bounds.js";
import { refusal } from "./errors.js";
import { floats, isListLike } from "./util.js";
import { assertKnots, inspectSplineKnots, knotsProblem } from "./knots.js";
import { formatApart, formatNumber as fmt } from "./format.js";
import type { SplineProblem } from "./problems.js";
import type { Point, Spline } from "./types.js";

/** A valid knot vector with its degree and domain [a, b]: all that parameters are checked against. */
export interface KnotFrame {
  readonly degree: number;
  /** The knots as the kernel read them, once each: a plain array that the kernel computes with. */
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
  /** Filled in by the first toBezier, evaluateMany or polynomialPieces: the Bezier points of every span. */
  bezier: FlatBezier | undefined;
  /** Filled in by the first evaluateMany: the spline's Bezier pieces, ready for evaluation. */
  pieces: PowerPieces | undefined;
  /** Filled in by the first insertKnot: the Greville abscissae of the knots (the kernel's, never handed out). */
  greville: readonly number[] | undefined;
}

/**
 * Bezier pieces: with power, segment s is sum_j coef[s][j] u^j with u = (t - start[s]) * scale[s];
 * without, coef holds each segment's D + 1 Bezier points, for de Casteljau. scale[s] is
 * 1 / (end[s] - start[s]), or 0 for a segment so narrow that this overflows.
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

/**
 * What the kernel remembers about a spline object: the parts it had when it was examined, and what
 * it found. A spline the kernel made itself (insertKnot's, withPoint's, decouple's) is valid from
 * the start: its flat form is then derived from the spline it came from, when it is first needed.
 */
interface CacheEntry {
  degree: unknown;
  knots: unknown;
  points: unknown;
  /** Its flat form: the spline is valid (null until `derive` has given it). */
  prepared: Prepared | null;
  derive: (() => Prepared) | null;
}

/**
 * A spline the kernel made: a plain spline to everyone else (its private field is seen by no
 * reflection, no spread, no comparison), which carries what the kernel knows about it, so that it
 * needs no entry in a WeakMap.
 */
class MadeSpline implements Spline {
  readonly #entry: CacheEntry;
  constructor(
    public degree: number,
    public knots: readonly number[],
    public points: readonly Point[],
    prepared: Prepared | null,
    derive: (() => Prepared) | null,
  ) {
    this.#entry = { degree, knots, points, prepared, derive };
  }

  static entryOf(x: object): CacheEntry | undefined {
    return #entry in x ? x.#entry : undefined;
  }
}

/**
 * A new spline of these parts that the kernel made from valid data: `derive` gives its flat form
 * when it is first needed (from the kernel's own copies, never from `knots` and `points`, which
 * are the caller's from now on).
 */
export function madeSpline(
  degree: number,
  knots: readonly number[],
  points: readonly Point[],
  derive: () => Prepared,
): Spline {
  return new MadeSpline(degree, knots, points, null, derive);
}

/** The same, with its flat form at hand. */
export function madeSplineFrom(
  degree: number,
  knots: readonly number[],
  points: readonly Point[],
  prepared: Prepared,
): Spline {
  return new MadeSpline(degree, knots, points, prepared, null);
}

/**
 * The splines of others that the kernel has examined. A spline is first remembered in a small ring
 * of the last RING ones, and for as long as it lives (in `seen`, a WeakMap) once it is looked at
 * again. So a spline built for one call and dropped (one per pointer move, say) costs no entry in a
 * WeakMap: V8 keeps a WeakMap's entries, and all they hold, until a full collection, which made
 * each such spline cost more to collect than to check. A spline used once and then again only
 * after RING other new splines is checked a second time, and from then on remembered.
 */
const seen = new WeakMap<object, CacheEntry>();
const RING = 8;
const ringKeys = new Array<object | null>(RING).fill(null);
const ringEntries = new Array<CacheEntry | null>(RING).fill(null);
let ringNext = 0;
/** Whether the spline last looked up had an entry in `seen` that no longer fits it. */
let staleInSeen = false;

/** The spline looked at last, and its entry: a second look at it needs no lookup at all. */
let lastSpline: object | null = null;
let lastEntry: CacheEntry | null = null;

/** Whether the entry was made for exactly these parts. */
function holds(
  entry: CacheEntry | null | undefined,
  degree: unknown,
  knots: unknown,
  points: unknown,
): entry is CacheEntry {
  return entry != null && entry.degree === degree && entry.knots === knots && entry.points === points;
}

/** What the kernel remembers of the spline with these parts, if anything. */
function lookup(spline: object, degree: unknown, knots: unknown, points: unknown): CacheEntry | undefined {
  staleInSeen = false;
  if (spline === lastSpline && holds(lastEntry, degree, knots, points)) return lastEntry;
  const own = MadeSpline.entryOf(spline);
  if (holds(own, degree, knots, points)) return own;
  const kept = seen.get(spline);
  if (holds(kept, degree, knots, points)) return kept;
  staleInSeen = kept !== undefined;
  for (let r = 0; r < RING; r++) {
    if (ringKeys[r] !== spline) continue;
    const hit = ringEntries[r];
    ringKeys[r] = null;
    ringEntries[r] = null;
    if (!holds(hit, degree, knots, points)) return undefined;
    // Looked at a second time: remembered for as long as it lives.
    seen.set(spline, hit);
    return hit;
  }
  return undefined;
}

function remember(spline: object, entry: CacheEntry): void {
  if (staleInSeen) seen.set(spline, entry);
  else {
    ringKeys[ringNext] = spline;
    ringEntries[ringNext] = entry;
    ringNext = (ringNext + 1) % RING;
  }
  lastSpline = spline;
  lastEntry = entry;
}

/** The flat form of a spline the kernel remembers (derived now if it was not yet). */
function resolve(entry: CacheEntry): Prepared {
  let prepared = entry.prepared;
  if (prepared === null) {
    prepared = entry.prepared = entry.derive!();
    entry.derive = null;
  }
  return prepared;
}

/** What `examine` says of a valid spline. */
function validExamination(prepared: Prepared): Examination {
  return { problems: NO_PROBLEMS, frame: prepared, prepared };
}

const NOT_A_SPLINE = "A spline needs a degree, a knot vector and control points.";
const UNREADABLE = "The spline could not be read as a degree, a knot vector and control points.";

/** Validates a spline once and returns its flat form; later calls on the same object are O(1). */
export function prepare(spline: Spline): Prepared {
  let examination: Examination;
  if (spline === lastSpline) {
    // The spline looked at last, asked about again: its three parts read and compared, nothing more.
    let degree: unknown, knots: unknown, points: unknown;
    try {
      ({ degree, knots, points } = spline);
    } catch {
      throw refusal(unreadable());
    }
    const entry = lastEntry!;
    // An entry the kernel looked up last is resolved: its flat form is there.
    if (holds(entry, degree, knots, points)) return entry.prepared!;
    examination = examineRead(spline, degree, knots, points);
  } else examination = examine(spline);
  if (examination.prepared === null) throw refusal(examination.problems[0]!);
  return examination.prepared;
}

/** `prepare`, and the knots array the spline had when it was examined (its own, not the kernel's copy). */
export function prepareWithKnots(spline: Spline): { prepared: Prepared; knots: unknown } {
  const prepared = prepare(spline);
  // A spline that passes `examine` is the last one looked at.
  return { prepared, knots: lastEntry!.knots };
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
  if (typeof spline !== "object" || spline === null) {
    return {
      problems: [{ code: "invalid-spline", index: null, message: NOT_A_SPLINE }],
      frame: null,
      prepared: null,
    };
  }
  let degree: unknown, knots: unknown, points: unknown;
  try {
    ({ degree, knots, points } = spline as Partial<Record<keyof Spline, unknown>>);
  } catch {
    return { problems: [unreadable()], frame: null, prepared: null };
  }
  return examineRead(spline, degree, knots, points);
}

/** `examine` of a spline whose three parts have just been read (once each). It never throws. */
function examineRead(spline: object, degree: unknown, knots: unknown, points: unknown): Examination {
  try {
    const hit = lookup(spline, degree, knots, points);
    if (hit !== undefined) {
      lastSpline = spline;
      lastEntry = hit;
      return validExamination(resolve(hit));
    }
    const examination = examineParts(degree, knots, points);
    const prepared = examination.prepared;
    if (prepared !== null) remember(spline, { degree, knots, points, prepared, derive: null });
    return examination;
  } catch {
    return { problems: [unreadable()], frame: null, prepared: null };
  }
}

/** The checks, in the order the kernel has always made them, each problem listed, not thrown. */
function examineParts(degree: unknown, knots: unknown, points: unknown): Examination {
  const problems: SplineProblem[] = [];
  let frame: KnotFrame | null = null;
  const { problems: knotProblems, list, U } = inspectSplineKnots(knots, degree);
  if (knotProblems.length > 0) {
    problems.push(knotsProblem(knotProblems));
  } else if (U !== null) {
    frame = new PreparedSpline(degree as number, null, U, NO_POINTS, U.length - 1 - (degree as number), 0);
  } else {
    frame = preparedFrom(degree as number, list!, NO_POINTS, 0);
  }
  if (!Array.isArray(points)) {
    problems.push({ code: "invalid-spline", index: null, message: "The control points must be a list of points." });
    return { problems, frame, prepared: null };
  }
  const count = points.length;
  const n = frame === null ? -1 : (frame as PreparedSpline).n;
  if (frame !== null && count !== n) {
    const D = frame.degree;
    const m = n + D - 1;
    problems.push({
      code: "point-count",
      index: null,
      message:
        `A degree-${D} knot vector of length ${m} carries ${n} control points (m - D + 1 = ${m} - ${D} + 1), ` +
        `but ${count} were given.`,
    });
  }
  if (count === 0) return { problems, frame, prepared: null };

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
  const P = problems.length === 0 ? floats(n * dim) : null;
  const limit = COORDINATE_LIMIT;
  for (let i = 0; i < count; i++) {
    // Each point read once: the first was read above.
    const p: unknown = i === 0 ? first : points[i];
    // The common cases first: an array of finite numbers within the bounds (NaN fails the test too),
    // in the plane, and of any dimension.
    if (dim === 2 && P !== null && Array.isArray(p) && p.length === 2) {
      const x: unknown = p[0];
      const y: unknown = p[1];
      if (typeof x === "number" && typeof y === "number" && x >= -limit && x <= limit && y >= -limit && y <= limit) {
        P[2 * i] = x;
        P[2 * i + 1] = y;
      } else {
        const px = coordinateProblem(i, 0, x);
        if (px !== null) problems.push(px);
        const py = coordinateProblem(i, 1, y);
        if (py !== null) problems.push(py);
      }
      continue;
    }
    if (P !== null && Array.isArray(p) && p.length === dim) {
      for (let c = 0; c < dim; c++) {
        const x: unknown = p[c];
        if (typeof x === "number" && x >= -limit && x <= limit) P[i * dim + c] = x;
        else {
          const problem = coordinateProblem(i, c, x);
          if (problem !== null) problems.push(problem);
        }
      }
      continue;
    }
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
      const problem = coordinateProblem(i, c, x);
      if (problem !== null) problems.push(problem);
      else if (P !== null) P[i * dim + c] = x as number;
    }
  }
  if (frame === null || P === null || problems.length > 0) return { problems, frame, prepared: null };

  const { degree: D, U: padded } = frame as PreparedSpline;
  const prepared = new PreparedSpline(D, (frame as PreparedSpline).ownKnots, padded, P, n, dim);
  return { problems: NO_PROBLEMS, frame: prepared, prepared };
}

/** The problems of a valid spline: none (shared, and never changed). */
const NO_PROBLEMS: readonly SplineProblem[] = Object.freeze([]);
const NO_POINTS = new Float64Array(0);

/**
 * The flat form of a spline the kernel made itself from valid data: its knots (a list the kernel
 * owns from now on) and its points, flat (likewise). It pads the knots into U.
 */
export function preparedFrom(degree: number, knots: readonly number[], P: Float64Array, dim: number): Prepared {
  const m = knots.length;
  const U = floats(m + 2);
  U[0] = knots[0]!;
  for (let i = 0; i < m; i++) U[i + 1] = knots[i]!;
  U[m + 1] = knots[m - 1]!;
  return new PreparedSpline(degree, knots, U, P, m - degree + 1, dim);
}

/** The flat form of a spline with the knots of `prep` (shared: neither is ever changed) and the points P. */
export function withPoints(prep: Prepared, P: Float64Array): Prepared {
  const { degree, ownKnots, U, n, dim } = prep as PreparedSpline;
  return new PreparedSpline(degree, ownKnots, U, P, n, dim);
}

class PreparedSpline implements Prepared {
  readonly a: number;
  readonly b: number;
  bezier: FlatBezier | undefined = undefined;
  pieces: PowerPieces | undefined = undefined;
  greville: readonly number[] | undefined = undefined;

  constructor(
    readonly degree: number,
    public ownKnots: readonly number[] | null,
    readonly U: Float64Array,
    readonly P: Float64Array,
    readonly n: number,
    readonly dim: number,
  ) {
    this.a = U[0]!;
    this.b = U[U.length - 1]!;
  }

  /** The knots as the kernel read them: U without its padding, made when first needed. */
  get knots(): readonly number[] {
    return (this.ownKnots ??= knotsOf(this.U));
  }
}

/** U without its padding, as a plain array: the knots b_1 .. b_m. */
export function knotsOf(U: Float64Array): number[] {
  const m = U.length - 2;
  const knots = new Array<number>(m);
  for (let i = 0; i < m; i++) knots[i] = U[i + 1]!;
  return knots;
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
export function pointAt(P: ArrayLike<number>, i: number, dim: number): number[] {
  return rowAt(P, i * dim, dim);
}

/** The dim numbers of a flat array from offset o on, as a fresh number[] (written out for the plane). */
export function rowAt(P: ArrayLike<number>, o: number, dim: number): number[] {
  if (dim === 2) return [P[o]!, P[o + 1]!];
  if (dim === 1) return [P[o]!];
  if (dim === 3) return [P[o]!, P[o + 1]!, P[o + 2]!];
  const out = new Array<number>(dim);
  for (let c = 0; c < dim; c++) out[c] = P[o + c]!;
  return out;
}

const knotSplines = new WeakMap<object, Map<unknown, Prepared>>();
let lastKnots: unknown = null;
let lastKnotDegree: unknown = null;
let lastKnotPrep: Prepared | null = null;

/**
 * The flat form of a knot vector alone (with unit points of dimension 1), for `basis` and
 * `support`: checked once per knots array and degree, as a spline is once per spline object.
 * It throws a SplineError listing every problem when the knot vector is not valid.
 */
export function prepareKnots(knots: readonly number[], degree: number): Prepared {
  if (knots === lastKnots && degree === lastKnotDegree && lastKnotPrep !== null) return lastKnotPrep;
  const keyed = typeof knots === "object" && knots !== null;
  let byDegree = keyed ? knotSplines.get(knots) : undefined;
  if (byDegree === undefined) {
    byDegree = new Map();
    if (keyed) knotSplines.set(knots, byDegree);
  }
  let prep = byDegree.get(degree);
  if (prep === undefined) {
    // The knots as read once; only a valid knot vector gets this far.
    const list = assertKnots(knots, degree);
    prep = preparedFrom(degree, list, floats(list.length - degree + 1), 1);
    byDegree.set(degree, prep);
  }
  if (keyed) {
    lastKnots = knots;
    lastKnotDegree = degree;
    lastKnotPrep = prep;
  }
  return prep;
}
