import { breakpoints, distinctKnots } from "./breakpoints.js";
import { assertKnots } from "./knots.js";

/** dim V(b) = m - D + 1: the number of control points of a valid knot vector. */
export function dimension(knots: readonly number[], degree: number): number {
  assertKnots(knots, degree);
  return knots.length - degree + 1;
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
 * that its derivatives 0..D-d agree.
 */
export function countDimension(knots: readonly number[], degree: number): DimensionCount {
  assertKnots(knots, degree);
  const alphas = distinctKnots(knots, degree);
  const pieces: Piece[] = [];
  for (let i = 0; i + 1 < alphas.length; i++) {
    pieces.push({ index: i + 1, interval: [alphas[i]!, alphas[i + 1]!], unknowns: degree + 1 });
  }
  const junctions: Junction[] = breakpoints(knots, degree).map((bp, i) => {
    const relations: Relation[] = [];
    for (let order = 0; order <= degree - bp.defect; order++) {
      relations.push({
        at: bp.value,
        order,
        left: i + 1,
        right: i + 2,
        coefficients: monomialDerivativeRow(bp.value, order, degree),
      });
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

/** The values at t of the order-th derivatives of 1, t, ..., t^D: j!/(j-order)! t^(j-order). */
export function monomialDerivativeRow(t: number, order: number, degree: number): number[] {
  const row: number[] = [];
  for (let j = 0; j <= degree; j++) {
    if (j < order) {
      row.push(0);
      continue;
    }
    let factor = 1;
    for (let f = j - order + 1; f <= j; f++) factor *= f;
    row.push(factor * t ** (j - order));
  }
  return row;
}
