import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { checkKnots, type KnotProblem } from "../../src/kernel/index.js";
import { knotVectorArb } from "../helpers.js";

const codes = (problems: KnotProblem[]) => problems.map((p) => [p.code, p.index]);

describe("checkKnots", () => {
  it("returns [] for the lecture's valid knot vectors", () => {
    for (const k of [
      [0, 0, 0, 1, 1, 1],
      [0, 0, 0, 2, 4, 4, 4],
      [0, 0, 0, 2, 2, 4, 4, 4],
      [0, 0, 0, 1, 2, 2, 4, 4, 4],
    ]) {
      expect(checkKnots(k, 3)).toEqual([]);
    }
    expect(checkKnots([0, 0, 1, 2, 2], 2)).toEqual([]);
    expect(checkKnots([0, 1], 1)).toEqual([]);
  });

  it("says which knot occurs too often, counting positions from 1", () => {
    expect(checkKnots([0, 0, 0, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3], 3)).toEqual([
      { code: "too-many", index: 6, message: "Knot 7 (2) occurs 4 times; a degree-3 knot vector allows at most 3." },
    ]);
  });

  it("says when an end is not repeated exactly D times", () => {
    expect(codes(checkKnots([0, 0, 1, 2, 2, 2], 3))).toEqual([["start-multiplicity", 0]]);
    expect(checkKnots([0, 0, 1, 2, 2, 2], 3)[0]!.message).toBe(
      "The first knot (0) occurs twice; a degree-3 knot vector starts with it exactly 3 times.",
    );
    expect(codes(checkKnots([0, 0, 0, 0, 1, 1, 1], 3))).toEqual([["too-many", 0]]);
    expect(codes(checkKnots([0, 0, 0, 1, 2], 3))).toEqual([["end-multiplicity", 4]]);
    expect(checkKnots([0, 0, 0, 1, 2], 3)[0]!.message).toMatch(/last knot \(2\) occurs once/);
  });

  it("says where a knot vector decreases", () => {
    expect(checkKnots([0, 0, 0, 3, 2, 4, 4, 4], 3)).toEqual([
      { code: "decreasing", index: 4, message: "Knot 5 (2) is smaller than knot 4 (3); knots must never decrease." },
    ]);
  });

  it("says which entries are not numbers or not finite", () => {
    expect(codes(checkKnots([0, 0, Number.NaN, 1, 1, 1], 3))).toEqual([["not-a-number", 2]]);
    expect(codes(checkKnots([0, 0, 0, Infinity, 1, 1], 3))).toEqual([["not-finite", 3]]);
    expect(codes(checkKnots([0, "1", 1] as unknown, 2))).toEqual([["not-a-number", 1]]);
    expect(checkKnots([0, 0, Number.NaN, 1, 1, 1], 3)[0]!.message).toBe("Knot 3 (NaN) is not a number.");
  });

  it("refuses an empty vector, an empty domain and a bad degree", () => {
    expect(checkKnots([], 3)).toEqual([
      {
        code: "empty",
        index: null,
        message: "The knot vector is empty. A degree-3 knot vector needs at least 6 entries.",
      },
    ]);
    expect(codes(checkKnots([1, 1, 1], 3))).toEqual([["empty-domain", null]]);
    expect(codes(checkKnots([0, 0, 0, 1, 1, 1], 0))).toEqual([["invalid-degree", null]]);
    expect(codes(checkKnots([0, 0, 0, 1, 1, 1], 2.5))).toEqual([["invalid-degree", null]]);
    expect(checkKnots([0, 1], 0)[0]!.message).toBe("The degree must be a whole number, at least 1; it is 0.");
    expect(codes(checkKnots("0 0 1 1", 2))).toEqual([["not-a-list", null]]);
  });

  it("finds every valid knot vector valid", () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 6 }).chain((d) => knotVectorArb(d).map((k) => [d, k] as const)),
        ([d, k]) => {
          expect(checkKnots(k, d)).toEqual([]);
        },
      ),
    );
  });

  it("never throws, whatever it is given, and always explains itself", () => {
    const anything = fc.oneof(fc.anything(), fc.array(fc.oneof(fc.double(), fc.integer(), fc.anything())));
    fc.assert(
      fc.property(anything, fc.oneof(fc.integer({ min: -2, max: 6 }), fc.double(), fc.anything()), (knots, degree) => {
        const problems = checkKnots(knots, degree);
        expect(Array.isArray(problems)).toBe(true);
        for (const p of problems) {
          expect(typeof p.code).toBe("string");
          expect(p.message.length).toBeGreaterThan(10);
          expect(p.index === null || (Number.isInteger(p.index) && p.index >= 0)).toBe(true);
        }
      }),
      { numRuns: 2000 },
    );
  });

  it("never throws on a list whose entries cannot even be read", () => {
    const hostile = new Proxy([0, 0, 1, 1], {
      get(target, prop) {
        if (prop === "2") throw new Error("no");
        return Reflect.get(target, prop) as unknown;
      },
    });
    expect(codes(checkKnots(hostile, 2))).toEqual([["unreadable", null]]);
  });
});
