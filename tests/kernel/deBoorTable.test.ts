import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { checkParameter, deBoorTable, evaluate, evaluateByInsertion, type Spline } from "../../src/kernel/index.js";
import fixtures from "../fixtures/scipy.json" with { type: "json" };
import { expectClose, magnitude, splineAndParameterArb } from "../helpers.js";

/** The lecture's example of Evaluation: B = [0,0,0,1,2,2,4,4,4] with seven control values. */
const B: Spline = {
  degree: 3,
  knots: [0, 0, 0, 1, 2, 2, 4, 4, 4],
  points: [0.4, 2.2, 0.6, 2.9, 1.0, 2.6, 1.4].map((v) => [v]),
};

describe("de Boor's triangular table", () => {
  it("at t = 3 on B has the control points p4 to p7, then 3, 2 and 1 new points, the last f(3)", () => {
    const table = deBoorTable(B, 3);
    expect(table.columns.map((c) => c.length)).toEqual([4, 3, 2, 1]);
    expect(table.columns[0]!.map((c) => c.index + 1)).toEqual([4, 5, 6, 7]);
    expect(table.columns.map((c) => c.map((cell) => cell.index + 1))).toEqual([[4, 5, 6, 7], [5, 6, 7], [6, 7], [7]]);
    expect(table.value[0]).toBeCloseTo(1.808333333333, 12);
    expect(table.value).toEqual(evaluateByInsertion(B, 3).value);
  });

  it("makes p5,1 = 1/3 p4 + 2/3 p5 at t = 3, the weight of the first insertion", () => {
    const cell = deBoorTable(B, 3).columns[1]![0]!;
    expect(cell.from).toEqual({ left: 0, right: 1, weight: 2 / 3 });
    expect(cell.point[0]).toBeCloseTo((1 / 3) * 2.9 + (2 / 3) * 1.0, 14);
    expect(cell.abscissa).toBeCloseTo(7 / 3, 14);
  });

  it("has D - s + 1 columns when t occurs s times: two at the double knot 2, one cell at either end", () => {
    expect(deBoorTable(B, 2).columns.map((c) => c.length)).toEqual([2, 1]);
    expect(deBoorTable(B, 1).columns.map((c) => c.length)).toEqual([3, 2, 1]);
    expect(deBoorTable(B, 0).columns).toEqual([
      [{ column: 0, row: 0, index: 0, position: 0, point: [0.4], abscissa: 0, from: null }],
    ]);
    expect(deBoorTable(B, 4).value).toEqual([1.4]);
  });

  it("keeps every cell for a t a hair from a knot, where a weight rounds to 0", () => {
    const table = deBoorTable(B, 5e-324);
    expect(table.columns.map((c) => c.length)).toEqual([4, 3, 2, 1]);
    expect(table.columns.flat().some((c) => c.from?.weight === 0)).toBe(true);
    expect(table.value).toEqual([0.4]);
  });

  it("refuses what evaluateByInsertion refuses, with the same message", () => {
    expect(() => deBoorTable(B, 5)).toThrow(checkParameter(B, 5)[0]!.message);
  });

  it("for every spline and t: each cell is its two parents mixed with its weight, and the last is f(t)", () => {
    fc.assert(
      fc.property(splineAndParameterArb, ({ spline, t }) => {
        const table = deBoorTable(spline, t);
        const D = spline.degree;
        const s = table.multiplicityBefore;
        const scale = magnitude(spline.points);
        expect(table.columns.map((c) => c.length)).toEqual(
          Array.from({ length: Math.max(1, D - s + 1) }, (_, r) => (s >= D ? 1 : D - s + 1 - r)),
        );
        table.columns.forEach((column, r) =>
          column.forEach((cell, row) => {
            expect([cell.column, cell.row]).toEqual([r, row]);
            expect(cell.index).toBe(table.columns[0]![0]!.index + r + row);
            if (r === 0) {
              expect(cell.from).toBeNull();
              expect(cell.point).toEqual([...spline.points[cell.position]!]);
              return;
            }
            const { left, right, weight } = cell.from!;
            expect([left, right]).toEqual([row, row + 1]);
            // In (0, 1); it rounds to 0 only for a t a hair from a knot.
            expect(weight).toBeGreaterThanOrEqual(0);
            expect(weight).toBeLessThanOrEqual(1);
            const [a, b] = [table.columns[r - 1]![left]!.point, table.columns[r - 1]![right]!.point];
            expectClose(
              cell.point,
              a.map((x, c) => (1 - weight) * x + weight * b[c]!),
              scale,
              1e-12,
            );
          }),
        );
        expectClose(table.value, evaluate(spline, t), scale, 1e-10);
        expect(table.columns[table.columns.length - 1]![0]!.position).toBe(table.evaluation.index);
      }),
    );
  });

  it("reads the same f(t) as scipy.interpolate.BSpline at every parameter of the fixtures", () => {
    for (const c of fixtures.cases as unknown as {
      degree: number;
      knots: number[];
      points: number[][];
      params: number[];
      values: number[][];
    }[]) {
      const spline: Spline = { degree: c.degree, knots: c.knots, points: c.points };
      c.params.forEach((t, i) => expectClose(deBoorTable(spline, t).value, c.values[i]!, magnitude(c.points), 1e-9));
    }
  });
});
