import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { insertKnot } from "../../src/kernel/index.js";
import { insertWeightsExercise as e, problemFor } from "../../src/exercises/index.js";
import { O, O_VALUES, functionSpline } from "../../src/lecture/index.js";
import { exerciseContract } from "./contract.js";

const read = (text: string) => {
  if (e.answer.type !== "typed") throw new Error("typed");
  const r = e.answer.read(text);
  if (!r.ok) throw new Error(r.message);
  return r.value;
};
const says = (t: number, text: string) => e.check({ t }, read(text));

describe("the weights of inserting t", () => {
  exerciseContract(e);

  it("draws a t that O takes, and the weights are unique: each rebuilds its new abscissa from two old ones", () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 99999 }), (seed) => {
        const p = problemFor(e, seed);
        const ins = insertKnot(functionSpline(O, O_VALUES), p.t);
        const mixed = ins.weights.filter((w) => w.left !== w.right);
        const ws = e.solve(p).map((w) => w.value);
        expect(ws).toEqual(mixed.map((w) => w.weight));
        // η = (1 − w) ξ_left + w ξ_right, with ξ_left < ξ_right: one w, strictly inside (0, 1].
        mixed.forEach((w, i) => {
          const [l, r] = [ins.grevilleBefore[w.left]!, ins.grevilleBefore[w.right]!];
          expect(l).toBeLessThan(r);
          expect((1 - ws[i]!) * l + ws[i]! * r).toBeCloseTo(w.eta, 12);
          expect(ws[i]).toBeGreaterThan(0);
          expect(ws[i]).toBeLessThanOrEqual(1);
        });
        // Fractions a student writes: denominators of at most 12.
        for (const w of e.solve(p)) expect(w.text).toMatch(/^\d+(\/([2-9]|1[0-2]))?$/);
      }),
    );
  });

  it("names the mistake: the other side, t in place of η, a weight out of [0, 1], a miscount", () => {
    expect(says(0.5, "1/4 1/8 1/8")).toEqual({
      correct: true,
      message: "Yes: w₂ = 1/4, w₃ = 1/8, w₄ = 1/8; each η lies that far along from its left ξ to its right one.",
    });
    expect(says(0.5, "0.25, 0.125, 0.13").correct).toBe(true);
    expect(says(0.5, "3/4 7/8 7/8").message).toBe(
      "These are the weights of the other side, 1 − w. Each w is the share of the right-hand old point: how far " +
        "the new abscissa η lies from the left ξ toward the right one.",
    );
    expect(says(0.5, "1/4 7/8 1/8").message).toBe(
      "For w₃ you have 7/8, the share of p₂, the left-hand point. w₃ is the share of p₃: how far η₃ lies along " +
        "the way from ξ₂ = 2/3 to ξ₃ = 2.",
    );
    // t = 1/2 placed between ξ₂ = 2/3 and ξ₃ = 2: (1/2 − 2/3) / (4/3) = −1/8.
    expect(says(0.5, "1/4 -1/8 1/8").message).toBe(
      "For w₃ you placed t = 1/2 on the way from ξ₂ = 2/3 to ξ₃ = 2. It is the new abscissa η₃ that lies there: " +
        "the average of knots 3 to 5 of A.",
    );
    expect(says(0.5, "1/4 3/2 1/8").message).toBe(
      "w₃ = 3/2 is not between 0 and 1: η₃ lies between ξ₂ and ξ₃, so its weight is a fraction of the way from " +
        "ξ₂ = 2/3 to ξ₃ = 2.",
    );
    expect(says(0.5, "1/4 1/3 1/8").message).toBe(
      "w₃ is not 1/3: work out η₃ (the average of knots 3 to 5 of A), then how far along it lies from ξ₂ = 2/3 " +
        "to ξ₃ = 2.",
    );
    expect(says(0.5, "0.3 1/8 1/8").message).toBe(
      "0.3 for w₂ is rounded to one decimal: give it as a fraction, or with two decimals or more.",
    );
    // At 2, already a knot: two new points combine, the third is the old p₄.
    expect(says(2, "1/2 1/2").correct).toBe(true);
    expect(says(2, "1/2 1/2 0").message).toBe(
      "You typed 3 weights; type 2, one for each of q₃ and q₄, in that order. The other new points are old " +
        "points: they need no weight.",
    );
  });

  it("reads a list of fractions or decimals, in brackets or not, and opens The Knot Insertion at this t", () => {
    if (e.answer.type !== "typed") throw new Error("typed");
    expect(e.answer.read("[1/4, 1/8, 1/8]").ok).toBe(true);
    expect(e.answer.read("").ok).toBe(false);
    expect(e.answer.read("1/4 x 1/8").ok).toBe(false);
    expect(e.showMe({ t: 1 / 3 })).toEqual({
      title: "The Knot Insertion",
      step: 3,
      params: { t: "1/3" },
      label: "Show me the weights",
    });
  });
});
