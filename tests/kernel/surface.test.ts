import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  basis,
  checkSurface,
  checkSurfaceInsertion,
  checkSurfaceParameters,
  decoupleSurface,
  deCasteljau,
  evaluate,
  evaluateSurface,
  evaluateSurfaceByCurves,
  insertSurfaceKnot,
  multiplicity,
  surfaceDimension,
  surfaceGrid,
  surfaceIsolines,
  SplineError,
  type Surface,
} from "../../src/kernel/index.js";
import { expectClose, knotVectorArb, magnitude } from "../helpers.js";

/** A bicubic surface over [0,2] x [0,1]: 5 x 4 control points, one interior knot in u. */
const bicubic: Surface = {
  degreeU: 3,
  degreeV: 3,
  knotsU: [0, 0, 0, 1, 2, 2, 2],
  knotsV: [0, 0, 0, 1, 1, 1],
  points: [0, 1, 2, 3].map((j) => [0, 1, 2, 3, 4].map((i) => [i, j, Math.sin(i + j)])),
};

const coordinate = fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true });

/** A valid surface: degrees 1..4 in each direction, a net of points in space. */
const surfaceArb: fc.Arbitrary<Surface> = fc
  .record({ degreeU: fc.integer({ min: 1, max: 4 }), degreeV: fc.integer({ min: 1, max: 4 }) })
  .chain(({ degreeU, degreeV }) =>
    fc.tuple(knotVectorArb(degreeU), knotVectorArb(degreeV)).chain(([knotsU, knotsV]) => {
      const nU = knotsU.length - degreeU + 1;
      const nV = knotsV.length - degreeV + 1;
      const point = fc.tuple(coordinate, coordinate, coordinate);
      const row = fc.array(point, { minLength: nU, maxLength: nU });
      return fc
        .array(row, { minLength: nV, maxLength: nV })
        .map((points): Surface => ({ degreeU, degreeV, knotsU, knotsV, points }));
    }),
  );

const domainOf = (knots: readonly number[]): [number, number] => [knots[0]!, knots[knots.length - 1]!];
const parameterIn = (knots: readonly number[]) => {
  const [a, b] = domainOf(knots);
  return fc.oneof(fc.double({ min: a, max: b, noNaN: true }), fc.constantFrom(...knots));
};
const withParameters = surfaceArb.chain((surface) =>
  fc.record({ surface: fc.constant(surface), u: parameterIn(surface.knotsU), v: parameterIn(surface.knotsV) }),
);
const scaleOf = (s: Surface) => magnitude(s.points.flat());
const runs = { numRuns: 60 };

describe("a tensor-product surface", () => {
  it("has as many control points as the product of the dimensions of its two curve spaces", () => {
    expect(surfaceDimension(bicubic.knotsU, 3, bicubic.knotsV, 3)).toEqual({ u: 5, v: 4, total: 20 });
  });

  it("is evaluated as curves of curves: each row at u, then the column of their values at v", () => {
    const rows = bicubic.points.map((row) => evaluate({ degree: 3, knots: bicubic.knotsU, points: row }, 0.7));
    const expected = evaluate({ degree: 3, knots: bicubic.knotsV, points: rows }, 0.4);
    expectClose(evaluateSurface(bicubic, 0.7, 0.4), expected);
    const steps = evaluateSurfaceByCurves(bicubic, 0.7, 0.4);
    expect(steps.rows).toHaveLength(4);
    steps.rows.forEach((r, j) => expectClose(r.value, rows[j]!));
    expect(steps.columnEvaluation.steps).toHaveLength(3);
    expectClose(steps.value, expected);
  });

  it("starts at its first control point and ends at its last: both directions are clamped", () => {
    expectClose(evaluateSurface(bicubic, 0, 0), bicubic.points[0]![0]!);
    expectClose(evaluateSurface(bicubic, 2, 1), bicubic.points[3]![4]!);
  });

  it("is a Bezier patch in v on [0,1], since knotsV is the Bezier knot vector", () => {
    const column = bicubic.points.map((row) => row[0]!);
    expectClose(evaluateSurface(bicubic, 0, 0.3), deCasteljau(column, 0.3).value);
  });

  it("has isolines that are B-spline curves of the other direction and lie on the surface", () => {
    const [atU, atV] = surfaceIsolines(bicubic, { u: [0.5], v: [0.25] }, 5);
    expect(atU!.fixed).toBe("u");
    expect(atU!.curve.knots).toEqual(bicubic.knotsV);
    expect(atU!.points).toHaveLength(5);
    atU!.points.forEach((p, k) => expectClose(p, evaluateSurface(bicubic, 0.5, k / 4)));
    expect(atV!.curve.knots).toEqual(bicubic.knotsU);
    atV!.points.forEach((p, k) => expectClose(p, evaluateSurface(bicubic, (2 * k) / 4, 0.25)));
  });

  it("gains one column of control points when a knot is inserted in u, and one row in v", () => {
    const inU = insertSurfaceKnot(bicubic, "u", 0.5);
    expect(inU.surface.knotsU).toEqual([0, 0, 0, 0.5, 1, 2, 2, 2]);
    expect(inU.surface.points.map((r) => r.length)).toEqual([6, 6, 6, 6]);
    expect(inU.insertions).toHaveLength(4);
    const inV = insertSurfaceKnot(bicubic, "v", 0.5);
    expect(inV.surface.points).toHaveLength(5);
    expect(inV.insertions).toHaveLength(5);
  });

  it("decouples into one bicubic Bezier patch per rectangle of knot intervals", () => {
    const d = decoupleSurface(bicubic);
    expect(d.patches.map((p) => [p.u, p.v])).toEqual([
      [
        [0, 1],
        [0, 1],
      ],
      [
        [1, 2],
        [0, 1],
      ],
    ]);
    expect(d.patches[0]!.points.map((r) => r.length)).toEqual([4, 4, 4, 4]);
    expect(d.surface.knotsU).toEqual([0, 0, 0, 1, 1, 1, 2, 2, 2]);
  });

  it("does not change the surface it is given", () => {
    const copy = JSON.stringify(bicubic);
    evaluateSurfaceByCurves(bicubic, 1.2, 0.6);
    insertSurfaceKnot(bicubic, "v", 0.3);
    decoupleSurface(bicubic);
    surfaceIsolines(bicubic, { u: [1], v: [0.5] });
    expect(JSON.stringify(bicubic)).toBe(copy);
  });
});

describe("checkSurface says what to change and never throws", () => {
  it("finds nothing wrong with a valid surface", () => {
    expect(checkSurface(bicubic)).toEqual([]);
  });

  it("names the direction of a bad knot vector", () => {
    const [problem] = checkSurface({ ...bicubic, knotsV: [0, 0, 1, 1, 1] });
    expect(problem!.code).toBe("invalid-knots");
    expect(problem!.message).toMatch(/^In v: The first knot \(0\) occurs twice/);
  });

  it("counts the rows the knot vector in v asks for", () => {
    const [problem] = checkSurface({ ...bicubic, points: bicubic.points.slice(1) });
    expect(problem!.code).toBe("point-count");
    expect(problem!.message).toContain("the net has 4 rows");
    expect(problem!.message).toContain("but 3 were given");
  });

  it("names the row of a bad point", () => {
    const points = bicubic.points.map((row, j) => (j === 2 ? row.map((p, i) => (i === 1 ? [0, NaN, 0] : p)) : row));
    const [problem] = checkSurface({ ...bicubic, points });
    expect(problem!.code).toBe("point-not-finite");
    expect(problem!.message).toBe(
      "Row 3 of the net: Coordinate 2 of control point 2 is NaN; it must be a finite number.",
    );
  });

  it("refuses rows of points of different dimensions", () => {
    const points = bicubic.points.map((row, j) => (j === 1 ? row.map((p) => p.slice(0, 2)) : row));
    expect(checkSurface({ ...bicubic, points }).map((p) => p.code)).toEqual(["point-dimension"]);
  });

  it("answers anything at all with a list of problems", () => {
    const hostile = [
      null,
      undefined,
      42,
      "surface",
      [],
      {},
      { ...bicubic, points: "net" },
      { ...bicubic, points: [[null]] },
      new Proxy(
        {},
        {
          get() {
            throw new Error("no");
          },
        },
      ),
    ];
    for (const x of hostile) {
      const problems = checkSurface(x);
      expect(problems.length).toBeGreaterThan(0);
      for (const p of problems) expect(p.message.length).toBeGreaterThan(10);
    }
  });

  it("lists the refusal each surface function throws: parameters and insertions named by direction", () => {
    expect(checkSurfaceParameters(bicubic, 3, 0)[0]!.message).toBe(
      "The parameter u = 3 lies outside the surface's u-domain [0, 2].",
    );
    expect(() => evaluateSurface(bicubic, 3, 0)).toThrow(SplineError);
    expect(checkSurfaceInsertion(bicubic, "v", 1)[0]!.message).toMatch(/^In v: /);
    expect(() => insertSurfaceKnot(bicubic, "v", 1)).toThrow(/^In v: /);
    expect(checkSurfaceInsertion(bicubic, "w", 0.5)[0]!.message).toContain('"u"');
    expect(checkSurfaceInsertion(bicubic, "u", 0.5)).toEqual([]);
  });
});

describe("properties of every valid surface", () => {
  it("its basis functions N_i(u) M_j(v) are non-negative and sum to 1 (partition of unity)", () => {
    fc.assert(
      fc.property(withParameters, ({ surface, u, v }) => {
        const Nu = basis(surface.knotsU, surface.degreeU, u);
        const Mv = basis(surface.knotsV, surface.degreeV, v);
        const products = Mv.flatMap((m) => Nu.map((n) => n * m));
        expect(products).toHaveLength(
          surfaceDimension(surface.knotsU, surface.degreeU, surface.knotsV, surface.degreeV).total,
        );
        for (const w of products) expect(w).toBeGreaterThanOrEqual(-1e-15);
        expect(products.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 12);
        // S(u, v) is the combination of the net with these weights.
        const combo = [0, 1, 2].map((c) =>
          surface.points.reduce((acc, row, j) => acc + row.reduce((s, p, i) => s + Nu[i]! * Mv[j]! * p[c]!, 0), 0),
        );
        expectClose(evaluateSurface(surface, u, v), combo, scaleOf(surface), 1e-10);
      }),
      runs,
    );
  });

  it("S(u, v) lies in the convex hull of the (Du + 1)(Dv + 1) control points that play a role (their box)", () => {
    fc.assert(
      fc.property(withParameters, ({ surface, u, v }) => {
        const Nu = basis(surface.knotsU, surface.degreeU, u);
        const Mv = basis(surface.knotsV, surface.degreeV, v);
        const active = surface.points.flatMap((row, j) => row.filter((_, i) => Nu[i]! * Mv[j]! > 0));
        expect(active.length).toBeLessThanOrEqual((surface.degreeU + 1) * (surface.degreeV + 1));
        const value = evaluateSurface(surface, u, v);
        const slack = 1e-10 * Math.max(1, scaleOf(surface));
        for (let c = 0; c < 3; c++) {
          expect(value[c]!).toBeGreaterThanOrEqual(Math.min(...active.map((p) => p[c]!)) - slack);
          expect(value[c]!).toBeLessThanOrEqual(Math.max(...active.map((p) => p[c]!)) + slack);
        }
      }),
      runs,
    );
  });

  it("curves of curves in either order give the same point: u first or v first", () => {
    fc.assert(
      fc.property(withParameters, ({ surface, u, v }) => {
        const vFirst = surface.points[0]!.map((_, i) =>
          evaluate({ degree: surface.degreeV, knots: surface.knotsV, points: surface.points.map((r) => r[i]!) }, v),
        );
        const other = evaluate({ degree: surface.degreeU, knots: surface.knotsU, points: vFirst }, u);
        expectClose(evaluateSurface(surface, u, v), other, scaleOf(surface), 1e-10);
        expectClose(evaluateSurfaceByCurves(surface, u, v).value, other, scaleOf(surface), 1e-10);
        expectClose(surfaceGrid(surface, [u], [v])[0]![0]!, other, scaleOf(surface), 1e-10);
      }),
      runs,
    );
  });

  it("inserting a knot in u or in v leaves the surface unchanged", () => {
    const arb = withParameters.chain(({ surface, u, v }) => {
      const [a, b] = domainOf(surface.knotsU);
      const [c, d] = domainOf(surface.knotsV);
      return fc.record({
        surface: fc.constant(surface),
        u: fc.constant(u),
        v: fc.constant(v),
        direction: fc.constantFrom("u" as const, "v" as const),
        tu: fc.double({ min: a, max: b, noNaN: true }),
        tv: fc.double({ min: c, max: d, noNaN: true }),
      });
    });
    fc.assert(
      fc.property(arb, ({ surface, u, v, direction, tu, tv }) => {
        const t = direction === "u" ? tu : tv;
        const knots = direction === "u" ? surface.knotsU : surface.knotsV;
        const degree = direction === "u" ? surface.degreeU : surface.degreeV;
        const [a, b] = domainOf(knots);
        const ok = t > a && t < b && multiplicity(knots, t) < degree;
        expect(checkSurfaceInsertion(surface, direction, t).length === 0).toBe(ok);
        if (!ok) return;
        const after = insertSurfaceKnot(surface, direction, t).surface;
        expect(checkSurface(after)).toEqual([]);
        expectClose(evaluateSurface(after, u, v), evaluateSurface(surface, u, v), scaleOf(surface), 1e-10);
      }),
      runs,
    );
  });

  it("decoupling leaves the surface unchanged, and each patch is the Bezier patch of its net", () => {
    fc.assert(
      fc.property(withParameters, ({ surface, u, v }) => {
        const d = decoupleSurface(surface);
        const scale = scaleOf(surface);
        expectClose(evaluateSurface(d.surface, u, v), evaluateSurface(surface, u, v), scale, 1e-10);
        expectClose(evaluateSurface(d.halfway, u, v), evaluateSurface(surface, u, v), scale, 1e-10);
        const patch = d.patches.find((p) => p.u[0] <= u && u <= p.u[1] && p.v[0] <= v && v <= p.v[1])!;
        const s = (u - patch.u[0]) / (patch.u[1] - patch.u[0]);
        const r = (v - patch.v[0]) / (patch.v[1] - patch.v[0]);
        const rows = patch.points.map((row) => deCasteljau(row, s).value);
        expectClose(deCasteljau(rows, r).value, evaluateSurface(surface, u, v), scale, 1e-9);
      }),
      runs,
    );
  });
});
