import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { countDimension, dimension } from "../../src/kernel/index.js";
import { dimensionExercise as e, problemFor } from "../../src/exercises/index.js";
import { exerciseContract } from "./contract.js";

describe("the dimension of V(β)", () => {
  exerciseContract(e);

  it("asks for a knot vector of the lecture's form, whose count the kernel agrees with piece by piece", () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 99999 }), (seed) => {
        const p = problemFor(e, seed);
        const count = countDimension(p.knots, p.degree);
        expect(e.solve(p)).toBe(dimension(p.knots, p.degree));
        expect(count.dimension).toBe(p.knots.length - p.degree + 1);
      }),
    );
  });

  it("says which junction was miscounted, and recognizes counting the knots or all the coefficients", () => {
    const p = { knots: [0, 0, 0, 1, 2, 2, 4, 4, 4], degree: 3 };
    expect(e.check(p, 7)).toEqual({ correct: true, message: "Yes: 9 − 3 + 1 = 7." });
    expect(e.check(p, 6).message).toBe(
      "You have 6; count the junction relations again: the knot 2 has multiplicity 2, so only derivatives 0 to 1 " +
        "agree there: 2 relations, and it leaves 2 free.",
    );
    expect(e.check(p, 9).message).toMatch(/^You have 9, the number of knots\./);
    expect(e.check(p, 12).message).toMatch(/^You have 12: that is every coefficient of the 3 pieces, 3 · 4/);
  });

  it("reads a whole number only", () => {
    if (e.answer.type !== "typed") throw new Error("typed");
    expect(e.answer.read(" 7 ")).toEqual({ ok: true, value: 7 });
    expect(e.answer.read("7.5").ok).toBe(false);
    expect(e.answer.read("").ok).toBe(false);
  });
});
