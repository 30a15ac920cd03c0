import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  basis,
  deCasteljau,
  decouple,
  evaluate,
  evaluateByInsertion,
  evaluateMany,
  greville,
  insertKnot,
  multiplicity,
  polynomialPieces,
  support,
  toBezier,
  type Spline,
} from "../../src/kernel/index.js";
import { expectClose, magnitude, splineAndParameterArb, splineArb } from "../helpers.js";

const domain = (s: Spline): [number, number] => [s.knots[0]!, s.knots[s.knots.length - 1]!];
const samples = (s: Spline, count = 23): number[] => {
  const [a, b] = domain(s);
  return [...Array.from({ length: count }, (_, i) => Math.min(b, a + ((b - a) * i) / (count - 1))), ...s.knots];
};
const tol = 1e-10;

describe("properties of every valid spline", () => {
  it("the basis functions are non-negative and sum to 1 (partition of unity)", () => {
    fc.assert(
      fc.property(splineAndParameterArb, ({ spline, t }) => {
        const values = basis(spline.knots, spline.degree, t);
        expect(values).toHaveLength(spline.knots.length - spline.degree + 1);
        for (const v of values) expect(v).toBeGreaterThanOrEqual(-1e-15);
        expect(values.reduce((x, y) => x + y, 0)).toBeCloseTo(1, 12);
      }),
    );
  });

  it("f(t) is the combination of the control points with the basis functions as weights", () => {
    fc.assert(
      fc.property(splineAndParameterArb, ({ spline, t }) => {
        const w = basis(spline.knots, spline.degree, t);
        const dim = spline.points[0]!.length;
        const combo = Array.from({ length: dim }, (_, c) =>
          spline.points.reduce((acc, p, i) => acc + w[i]! * p[c]!, 0),
        );
        expectClose(evaluate(spline, t), combo, magnitude(spline.points), tol);
      }),
    );
  });

  it("inserting a knot leaves the curve unchanged and adds exactly one control point", () => {
    const arb = splineArb.chain((spline) => {
      const [a, b] = domain(spline);
      const insertable = spline.knots.filter((k) => k > a && k < b && multiplicity(spline.knots, k) < spline.degree);
      const t =
        insertable.length > 0
          ? fc.oneof(fc.double({ min: a, max: b, noNaN: true }), fc.constantFrom(...insertable))
          : fc.double({ min: a, max: b, noNaN: true });
      return t
        .filter((x) => x > a && x < b && multiplicity(spline.knots, x) < spline.degree)
        .map((x) => ({ spline, t: x }));
    });
    fc.assert(
      fc.property(arb, ({ spline, t }) => {
        const result = insertKnot(spline, t);
        expect(result.spline.points).toHaveLength(spline.points.length + 1);
        expect(result.multiplicityAfter).toBe(multiplicity(result.spline.knots, t));
        const ts = samples(spline);
        expectClose(evaluateMany(result.spline, ts), evaluateMany(spline, ts), magnitude(spline.points), tol);
      }),
    );
  });

  it("each new Greville abscissa is the stated convex combination of two adjacent old ones", () => {
    fc.assert(
      fc.property(splineAndParameterArb, ({ spline, t }) => {
        const [a, b] = domain(spline);
        fc.pre(t > a && t < b && multiplicity(spline.knots, t) < spline.degree);
        const result = insertKnot(spline, t);
        const xi = greville(spline.knots, spline.degree);
        const eta = greville(result.spline.knots, spline.degree);
        expect(result.grevilleBefore).toEqual(xi);
        expect(result.grevilleAfter).toEqual(eta);
        result.weights.forEach((w, i) => {
          expect(w.weight).toBeGreaterThanOrEqual(0);
          expect(w.weight).toBeLessThanOrEqual(1);
          expect(w.right - w.left).toBeLessThanOrEqual(1);
          expect(w.eta).toBeCloseTo((1 - w.weight) * xi[w.left]! + w.weight * xi[w.right]!, 10);
          const q = spline.points[w.left]!.map((x, c) => (1 - w.weight) * x + w.weight * spline.points[w.right]![c]!);
          expectClose(result.spline.points[i]!, q, magnitude(spline.points), 1e-14);
        });
      }),
    );
  });

  it("decoupling leaves the curve unchanged: each segment is the Bezier curve of its points", () => {
    fc.assert(
      fc.property(splineArb, fc.double({ min: 0, max: 1, noNaN: true }), (spline, s) => {
        const segments = toBezier(spline);
        const lectureWay = decouple(spline);
        expect(lectureWay.segments.length).toBe(segments.length);
        for (const [i, seg] of segments.entries()) {
          expect(seg.points).toHaveLength(spline.degree + 1);
          const [a, b] = seg.interval;
          const t = Math.min(b, a + s * (b - a));
          const scale = magnitude(spline.points);
          expectClose(deCasteljau(seg.points, s).value, evaluate(spline, t), scale, tol);
          expectClose(lectureWay.segments[i]!.points.flat(), seg.points.flat(), scale, tol);
        }
        for (const run of new Set(lectureWay.spline.knots.slice(spline.degree, -spline.degree))) {
          expect(multiplicity(lectureWay.spline.knots, run)).toBe(spline.degree);
        }
      }),
    );
  });

  it("f(t) lies in the convex hull of the D + 1 active control points", () => {
    fc.assert(
      fc.property(splineAndParameterArb, ({ spline, t }) => {
        const w = basis(spline.knots, spline.degree, t);
        const active = w.map((v, i) => [v, i] as const).filter(([v]) => v > 0);
        expect(active.length).toBeLessThanOrEqual(spline.degree + 1);
        const indices = active.map(([, i]) => i);
        expect(Math.max(...indices) - Math.min(...indices)).toBeLessThanOrEqual(spline.degree);
        // In every coordinate f(t) lies between the smallest and largest active coordinate.
        const value = evaluate(spline, t);
        value.forEach((x, c) => {
          const coords = indices.map((i) => spline.points[i]![c]!);
          expect(x).toBeGreaterThanOrEqual(Math.min(...coords) - 1e-9);
          expect(x).toBeLessThanOrEqual(Math.max(...coords) + 1e-9);
        });
      }),
    );
  });

  it("moving one control point changes the curve only on that point's support", () => {
    fc.assert(
      fc.property(splineArb, fc.nat(), fc.double({ min: 0.5, max: 5, noNaN: true }), (spline, pick, delta) => {
        const i = pick % spline.points.length;
        const moved: Spline = {
          ...spline,
          points: spline.points.map((p, j) => (j === i ? p.map((x) => x + delta) : p)),
        };
        const [lo, hi] = support(spline.knots, spline.degree, i);
        const ts = samples(spline, 41);
        const before = evaluateMany(spline, ts);
        const after = evaluateMany(moved, ts);
        const dim = spline.points[0]!.length;
        ts.forEach((t, k) => {
          const weight = basis(spline.knots, spline.degree, t)[i]!;
          for (let c = 0; c < dim; c++) {
            const change = after[k * dim + c]! - before[k * dim + c]!;
            // Outside the support not one bit changes; inside, the change is delta times f_i(t).
            if (t < lo || t > hi) expect(change).toBe(0);
            else expect(change).toBeCloseTo(delta * weight, 9);
          }
          if (t > lo && t < hi) expect(weight).toBeGreaterThan(0);
        });
      }),
    );
  });

  it("evaluateByInsertion equals evaluate, after D minus the multiplicity of t insertions", () => {
    fc.assert(
      fc.property(splineAndParameterArb, ({ spline, t }) => {
        const result = evaluateByInsertion(spline, t);
        expectClose(result.value, evaluate(spline, t), magnitude(spline.points), tol);
        expect(result.steps).toHaveLength(spline.degree - multiplicity(spline.knots, t));
        expect(greville(result.spline.knots, spline.degree)[result.index]).toBeCloseTo(t, 12);
      }),
    );
  });

  it("evaluateMany agrees with evaluate on sorted, unsorted and repeated parameters", () => {
    fc.assert(
      fc.property(splineArb, fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { maxLength: 40 }), (spline, us) => {
        const [a, b] = domain(spline);
        const ts = [...us.map((u) => Math.min(b, a + u * (b - a))), ...spline.knots, a, b];
        const flat = evaluateMany(spline, ts);
        const dim = spline.points[0]!.length;
        expect(flat).toHaveLength(ts.length * dim);
        ts.forEach((t, k) =>
          expectClose(flat.subarray(k * dim, k * dim + dim), evaluate(spline, t), magnitude(spline.points), tol),
        );
      }),
    );
  });
});

describe("polynomial pieces", () => {
  it("each piece, written in powers of t, agrees with the spline on its interval", () => {
    fc.assert(
      fc.property(splineArb, fc.double({ min: 0, max: 1, noNaN: true }), (spline, s) => {
        const pieces = polynomialPieces(spline);
        expect(pieces.map((p) => p.interval)).toEqual(toBezier(spline).map((seg) => seg.interval));
        for (const { interval, coefficients } of pieces) {
          const t = interval[0] + s * (interval[1] - interval[0]);
          const value = coefficients[0]!.map((_, c) => coefficients.reduce((acc, cj, j) => acc + cj[c]! * t ** j, 0));
          const scale = magnitude(spline.points) * Math.max(1, Math.abs(t)) ** spline.degree * 10;
          expectClose(value, evaluate(spline, Math.min(interval[1], t)), scale, 1e-9);
        }
      }),
    );
  });
});
