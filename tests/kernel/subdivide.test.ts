import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  checkSubdivide,
  cornerCut,
  evaluateMany,
  insertKnot,
  laneRiesenfeld,
  MAX_LEVELS,
  MAX_SUBDIVISION_POINTS,
  polygonDistance,
  refine,
  spanMidpoints,
  subdivide,
  type Point,
  type Spline,
} from "../../src/kernel/index.js";
import fixtures from "../fixtures/scipy.json" with { type: "json" };
import { expectClose, magnitude, splineArb } from "../helpers.js";

/** Evenly spaced knots with the lecture's ends: [0 (D times), 1, 2, ..., L (D times)], for n = L + D points. */
const uniform = (degree: number, n: number): number[] => {
  const L = n - degree;
  return [
    ...Array<number>(degree).fill(0),
    ...Array.from({ length: L - 1 }, (_, i) => i + 1),
    ...Array<number>(degree).fill(L),
  ];
};
const POINTS: Point[] = [
  [0.4, 0.6],
  [1.2, 3.2],
  [3, 3.6],
  [4, 1],
  [5.4, 0.8],
  [6.4, 3.2],
  [7.6, 2],
];
const gap = (a: readonly Point[], b: readonly Point[]) =>
  Math.max(...a.map((p, i) => Math.max(...p.map((x, c) => Math.abs(x - b[i]![c]!)))));
const coordinate = fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true });
const pointsArb = (min: number) => fc.array(fc.tuple(coordinate, coordinate), { minLength: min, maxLength: 12 });

describe("subdivision", () => {
  it("inserts the midpoint of every span: [0,0,1,2,2] gains 1/2 and 3/2", () => {
    expect(spanMidpoints([0, 0, 1, 2, 2])).toEqual([0.5, 1.5]);
    expect(spanMidpoints([0, 0, 0, 1, 2, 2, 4, 4, 4])).toEqual([0.5, 1.5, 3]);
  });

  it("a uniform quadratic's 7 points become 12, 22, 42: the spans double, the distance quarters", () => {
    const levels = subdivide({ degree: 2, knots: uniform(2, 7), points: POINTS }, 3);
    expect(levels.map((l) => l.spline.points.length)).toEqual([7, 12, 22, 42]);
    expect(levels.map((l) => l.spline.knots.length - 2 * 2 + 1)).toEqual([5, 10, 20, 40]);
    for (let k = 1; k < levels.length; k++)
      expect(levels[k]!.distance.distance / levels[k - 1]!.distance.distance).toBeCloseTo(0.25, 12);
  });

  it("is Chaikin's corner cutting (end legs cut at their middle) for a uniform quadratic, level after level", () => {
    let points: Point[] = POINTS;
    for (const level of subdivide({ degree: 2, knots: uniform(2, 7), points: POINTS }, 4).slice(1)) {
      points = cornerCut(points).points;
      expect(gap(level.spline.points, points)).toBeLessThan(1e-13);
    }
  });

  it("is Lane and Riesenfeld's doubling and averaging, except at the first and last 2(D - 1) points", () => {
    for (const D of [2, 3, 4, 5]) {
      const levels = subdivide(
        {
          degree: D,
          knots: uniform(D, 3 * D + 1),
          points: uniform(D, 3 * D + 1)
            .slice(D - 1)
            .map((x, i) => [x, (i % 3) - 1]),
        },
        3,
      );
      for (const level of levels.slice(1)) {
        const before = levels[level.level - 1]!.spline.points;
        const lr = laneRiesenfeld(before, D).rounds[D - 1]!;
        const ins = level.spline.points;
        expect(lr).toHaveLength(ins.length);
        const inner = (p: readonly Point[]) => p.slice(2 * (D - 1), p.length - 2 * (D - 1));
        expect(inner(ins).length).toBeGreaterThan(0);
        expect(gap(inner(lr), inner(ins))).toBeLessThan(1e-12);
      }
    }
  });

  it("takes D rounds of averaging after doubling: 2n then 2n - 1, ..., 2n - D points", () => {
    const { doubled, rounds } = laneRiesenfeld(POINTS, 3);
    expect(doubled).toHaveLength(14);
    expect(rounds.map((r) => r.length)).toEqual([13, 12, 11]);
    expect(rounds[0]![1]).toEqual([(0.4 + 1.2) / 2, (0.6 + 3.2) / 2]);
  });

  it("refuses a number of levels it cannot make, and says what to change", () => {
    const s: Spline = { degree: 2, knots: uniform(2, 7), points: POINTS };
    expect(checkSubdivide(s, 3)).toEqual([]);
    expect(checkSubdivide(s, 2.5)[0]!.message).toBe(
      `The number of levels of subdivision is 2.5; it must be a whole number from 0 to ${MAX_LEVELS} ` +
        "(each level about doubles the control points).",
    );
    expect(checkSubdivide(s, "3")[0]!.message).toMatch(/is a string; it must be a whole number/);
    expect(checkSubdivide({ degree: 2, knots: [0, 1], points: [] }, 1)[0]!.code).toBe("invalid-knots");
    expect(() => subdivide(s, MAX_LEVELS + 1)).toThrow(checkSubdivide(s, MAX_LEVELS + 1)[0]!.message);
    expect(() => cornerCut(POINTS.slice(0, 2))).toThrow("Corner cutting needs at least 3 points");
    // A polygon that 8 levels would grow past MAX_SUBDIVISION_POINTS.
    const big: Spline = { degree: 2, knots: uniform(2, 200), points: Array.from({ length: 200 }, (_, i) => [i, 0]) };
    expect(checkSubdivide(big, 8)[0]!.message).toBe(
      `8 levels of subdivision would make ${200 + 255 * 198} control points, more than ${MAX_SUBDIVISION_POINTS}; ` +
        "ask for fewer levels.",
    );
    expect(checkSubdivide(big, 6)).toEqual([]);
  });

  it("for every spline: the curve is unchanged, and each level is the midpoints inserted one by one", () => {
    fc.assert(
      fc.property(splineArb, (spline) => {
        const [a, b] = [spline.knots[0]!, spline.knots[spline.knots.length - 1]!];
        const ts = Array.from({ length: 17 }, (_, i) => Math.min(b, a + ((b - a) * i) / 16));
        const levels = subdivide(spline, 2);
        const scale = magnitude(spline.points);
        const before = evaluateMany(spline, ts);
        for (const level of levels.slice(1)) {
          expectClose(evaluateMany(level.spline, ts), before, scale, 1e-9);
          let s = levels[level.level - 1]!.spline;
          for (const t of spanMidpoints(s.knots)) s = insertKnot(s, t).spline;
          expect(level.spline).toEqual(s);
          expect(level.inserted).toEqual(spanMidpoints(levels[level.level - 1]!.spline.knots));
          expect(level.insertions.map((i) => i.t)).toEqual(level.inserted);
          expect(level.spline.points.length).toBe(
            levels[level.level - 1]!.spline.points.length + level.inserted.length,
          );
        }
        expect(spline).toEqual(levels[0]!.spline);
      }),
    );
  });

  it("for every uniform quadratic: the corner cut is the refinement, and the polygon comes closer", () => {
    fc.assert(
      fc.property(pointsArb(3), (points) => {
        const s: Spline = { degree: 2, knots: uniform(2, points.length), points };
        const next = refine(s).spline;
        expect(gap(cornerCut(points).points, next.points)).toBeLessThan(1e-12);
        expect(polygonDistance(next).distance).toBeLessThanOrEqual(polygonDistance(s).distance * 0.25 + 1e-12);
      }),
    );
  });

  it("measures the distance at the Greville abscissae: 0 for a straight, evenly spread polygon", () => {
    const line: Spline = { degree: 3, knots: uniform(3, 6), points: [0, 1 / 3, 1, 2, 8 / 3, 3].map((x) => [x, 2 * x]) };
    expect(polygonDistance(line).distance).toBeLessThan(1e-14);
    const bent = polygonDistance({ degree: 2, knots: [0, 0, 1, 1], points: [[0], [1], [0]] });
    expect(bent).toEqual({ distance: 0.5, index: 1, point: [1], curvePoint: [0.5] });
  });

  it("makes the knots and polygons of scipy.interpolate.insert, level after level, to 1e-12", () => {
    const cases = (
      fixtures as unknown as {
        subdivision: { name: string; degree: number; levels: { knots: number[]; points: number[][] }[] }[];
      }
    ).subdivision;
    expect(cases.length).toBeGreaterThanOrEqual(5);
    for (const c of cases) {
      const first = c.levels[0]!;
      const levels = subdivide({ degree: c.degree, knots: first.knots, points: first.points }, c.levels.length - 1);
      levels.forEach((level, k) => {
        expect(level.spline.knots, c.name).toEqual(c.levels[k]!.knots);
        expectClose(level.spline.points.flat(), c.levels[k]!.points.flat(), 8, 1e-12);
      });
    }
  });
});
