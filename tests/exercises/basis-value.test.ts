import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { basis, deBoorTable, evaluate, support } from "../../src/kernel/index.js";
import { toFraction } from "../../src/figures/fraction.js";
import { functionSpline } from "../../src/lecture/index.js";
import { basisValueExercise as e, problemFor } from "../../src/exercises/index.js";
import { exerciseContract } from "./contract.js";

if (e.answer.type !== "typed") throw new Error("basis-value is typed");
const form = e.answer;

describe("the value of a basis function", () => {
  exerciseContract(e);

  it("asks a small knot vector at a half; the answer is the spline of a unit polygon, a fraction", () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 99999 }), (seed) => {
        const p = problemFor(e, seed);
        const n = p.knots.length - p.degree + 1;
        expect(p.i).toBeGreaterThanOrEqual(0);
        expect(p.i).toBeLessThan(n);
        expect(Number.isInteger(p.t * 2)).toBe(true);
        expect(p.knots.length).toBeLessThanOrEqual(9);
        const unit = Array.from({ length: n }, (_, j) => (j === p.i ? 1 : 0));
        // The unique answer: f_i(t) is the unit polygon's spline at t, by de Boor's table as by evaluate.
        const value = e.solve(p).value;
        expect(value).toBe(basis(p.knots, p.degree, p.t)[p.i]);
        expect(Math.abs(evaluate(functionSpline(p, unit), p.t)[0]! - value)).toBeLessThan(1e-12);
        expect(Math.abs(deBoorTable(functionSpline(p, unit), p.t).value[0]! - value)).toBeLessThan(1e-12);
        // Written exactly, as a fraction a student can write: a denominator of 64 at most.
        expect(form.write(e.solve(p))).toMatch(/^\d+(\/\d{1,2})?$/);
        expect(toFraction(value, 64)).not.toBeNull();
      }),
    );
  });

  it("asks mostly inside the support, sometimes outside it, where the answer is 0", () => {
    const ps = Array.from({ length: 300 }, (_, s) => problemFor(e, s + 1));
    const zero = ps.filter((p) => e.solve(p).value === 0);
    expect(zero.length).toBeGreaterThan(10);
    expect(zero.length).toBeLessThan(90);
    for (const p of zero) {
      const [a, b] = support(p.knots, p.degree, p.i);
      expect(p.t <= a || p.t >= b).toBe(true);
    }
  });

  // [0,0,1,3,3], D = 2: f₁(1/2) = 2/3 (its neighbours: f₀ = 1/4, f₂ = 1/12).
  const p = { knots: [0, 0, 1, 3, 3], degree: 2, i: 1, t: 0.5 };
  const check = (text: string, q = p) => {
    const read = form.read(text);
    if (!read.ok) throw new Error(read.message);
    return e.check(q, read.value);
  };

  it("accepts the value as a fraction or as a decimal rounded to two decimals or more", () => {
    expect(check("2/3")).toEqual({ correct: true, message: "Yes: f₁(1/2) = 2/3." });
    expect(check("0.67").correct).toBe(true);
    expect(check("0.6667").correct).toBe(true);
    expect(check("0.66").correct).toBe(false);
    expect(check("0.7").message).toBe(
      "0.7 is 2/3 rounded to one decimal: give it as a fraction, or with two decimals or more.",
    );
  });

  it("names the typical mistakes: the neighbour's value, a weight from the wrong side, the support", () => {
    expect(check("1/4").message).toBe(
      "You have 1/4: that is f₀(1/2), the basis function before f₁. They are numbered from f₀, the basis " +
        "function of p₁: f₁ has its control value 1 in place 2.",
    );
    expect(check("1/12").message).toMatch(/^You have 1\/12: that is f₂\(1\/2\), the basis function after f₁\./);
    // By hand: 0, 1, 0 act; inserting 1/2 with the weights swapped gives 1/2 and 1/6, then 1/4 + 1/12 = 1/3.
    const table = deBoorTable(functionSpline(p, [0, 1, 0, 0]), 0.5);
    expect(table.columns.map((c) => c.length)).toEqual([3, 2, 1]);
    expect(check("1/3").message).toBe(
      "You have 1/3: a weight taken from the wrong side. Each new value is (1 − w) · left + w · right, where " +
        "w is how far the new abscissa lies from the left one towards the right one: the nearer it is to the " +
        "right one, the more the right value counts.",
    );
    expect(check("0").message).toBe(
      "You have 0, but f₁ is not zero at t = 1/2: t lies inside its support (0, 3), where it is positive.",
    );
    expect(check("3/2").message).toBe(
      "You have 3/2, but the values of a basis function lie between 0 and 1: they are never negative, and at " +
        "each t they sum to 1.",
    );
    expect(check("1/2").message).toBe(
      "You have 1/2, not f₁(1/2). Evaluate the spline of the control values [0, 1, 0, 0] at t = 1/2, inserting " +
        "t until it occurs D = 2 times.",
    );
    const outside = { ...p, i: 0, t: 2 };
    expect(check("0", outside).correct).toBe(true);
    expect(check("1/4", outside).message).toBe(
      "You have 1/4. Look first at where f₀ is not zero, its support, and at where t = 2 lies: a basis function " +
        "is zero outside its support and at its ends.",
    );
  });

  it("works the solution as de Boor's table on the unit polygon, with the kernel's weights", () => {
    expect(e.solution(p)).toEqual([
      "$f_{1}$ is the spline whose control values are $[0, 1, 0, 0]$: 1 in place 2.",
      "At $t = \\tfrac{1}{2}$ the values that act are those of $p_{1}$, $p_{2}$, $p_{3}$: $0, 1, 0$.",
      "Insertion 1 of $t$: $\\tfrac{1}{2} \\cdot 0 + \\tfrac{1}{2} \\cdot 1 = \\tfrac{1}{2}$; " +
        "$\\tfrac{5}{6} \\cdot 1 + \\tfrac{1}{6} \\cdot 0 = \\tfrac{5}{6}$.",
      "Insertion 2 of $t$: $\\tfrac{1}{2} \\cdot \\tfrac{1}{2} + \\tfrac{1}{2} \\cdot \\tfrac{5}{6} = \\tfrac{2}{3}$.",
      "So $f_{1}(\\tfrac{1}{2}) = \\tfrac{2}{3}$.",
    ]);
  });

  it("reads one number", () => {
    expect(form.read(" 3/8 ")).toMatchObject({ ok: true, value: { value: 0.375 } });
    expect(form.read("3/8 1/2").ok).toBe(false);
    expect(form.read("").ok).toBe(false);
  });
});
