import { describe, expect, it } from "vitest";
import {
  basis,
  deCasteljau,
  decouple,
  derivativeAt,
  evaluate,
  evaluateByInsertion,
  evaluateMany,
  greville,
  insertKnot,
  toBezier,
  type Spline,
} from "../../src/kernel/index.js";
import fixtures from "../fixtures/scipy.json" with { type: "json" };
import { expectClose, magnitude } from "../helpers.js";

interface Case {
  name: string;
  degree: number;
  knots: number[];
  points: number[][];
  params: number[];
  values: number[][];
  derivatives: Record<string, number[][]>;
  basis: number[][];
  greville: number[];
  insertions: { t: number; knots: number[]; points: number[][] }[];
  bezier: { interval: [number, number]; points: number[][] }[];
  bernstein: { points: number[][]; s: number[]; values: number[][] };
}

const cases = fixtures.cases as unknown as Case[];

describe("the kernel agrees with scipy.interpolate to 1e-12", () => {
  it("has fixtures for degrees 1 to 5 in dimensions 1, 2 and 3, and high degrees up to 12", () => {
    expect(new Set(cases.map((c) => c.degree))).toEqual(new Set([1, 2, 3, 4, 5, 6, 8, 10, 12]));
    expect(new Set(cases.map((c) => c.points[0]!.length))).toEqual(new Set([1, 2, 3]));
  });

  describe.each(cases.map((c) => [c.name, c] as const))("%s", (_name, c) => {
    const spline: Spline = { degree: c.degree, knots: c.knots, points: c.points };
    const scale = magnitude(c.points);

    it("evaluate gives BSpline's value at every knot, both ends and random parameters", () => {
      c.params.forEach((t, i) => expectClose(evaluate(spline, t), c.values[i]!, scale));
    });

    it("evaluateMany gives the same values, interleaved", () => {
      const flat = evaluateMany(spline, c.params);
      expectClose(flat, c.values.flat(), scale);
    });

    it("evaluateMany gives the same values for the parameters in reverse order", () => {
      const flat = evaluateMany(spline, [...c.params].reverse());
      expectClose(flat, [...c.values].reverse().flat(), scale);
    });

    it("evaluateByInsertion reads the same value off the refined polygon", () => {
      c.params.forEach((t, i) => expectClose(evaluateByInsertion(spline, t).value, c.values[i]!, scale));
    });

    it("derivativeAt gives BSpline's derivatives of orders 1 to D + 1", () => {
      for (const [order, values] of Object.entries(c.derivatives)) {
        const dscale = Math.max(scale, magnitude(values));
        c.params.forEach((t, i) => expectClose(derivativeAt(spline, t, Number(order)), values[i]!, dscale));
      }
    });

    it("basis gives the n basis functions at every parameter", () => {
      c.params.forEach((t, i) => expectClose(basis(c.knots, c.degree, t), c.basis[i]!));
    });

    it("greville gives the averages of D consecutive knots", () => {
      expectClose(greville(c.knots, c.degree), c.greville, magnitude(c.knots));
    });

    it("insertKnot gives the knots and points of scipy.interpolate.insert", () => {
      for (const ins of c.insertions) {
        const result = insertKnot(spline, ins.t);
        expect(result.spline.knots).toEqual(ins.knots);
        expectClose(result.spline.points.flat(), ins.points.flat(), scale);
      }
    });

    it("toBezier and decouple give the Bezier points that repeated scipy insertion leaves", () => {
      const fast = toBezier(spline);
      const slow = decouple(spline).segments;
      expect(fast.map((s) => s.interval)).toEqual(c.bezier.map((s) => s.interval));
      expect(slow.map((s) => s.interval)).toEqual(c.bezier.map((s) => s.interval));
      fast.forEach((s, i) => expectClose(s.points.flat(), c.bezier[i]!.points.flat(), scale));
      slow.forEach((s, i) => expectClose(s.points.flat(), c.bezier[i]!.points.flat(), scale));
    });

    it("deCasteljau gives the Bezier curve of D + 1 points", () => {
      const { points, s, values } = c.bernstein;
      s.forEach((si, i) => expectClose(deCasteljau(points, si).value, values[i]!, magnitude(points)));
    });
  });
});
