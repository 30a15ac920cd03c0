import { describe, expect, it } from "vitest";
import {
  decoupleSurface,
  evaluateSurface,
  evaluateSurfaceByCurves,
  insertSurfaceKnot,
  surfaceGrid,
  type Direction,
  type Surface,
} from "../../src/kernel/index.js";
import fixtures from "../fixtures/scipy.json" with { type: "json" };
import { expectClose, magnitude } from "../helpers.js";

interface SurfaceCase {
  name: string;
  degreeU: number;
  degreeV: number;
  knotsU: number[];
  knotsV: number[];
  points: number[][][];
  params: [number, number][];
  values: number[][];
  insertions: { direction: Direction; t: number; knots: number[]; points: number[][][] }[];
  patches: { u: [number, number]; v: [number, number]; points: number[][][] }[];
}

const cases = (fixtures as unknown as { surfaces: SurfaceCase[] }).surfaces;

describe("the surface kernel agrees with scipy.interpolate.NdBSpline and insert to 1e-12", () => {
  it("has bicubic fixtures and mixed degrees from 1 to 4", () => {
    expect(cases.filter((c) => c.degreeU === 3 && c.degreeV === 3).length).toBeGreaterThanOrEqual(2);
    expect(new Set(cases.flatMap((c) => [c.degreeU, c.degreeV]))).toEqual(new Set([1, 2, 3, 4]));
  });

  describe.each(cases.map((c) => [c.name, c] as const))("%s", (_name, c) => {
    const surface: Surface = {
      degreeU: c.degreeU,
      degreeV: c.degreeV,
      knotsU: c.knotsU,
      knotsV: c.knotsV,
      points: c.points,
    };
    const scale = magnitude(c.points.flat());

    it("evaluateSurface gives NdBSpline's value at every pair of knots and random parameters", () => {
      c.params.forEach(([u, v], k) => expectClose(evaluateSurface(surface, u, v), c.values[k]!, scale));
    });

    it("curves of curves (de Boor by insertion on each row, then on the column) gives the same values", () => {
      c.params.forEach(([u, v], k) => expectClose(evaluateSurfaceByCurves(surface, u, v).value, c.values[k]!, scale));
    });

    it("surfaceGrid gives the same values on the grid of the parameters", () => {
      const us = [...new Set(c.params.map((p) => p[0]))];
      const vs = [...new Set(c.params.map((p) => p[1]))];
      const grid = surfaceGrid(surface, us, vs);
      c.params.forEach(([u, v], k) => expectClose(grid[vs.indexOf(v)]![us.indexOf(u)]!, c.values[k]!, scale));
    });

    it("inserting a knot in u or in v gives the knots and the net of insert on every row or column", () => {
      for (const ins of c.insertions) {
        const done = insertSurfaceKnot(surface, ins.direction, ins.t).surface;
        expect(ins.direction === "u" ? done.knotsU : done.knotsV).toEqual(ins.knots);
        expect(done.points.length).toBe(ins.points.length);
        done.points.forEach((row, j) => expectClose(row.flat(), ins.points[j]!.flat(), scale));
      }
    });

    it("decoupling gives the Bezier patches of insert applied in u and then in v", () => {
      const { patches } = decoupleSurface(surface);
      expect(patches.map((p) => [p.u, p.v])).toEqual(c.patches.map((p) => [p.u, p.v]));
      patches.forEach((p, k) => expectClose(p.points.flat(2), c.patches[k]!.points.flat(2), scale));
    });
  });
});
