import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { PLANE_BOX } from "../../src/figures/planeFrame.js";
import { subdivide } from "../../src/kernel/index.js";
import { problemFor, readTypedList, subdivisionExercise as e, type Typed } from "../../src/exercises/index.js";
import { CORNER_POINTS, cornerKnots, legCuts, type CornerProblem } from "../../src/exercises/kinds/subdivision.js";
import { slides } from "../../src/slides/index.js";
import { exerciseContract } from "./contract.js";

const typed = (text: string): Typed[] => {
  if (e.answer.type !== "typed") throw new Error("typed");
  const r = e.answer.read(text);
  if (!r.ok) throw new Error(r.message);
  return [...r.value];
};
/** p₁ .. p₇: the inner leg p₃p₄ from (2, 0) to (4, 4); the end leg p₁p₂ from (0, 1) to (1, 3). */
const POINTS = [
  [0, 1],
  [1, 3],
  [2, 0],
  [4, 4],
  [5, 1],
  [7, 3],
  [8, 2],
] as const;
const inner: CornerProblem = { points: POINTS, leg: 2 };
const endLeg: CornerProblem = { points: POINTS, leg: 0 };

describe("one round of corner cutting", () => {
  exerciseContract(e);

  it("asks of seven points with whole coordinates in the plane box, one leg, answered in quarters", () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 99999 }), (seed) => {
        const p = problemFor(e, seed);
        expect(p.points).toHaveLength(CORNER_POINTS);
        for (const [x, y] of p.points) {
          expect(Number.isInteger(x) && Number.isInteger(y)).toBe(true);
          expect(x >= PLANE_BOX.x[0] && x <= PLANE_BOX.x[1] && y >= PLANE_BOX.y[0] && y <= PLANE_BOX.y[1]).toBe(true);
        }
        expect(p.leg >= 0 && p.leg <= CORNER_POINTS - 2).toBe(true);
        for (const v of e.solve(p)) expect(Number.isInteger(v.value * 4)).toBe(true);
      }),
    );
  });

  it("has one answer: the corner cut's points are those that inserting every midpoint of the quadratic gives", () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 99999 }), (seed) => {
        const p = problemFor(e, seed);
        const level = subdivide({ degree: 2, knots: cornerKnots(p.points.length), points: p.points }, 1)[1]!;
        // The new points, in order: p₁, then one point on the first leg, two on each inner leg, one on the last, p₇.
        const start = p.leg === 0 ? 1 : 2 * p.leg;
        const cuts = legCuts(p);
        expect(cuts).toHaveLength(p.leg === 0 || p.leg === CORNER_POINTS - 2 ? 1 : 2);
        cuts.forEach((q, k) => {
          const r = level.spline.points[start + k]!;
          expect(Math.hypot(q[0]! - r[0]!, q[1]! - r[1]!)).toBeLessThan(1e-12);
        });
      }),
    );
  });

  it("names the typical mistakes on an inner leg: the middle, the order, thirds, one point wrong, x for y", () => {
    expect(e.check(inner, typed("(5/2, 1) (7/2, 3)"))).toEqual({
      correct: true,
      message: "Yes: 3/4 p₃ + 1/4 p₄ = (5/2, 1) and 1/4 p₃ + 3/4 p₄ = (7/2, 3).",
    });
    expect(e.check(inner, typed("2.5 1 3.5 3")).correct).toBe(true);
    expect(e.check(inner, typed("(3, 2)")).message).toBe(
      "You have the middle of the leg, where only the end legs are cut. p₃p₄ is an inner leg: it is cut at 1/4 " +
        "and at 3/4 of its length.",
    );
    expect(e.check(inner, typed("(7/2, 3) (5/2, 1)")).message).toBe(
      "Those are the two points, the other way round: give first the one nearer p₃, a quarter of the way.",
    );
    expect(e.check(inner, typed("(8/3, 4/3) (10/3, 8/3)")).message).toBe(
      "You cut the leg into thirds; corner cutting keeps the points at 1/4 and at 3/4 of its length.",
    );
    expect(e.check(inner, typed("(5/2, 1) (7/2, 2)")).message).toBe(
      "Your first point is right. Your second point has the right x but not the right y: mix the y's of p₃ and p₄ " +
        "as you did the x's.",
    );
    expect(e.check(inner, typed("(1, 5/2) (7/2, 3)")).message).toBe(
      "Your second point is right. Your first point has its y before its x: give x first.",
    );
    expect(e.check(inner, typed("(0, 0) (1, 1)")).message).toBe(
      "Neither point is right. The first is 1/4 of the way from p₃: 3/4 p₃ + 1/4 p₄ (the nearer point weighs " +
        "more); the second is 3/4 of the way from p₃: 1/4 p₃ + 3/4 p₄. Work out x and y alike.",
    );
    expect(e.check(inner, typed("2.5 1 3.5 3.0")).correct).toBe(true);
  });

  it("names the typical mistakes on an end leg: Chaikin's own cuts, keeping p₁, a quarter", () => {
    expect(e.check(endLeg, typed("1/2 2"))).toEqual({
      correct: true,
      message: "Yes: the end leg is cut once, at its middle: 1/2 (p₁ + p₂) = (1/2, 2).",
    });
    expect(e.check(endLeg, typed("(1/4, 3/2) (3/4, 5/2)")).message).toBe(
      "You cut the end leg at 1/4 and 3/4, as Chaikin's own rule does. With the lecture's ends the curve starts " +
        "at p₁ and ends at p₇: these stay, and each end leg is cut once, at its middle.",
    );
    expect(e.check(endLeg, typed("(0, 1) (1/2, 2)")).message).toBe(
      "p₁ stays as it is: it is not a new point. The new point on an end leg is its middle.",
    );
    expect(e.check(endLeg, typed("(1/4, 3/2)")).message).toMatch(/^That point is a quarter of the leg's length/);
    expect(e.check({ points: POINTS, leg: 5 }, typed("(15/2, 5/2)")).correct).toBe(true);
  });

  it("refuses a coarse decimal with the fraction it rounds", () => {
    const p: CornerProblem = { points: POINTS, leg: 3 };
    // 3/4 (4, 4) + 1/4 (5, 1) = (17/4, 13/4); 1/4 (4, 4) + 3/4 (5, 1) = (19/4, 7/4).
    expect(e.check(p, typed("4.3 3.25 4.75 1.75")).message).toBe(
      "4.3 is 17/4 rounded to one decimal: give it as a fraction, or with two decimals or more.",
    );
  });

  it("reads points as pairs in brackets or plain numbers, and refuses an odd count", () => {
    expect(typed("(1/2, 3), (5/4, 2)").map((t) => t.value)).toEqual([0.5, 3, 1.25, 2]);
    expect(typed("[0.5 3 1.25 2]").map((t) => t.value)).toEqual([0.5, 3, 1.25, 2]);
    if (e.answer.type !== "typed") throw new Error("typed");
    expect(e.answer.read("1 2 3")).toEqual({
      ok: false,
      message: "That is 3 numbers: give each point as two, its x and its y.",
    });
    expect(e.answer.read("").ok).toBe(false);
    expect(readTypedList("(1, 2) (3, 4)").ok).toBe(false);
  });

  it("Show me opens Corner Cutting at level 1 with this polygon in its link", () => {
    expect(e.showMe(inner)).toEqual({
      title: "Subdivision: Corner Cutting",
      step: 1,
      params: { p: "0,1;1,3;2,0;4,4;5,1;7,3;8,2" },
      label: "See it on “Corner Cutting”",
    });
    expect(slides.find((s) => s.title === "Subdivision: Corner Cutting")!.steps[0]).toBe("Cut every corner: level 1");
  });
});
