import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { greville } from "../../src/kernel/index.js";
import { grevilleExercise as e, problemFor } from "../../src/exercises/index.js";
import { exerciseContract } from "./contract.js";

if (e.answer.type !== "typed") throw new Error("greville is typed");
const form = e.answer;

describe("the Greville abscissae Gr(β)", () => {
  exerciseContract(e);

  it("asks a knot vector small enough to average by hand; the kernel's Gr has m − D + 1 numbers", () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 99999 }), (seed) => {
        const p = problemFor(e, seed);
        const xi = e.solve(p).map((t) => t.value);
        expect(xi).toEqual(greville(p.knots, p.degree));
        expect(xi.length).toBe(p.knots.length - p.degree + 1);
        expect(xi.length).toBeLessThanOrEqual(9);
        expect([2, 3]).toContain(p.degree);
        // Fractions with the denominator D at most: the kernel's answer is written exactly.
        expect(form.write(e.solve(p))).toMatch(/^-?\d+(\/[23])?(, -?\d+(\/[23])?)*$/);
      }),
    );
  });

  // O = [0,0,0,2,4,4,4], D = 3: Gr(O) = {0, 2/3, 2, 10/3, 4}.
  const p = { knots: [0, 0, 0, 2, 4, 4, 4], degree: 3 };
  const verdict = (text: string) => {
    const read = form.read(text);
    if (!read.ok) throw new Error(read.message);
    return e.check(p, read.value);
  };
  const message = (text: string) => verdict(text).message;
  const count = "There must be m − D + 1 = 7 − 3 + 1 = 5 of them, one per window of 3 consecutive knots.";

  it("accepts Gr(O) as fractions or as decimals rounded correctly to two or more decimals", () => {
    expect(verdict("0, 2/3, 2, 10/3, 4")).toEqual({
      correct: true,
      message: "Yes: the 5 averages of 3 consecutive knots, from 0 to 4.",
    });
    expect(verdict("{0; 0.67; 2; 3.333; 4}").correct).toBe(true);
    expect(verdict("0 0.66 2 3.33 4").correct).toBe(false);
    expect(message("0, 0.7, 2, 3.3, 4")).toBe(
      "ξ₂: 0.7 is 2/3 rounded to one decimal: give it as a fraction, or with two decimals or more.",
    );
  });

  it("names the typical mistakes, and how many abscissae there must be", () => {
    expect(message("1/2, 3/2, 5/2, 7/2")).toBe(
      `You have averaged D + 1 = 4 knots at a time; each ξ averages D = 3. ${count}`,
    );
    expect(message("2/3, 2, 10/3, 4")).toBe(
      `You have started at the second window: ξ₁ averages the first 3 knots, β₁, β₂ and β₃ (0, 0 and 0). ${count}`,
    );
    expect(message("0, 2/3, 2, 10/3")).toBe(
      "You have stopped one window early: the last one, ξ₅, averages the last 3 knots, β₅, β₆ and β₇ " +
        `(4, 4 and 4). ${count}`,
    );
    expect(message("0, 2/3, 2, 10/3, 4, 4")).toBe(`You have 6 numbers. ${count}`);
    expect(message("0 0 0 2 4 4 4")).toBe(
      `You have written the knots themselves; each ξ averages 3 consecutive knots. ${count}`,
    );
    expect(message("0 0 1 3 4 4")).toBe(`You have averaged D − 1 = 2 knots at a time; each ξ averages D = 3. ${count}`);
    expect(message("0, 2, 6, 10, 12")).toBe(
      "You have added the 3 knots of each window: divide each sum by D = 3, for their average.",
    );
    expect(message("0, 2, 2/3, 10/3, 4")).toBe(
      "Those are the right numbers, but not in order: ξ₁ is the first window's, ξ₅ the last's.",
    );
    expect(message("0, 2/3, 3, 10/3, 4")).toBe(
      "Your ξ₃ = 3 is not right: it averages β₃, β₄ and β₅ (0, 2 and 4). Look at that window again.",
    );
  });

  it("reads a list of numbers, and refuses what is not one", () => {
    expect(form.read("[0, 2/3, 2]").ok).toBe(true);
    expect(form.read("0, 2/3, two")).toEqual({ ok: false, message: 'Entry 3 ("two") is not a number.' });
    expect(form.read("").ok).toBe(false);
    expect(form.write(e.solve(p))).toBe("0, 2/3, 2, 10/3, 4");
  });
});
