import { describe, expect, it } from "vitest";
import { evaluateByInsertion, multiplicity } from "../../src/kernel/index.js";
import { insertionsNeededExercise as e, problemFor } from "../../src/exercises/index.js";
import { B, B_VALUES, functionSpline } from "../../src/lecture/index.js";
import { exerciseContract } from "./contract.js";

const says = (t: number, n: number) => e.check({ t }, n).message;

describe("how many insertions de Boor makes at t", () => {
  exerciseContract(e);

  it("is D minus the multiplicity of t, as many as the kernel's evaluation makes; none at the ends", () => {
    const seen = new Set<number>();
    for (let seed = 1; seed <= 400; seed++) {
      const p = problemFor(e, seed);
      const steps = evaluateByInsertion(functionSpline(B, B_VALUES), p.t).steps.length;
      expect(e.solve(p)).toBe(steps);
      expect(steps).toBe(B.degree - multiplicity(B.knots, p.t));
      seen.add(steps);
    }
    // Every case comes up: t at an end, at a knot of multiplicity 2 or 1, and off the knots.
    expect([...seen].sort()).toEqual([0, 1, 2, 3]);
    expect(e.solve({ t: 0 })).toBe(0);
    expect(e.solve({ t: 4 })).toBe(0);
  });

  it("names the mistake: inserting D times at a knot, its multiplicity, one too many or too few", () => {
    expect(e.check({ t: 2 }, 1)).toEqual({
      correct: true,
      message: "Yes: 2 already occurs twice in B, so it takes D − 2 = 1 insertion to make it occur 3 times.",
    });
    expect(says(2, 3)).toBe(
      "You have 3, as for a t that is not a knot. But 2 is already a knot of B: t is inserted only until it " +
        "occurs D = 3 times. Count how often 2 occurs in B = [0,0,0,1,2,2,4,4,4].",
    );
    expect(says(2, 2)).toBe(
      "You have 2, how often 2 occurs in B already. The insertions are the ones still missing: t must occur " +
        "D = 3 times when de Boor reads f(t) off.",
    );
    expect(says(2, 0)).toBe(
      "You have 0: one too few. After the insertions 2 must occur D = 3 times: count how often it occurs in " +
        "B = [0,0,0,1,2,2,4,4,4].",
    );
    expect(says(2, 4)).toBe("De Boor never inserts t more than D = 3 times: once t occurs 3 times, it stops.");
    expect(e.check({ t: 0.5 }, 3).message).toBe("Yes: 1/2 is not a knot of B, so de Boor inserts it D = 3 times.");
    expect(says(0.5, 2)).toBe(
      "1/2 is not a knot of B: it occurs nowhere yet, and de Boor inserts it until it occurs D = 3 times.",
    );
    expect(e.check({ t: 0 }, 0).message).toBe(
      "Yes: 0 already occurs 3 times in B: no insertion, f(0) is the control value over it.",
    );
    expect(says(0, 1)).toBe(
      "You have 1: one too many. After the insertions 0 occurs D = 3 times, not 4: count how often it occurs in " +
        "B = [0,0,0,1,2,2,4,4,4].",
    );
    expect(says(1, 0)).toBe(
      "Count how often 1 occurs in B = [0,0,0,1,2,2,4,4,4]; de Boor inserts t until it occurs D = 3 times, and " +
        "no more.",
    );
  });

  it("reads a whole number, and opens Evaluation at this t, at its first insertion", () => {
    if (e.answer.type !== "typed") throw new Error("typed");
    expect(e.answer.read(" 2 ")).toEqual({ ok: true, value: 2 });
    expect(e.answer.read("1.5").ok).toBe(false);
    expect(e.showMe({ t: 1.5 })).toEqual({
      title: "Evaluation",
      step: 2,
      params: { t: "3/2" },
      label: "Show me on “Evaluation”",
    });
  });
});
