import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { basis, support } from "../../src/kernel/index.js";
import { basisSupportExercise as e, problemFor } from "../../src/exercises/index.js";
import { exerciseContract } from "./contract.js";

if (e.answer.type !== "typed") throw new Error("basis-support is typed");
const form = e.answer;

describe("the support of a basis function", () => {
  exerciseContract(e);

  it("has one answer: f_i is positive inside it and zero outside it, at the kernel's samples", () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 99999 }), (seed) => {
        const p = problemFor(e, seed);
        const [a, b] = e.solve(p);
        expect([a, b]).toEqual(support(p.knots, p.degree, p.i));
        expect(p.knots).toContain(a);
        expect(p.knots).toContain(b);
        const [lo, hi] = [p.knots[0]!, p.knots[p.knots.length - 1]!];
        for (let k = 0; k <= 64; k++) {
          const t = lo + ((hi - lo) * k) / 64;
          const v = basis(p.knots, p.degree, t)[p.i]!;
          if (t > a! && t < b!) expect(v).toBeGreaterThan(0);
          else if (t < a! || t > b!) expect(v).toBe(0);
        }
      }),
    );
  });

  // B = [0,0,0,1,2,2,4,4,4], D = 3: f₄ belongs to p₅ and lives on [β₄, β₈] = [1, 4].
  const p = { knots: [0, 0, 0, 1, 2, 2, 4, 4, 4], degree: 3, i: 4 };
  const check = (text: string, q = p) => {
    const read = form.read(text);
    if (!read.ok) throw new Error(read.message);
    return e.check(q, read.value);
  };
  const rule =
    "fᵢ is zero outside [βᵢ, βᵢ₊₄], here with i = 4, D = 3: count the knots from β₁, a repeated knot each " +
    "time (past an end, take the end knot).";

  it("confirms the support", () => {
    expect(check("1 4")).toEqual({ correct: true, message: "Yes: f₄ is positive on (1, 4) and zero elsewhere." });
    expect(check("[1, 4]").correct).toBe(true);
  });

  it("names the typical mistakes: the neighbour's support, a knot short or too many, the order, not a knot", () => {
    expect(check("2 4").message).toBe(
      "You have [2, 4]: that is the support of f₅. The basis functions are numbered from f₀, the one of p₁: f₄ " +
        "belongs to p₅.",
    );
    expect(check("0 4").message).toBe(
      "You have [0, 4]: that is the support of f₃. The basis functions are numbered from f₀, the one of p₁: f₄ " +
        "belongs to p₅.",
    );
    // [β₃, β₆] = [1, 4]; one knot short: [β₃, β₅] = [1, 3] or [β₄, β₆] = [2, 4] (f₂ is [0, 3], f₄ is [2, 5]).
    const short = { knots: [0, 0, 1, 2, 3, 4, 5, 5], degree: 2, i: 3 };
    expect(check("1 4", short).correct).toBe(true);
    const shortRule = rule.replace("₄], here with i = 4, D = 3", "₃], here with i = 3, D = 2");
    for (const text of ["1 3", "2 4"]) {
      expect(check(text, short).message).toBe(
        `You have [${text.replace(" ", ", ")}]: one knot short. A basis function of degree 2 reaches over ` +
          `D + 2 = 4 knots, repeated ones counted: ${shortRule}`,
      );
    }
    const long = { knots: [0, 0, 1, 2, 3, 5, 5], degree: 2, i: 2 }; // [β₂, β₅] = [0, 3]
    expect(check("0 3", long).correct).toBe(true);
    expect(check("0 5", long).message).toMatch(/^You have \[0, 5\]: one knot too many\. /);
    expect(check("4 1").message).toBe("Those are the two ends, the wrong way round: give the left end first.");
    expect(check("1 3").message).toBe(
      "3 is not a knot of β: a support begins and ends at knots, because a basis function is one polynomial on " +
        "each span between them.",
    );
    expect(check("1 2").message).toBe(`The left end of [1, 2] is right, the right end is not: ${rule}`);
  });

  it("reads two numbers, the left end first", () => {
    expect(form.read("[1/2, 3]")).toEqual({ ok: true, value: [0.5, 3] });
    expect(form.read("1").ok).toBe(false);
    expect(form.read("1 2 3")).toEqual({
      ok: false,
      message: "That is 3 numbers; give two, the left end and the right end, such as 1/2 3.",
    });
  });

  it("works the solution from locality, with the end knots standing in past the ends", () => {
    expect(e.solution({ ...p, i: 0 })[1]).toBe(
      "Locality: on $[\\beta_k, \\beta_{k+1})$ the points $p_{k-2}, \\dots, p_{k+1}$ act, so $p_{1}$ acts for " +
        "$k = 0, \\dots, 3$: from $\\beta_{0}$ to $\\beta_{4}$, over $D + 2 = 5$ knots (there is no $\\beta_0$: " +
        "take the end knot $\\beta_1$).",
    );
    expect(e.solution(p)[2]).toBe(
      "That is from $\\beta_{4} = 1$ to $\\beta_{8} = 4$: the support of $f_{4}$ is $[1, 4]$. It is positive " +
        "on $(1, 4)$ and zero elsewhere.",
    );
  });
});
