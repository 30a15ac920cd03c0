import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { breakpoints, checkKnots } from "../../src/kernel/index.js";
import { knotVectorExercise as e, problemFor, seeded } from "../../src/exercises/index.js";
import { describedSpace, knotsOf, type SpaceProblem } from "../../src/exercises/kinds/knotVector.js";
import { randomKnots } from "../../src/exercises/problems.js";
import { exerciseContract } from "./contract.js";

/** Valid knot vectors of the lecture's form, halves too, drawn from a seed. */
const vectors = fc
  .tuple(fc.integer({ min: 1, max: 99999 }), fc.boolean())
  .map(([seed, halves]) => randomKnots(seeded(seed, "vector"), { degrees: [1, 2, 3, 4], interior: [0, 4], halves }));

describe("the knot vector of a described space", () => {
  exerciseContract(e);

  it("asks a space the kernel reads back from its knot vector: the description is the problem", () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 99999 }), (seed) => {
        const p = problemFor(e, seed);
        const knots = e.solve(p);
        expect(checkKnots(knots, p.degree)).toEqual([]);
        expect(describedSpace(knots, p.degree)).toEqual(p);
        expect(p.breaks.length).toBeGreaterThan(0);
      }),
    );
  });

  it("has one answer: the degree, the ends and the continuities determine the knot vector", () => {
    fc.assert(
      fc.property(vectors, ({ knots, degree }) => {
        expect(knotsOf(describedSpace(knots, degree))).toEqual(knots);
      }),
    );
    // Any other knot vector of the same degree is refused: it describes another space.
    fc.assert(
      fc.property(vectors, vectors, (v, w) => {
        const p = describedSpace(v.knots, v.degree);
        const same = JSON.stringify(v.knots) === JSON.stringify(w.knots);
        expect(e.check(p, [...w.knots]).correct).toBe(same);
      }),
    );
  });

  // Cubics on [0, 5], C² at 1, C⁰ at 2, C¹ at 4: β = [0,0,0,1,2,2,2,4,4,5,5,5].
  const p: SpaceProblem = {
    degree: 3,
    domain: [0, 5],
    breaks: [
      { at: 1, continuity: 2 },
      { at: 2, continuity: 0 },
      { at: 4, continuity: 1 },
    ],
  };
  const message = (knots: number[]) => e.check(p, knots).message;

  it("confirms the right vector, and says which feature of a wrong one differs", () => {
    expect(e.solve(p)).toEqual([0, 0, 0, 1, 2, 2, 2, 4, 4, 5, 5, 5]);
    expect(e.check(p, [0, 0, 0, 1, 2, 2, 2, 4, 4, 5, 5, 5])).toEqual({
      correct: true,
      message: "Yes: 0 and 5 three times each, and inside 1 once (C²), 2 three times (C⁰) and 4 twice (C¹).",
    });
    expect(message([0, 0, 0, 1, 2, 2, 4, 4, 5, 5, 5])).toBe(
      "At 2 your vector is C¹ (multiplicity 2), the space asks C⁰: the knot 2 must occur three times.",
    );
    // A knot written k times for Cᵏ.
    expect(message([0, 0, 0, 1, 1, 2, 2, 2, 4, 4, 5, 5, 5])).toBe(
      "At 1 your vector is C¹ (multiplicity 2), the space asks C²: the knot 1 must occur once (d = D − k, not k).",
    );
    expect(message([0, 0, 0, 2, 2, 2, 4, 4, 5, 5, 5])).toBe(
      "Your vector has no knot 1 inside, yet the pieces meet there (C²): the knot 1 must occur once.",
    );
    expect(message([0, 0, 0, 1, 2, 2, 2, 3, 4, 4, 5, 5, 5])).toBe(
      "Your vector has a breakpoint at 3, where the space has none: the pieces join there only if 3 is a knot. " +
        "Take it out.",
    );
    expect(message([1, 1, 1, 2, 2, 2, 4, 4, 5, 5, 5])).toBe(
      "Your vector starts at 1; the splines live on [0, 5], so it starts with 0, three times.",
    );
    expect(message([0, 0, 0, 1, 2, 2, 2, 4, 4, 6, 6, 6])).toBe(
      "Your vector ends at 6; the splines live on [0, 5], so it ends with 5, three times.",
    );
  });

  it("recognizes the books' convention (each end D + 1 times), and says why a list is no knot vector", () => {
    expect(message([0, 0, 0, 0, 1, 2, 2, 2, 4, 4, 5, 5, 5, 5])).toBe(
      "Your vector has 0 four times at the start: in the lecture each end occurs D = 3 times, not D + 1.",
    );
    expect(message([0, 0, 0, 1, 2, 2, 2, 4, 4, 5, 5, 5, 5])).toMatch(/^Your vector has 5 four times at the end:/);
    expect(message([0, 0, 0, 2, 1, 2, 2, 4, 4, 5, 5, 5])).toBe(
      "That is not a knot vector of degree 3: knot 5 (1) is smaller than knot 4 (2); knots must never decrease.",
    );
    expect(message([0, 0, 1, 2, 2, 2, 4, 4, 5, 5, 5])).toBe(
      "That is not a knot vector of degree 3: the first knot (0) occurs twice; a degree-3 knot vector starts " +
        "with it exactly 3 times.",
    );
    expect(e.check(p, []).correct).toBe(false);
  });

  it("reads a list of knots, with or without brackets, fractions and decimals", () => {
    if (e.answer.type !== "typed") throw new Error("typed");
    expect(e.answer.read("[0, 0, 1/2, 1 1]")).toEqual({ ok: true, value: [0, 0, 0.5, 1, 1] });
    expect(e.answer.read("0;0;0.5;1;1")).toEqual({ ok: true, value: [0, 0, 0.5, 1, 1] });
    expect(e.answer.read("0 0 a 1")).toEqual({ ok: false, message: 'Entry 3 ("a") is not a number.' });
    expect(e.answer.read(" ").ok).toBe(false);
    expect(e.answer.write([0, 0, 0.5, 1, 1])).toBe("0, 0, 1/2, 1, 1");
    expect(breakpoints(e.solve(p), 3).map((b) => b.continuity)).toEqual([2, 0, 1]);
  });
});
