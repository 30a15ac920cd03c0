/**
 * The lecture's knot vectors, in its convention (ends of multiplicity D). Every slide that uses
 * one takes it from here. The lecture lists them on its page 8.
 */
export interface NamedKnots {
  readonly name: string;
  readonly knots: readonly number[];
  readonly degree: number;
}

/** S: the Bézier knot vector of degree 3. */
export const S: NamedKnots = { name: "S", knots: [0, 0, 0, 1, 1, 1], degree: 3 };
/** O: one breakpoint, 2, of defect 1. */
export const O: NamedKnots = { name: "O", knots: [0, 0, 0, 2, 4, 4, 4], degree: 3 };
/** A: O with 2 inserted once more (defect 2 at 2). */
export const A: NamedKnots = { name: "A", knots: [0, 0, 0, 2, 2, 4, 4, 4], degree: 3 };
/** B: A with 1 inserted (defect 1 at 1, defect 2 at 2). */
export const B: NamedKnots = { name: "B", knots: [0, 0, 0, 1, 2, 2, 4, 4, 4], degree: 3 };
/** "D" as the lecture prints it: it breaks the lecture's own rules, and the checker says so. */
export const D_AS_PRINTED: NamedKnots = { name: "D (as printed)", knots: [0, 0, 0, 1, 2, 2, 3, 4, 4], degree: 3 };
/** The small example of page 9: degree 2 on [0, 2], defect 1 at 1. */
export const SMALL: NamedKnots = { name: "[0,0,1,2,2]", knots: [0, 0, 1, 2, 2], degree: 2 };

/** The examples of page 8, in the lecture's order. */
export const EXAMPLES: readonly NamedKnots[] = [S, O, A, B, D_AS_PRINTED];
/** The examples that keep the lecture's rules (all but D as printed): those a knot field offers. */
export const VALID_EXAMPLES: readonly NamedKnots[] = EXAMPLES.filter((e) => e !== D_AS_PRINTED);

/**
 * The knots of `bigger` that `smaller` lacks (as a multiset, in the order of `bigger`), or null if
 * `smaller` is not inside it: A is O with [2] added, B is A with [1] added.
 */
export function addedKnots(smaller: readonly number[], bigger: readonly number[]): number[] | null {
  const rest = [...bigger];
  for (const k of smaller) {
    const i = rest.indexOf(k);
    if (i < 0) return null;
    rest.splice(i, 1);
  }
  return rest;
}

/** The Bézier knot vector of degree n in the lecture's convention: [0 (n times), 1 (n times)]. */
export function bezierKnots(n: number): number[] {
  return [...Array<number>(n).fill(0), ...Array<number>(n).fill(1)];
}
