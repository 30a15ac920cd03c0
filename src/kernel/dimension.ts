import { notRepresentable } from "./bounds.js";
import { breakpoints, distinctKnots } from "./breakpoints.js";
import { refusal, SplineError } from "./errors.js";
import { formatNumber as fmt } from "./format.js";
import { assertKnots } from "./knots.js";

/** dim V(b) = m - D + 1: the number of control points of a valid knot vector. */
export function dimension(knots: readonly number[], degree: number): number {
  return assertKnots(knots, degree).length - degree + 1;
}

/** One polynomial piece p_i = c_0 + c_1 t + ... + c_D t^D on [alpha_i, alpha_{i+1}]. */
export interface Piece {
  /** 1-based, as p_1, p_2, ... in the lecture. */
  index: number;
  interval: [number, number];
  /** Its D + 1 coefficients, all unknown before the relations are imposed. */
  unknowns: number;
}

/**
 * One continuity relation p_left^(order)(at) = p_right^(order)(at), written in the coefficients of
 * the two pieces: sum_j coefficients[j] * a_j = sum_j coefficients[j] * b_j, where a_j and b_j are
 * the coefficients of t^j in p_left and p_right.
 */
export interface Relation {
  at: number;
  order: number;
  left: number;
  right: number;
  coefficients: number[];
}

/** A breakpoint between two pieces and the relations that its defect imposes there. */
export interface Junction {
  at: number;
  left: number;
  right: number;
  defect: number;
  continuity: number;
  /** Derivatives 0..D-d equal: D - d + 1 relations. */
  relations: Relation[];
}

/** The dimension of a spline space counted the lecture's way, as data a slide can typeset. */
export interface DimensionCount {
  degree: number;
  /** alpha_1 < ... < alpha_k */
  breakpoints: number[];
  pieces: Piece[];
  junctions: Junction[];
  /** (k - 1)(D + 1): all coefficients of all pieces. */
  unknowns: number;
  /** The number of relations at all junctions. */
  relations: number;
  /** unknowns - relations, which equals m - D + 1. */
  dimension: number;
  /**
   * The "Free Dimensions" count piece by piece: running[0] = D + 1 (p_1 is free), running[i] =
   * running[i-1] + d_{i+1} (the defect at the junction before piece i + 1 leaves d free conditions).
   */
  running: number[];
}

/**
 * Counts dim V(knots) as the lecture does on its "Free Dimensions" and "Small Example" pages:
 * D + 1 unknown coefficients per piece, and at each breakpoint of defect d the D - d + 1 relations
 * that its derivatives 0..D-d agree. The relations are written in powers of t, whose coefficients
 * grow like alpha^D: when one is beyond floating point it refuses with code "not-representable".
 */
export function countDimension(knots: readonly number[], degree: number): DimensionCount {
  const list = assertKnots(knots, degree);
  const alphas = distinctKnots(list, degree);
  const pieces: Piece[] = [];
  for (let i = 0; i + 1 < alphas.length; i++) {
    pieces.push({ index: i + 1, interval: [alphas[i]!, alphas[i + 1]!], unknowns: degree + 1 });
  }
  const junctions: Junction[] = breakpoints(list, degree).map((bp, i) => {
    const relations: Relation[] = [];
    for (let order = 0; order <= degree - bp.defect; order++) {
      const coefficients = monomialRow(bp.value, order, degree);
      if (coefficients === null) throw refusal(notRepresentable.relations(bp.value));
      relations.push({ at: bp.value, order, left: i + 1, right: i + 2, coefficients });
    }
    return { at: bp.value, left: i + 1, right: i + 2, defect: bp.defect, continuity: bp.continuity, relations };
  });
  const unknowns = pieces.length * (degree + 1);
  const relationCount = junctions.reduce((sum, j) => sum + j.relations.length, 0);
  const running = [degree + 1];
  for (const j of junctions) running.push(running[running.length - 1]! + j.defect);
  return {
    degree,
    breakpoints: alphas,
    pieces,
    junctions,
    unknowns,
    relations: relationCount,
    dimension: unknowns - relationCount,
    running,
  };
}

/** The largest degree `monomialDerivativeRow` writes a row for: its row has degree + 1 entries. */
const MAX_ROW_DEGREE = 1_000_000;

/**
 * The values at t of the order-th derivatives of 1, t, ..., t^D: j!/(j-order)! t^(j-order). t is a
 * finite number, order and degree whole numbers from 0 (degree at most 1,000,000); when an entry is
 * beyond floating point it refuses with code "not-representable".
 */
export function monomialDerivativeRow(t: number, order: number, degree: number): number[] {
  if (typeof t !== "number" || !Number.isFinite(t)) {
    throw new SplineError("parameter-not-finite", `The parameter t is ${fmt(t)}; it must be a finite number.`);
  }
  if (typeof order !== "number" || !Number.isInteger(order) || order < 0) {
    throw new SplineError(
      "invalid-order",
      `The order of a derivative must be a whole number, 0 or more; it is ${fmt(order)}.`,
    );
  }
  if (typeof degree !== "number" || !Number.isInteger(degree) || degree < 0 || degree > MAX_ROW_DEGREE) {
    throw new SplineError(
      "invalid-degree",
      `The degree of the row must be a whole number from 0 to ${MAX_ROW_DEGREE}; it is ${fmt(degree)}.`,
    );
  }
  const row = monomialRow(t, order, degree);
  if (row === null) throw refusal(notRepresentable.monomial(order, degree, t));
  return row;
}

/** The row of `monomialDerivativeRow`, or null when an entry is not a finite number. */
function monomialRow(t: number, order: number, degree: number): number[] | null {
  const row: number[] = [];
  // factor = j! / (j - order)!, kept from one j to the next: exact while it is a safe integer.
  let factor = 1;
  for (let f = 2; f <= Math.min(order, degree); f++) factor *= f;
  for (let j = 0; j <= degree; j++) {
    if (j < order) {
      row.push(0);
      continue;
    }
    if (j > order) factor = (factor * j) / (j - order);
    const value = t === 0 && j > order ? 0 : factor * t ** (j - order);
    if (!Number.isFinite(value)) return null;
    row.push(value);
  }
  return row;
}
