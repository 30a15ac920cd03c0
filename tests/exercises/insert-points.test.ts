import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { evaluateMany, insertKnot } from "../../src/kernel/index.js";
import { insertPointsExercise as e, problemFor } from "../../src/exercises/index.js";
import { MAX_TOLERANCE } from "../../src/exercises/kinds/insertPoints.js";
import { O } from "../../src/lecture/index.js";
import type { XY } from "../../src/figures/xy.js";
import { exerciseContract } from "./contract.js";

/** A fixed problem: the corner at p₃ = (4, 3.5); q₃ = (3, 3.25) and q₄ = (5, 2.25) halve its edges. */
const P = {
  points: [
    [0.5, 1],
    [2, 3],
    [4, 3.5],
    [6, 1],
    [7.5, 3],
  ] as XY[],
};
const placed = (q3: XY, q4: XY, tolerance = 0.18) => e.check(P, { points: [q3, q4], tolerance });
const Q3: XY = [3, 3.25];
const Q4: XY = [5, 2.25];
const WHERE = "as far along as η₃ = 4/3 lies from ξ₂ = 2/3 to ξ₃ = 2";

describe("the new control points, placed by dragging", () => {
  exerciseContract(e);

  it("puts q₃ and q₄ where the kernel's insertion of 2 puts them: the only places that keep the curve", () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 99999 }), (seed) => {
        const p = problemFor(e, seed);
        const ins = insertKnot({ degree: O.degree, knots: O.knots, points: p.points }, 2);
        const [q3, q4] = e.solve(p).points as [XY, XY];
        const pt = p.points;
        // The lecture's picture: each the midpoint of an edge at the corner p₃.
        expect(q3[0]).toBeCloseTo((pt[1]![0] + pt[2]![0]) / 2, 12);
        expect(q3[1]).toBeCloseTo((pt[1]![1] + pt[2]![1]) / 2, 12);
        expect(q4[0]).toBeCloseTo((pt[2]![0] + pt[3]![0]) / 2, 12);
        expect(q4[1]).toBeCloseTo((pt[2]![1] + pt[3]![1]) / 2, 12);
        // Q with these points is the same curve as P.
        const Q = [pt[0]!, pt[1]!, q3, q4, pt[3]!, pt[4]!];
        const ts = Array.from({ length: 41 }, (_, i) => i / 10);
        const before = evaluateMany({ degree: 3, knots: O.knots, points: pt }, ts);
        const after = evaluateMany({ degree: 3, knots: ins.spline.knots, points: Q }, ts);
        after.forEach((v, i) => expect(v).toBeCloseTo(before[i]!, 12));
        // Every point in the plane's box, and the new points well away from the old ones.
        for (const [x, y] of pt) expect(x >= 0 && x <= 8 && y >= 0 && y <= 4).toBe(true);
        for (const q of [q3, q4])
          for (const o of pt) expect(Math.hypot(q[0] - o[0], q[1] - o[1])).toBeGreaterThan(2 * MAX_TOLERANCE);
      }),
    );
  });

  it("counts a place within the tolerance the figure passes, never more than its cap", () => {
    expect(placed([3.1, 3.3], [4.9, 2.2])).toEqual({
      correct: true,
      message:
        "Yes: q₃ = 1/2·p₂ + 1/2·p₃ and q₄ = 1/2·p₃ + 1/2·p₄. The corner at p₃ is cut off, and the curve is the same.",
    });
    expect(placed([3.2, 3.25], Q4, 0.18).correct).toBe(false);
    expect(placed([3.2, 3.25], Q4, 0.25).correct).toBe(true);
    // A tiny figure's tolerance is capped: 0.4 off is never right.
    expect(placed([3.4, 3.25], Q4, 5).correct).toBe(false);
  });

  it("names the mistake: not moved, swapped, on an old point, the wrong place along its edge, another edge", () => {
    const message = (q3: XY, q4: XY) => placed(q3, q4).message;
    expect(message([3.4, 0.35], [4.6, 0.35])).toBe(
      "q₃ has not moved yet: drag it (or focus it and use the arrow keys) where the insertion puts it.",
    );
    expect(message(Q4, Q3)).toBe("q₃ and q₄ are swapped: q₃ goes on the edge p₂p₃, q₄ on the edge p₃p₄.");
    expect(message([4, 3.5], Q4)).toBe(
      `q₃ sits on p₃, but it is a true combination of p₂ and p₃: it lies strictly between them, ${WHERE}.`,
    );
    expect(message([7.5, 3], Q4)).toBe("q₃ sits on p₅. q₃ combines p₂ and p₃, so it lies on the edge p₂p₃.");
    expect(message([2.4, 3.1], Q4)).toBe(
      `q₃ is on its edge, p₂p₃, but at about 0.2 of the way from p₂; it goes ${WHERE}.`,
    );
    expect(message([4.5, 2.875], Q4)).toBe(
      "q₃ is on the edge p₃p₄. q₃ combines p₂ and p₃, so it lies on the edge p₂p₃.",
    );
    expect(message([2, 1.5], Q4)).toBe(
      `q₃ is off the polygon P, but the new points lie on its edges: q₃ combines p₂ and p₃, so it lies on the edge ` +
        `p₂p₃, ${WHERE}.`,
    );
    expect(message(Q3, [5, 1])).toMatch(/^q₄ is off the polygon P/);
  });

  it("opens Pictorially with the problem's points, at the step that draws the new polygon", () => {
    expect(e.showMe(P)).toEqual({
      title: "Pictorially",
      step: 4,
      params: { p: "0.5,1;2,3;4,3.5;6,1;7.5,3" },
      label: "Show me the corner cut",
    });
    if (e.answer.type !== "drag") throw new Error("drag");
    expect(e.answer.write({ points: [Q3, Q4], tolerance: 0.2 })).toBe("q₃ = (3, 3.25), q₄ = (5, 2.25)");
  });
});
