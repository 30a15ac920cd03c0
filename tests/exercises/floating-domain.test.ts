import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { checkKnots, clampEnds, splineDomain } from "../../src/kernel/index.js";
import { floatingDomainExercise as e, problemFor, readTypedList, type Typed } from "../../src/exercises/index.js";
import { FLOATING_DOMAIN_STEP } from "../../src/exercises/kinds/floatingDomain.js";
import { slides } from "../../src/slides/index.js";
import { exerciseContract } from "./contract.js";

const GENERAL = { ends: "at-most-D" } as const;
/** Two typed numbers, as the field reads them. */
const typed = (text: string): Typed[] => {
  const r = readTypedList(text);
  if (!r.ok) throw new Error(r.message);
  return r.value;
};

describe("the domain of a floating knot vector", () => {
  exerciseContract(e);

  it("asks of a knot vector of the general form, not the lecture's, whose domain is [b_D, b_(m−D+1)]", () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 99999 }), (seed) => {
        const p = problemFor(e, seed);
        expect(checkKnots(p.knots, p.degree, GENERAL)).toEqual([]);
        expect(checkKnots(p.knots, p.degree)).not.toEqual([]);
        const d = splineDomain(p.knots, p.degree, GENERAL);
        expect([d.fromKnot, d.toKnot]).toEqual([p.degree, p.knots.length - p.degree + 1]);
        expect(Math.min(...d.multiplicity)).toBeLessThan(p.degree);
        // The answer is the domain of the curve: clamping it to the lecture's form keeps exactly that interval.
        const n = p.knots.length - p.degree + 1;
        const clamped = clampEnds({
          degree: p.degree,
          knots: p.knots,
          points: Array.from({ length: n }, (_, i) => [i]),
        });
        const k = clamped.spline.knots;
        expect(e.solve(p).map((t) => t.value)).toEqual([k[0], k[k.length - 1]]);
        // Whole numbers, small enough to count by hand.
        expect(p.knots.every((x) => Number.isInteger(x))).toBe(true);
        expect(p.knots.length).toBeLessThanOrEqual(12);
      }),
    );
  });

  it("says which end was counted wrong, and recognizes the first and last knot, distinct values and a swap", () => {
    // D = 3, m = 10: b = [-1, 0, 0, 1, 2, 2, 3, 4, 4, 6]; the domain [b₃, b₈] = [0, 4].
    const p = { knots: [-1, 0, 0, 1, 2, 2, 3, 4, 4, 6], degree: 3 };
    expect(e.check(p, typed("0 4"))).toEqual({
      correct: true,
      message: "Yes: [b₃, b₈] = [0, 4], from the third knot to the third from the end.",
    });
    expect(e.check(p, typed("[-1, 6]")).message).toBe(
      "You have [-1, 6], the first and the last knot, as in the lecture, whose ends occur D times. Here the curve " +
        "lives where its basis functions sum to 1: from the third knot to the third from the end.",
    );
    expect(e.check(p, typed("0 6")).message).toBe(
      "Your start, 0, is right. Your end, 6, is the last knot; the curve ends at the third knot from the right: " +
        "the knots after it only shape the basis functions near the end, where they do not sum to 1.",
    );
    // The third different value from the left is 1: the knots counted without their repeats.
    expect(e.check(p, typed("1 4")).message).toBe(
      "Your start, 1, is the third different value from the left; count the knots with their repeats: a knot " +
        "that occurs twice counts twice. Your end, 4, is right.",
    );
    // From the right, 6, 4, 4, 3: the third different value is 3.
    expect(e.check(p, typed("0 3")).message).toBe(
      "Your start, 0, is right. Your end, 3, is the third different value from the right; count the knots with " +
        "their repeats: a knot that occurs twice counts twice.",
    );
    // One knot too far: b₄ on the uniform knots, where the domain starts at b₃.
    const uniform = { knots: [-2, -1, 0, 1, 2, 3, 4, 5, 6], degree: 3 };
    expect(e.check(uniform, typed("1 4")).message).toBe(
      "Your start, 1, is the fourth knot from the left; the domain starts at the third, for the degree D = 3: " +
        "count 3 knots from the left, repeats included. Your end, 4, is right.",
    );
    expect(e.check(p, typed("0 2")).message).toMatch(
      /^Your start, 0, is right\. Your end, 2, is the fifth to the sixth/,
    );
    expect(e.check(p, typed("4 0")).message).toBe(
      "You have the two ends the other way round: give the start of the domain first, then its end.",
    );
    expect(e.check(p, typed("1/2 4")).message).toBe(
      "Your start, 1/2, is not a knot: the domain starts at the third knot from the left. Your end, 4, is right.",
    );
  });

  it("reads two numbers, in brackets or not, and refuses one or three", () => {
    if (e.answer.type !== "typed") throw new Error("typed");
    const field = e.answer;
    const read = (text: string) => field.read(text);
    expect(read("[0, 4]")).toMatchObject({ ok: true, value: [{ value: 0 }, { value: 4 }] });
    expect(read("0 4")).toMatchObject({ ok: true });
    expect(read("0")).toEqual({
      ok: false,
      message: "That is one number; the domain is an interval: give its two ends, the start first.",
    });
    const three = read("0 1 4");
    expect(three.ok ? "" : three.message).toMatch(/^That is 3 numbers;/);
    expect(read("zero, four").ok).toBe(false);
  });

  it("Show me opens the floating slide at the step that shades the domain, a cubic's start as often as here", () => {
    const floating = slides.find((s) => s.title === "End Conditions: Floating")!;
    expect(floating.steps[FLOATING_DOMAIN_STEP - 1]).toBe("The domain");
    const cubic = { knots: [-1, 0, 0, 1, 2, 2, 3, 4, 4, 6], degree: 3 };
    expect(e.showMe(cubic)).toMatchObject({ step: FLOATING_DOMAIN_STEP, params: { mult: "2" } });
    expect(e.showMe({ knots: [0, 0, 2, 4, 5], degree: 2 }).params).toEqual({});
  });
});
