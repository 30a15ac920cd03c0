import { SplineError } from "./errors.js";
import { formatNumber as fmt } from "./format.js";
import { grevilleUnchecked } from "./greville.js";
import { insertionWeights, type Insertion, type InsertionWeight } from "./insert.js";
import { madeSpline, pointAt, preparedFrom, prepare, rowAt, type Prepared } from "./prepared.js";
import { floats } from "./util.js";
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
 *
 * With `first` and `end` (whole numbers, as for Array.prototype.slice but never negative) it gives
 * only segments first .. end - 1: the part of the curve a figure redraws. The Bezier points of all
 * segments are computed once per spline and remembered (see `withPoint` for a spline that differs
 * from another in one control point), so a range costs O(end - first) after the first call.
 */
export function toBezier(spline: Spline, first?: number, end?: number): BezierSegment[] {
  const prep = prepare(spline);
  const bz = bezierOf(prep);
  const from = first === undefined ? 0 : segmentIndex(first, "first", bz.count);
  const to = end === undefined ? bz.count : segmentIndex(end, "end", bz.count);
  return segmentsOf(bz, prep.degree, prep.dim, from, Math.max(from, to));
}

/** A whole number of at least 0, clamped to count; otherwise it throws a SplineError. */
function segmentIndex(x: unknown, what: string, count: number): number {
  if (typeof x !== "number" || !Number.isInteger(x) || x < 0) {
    throw new SplineError(
      "invalid-parameters",
      `The segments to read off are given by whole numbers, 0 or more; ${what} is ${fmt(x)}.`,
    );
  }
  return Math.min(x, count);
}

/** Segments first .. end - 1 of the flat Bezier points, as BezierSegments of fresh arrays. */
function segmentsOf(bz: FlatBezier, p: number, dim: number, first: number, end: number): BezierSegment[] {
  const segments = new Array<BezierSegment>(end - first);
  const { points: flat, start, end: ends } = bz;
  for (let s = first; s < end; s++) {
    const points = new Array<Point>(p + 1);
    for (let j = 0, o = s * (p + 1) * dim; j <= p; j++, o += dim) points[j] = rowAt(flat, o, dim);
    segments[s - first] = { interval: [start[s]!, ends[s]!], points };
  }
  return segments;
}

/** The Bezier points of every non-empty span, flat: ((s * (D+1)) + j) * dim + c. */
export interface FlatBezier {
  readonly count: number;
  /** The knot span of segment s in the padded vector U: it lies on [U[spans[s]], U[spans[s] + 1]]. */
  readonly spans: Float64Array;
  readonly start: Float64Array;
  readonly end: Float64Array;
  readonly points: Float64Array;
}

/** The spline's Bezier points, computed on first use and remembered with it. */
export function bezierOf(prep: Prepared): FlatBezier {
  return prep.bezier ?? (prep.bezier = bezierPoints(prep));
}

/** Bezier points of all spans, O(n D^2): each span's by `spanBezierInto`. */
export function bezierPoints(prep: Prepared): FlatBezier {
  const { degree: p, n, dim, U } = prep;
  let count = 0;
  for (let k = p; k <= n - 1; k++) if (U[k]! < U[k + 1]!) count++;
  const spans = floats(count);
  const start = floats(count);
  const end = floats(count);
  const points = floats(count * (p + 1) * dim);
  for (let k = p, s = 0; k <= n - 1; k++) {
    if (!(U[k]! < U[k + 1]!)) continue;
    spans[s] = k;
    start[s] = U[k]!;
    end[s] = U[k + 1]!;
    spanBezierInto(prep, k, points, s * (p + 1) * dim);
    s++;
  }
  return { count, spans, start, end, points };
}

/** The segments whose spans lie in [lo, hi]: [first, end) for `FlatBezier`'s arrays. */
export function segmentsOnSpans(bz: FlatBezier, lo: number, hi: number): [number, number] {
  return [lowerBound(bz.spans, lo), lowerBound(bz.spans, hi + 1)];
}

/** The first index whose entry is at least x (entries increasing). */
function lowerBound(xs: Float64Array, x: number): number {
  let lo = 0;
  let hi = xs.length;
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (xs[mid]! < x) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

/**
 * The D + 1 Bezier points of the piece on the non-empty span k into out[o ..], by inserting its two
 * ends locally: on its D + 1 active points and the 2D knots kn[x] = U[k-D+1+x] around it, a = U[k]
 * until the first D of them equal it, then b = U[k+1] until the last D do. After r insertions of a,
 * the first knots are kn[r ..] and then a, r times, so the weights read kn directly; likewise on the
 * right. Each step is q = (1 - w) q_left + w q_right with w a ratio of two differences of knots, the
 * second containing the first, so in [0, 1]: every Bezier point is a convex combination of control
 * points.
 */
export function spanBezierInto(prep: Prepared, k: number, out: Float64Array, o: number): void {
  const { degree: p, dim, U, P } = prep;
  const size = (p + 1) * dim;
  for (let x = 0, from = (k - p) * dim; x < size; x++) out[o + x] = P[from + x]!;
  // kn[x] = U[u + x].
  const u = k - p + 1;
  const a = U[k]!;
  const b = U[k + 1]!;
  let s = 1;
  while (s < p && U[k - s] === a) s++;
  for (let r = 0; r < p - s; r++) {
    for (let j = 0; j < p - s - r; j++) {
      const left = U[u + j + r]!;
      const w = (a - left) / (U[u + j + p]! - left);
      const at = o + j * dim;
      if (dim === 2) {
        out[at] = (1 - w) * out[at]! + w * out[at + 2]!;
        out[at + 1] = (1 - w) * out[at + 1]! + w * out[at + 3]!;
      } else for (let c = 0; c < dim; c++) out[at + c] = (1 - w) * out[at + c]! + w * out[at + dim + c]!;
    }
  }
  s = 1;
  while (s < p && U[k + 1 + s] === b) s++;
  for (let r = 0; r < p - s; r++) {
    for (let j = 0; j < p - s - r; j++) {
      const right = U[u + 2 * p - 1 - j - r]!;
      const w = (right - b) / (right - a);
      const at = o + (p - j) * dim;
      if (dim === 2) {
        out[at] = (1 - w) * out[at]! + w * out[at - 2]!;
        out[at + 1] = (1 - w) * out[at + 1]! + w * out[at - 1]!;
      } else for (let c = 0; c < dim; c++) out[at + c] = (1 - w) * out[at + c]! + w * out[at - dim + c]!;
    }
  }
}

/** The decoupling done the lecture's way, one knot insertion at a time. */
export interface Decoupling {
  /**
   * Every insertion, in order: each interior knot, left to right, until its multiplicity is D. The
   * list is made when first read (and then kept), and each step keeps only what its insertion made
   * (t, where, and the D new points with their weights); its `spline`, `grevilleBefore`,
   * `grevilleAfter` and `weights` are computed when read, in O(n) time each, and equal what
   * `insertKnot` returns for that step. So the whole trace takes memory linear in the number of
   * control points, and no time unless it is read.
   */
  readonly steps: Insertion[];
  /** The spline after the last step: every interior knot has multiplicity D. */
  spline: Spline;
  /** Its polygon read off as Bezier segments, as `toBezier` returns them. */
  segments: BezierSegment[];
}

/**
 * "For the knot vector, insert each knot so that its multiplicity becomes D. Now read off the
 * control points for each segment." Each step is an `insertKnot` with its trace, for animation.
 * The segments agree with `toBezier`. Time and memory O(n D dim) for the insertions, each step's
 * full spline O(n) when it is read.
 */
export function decouple(spline: Spline): Decoupling {
  const prep = prepare(spline);
  // The insertions once, keeping only where they lead; the steps, when read, run them again and keep each.
  const sweep = new Trace(prep, null);
  const { degree: p, dim } = prep;
  if (sweep.count === 0) {
    const polygon = Array.from({ length: prep.n }, (_, i) => pointAt(prep.P, i, dim));
    return { steps: [], spline, segments: polygonSegments(p, sweep.breaks, polygon) };
  }
  const last = sweep.state(sweep.count);
  return new DecouplingResult(prep, last, polygonSegments(p, sweep.breaks, last.spline.points));
}

/**
 * The Decoupling that decouple returns: its spline and segments, and `steps`, a getter of its own
 * that runs the insertions again, keeping each step, when first read. (Shared getters, not closures:
 * a getter made per call, in an object literal, kept everything the call made from one garbage
 * collection to the next.)
 */
class DecouplingResult {
  declare readonly steps: Insertion[];
  readonly #prep: Prepared;
  readonly #last: State;
  #steps: Insertion[] | null = null;

  // Declared only: the constructor makes them, in the order of the Decoupling interface.
  declare spline: Spline;
  declare segments: BezierSegment[];

  constructor(prep: Prepared, last: State, segments: BezierSegment[]) {
    this.#prep = prep;
    this.#last = last;
    Object.defineProperty(this, "steps", DecouplingResult.#lazySteps);
    this.spline = last.spline;
    this.segments = segments;
  }

  #stepsOf(): Insertion[] {
    if (this.#steps === null) {
      const trace = new Trace(this.#prep, this.#last);
      this.#steps = Array.from({ length: trace.count }, (_, j) => trace.step(j + 1));
    }
    return this.#steps;
  }

  static readonly #lazySteps: PropertyDescriptor = {
    get(this: DecouplingResult) {
      return this.#stepsOf();
    },
    enumerable: true,
    configurable: true,
  };
}

/**
 * The Bezier segments of a polygon whose interior knots (the breaks between the ends) all have
 * multiplicity D: segment s has the points s D .. s D + D, the polygon's own arrays.
 */
function polygonSegments(D: number, breaks: readonly number[], polygon: readonly Point[]): BezierSegment[] {
  const segments = new Array<BezierSegment>(breaks.length - 1);
  for (let s = 0; s + 1 < breaks.length; s++) {
    segments[s] = { interval: [breaks[s]!, breaks[s + 1]!], points: polygon.slice(s * D, s * D + D + 1) };
  }
  return segments;
}

/** A state of the decoupling (after some of its insertions): its spline, and its Greville abscissae once asked for. */
interface State {
  spline: Spline;
  greville: number[] | null;
}

/**
 * The insertions of a decoupling, kept compactly. The insertions go left to right, and insertion j
 * (1-based) at position k_j changes only the points k_j - D + 1 .. k_j; the points to the right of
 * k_j are the original points, shifted by j. So the D new points of each step are all it needs to
 * keep: any state's polygon is put together from them and the original points in O(n).
 */
/**
 * A step of a decoupling, as an Insertion: what the step made (t, where, and the D weights), and
 * the rest as getters of the class, computed when read (O(n) each, not kept: the trace keeps the
 * last few splines). Getters of the class cost nothing to make, where getters of each step's own
 * cost some 700 ns a step: 7 ms to list the 10,000 steps of 5,000 points. So a spread of a step,
 * as of insertKnot's result, leaves `spline`, `grevilleBefore`, `grevilleAfter` and `weights` out.
 */
class DecouplingStep implements Insertion {
  readonly #trace: Trace;
  readonly #j: number;
  readonly #degree: number;
  readonly #alphas: ArrayLike<number>;
  readonly multiplicityAfter: number;

  constructor(
    trace: Trace,
    j: number,
    readonly t: number,
    readonly position: number,
    readonly multiplicityBefore: number,
    readonly changed: [number, number] | null,
    degree: number,
    alphas: ArrayLike<number>,
  ) {
    this.multiplicityAfter = multiplicityBefore + 1;
    this.#trace = trace;
    this.#j = j;
    this.#degree = degree;
    this.#alphas = alphas;
  }

  get spline(): Spline {
    return this.#trace.state(this.#j).spline;
  }

  get grevilleBefore(): number[] {
    return [...this.#trace.greville(this.#j - 1)];
  }

  get grevilleAfter(): number[] {
    return [...this.#trace.greville(this.#j)];
  }

  get weights(): InsertionWeight[] {
    return insertionWeights(this.#trace.greville(this.#j), this.position, this.#degree, this.#alphas);
  }
}

class Trace {
  readonly count: number;
  /** The distinct knot values, ends included. */
  readonly breaks: number[] = [];
  /** The points after the last insertion, coordinates interleaved. */
  readonly finalPoints: Float64Array;
  private readonly values: number[] = [];
  private readonly positions: number[] = [];
  private readonly before: number[] = [];
  /** Each step's D weights and D new points, kept only by a trace that records. */
  private readonly alphas: Float64Array;
  private readonly windows: Float64Array;
  private readonly cache = new Map<number, State>();
  private final: State | null;

  /**
   * Runs the insertions. With `final` (the last state, from a run that did not record) it records
   * every step, for `step` and `state`; with null it keeps only the points they lead to.
   */
  constructor(
    private readonly prep: Prepared,
    final: State | null,
  ) {
    this.final = final;
    const record = final !== null;
    const { degree: p, dim, knots: K0, P: P0 } = prep;
    // The interior knots are K0[p .. m - p - 1], between the two end runs of D each.
    const m0 = K0.length;
    this.breaks.push(K0[0]!);
    for (let i = p; i < m0 - p;) {
      const v = K0[i]!;
      let j = i;
      while (j < m0 - p && K0[j] === v) j++;
      for (let s = j - i; s < p; s++) this.values.push(v);
      this.breaks.push(v);
      i = j;
    }
    this.breaks.push(K0[m0 - 1]!);
    const S = (this.count = this.values.length);
    this.alphas = floats(record ? S * p : 0);
    this.windows = floats(record ? S * p * dim : 0);
    // The state before insertion j, as two parts: the knots and points with index below k (the
    // length of `left`) and L are in `left` and `points`; the rest are the original ones,
    // K0[ko + ...] and P0[i - j + 1].
    const left = new Array<number>(m0 + S);
    let k = 0;
    let ko = 0;
    const points = (this.finalPoints = floats((prep.n + S) * dim));
    let L = 0;
    const values = this.values;
    for (let j = 1; j <= S; j++) {
      const t = values[j - 1]!;
      while (ko < m0 && K0[ko]! <= t) left[k++] = K0[ko++]!;
      let before = 0;
      while (before < k && left[k - 1 - before] === t) before++;
      // Points L .. k are original ones, shifted by j - 1.
      for (let x = L * dim; x < (k + 1) * dim; x++) points[x] = P0[x - (j - 1) * dim]!;
      // New points k .. k - p + 1, right to left, in place: q_i needs the old points i - 1 and i.
      for (let i = k; i >= k - p + 1; i--) {
        const r = i - (k - p + 1);
        // insertionWeight on the current vector: its knots k - p + r (in `left`) and k + r (K0[ko + r]).
        const lo = left[k - p + r]!;
        const alpha = (t - lo) / (K0[ko + r]! - lo);
        if (alpha === 0) for (let c = 0; c < dim; c++) points[i * dim + c] = points[(i - 1) * dim + c]!;
        else if (dim === 2) {
          points[2 * i] = (1 - alpha) * points[2 * i - 2]! + alpha * points[2 * i]!;
          points[2 * i + 1] = (1 - alpha) * points[2 * i - 1]! + alpha * points[2 * i + 1]!;
        } else
          for (let c = 0; c < dim; c++) {
            points[i * dim + c] = (1 - alpha) * points[(i - 1) * dim + c]! + alpha * points[i * dim + c]!;
          }
        if (record) {
          this.alphas[(j - 1) * p + r] = alpha;
          for (let c = 0; c < dim; c++) this.windows[((j - 1) * p + r) * dim + c] = points[i * dim + c]!;
        }
      }
      L = k + 1;
      if (record) {
        this.positions.push(k);
        this.before.push(before);
      }
      left[k++] = t;
    }
    for (let x = L * dim; x < points.length; x++) points[x] = P0[x - S * dim]!;
  }

  /** Step j (1-based) as an Insertion: the little it keeps, and getters for the rest. */
  step(j: number): Insertion {
    const k = this.positions[j - 1]!;
    const p = this.prep.degree;
    const alphas = this.alphas.slice((j - 1) * p, j * p);
    let first = -1;
    let last = -1;
    for (let r = 0; r < p; r++) {
      if (alphas[r] === 0) continue;
      if (first < 0) first = k - p + 1 + r;
      last = k - p + 1 + r;
    }
    const changed: [number, number] | null = first < 0 ? null : [first, last];
    return new DecouplingStep(this, j, this.values[j - 1]!, k, this.before[j - 1]!, changed, p, alphas);
  }

  /** The Greville abscissae after J insertions. */
  greville(J: number): number[] {
    const state = this.state(J);
    return (state.greville ??= grevilleUnchecked(state.spline.knots, this.prep.degree));
  }

  /** The knots after J insertions: the original ones merged with the first J inserted values (all sorted). */
  private knots(J: number): number[] {
    const K0 = this.prep.knots;
    const knots = new Array<number>(K0.length + J);
    let o = 0;
    let at = 0;
    for (let j = 0; j < J; j++) {
      const t = this.values[j]!;
      while (o < K0.length && K0[o]! <= t) knots[at++] = K0[o++]!;
      knots[at++] = t;
    }
    while (o < K0.length) knots[at++] = K0[o++]!;
    return knots;
  }

  /** The spline after J insertions (J = 0: the original), put together in O(n); the last few are kept. */
  state(J: number): State {
    const hit = J === this.count ? this.final : this.cache.get(J);
    if (hit !== undefined && hit !== null) return hit;
    const { degree: p, dim, P: P0, n } = this.prep;
    const knots = this.knots(J);
    // Points, right to left: in the state after step j, a point right of k_j is an original one
    // (shifted by j), one in k_j - p + 1 .. k_j is step j's, one left of those is as before step j.
    const P = J === this.count ? this.finalPoints : floats((n + J) * dim);
    if (J < this.count) {
      const W = this.windows;
      let hi = n + J - 1;
      for (let j = J; j >= 1 && hi >= 0; j--) {
        const k = this.positions[j - 1]!;
        const lo = k - p + 1;
        for (; hi > k; hi--) for (let c = 0; c < dim; c++) P[hi * dim + c] = P0[(hi - j) * dim + c]!;
        for (; hi >= lo; hi--) for (let c = 0; c < dim; c++) P[hi * dim + c] = W[((j - 1) * p + hi - lo) * dim + c]!;
      }
      for (let x = 0; x < (hi + 1) * dim; x++) P[x] = P0[x]!;
    }
    const points = new Array<Point>(n + J);
    for (let i = 0; i < n + J; i++) points[i] = pointAt(P, i, dim);
    // A spline the kernel made: valid, and its flat form is put together when first needed, from
    // the kernel's own copies (not from `knots`, which is the caller's to keep).
    const spline = madeSpline(p, knots, points, () => preparedFrom(p, this.knots(J), P, dim));
    const state: State = { spline, greville: null };
    if (J === this.count) this.final = state;
    else {
      if (this.cache.size >= 4) this.cache.delete(this.cache.keys().next().value!);
      this.cache.set(J, state);
    }
    return state;
  }
}
