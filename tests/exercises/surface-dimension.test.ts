import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { checkSurface, dimension } from "../../src/kernel/index.js";
import { problemFor, surfaceDimensionExercise as e } from "../../src/exercises/index.js";
import { SURFACE_COUNT_STEP, type SurfaceProblem } from "../../src/exercises/kinds/surfaceDimension.js";
import { slides } from "../../src/slides/index.js";
import { exerciseContract } from "./contract.js";

/** A net of `rows` rows of `perRow` points (heights 0): a surface the kernel checks. */
const net = (p: SurfaceProblem, perRow: number, rows: number) => ({
  degreeU: p.u.degree,
  degreeV: p.v.degree,
  knotsU: p.u.knots,
  knotsV: p.v.knots,
  points: Array.from({ length: rows }, (_, j) => Array.from({ length: perRow }, (_, i) => [i, j, 0])),
});

describe("the dimension of a tensor-product space", () => {
  exerciseContract(e);

  it("has one answer: the points of the only control net the two knot vectors take", () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 99999 }), (seed) => {
        const p = problemFor(e, seed);
        const [nu, nv] = [dimension(p.u.knots, p.u.degree), dimension(p.v.knots, p.v.degree)];
        expect(e.solve(p)).toBe(nu * nv);
        expect(checkSurface(net(p, nu, nv))).toEqual([]);
        expect(checkSurface(net(p, nu, nv + 1))).not.toEqual([]);
        expect(checkSurface(net(p, nu + 1, nv))).not.toEqual([]);
      }),
    );
  });

  it("names adding instead of multiplying, counting knots or patches, and one direction miscounted", () => {
    // In u: D = 3, 8 knots, 6 functions; in v: D = 2, 7 knots, 6 functions... and 2 · 3 patches.
    const p: SurfaceProblem = {
      u: { knots: [0, 0, 0, 2, 2, 4, 4, 4], degree: 3 },
      v: { knots: [0, 0, 1, 2, 3, 4, 4], degree: 2 },
    };
    expect(e.check(p, 36)).toEqual({ correct: true, message: "Yes: (8 − 3 + 1) · (7 − 2 + 1) = 6 · 6 = 36." });
    expect(e.check(p, 12).message).toBe(
      "You have 12 = 6 + 6, the sum of the two curve dimensions. But each pair of a function in u and one in v " +
        "gives its own basis function Nᵢ(u) Mⱼ(v): the dimensions multiply.",
    );
    expect(e.check(p, 56).message).toMatch(/^You have 56, 8 · 7: the numbers of knots multiplied\./);
    expect(e.check(p, 15).message).toMatch(/^You have 15, 8 \+ 7: the numbers of knots added\./);
    expect(e.check(p, 8).message).toMatch(/^You have 8: the number of patches, 2 · 4\./);
    expect(e.check(p, 6).message).toMatch(/^You have 6: that is the dimension in u alone\./);
    expect(e.check(p, 30).message).toBe(
      "You have 30 = 5 · 6: count the basis functions in u again: m − D + 1 with m = 8 knots and D = 3.",
    );
    expect(e.check(p, 42).message).toBe(
      "You have 42 = 7 · 6: count the basis functions in u again: m − D + 1 with m = 8 knots and D = 3.",
    );
    expect(e.check(p, 37).message).toBe(
      "You have 37; count each direction's basis functions, m − D + 1 (the knots counted with their repeats), then " +
        "pair every one in u with every one in v.",
    );
  });

  it("reads a whole number only", () => {
    if (e.answer.type !== "typed") throw new Error("typed");
    expect(e.answer.read(" 36 ")).toEqual({ ok: true, value: 36 });
    expect(e.answer.read("6 · 6").ok).toBe(false);
    expect(e.answer.read("36.5").ok).toBe(false);
  });

  it("Show me opens the surface slide at the dimension count", () => {
    const slide = slides.find((s) => s.title === "Surfaces: Decoupling and Dimension")!;
    expect(slide.steps[SURFACE_COUNT_STEP - 1]).toBe("The dimension count");
    expect(e.showMe(problemFor(e, 1)).step).toBe(SURFACE_COUNT_STEP);
  });
});
