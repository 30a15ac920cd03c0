import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { decouple, evaluate, multiplicity } from "../../src/kernel/index.js";
import { splineFor } from "../../src/lecture/decoupling.js";
import { bezierPointsExercise as e, problemFor } from "../../src/exercises/index.js";
import { byInsertion } from "../../src/exercises/kinds/bezierPoints.js";
import { exerciseContract } from "./contract.js";

if (e.answer.type !== "typed") throw new Error("bezier-points is typed");
const form = e.answer;

describe("the Bézier points of one piece after decoupling", () => {
  exerciseContract(e);

  it("asks on the Decoupling slides' spline; the answer is its piece, also by inserting the piece's two ends", () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 99999 }), (seed) => {
        const p = problemFor(e, seed);
        const spline = splineFor({ knots: p.knots, degree: p.degree });
        const segment = decouple(spline).segments[p.piece]!;
        const right = e.solve(p).map((t) => t.value);
        expect(right).toEqual(segment.points.map((q) => q[1]));
        expect(right.length).toBe(p.degree + 1);
        // The worked solution's insertions of the two ends alone give the same points.
        byInsertion(p).forEach((v, k) => expect(Math.abs(v - right[k]!)).toBeLessThan(1e-12));
        // The piece's first and last points are on the curve, at its ends.
        const [a, b] = segment.interval;
        expect(Math.abs(evaluate(spline, a)[1]! - right[0]!)).toBeLessThan(1e-12);
        expect(Math.abs(evaluate(spline, b)[1]! - right[p.degree]!)).toBeLessThan(1e-12);
        // Small enough by hand: degree 2 or 3, one or two insertions at the piece's ends.
        expect([2, 3]).toContain(p.degree);
        const inside = [a, b].filter((x) => x > p.knots[0]! && x < p.knots[p.knots.length - 1]!);
        const insertions = inside.reduce((n, x) => n + p.degree - multiplicity(p.knots, x), 0);
        expect(insertions).toBeGreaterThanOrEqual(1);
        expect(insertions).toBeLessThanOrEqual(2);
        // Written so that it reads back as right: at most 4 decimals.
        expect(form.write(e.solve(p))).toMatch(/^\d+(\.\d{1,4})?( \d+(\.\d{1,4})?)*$/);
      }),
    );
  });

  // [0,0,1,2,4,4], D = 2: heights 0.9, 2.9, 1.4, 3.1, 1.15; the piece on [1, 2] is 2.15, 1.4, 59/30.
  const p = { knots: [0, 0, 1, 2, 4, 4], degree: 2, piece: 1 };
  const check = (text: string, q = p) => {
    const read = form.read(text);
    if (!read.ok) throw new Error(read.message);
    return e.check(q, read.value);
  };

  it("accepts the heights as decimals rounded to two or more, or as fractions", () => {
    expect(check("2.15 1.4 1.97")).toEqual({
      correct: true,
      message:
        "Yes: these are the Bézier points of the piece on [1, 2]; the first and the last are on the curve, at " +
        "t = 1 and t = 2.",
    });
    expect(check("43/20, 7/5, 59/30").correct).toBe(true);
    expect(check("2.15 1.4 1.96").correct).toBe(false);
    expect(check("2.15 1.4 2.0").message).toBe(
      "The third height: 2.0 is 59/30 rounded to one decimal: give it as a fraction, or with two decimals or more.",
    );
  });

  it("names the typical mistakes: nothing inserted, a weight from the wrong side, the order, the count", () => {
    expect(check("2.9 1.4 3.1").message).toBe(
      "Those are the heights of p₂ to p₄, the spline's own points on [1, 2]. Decoupling first inserts 1 once " +
        "more and 2 once more, until each occurs D = 2 times, and that moves the points near the ends.",
    );
    // Inserting 1: 1/2 · 2.9 + 1/2 · 1.4 (its own mirror); inserting 2: 1/3 · 1.4 + 2/3 · 3.1 = 2.5333.
    expect(check("2.15 1.4 2.5333").message).toBe(
      "A weight is taken from the wrong side: each new point of an insertion is (1 − w) · left + w · right, " +
        "where w is how far the new abscissa lies from the left one towards the right one, as on “The Knot " +
        "Insertion”.",
    );
    expect(check("1.9667 1.4 2.15").message).toBe(
      "Those are the right heights in the reverse order: start with the point at t = 1, the left end.",
    );
    expect(check("0.9 2.9 2.15").message).toBe(
      "Those are the Bézier points of the piece on [0, 1]; this question asks for [1, 2].",
    );
    expect(check("2.15 1.4").message).toBe("A Bézier piece of degree 2 has D + 1 = 3 points; you gave 2 heights.");
    expect(check("2.3 1.4 1.9667").message).toBe(
      "The first height is not right. The first Bézier point is on the curve, at t = 1: the point that the last " +
        "insertion of 1 makes, once it occurs D = 2 times.",
    );
    expect(check("2.15 1.5 2").message).toBe(
      "The second and third heights are not right. The inner points come from inserting 1 once more and 2 once " +
        "more: redo the weights of each insertion, (1 − w) · left + w · right, as on “The Knot Insertion”.",
    );
    expect(check("1 1 1").message).toBe(
      "None of the heights is right. The first Bézier point is on the curve, at t = 1: the point that the last " +
        "insertion of 1 makes, once it occurs D = 2 times.",
    );
    const first = { ...p, piece: 0 };
    expect(check("1 2.9 2.15", first).message).toBe(
      "The first height is not right. The first Bézier point is p₁ itself: the spline starts at its first " +
        "control point.",
    );
  });

  it("works the solution insertion by insertion, with the kernel's weights", () => {
    expect(e.solution(p)).toEqual([
      "On $[1, 2]$ the control points that act are $p_{2}, p_{3}, p_{4}$, at the heights $2.9, 1.4, 3.1$.",
      "Insert $1$ (it then occurs 2 times): $\\tfrac{1}{2} \\cdot 2.9 + \\tfrac{1}{2} \\cdot 1.4 = 2.15$.",
      "Insert $2$ (it then occurs 2 times): $\\tfrac{2}{3} \\cdot 1.4 + \\tfrac{1}{3} \\cdot 3.1 = 1.9667$.",
      "Now each end of the piece inside $\\beta$ occurs $D = 2$ times, and the piece's Bézier points are the 3 " +
        "points from $t = 1$ to $t = 2$: heights $2.15, 1.4, 1.9667$.",
    ]);
  });

  it("shows me the pieces of this very knot vector", () => {
    expect(e.showMe(p)).toEqual({
      title: "Decoupling: the Bézier pieces",
      step: 1,
      params: { knots: "0,0,1,2,4,4", degree: "2" },
      label: "See the pieces on “Decoupling: the Bézier pieces”",
    });
  });
});
