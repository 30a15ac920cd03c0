import { describe, expect, it } from "vitest";
import {
  SplineError,
  breakpoints,
  checkKnots,
  countDimension,
  dimension,
  evaluate,
  greville,
  insertKnot,
  polynomialPieces,
  type Spline,
} from "../../src/kernel/index.js";
import { expectClose } from "../helpers.js";

// The lecture's knot vectors ("Knot Vector", page 8).
const S = [0, 0, 0, 1, 1, 1];
const O = [0, 0, 0, 2, 4, 4, 4];
const A = [0, 0, 0, 2, 2, 4, 4, 4];
const B = [0, 0, 0, 1, 2, 2, 4, 4, 4];
const printedD = [0, 0, 0, 1, 2, 2, 3, 4, 4];
const small = [0, 0, 1, 2, 2];

describe("the lecture's own numbers", () => {
  it("dim V(S), V(O), V(A), V(B) are 4, 5, 6, 7 (More Examples)", () => {
    expect([S, O, A, B].map((k) => dimension(k, 3))).toEqual([4, 5, 6, 7]);
  });

  it("dim V([0,0,1,2,2]) is 4: 6 coefficients, 2 relations (A Small Example)", () => {
    expect(dimension(small, 2)).toBe(4);
    const count = countDimension(small, 2);
    expect(count.unknowns).toBe(6);
    expect(count.relations).toBe(2);
    expect(count.dimension).toBe(4);
  });

  it("writes the Small Example's relations as a0 + a1 + a2 = b0 + b1 + b2 and a1 + 2 a2 = b1 + 2 b2", () => {
    const [junction] = countDimension(small, 2).junctions;
    expect(junction!.at).toBe(1);
    expect(junction!.relations.map((r) => [r.order, r.coefficients])).toEqual([
      [0, [1, 1, 1]],
      [1, [0, 1, 2]],
    ]);
  });

  it("counts Free Dimensions piece by piece: D + 1, then + d at each breakpoint", () => {
    expect(countDimension(B, 3).running).toEqual([4, 5, 7]);
    expect(countDimension(O, 3).running).toEqual([4, 5]);
    expect(countDimension(S, 3).running).toEqual([4]);
  });

  it("reads O, A and B's breakpoints as the More Examples page does", () => {
    const summary = (k: number[]) => breakpoints(k, 3).map((b) => [b.value, b.defect, b.continuity]);
    expect(summary(S)).toEqual([]);
    expect(summary(O)).toEqual([[2, 1, 2]]);
    expect(summary(A)).toEqual([[2, 2, 1]]);
    expect(summary(B)).toEqual([
      [1, 1, 2],
      [2, 2, 1],
    ]);
  });

  it("Gr(O) = {0, 2/3, 2, 10/3, 4} and Gr([0,0,0,1,1,1]) = {0, 1/3, 2/3, 1} (The General Case)", () => {
    expectClose(greville(O, 3), [0, 2 / 3, 2, 10 / 3, 4], 1, 1e-15);
    expectClose(greville(S, 3), [0, 1 / 3, 2 / 3, 1], 1, 1e-15);
    expect(greville(O, 3)).toHaveLength(O.length - 3 + 1);
  });

  it("inserting 2 into O gives A, 4/3 = 1/2 * 2/3 + 1/2 * 2, q3 = (p2 + p3)/2, q4 = (p3 + p4)/2", () => {
    const p = [
      [1, 5],
      [2, -1],
      [4, 3],
      [7, 0],
      [9, 2],
    ];
    const spline: Spline = { degree: 3, knots: O, points: p };
    const result = insertKnot(spline, 2);
    expect(result.spline.knots).toEqual(A);
    const [w3, w4] = [result.weights[2]!, result.weights[3]!];
    expect([w3.left, w3.right, w3.weight]).toEqual([1, 2, 0.5]);
    expect([w4.left, w4.right, w4.weight]).toEqual([2, 3, 0.5]);
    expectClose([w3.eta, w4.eta], [4 / 3, 8 / 3], 1, 1e-15);
    expectClose(result.spline.points[2]!, [(2 + 4) / 2, (-1 + 3) / 2]);
    expectClose(result.spline.points[3]!, [(4 + 7) / 2, (3 + 0) / 2]);
    expect(result.changed).toEqual([2, 3]);
  });

  it("the printed f(t) of A Simple general Case is wrong: p2's coefficient is (2-t)t/2 + (2-t)(t-1)", () => {
    // The lecture prints f(t) = p1 (2-t)^2/2 + p2 [(2-t)t/2 + (2-t)(t-1)/2] + p3 (t-1)^2 on [1, 2],
    // where p1, p2, p3 are the three control points active there (the 2nd to 4th of four).
    // Its coefficients sum to 1 - (2-t)(t-1)/2, not 1. The kernel's basis functions say that the
    // second term of p2's coefficient has no 1/2.
    const printed = (t: number) => [(2 - t) ** 2 / 2, ((2 - t) * t) / 2 + ((2 - t) * (t - 1)) / 2, (t - 1) ** 2];
    const corrected = (t: number) => [(2 - t) ** 2 / 2, ((2 - t) * t) / 2 + (2 - t) * (t - 1), (t - 1) ** 2];
    const unit = (i: number, t: number) =>
      evaluate({ degree: 2, knots: small, points: [0, 1, 2, 3].map((j) => [j === i ? 1 : 0]) }, t)[0]!;
    for (const t of [1, 1.25, 1.5, 1.75, 2]) {
      expect(unit(0, t)).toBe(0);
      expectClose([unit(1, t), unit(2, t), unit(3, t)], corrected(t), 1, 1e-15);
    }
    const sum = (xs: number[]) => xs.reduce((a, b) => a + b, 0);
    expect(sum(printed(1.5))).toBeCloseTo(0.875, 15);
    expect(sum(corrected(1.5))).toBeCloseTo(1, 15);
  });

  it("refuses the printed example D = [0,0,0,1,2,2,3,4,4] and says why", () => {
    const problems = checkKnots(printedD, 3);
    expect(problems).toEqual([
      {
        code: "end-multiplicity",
        index: 7,
        message: "The last knot (4) occurs twice; a degree-3 knot vector ends with it exactly 3 times.",
      },
    ]);
    expect(() => dimension(printedD, 3)).toThrow(SplineError);
    expect(() => dimension(printedD, 3)).toThrow(/last knot \(4\) occurs twice/);
  });
});

describe("the Small Example's pieces", () => {
  it("writes a member of V([0,0,1,2,2]) as p1 = a0 + a1 t + a2 t^2, p2 = b0 + b1 t + b2 t^2 meeting both", () => {
    const spline = { degree: 2, knots: small, points: [[1], [3], [-1], [2]] };
    const [p1, p2] = polynomialPieces(spline);
    const a = p1!.coefficients.map((c) => c[0]!);
    const b = p2!.coefficients.map((c) => c[0]!);
    expect(a[0]! + a[1]! + a[2]!).toBeCloseTo(b[0]! + b[1]! + b[2]!, 12);
    expect(2 * a[2]! + a[1]!).toBeCloseTo(2 * b[2]! + b[1]!, 12);
    // p1 on [0, 1] starts at the first control point, p2 on [1, 2] ends at the last.
    expect(a[0]).toBeCloseTo(1, 12);
    expect(b[0]! + 2 * b[1]! + 4 * b[2]!).toBeCloseTo(2, 12);
  });
});
