import { formatApart, formatNumber as fmt } from "./format.js";
import type { KnotProblem, SplineProblem } from "./problems.js";

/**
 * The numbers the kernel computes with. Every input inside these bounds gives finite values in every
 * function; `checkKnots` and `checkSpline` refuse the rest, each with a code and a plain message.
 *
 * - Knots lie within +-KNOT_LIMIT = 1e150. Then the domain width b_m - b_1 (at most 2e150), every
 *   difference of knots, every Greville sum of D knots and every product of two knots are finite.
 * - Control-point coordinates lie within +-COORDINATE_LIMIT = 1e150. Every value, basis function,
 *   inserted point, blossom and Bezier point is a convex combination of them, and `evaluateMany`'s
 *   power-form coefficients are at most 4^6 times as large: all far from overflow.
 * - The domain is at least MIN_DOMAIN_WIDTH = 1e-300 wide (above the denormal numbers, which start
 *   at 2.2e-308, so that 1 / (b_m - b_1) is finite and parameters across the domain can be told
 *   apart). Knots inside the domain may lie as close together as floating point allows: inserting a
 *   knot next to another must stay possible, and every algorithm divides a difference of knots by a
 *   difference of knots that contains it, which gives a number in [0, 1] however close they are.
 *
 * Derivatives and pieces written in powers of t are the exception: across a knot span of width h
 * the q-th derivative can reach |p| (2D / h)^q, and a piece in powers of t has coefficients up to
 * |p| (2 |t| / h)^D, beyond floating point for close knots or large t whatever the bounds. So
 * `derivativeAt`, `polynomialPieces`, `countDimension` and `monomialDerivativeRow` check their
 * result once per call and refuse, with code "not-representable", what floating point cannot hold.
 */
export const KNOT_LIMIT = 1e150;
export const COORDINATE_LIMIT = 1e150;
export const MIN_DOMAIN_WIDTH = 1e-300;

const BEYOND = "beyond floating point (larger than 1.8e308)";

/** Knot i (0-based) is a finite number outside [-KNOT_LIMIT, KNOT_LIMIT]. */
export function knotOutOfRange(i: number, x: number): KnotProblem {
  return {
    code: "out-of-range",
    index: i,
    message: `Knots must lie between ${fmt(-KNOT_LIMIT)} and ${fmt(KNOT_LIMIT)}; knot ${i + 1} is ${fmt(x)}.`,
  };
}

/** The domain [a, b] is narrower than MIN_DOMAIN_WIDTH; `index` is where b first occurs. */
export function domainTooNarrow(index: number, a: number, b: number): KnotProblem {
  return {
    code: "too-close",
    index,
    message:
      `The knots ${formatApart(a, [b])} and ${formatApart(b, [a])} are too close to tell apart in floating ` +
      `point: the first and the last knot must lie at least ${fmt(MIN_DOMAIN_WIDTH)} apart.`,
  };
}

/** Why coordinate c of control point i (both 0-based) cannot be used, or null when it can. */
export function coordinateProblem(i: number, c: number, x: unknown): SplineProblem | null {
  if (typeof x !== "number" || !Number.isFinite(x)) {
    return {
      code: "point-not-finite",
      index: i,
      message: `Coordinate ${c + 1} of control point ${i + 1} is ${fmt(x)}; it must be a finite number.`,
    };
  }
  if (x > COORDINATE_LIMIT || x < -COORDINATE_LIMIT) {
    return {
      code: "point-out-of-range",
      index: i,
      message:
        `Coordinates must lie between ${fmt(-COORDINATE_LIMIT)} and ${fmt(COORDINATE_LIMIT)}; ` +
        `coordinate ${c + 1} of control point ${i + 1} is ${fmt(x)}.`,
    };
  }
  return null;
}

/** "1st", "2nd", "3rd", "4th", ... */
function ordinal(k: number): string {
  const tens = k % 100;
  if (tens >= 11 && tens <= 13) return `${k}th`;
  return `${k}${["th", "st", "nd", "rd"][k % 10] ?? "th"}`;
}

/** The refusals of a result that floating point cannot hold (code "not-representable"). */
export const notRepresentable = {
  derivative(order: number, t: number): SplineProblem {
    return {
      code: "not-representable",
      index: null,
      message:
        `The ${ordinal(order)} derivative at t = ${fmt(t)} is ${BEYOND}: the knots near t lie too close ` +
        "together for the size of the control points.",
    };
  },
  piece(a: number, b: number): SplineProblem {
    return {
      code: "not-representable",
      index: null,
      message:
        `Written in powers of t, the piece on [${formatApart(a, [b])}, ${formatApart(b, [a])}] has coefficients ` +
        "that floating point cannot hold (beyond 1.8e308, or below 2.2e-308 where they still matter); " +
        "toBezier gives the same piece as Bezier points, which stay finite.",
    };
  },
  relations(at: number): SplineProblem {
    return {
      code: "not-representable",
      index: null,
      message:
        `Written in powers of t, the relations at the breakpoint ${fmt(at)} have coefficients ${BEYOND}; ` +
        "counting the dimension this way needs breakpoints of moderate size.",
    };
  },
  monomial(order: number, degree: number, t: number): SplineProblem {
    return {
      code: "not-representable",
      index: null,
      message: `The derivatives of order ${fmt(order)} of 1, t, ..., t^${fmt(degree)} at t = ${fmt(t)} are ${BEYOND}.`,
    };
  },
};
