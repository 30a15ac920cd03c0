import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { basis, support } from "../../src/kernel/index.js";
import { B } from "../../src/lecture/index.js";
import { controlPointsExercise as e, problemFor } from "../../src/exercises/index.js";
import { exerciseContract } from "./contract.js";

if (e.answer.type !== "typed") throw new Error("control-points-at-t is typed");
const form = e.answer;

describe("which control points act at t", () => {
  exerciseContract(e);

  it("asks on the spline of Properties; the answer is locality's points, less those whose support ends at t", () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 99999 }), (seed) => {
        const p = problemFor(e, seed);
        expect(p.knots).toEqual(B.knots);
        expect(p.degree).toBe(B.degree);
        expect(p.t).toBeGreaterThan(0);
        expect(p.t).toBeLessThan(4);
        const right = e.solve(p);
        // The kernel's weights are not zero exactly at the answer's points.
        const w = basis(p.knots, p.degree, p.t);
        expect(w.flatMap((v, j) => (v > 0 ? [j + 1] : []))).toEqual(right);
        // Locality: for β_i ≤ t < β_(i+1), p_(i−D+1) .. p_(i+1) can act, D + 1 of them ...
        const i = p.knots.filter((k) => k <= p.t).length;
        const rule = Array.from({ length: p.degree + 1 }, (_, k) => i - p.degree + 1 + k);
        expect(rule.filter((j) => !right.includes(j)).length).toBe(
          p.knots.includes(p.t) ? p.knots.filter((k) => k === p.t).length : 0,
        );
        // ... and the rest are the points whose support begins at t: they are 0 there.
        for (const j of rule.filter((x) => !right.includes(x))) expect(support(p.knots, p.degree, j - 1)[0]).toBe(p.t);
        expect(right.every((j) => rule.includes(j))).toBe(true);
      }),
    );
  });

  it("draws t on a knot now and then, and off the knots as halves, thirds or quarters", () => {
    const ts = Array.from({ length: 200 }, (_, s) => problemFor(e, s + 1).t);
    expect(ts.filter((t) => t === 1 || t === 2).length).toBeGreaterThan(20);
    for (const t of ts) expect([2, 3, 4].some((q) => Number.isInteger(Math.round(t * q * 1e9) / 1e9))).toBe(true);
  });

  const at = (t: number) => ({ knots: B.knots, degree: B.degree, t });
  const check = (t: number, text: string) => {
    const read = form.read(text);
    if (!read.ok) throw new Error(read.message);
    return e.check(at(t), read.value);
  };

  it("confirms the right points, with their weights", () => {
    expect(check(2.5, "4 5 6 7")).toEqual({
      correct: true,
      message: "Yes: β₆ ≤ 5/2 < β₇, so p₄ to p₇ act, with weights 0.281, 0.563, 0.141, 0.016.",
    });
    expect(check(1, "[2, 3, 4]")).toEqual({
      correct: true,
      message: "Yes: t = 1 is a knot, so only 3 points act: p₂ to p₄, with weights 0.250, 0.500, 0.250.",
    });
    expect(check(2.5, "p7 p6 p5 p4").correct).toBe(true);
  });

  it("names the typical mistakes: an index off by one, D points for D + 1, t on a knot", () => {
    expect(check(2.5, "3 4 5 6").message).toBe(
      "You have p₃ to p₆: 4 points, as many as act, but one too far to the left. Find the i with " +
        "βᵢ ≤ t < βᵢ₊₁ again, counting from β₁, a repeated knot each time: then pᵢ₋₂ to pᵢ₊₁ act.",
    );
    expect(check(2.5, "5 6 7").message).toBe(
      "You have 3 points; but between two knots D + 1 = 4 points act: for βᵢ ≤ t < βᵢ₊₁, the points " + "pᵢ₋₂ to pᵢ₊₁.",
    );
    expect(check(1, "2 3 4 5").message).toBe(
      "You have p₂ to p₅, locality's 4 points for a t just after 1. But t = 1 is a knot, and a basis function " +
        "is zero at the ends of its support: check where each of these supports begins and ends.",
    );
    expect(check(1, "1 2 3 4").message).toMatch(/^You have p₁ to p₄, locality's 4 points for a t just before 1\./);
    expect(check(2, "4 5 6").message).toBe(
      "p₆ does not act at t = 2: its basis function is positive only on (2, 4), and t = 2 is an end of it.",
    );
    expect(check(0.5, "1 2 3 5").message).toBe(
      "p₅ does not act at t = 1/2: its basis function is positive only on (1, 4). And some of the points that " +
        "act are missing.",
    );
    expect(check(0.5, "2 3").message).toBe(
      "Some of the points that act at t = 1/2 are missing: 4 act there. Look for every point whose support " +
        "contains t, not at its end.",
    );
    expect(check(3, "5 6 7 8").message).toBe("There is no p₈: this spline has 7 control points, p₁ to p₇.");
  });

  it("reads indices, with or without a p, and refuses what is not one", () => {
    expect(form.read("p_2, p3,4")).toEqual({ ok: true, value: [2, 3, 4] });
    expect(form.read("{1; 2}")).toEqual({ ok: true, value: [1, 2] });
    expect(form.read("2 3.5")).toEqual({
      ok: false,
      message: 'Entry 2 ("3.5") is not an index: give whole numbers, as 2 for p₂.',
    });
    expect(form.read("0 1").ok).toBe(false);
    expect(form.read("").ok).toBe(false);
    expect(form.read("q2").ok).toBe(false);
  });

  it("shows me Properties at its first step, at the problem's t, on its own control points", () => {
    expect(e.showMe(at(7 / 3))).toEqual({
      title: "Properties",
      step: 1,
      params: { t: "7/3" },
      label: "See them act on “Properties”",
    });
  });
});
