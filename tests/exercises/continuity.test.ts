import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { breakpoints, multiplicity } from "../../src/kernel/index.js";
import { continuityExercise as e, problemFor } from "../../src/exercises/index.js";
import { exerciseContract } from "./contract.js";

describe("the continuity at a breakpoint", () => {
  exerciseContract(e);

  it("asks about a breakpoint inside, whose continuity D − d the kernel gives; every k from 0 to D − 1 occurs", () => {
    const seen = new Set<string>();
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 99999 }), (seed) => {
        const p = problemFor(e, seed);
        const bp = breakpoints(p.knots, p.degree).find((b) => b.value === p.at);
        expect(bp).toBeDefined();
        expect(e.solve(p)).toBe(p.degree - multiplicity(p.knots, p.at));
        // The answer is unique: no other k is accepted.
        for (let k = -1; k <= p.degree + 1; k++) expect(e.check(p, k).correct).toBe(k === e.solve(p));
        seen.add(`${p.degree}:${e.solve(p)}`);
      }),
    );
    for (const D of [2, 3, 4]) for (let k = 0; k < D; k++) expect(seen).toContain(`${D}:${k}`);
  });

  it("names the typical mistakes: the multiplicity, another knot, the count of derivatives, C^D", () => {
    const p = { knots: [0, 0, 0, 1, 2, 2, 4, 4, 4], degree: 3, at: 2 };
    expect(e.check(p, 1)).toEqual({
      correct: true,
      message: "Yes: 2 occurs twice, and 3 − 2 = 1: the pieces meet C¹ there.",
    });
    expect(e.check(p, 2).message).toBe(
      "You have 2: that is how often 2 occurs, its multiplicity (the defect d). The continuity is what the defect " +
        "leaves of the degree D = 3.",
    );
    expect(e.check(p, 3).message).toBe(
      "You have C³: pieces of degree 3 that meet C³ or better are one polynomial, with no breakpoint at all. Each " +
        "time 2 occurs, one derivative less agrees there.",
    );
    const q = { knots: [0, 0, 0, 1, 1, 2, 2, 2, 3, 3, 3], degree: 3, at: 1 };
    expect(e.check(q, 0).message).toBe(
      "You have C⁰: that is the continuity at 2, another breakpoint. Look at the knot 1: how often does it occur?",
    );
    const r = { knots: [0, 0, 0, 1, 1, 1, 3, 3, 3], degree: 3, at: 1 };
    expect(e.check(r, 1).message).toBe(
      "You have 1: that is how many derivatives agree at 1, counting the values (the 0th) too. Cᵏ names the " +
        "highest derivative that agrees.",
    );
    expect(e.check(r, -1).message).toMatch(/^You have -1: the pieces always meet at least C⁰/);
    const s = { knots: [0, 0, 0, 0, 1, 3, 3, 3, 3], degree: 4, at: 1 };
    expect(e.check(s, 0).message).toBe(
      "You have C⁰; count again how often 1 occurs in β: each time it occurs, one derivative less of the pieces " +
        "agrees there, starting from C⁴.",
    );
  });

  it("reads k, or Cᵏ written as C1, C^1, C^{1} or C¹; nothing else", () => {
    const form = e.answer;
    if (form.type !== "typed") throw new Error("typed");
    const read = (text: string) => form.read(text);
    for (const text of ["1", " 1 ", "C1", "c1", "C^1", "C ^ 1", "C^{1}", "C¹"]) {
      expect(read(text), text).toEqual({ ok: true, value: 1 });
    }
    expect(read("C12")).toEqual({ ok: true, value: 12 });
    expect(read("1.5")).toEqual({
      ok: false,
      message: '"1.5" is not a continuity: type the k of Cᵏ, such as 5 or C5.',
    });
    expect(read("C")).toEqual({ ok: false, message: '"C" is not a continuity: type the k of Cᵏ, such as 5 or C5.' });
    expect(read("")).toEqual({ ok: false, message: "Type the continuity: type the k of Cᵏ, such as 5 or C5." });
    expect(read("D1").ok).toBe(false);
  });
});
