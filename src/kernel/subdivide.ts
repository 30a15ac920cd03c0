import { refusal } from "./errors.js";
import { evaluateMany } from "./evaluateMany.js";
import { formatNumber as fmt } from "./format.js";
import { greville } from "./greville.js";
import { insertKnot, type Insertion } from "./insert.js";
import { examine, guarded, prepare } from "./prepared.js";
import type { SplineProblem } from "./problems.js";
import type { Point, Spline } from "./types.js";

/** The most refinement levels `subdivide` makes: each about doubles the polygon. */
export const MAX_LEVELS = 8;

/** The most control points the last level may have (each level inserts one knot per span, one at a time). */
export const MAX_SUBDIVISION_POINTS = 20000;

/** One level of subdivision: the same curve, every span halved by a knot at its midpoint. */
export interface SubdivisionLevel {
  /** 0: the spline as given; k: after k rounds of midpoint insertion. */
  level: number;
  spline: Spline;
  /** The midpoints inserted to reach this level from the one before, in order (none at level 0). */
  inserted: number[];
  /** Each insertion of a midpoint, in that order, with its construction (insertKnot's). */
  insertions: Insertion[];
  /** How far the polygon is from the curve (see `polygonDistance`). */
  distance: PolygonDistance;
}

/** How far a control polygon is from its curve. */
export interface PolygonDistance {
  /** The largest distance from a control point p_i to the curve's point f(ξ_i) over its Greville abscissa. */
  distance: number;
  /** 0-based i where it is largest (the first such). */
  index: number;
  /** That control point and the curve's point under it. */
  point: number[];
  curvePoint: number[];
}

/**
 * The midpoints of all the spans of the knot vector (between two different consecutive knots),
 * in order: the knots one level of subdivision inserts.
 */
export function spanMidpoints(knots: readonly number[]): number[] {
  const out: number[] = [];
  for (let i = 1; i < knots.length; i++) {
    const a = knots[i - 1]!;
    const b = knots[i]!;
    if (b > a) out.push(a + (b - a) / 2);
  }
  return out;
}

/**
 * How far the control polygon is from the curve: the largest distance from a control point p_i to
 * the point f(ξ_i) of the curve over its Greville abscissa. It is 0 for a straight polygon with
 * evenly spread abscissae, and under subdivision it shrinks about four times per level.
 */
export function polygonDistance(spline: Spline): PolygonDistance {
  const prep = prepare(spline);
  // Each ξ_i lies in the domain; a sum of D knots may round a hair past its end.
  const xi = greville(prep.knots, prep.degree).map((x) => Math.min(prep.b, Math.max(prep.a, x)));
  const flat = evaluateMany(spline, xi);
  const dim = prep.dim;
  let best = -1;
  let index = 0;
  for (let i = 0; i < xi.length; i++) {
    let sum = 0;
    for (let c = 0; c < dim; c++) sum += (prep.P[i * dim + c]! - flat[i * dim + c]!) ** 2;
    const d = Math.sqrt(sum);
    if (d > best) {
      best = d;
      index = i;
    }
  }
  const curvePoint = Array.from({ length: dim }, (_, c) => flat[index * dim + c]!);
  return { distance: best, index, point: [...spline.points[index]!], curvePoint };
}

/**
 * One round of subdivision: every midpoint of every span inserted with the lecture's knot
 * insertion, one after the other (insertKnot: the curve is unchanged). The input is not mutated.
 */
export function refine(spline: Spline): { spline: Spline; inserted: number[]; insertions: Insertion[] } {
  prepare(spline);
  const inserted = spanMidpoints(spline.knots);
  const insertions: Insertion[] = [];
  let current = spline;
  for (const t of inserted) {
    const step = insertKnot(current, t);
    insertions.push(step);
    current = step.spline;
  }
  return { spline: current, inserted, insertions };
}

/**
 * Subdivision: levels 0 .. `levels` of repeated midpoint insertion, each with its polygon's
 * distance to the curve. On a knot vector with evenly spaced knots (and the lecture's ends) one
 * level is Chaikin's corner cutting for degree 2 (`cornerCut`) and, away from the ends,
 * Lane and Riesenfeld's doubling and averaging for degree D (`laneRiesenfeld`). The polygons
 * converge to the curve. See `checkSubdivide` for what it refuses.
 */
export function subdivide(spline: Spline, levels: number): SubdivisionLevel[] {
  const prep = prepare(spline);
  const problem = levelsProblem(levels) ?? sizeProblem(prep.knots, prep.degree, levels);
  if (problem !== null) throw refusal(problem);
  const out: SubdivisionLevel[] = [
    { level: 0, spline, inserted: [], insertions: [], distance: polygonDistance(spline) },
  ];
  for (let k = 1; k <= levels; k++) {
    const next = refine(out[k - 1]!.spline);
    out.push({ level: k, ...next, distance: polygonDistance(next.spline) });
  }
  return out;
}

/**
 * Everything wrong with `subdivide(spline, levels)`: [] exactly when it succeeds. levels must be a
 * whole number from 0 to MAX_LEVELS. It never throws, whatever it is given.
 */
export function checkSubdivide(spline: unknown, levels: unknown): SplineProblem[] {
  return guarded(() => {
    const { problems, frame } = examine(spline);
    const problem =
      levelsProblem(levels) ?? (frame === null ? null : sizeProblem(frame.knots, frame.degree, levels as number));
    return problem === null ? [...problems] : [...problems, problem];
  });
}

function levelsProblem(levels: unknown): SplineProblem | null {
  if (typeof levels === "number" && Number.isInteger(levels) && levels >= 0 && levels <= MAX_LEVELS) return null;
  const what = typeof levels === "number" ? fmt(levels) : `a ${typeof levels}`;
  return {
    code: "invalid-levels",
    index: null,
    message:
      `The number of levels of subdivision is ${what}; it must be a whole number from 0 to ${MAX_LEVELS} ` +
      "(each level about doubles the control points).",
  };
}

/** Why `levels` levels would make too many control points from these knots, or null. */
function sizeProblem(knots: readonly number[], degree: number, levels: number): SplineProblem | null {
  const spans = spanMidpoints(knots).length;
  const n = knots.length - degree + 1;
  const last = n + (2 ** levels - 1) * spans;
  if (last <= MAX_SUBDIVISION_POINTS) return null;
  return {
    code: "invalid-levels",
    index: null,
    message:
      `${levels} levels of subdivision would make ${last} control points, more than ${MAX_SUBDIVISION_POINTS}; ` +
      "ask for fewer levels.",
  };
}

/** Where one point of a corner cut lies: on leg (p_leg, p_(leg+1)), 0-based, at the fraction `at` from p_leg. */
export interface Cut {
  leg: number;
  at: number;
  point: number[];
}

/**
 * Chaikin's corner cutting with the lecture's ends: keep the first and the last control point,
 * cut every inner leg at 1/4 and 3/4 of its length and the two end legs at their middle. This
 * is one level of subdivision of a quadratic with evenly spaced knots and ends of multiplicity 2
 * (Chaikin's own rule, 1974, cuts the end legs at 1/4 and 3/4 too: the uniform quadratic without
 * the lecture's ends, `laneRiesenfeld(points, 2)`). At least 3 points; the input is not mutated.
 */
export function cornerCut(points: readonly Point[]): { points: number[][]; cuts: Cut[] } {
  const n = points.length;
  if (n < 3) {
    throw refusal({
      code: "point-count",
      index: null,
      message: `Corner cutting needs at least 3 points (a corner); there are ${n}.`,
    });
  }
  const at = (leg: number, u: number): number[] => points[leg]!.map((x, c) => (1 - u) * x + u * points[leg + 1]![c]!);
  const cuts: Cut[] = [];
  for (let leg = 0; leg < n - 1; leg++) {
    const fractions = leg === 0 || leg === n - 2 ? [0.5] : [0.25, 0.75];
    for (const u of fractions) cuts.push({ leg, at: u, point: at(leg, u) });
  }
  return { points: [[...points[0]!], ...cuts.map((c) => c.point), [...points[n - 1]!]], cuts };
}

/**
 * Lane and Riesenfeld's subdivision of degree D (1980): double every point, then D times replace
 * the polygon by the midpoints of its legs. `rounds[k]` is the polygon after k + 1 rounds of
 * averaging; the last is the refined polygon, 2n - D points for n. For evenly spaced knots it is
 * the insertion of every midpoint; with the lecture's ends it is that away from the ends only.
 * Needs more than D points; the input is not mutated.
 */
export function laneRiesenfeld(
  points: readonly Point[],
  degree: number,
): { doubled: number[][]; rounds: number[][][] } {
  const n = points.length;
  if (!Number.isInteger(degree) || degree < 1 || n <= degree) {
    throw refusal({
      code: "point-count",
      index: null,
      message:
        `Lane and Riesenfeld's rule of degree ${fmt(degree)} needs a whole degree of at least 1 and more points ` +
        `than that; there are ${n}.`,
    });
  }
  const doubled = points.flatMap((p) => [[...p], [...p]]);
  const rounds: number[][][] = [];
  let current = doubled;
  for (let r = 0; r < degree; r++) {
    current = current.slice(1).map((q, i) => q.map((x, c) => (current[i]![c]! + x) / 2));
    rounds.push(current);
  }
  return { doubled, rounds };
}
