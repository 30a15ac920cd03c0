import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { deBoorTable, evaluate } from "../../src/kernel/index.js";
import { deBoorValueExercise as e, problemFor } from "../../src/exercises/index.js";
import { B, B_VALUES, functionSpline } from "../../src/lecture/index.js";
import { exerciseContract } from "./contract.js";

const spline = functionSpline(B, B_VALUES);
const says = (t: number, text: string) => {
  if (e.answer.type !== "typed") throw new Error("typed");
  const r = e.answer.read(text);
  if (!r.ok) throw new Error(r.message);
  return e.check({ t }, r.value);
};

describe("f(t) by de Boor", () => {
  exerciseContract(e);

  it("is the tip of the kernel's de Boor table, the value of f at t, for a t inside B", () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 99999 }), (seed) => {
        const p = problemFor(e, seed);
        const v = e.solve(p).value;
        expect(v).toBeCloseTo(evaluate(spline, p.t)[0]!, 12);
        expect(v).toBe(deBoorTable(spline, p.t).value[0]);
        expect(p.t > 0 && p.t < 4 && Number.isInteger(4 * p.t)).toBe(true);
      }),
    );
  });

  it("names the mistake: too coarse, outside the values, a control value, a step short, a slip", () => {
    // At 1/2: column 0 is 0.4, 2.2, 0.6, 2.9; then 1.3, 1.8, 1.175; then 1.55, 1.64375; f(1/2) = 1.596875.
    expect(says(0.5, "1.5969")).toEqual({
      correct: true,
      message: "Yes: f(1/2) = 1.5969 (to 4 decimals), the last point of de Boor's table.",
    });
    expect(says(0.5, "1.60").correct).toBe(true);
    expect(says(0.5, "511/320").correct).toBe(true);
    expect(says(0.5, "1.6").message).toBe(
      "1.6 is f(1/2) rounded to one decimal: give it with two decimals or more, or as a fraction.",
    );
    expect(says(0.5, "3").message).toBe(
      "3 cannot be f(1/2): f(t) is a convex combination of the control values that play a role at t (p₁ to p₄), " +
        "so it lies between the smallest and the largest of them, 0.4 and 2.9.",
    );
    expect(says(0.5, "2.2").message).toBe(
      "You have 2.2, the control value p₂. f(t) is a control value only where t occurs D = 3 times; 1/2 occurs " +
        "nowhere in B: insert it until it occurs 3 times, then read f(t) off.",
    );
    expect(says(0.5, "1.55").message).toBe(
      "You have p₃² = 1.55, a point after 2 insertions of t. Insert t again, until one point is left: that one " +
        "is f(t).",
    );
    expect(says(0.5, "1.59").message).toBe(
      "1.59 is f(1/2) cut off after 2 decimals: round the last one (1.60), or give it as a fraction.",
    );
    expect(says(0.5, "1.58").message).toBe(
      "Close, but 1.58 is not f(1/2) correctly rounded: a slip, or rounding too early. Keep three or four " +
        "decimals in the steps (or work with fractions), and round only at the end.",
    );
    expect(says(0.5, "0.9").message).toBe(
      "That is not f(1/2). Start from the 4 control values that play a role at t, p₁ to p₄, and insert t 3 " +
        "times: each insertion makes one point fewer, until one is left.",
    );
  });

  it("recognizes the control polygon's height at t, and every weight on the wrong side", () => {
    // At 3/4 the polygon runs from (1/3, 2.2) to (1, 0.6): 2.2 − 5/8 · 1.6 = 1.2.
    expect(says(0.75, "1.2").message).toBe(
      "1.2 is the height of the control polygon at t, not of the curve: the curve runs near its polygon, not on " +
        "it. Insert t until it occurs D = 3 times; then the polygon passes through f(t).",
    );
    // The table with each weight a taken for the left point: a·left + (1 − a)·right.
    const table = deBoorTable(spline, 0.75);
    let column = table.columns[0]!.map((c) => c.point[0]!);
    for (const cells of table.columns.slice(1)) {
      const before = column;
      column = cells.map((c) => c.from!.weight * before[c.from!.left]! + (1 - c.from!.weight) * before[c.from!.right]!);
    }
    expect(Math.abs(column[0]! - table.value[0]!)).toBeGreaterThan(0.05);
    expect(says(0.75, column[0]!.toFixed(3)).message).toMatch(/^It looks as if each weight went to the wrong side\./);
  });

  it("reads a number, and opens de Boor's table at this t, at its tip", () => {
    if (e.answer.type !== "typed") throw new Error("typed");
    expect(e.answer.read("1.25").ok).toBe(true);
    expect(e.answer.read("1.2.5").ok).toBe(false);
    expect(e.showMe({ t: 2.25 })).toEqual({
      title: "de Boor's Triangular Table",
      step: 4,
      params: { t: "9/4" },
      label: "Show me the table",
    });
  });
});
