import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  checkKnots,
  checkPeriodic,
  checkSpline,
  checkUnclamped,
  clampEnds,
  derivativeAt,
  evaluate,
  periodicSpline,
  splineDomain,
  type Spline,
} from "../../src/kernel/index.js";
import fixtures from "../fixtures/scipy.json" with { type: "json" };
import { expectClose, knotVectorArb, magnitude } from "../helpers.js";

const AT_MOST = { ends: "at-most-D" } as const;
const codes = (problems: readonly { code: string }[]) => problems.map((p) => p.code);

/** de Boor's algorithm written out on the general form's knots u_1 .. u_m (no padding read). */
function deBoorGeneral(s: Spline, t: number): number[] {
  const D = s.degree;
  const u = (i: number) => s.knots[i - 1]!;
  const n = s.points.length;
  let k = D;
  while (k + 1 <= n - 1 && u(k + 1) <= t) k++;
  const d = Array.from({ length: D + 1 }, (_, j) => s.points[k - D + j]!.slice());
  for (let r = 1; r <= D; r++) {
    for (let j = D; j >= r; j--) {
      const i = k - D + j;
      const a = (t - u(i)) / (u(i + D + 1 - r) - u(i));
      d[j] = d[j]!.map((x, c) => (1 - a) * d[j - 1]![c]! + a * x);
    }
  }
  return d[D]!;
}

describe("the general form: ends of multiplicity at most D", () => {
  it("keeps the lecture's rule by default, with its messages unchanged", () => {
    expect(codes(checkKnots([0, 1, 2, 3, 4, 5], 3))).toEqual(["start-multiplicity", "end-multiplicity"]);
    expect(checkKnots([0, 1, 2, 3, 4, 5], 3)[0]!.message).toBe(
      "The first knot (0) occurs once; a degree-3 knot vector starts with it exactly 3 times.",
    );
    expect(checkKnots([0, 0, 0, 1, 1, 1], 3, { ends: "exactly-D" })).toEqual([]);
  });

  it("accepts uniform knots as the general form, whose domain is [b_D, b_(m-D+1)]", () => {
    const knots = [0, 1, 2, 3, 4, 5, 6, 7, 8];
    expect(checkKnots(knots, 3, AT_MOST)).toEqual([]);
    expect(splineDomain(knots, 3, AT_MOST)).toEqual({ from: 2, to: 6, fromKnot: 3, toKnot: 7, multiplicity: [1, 1] });
  });

  it("gives the lecture's domain [b_1, b_m] for the lecture's knots, in either form", () => {
    const B = [0, 0, 0, 1, 2, 2, 4, 4, 4];
    expect(splineDomain(B, 3)).toEqual({ from: 0, to: 4, fromKnot: 3, toKnot: 7, multiplicity: [3, 3] });
    expect(splineDomain(B, 3, AT_MOST)).toEqual(splineDomain(B, 3));
  });

  it("says what to change when the domain is empty or the vector too short", () => {
    expect(checkKnots([0, 1, 2, 3], 3, AT_MOST)).toEqual([
      {
        code: "too-short",
        index: null,
        message:
          "A degree-3 knot vector needs at least 6 knots (2D), so that its domain [b_3, b_(m-3+1)] is not empty; " +
          "it has 4: add 2 more.",
      },
    ]);
    expect(checkKnots([0, 1, 2, 2, 3, 4], 3, AT_MOST)).toEqual([
      {
        code: "empty-domain",
        index: 3,
        message: "The domain [b_3, b_4] is empty: knot 3 (2) and knot 4 (2) are equal; make knot 4 larger than knot 3.",
      },
    ]);
    expect(codes(checkKnots([0, 1, 1, 1, 1, 2, 3, 4], 3, AT_MOST))).toEqual(["too-many"]);
    expect(codes(checkKnots([0, 2, 1, 3, 4, 5], 3, AT_MOST))).toEqual(["decreasing"]);
  });

  it("refuses an ends rule it does not know, and never throws", () => {
    // The knots are judged by the lecture's rule besides.
    const problems = checkKnots([0, 1, 2, 3, 4, 5], 3, { ends: "loose" } as never);
    expect(codes(problems)).toEqual(["invalid-ends", "start-multiplicity", "end-multiplicity"]);
    expect(problems.slice(0, 1)).toEqual([
      {
        code: "invalid-ends",
        index: null,
        message:
          'The ends of a knot vector are "exactly-D" (the lecture\'s) or "at-most-D" (the general form); ' +
          'they were given as "loose".',
      },
    ]);
    const hostile = new Proxy(
      {},
      {
        get: () => {
          throw new Error("no");
        },
      },
    );
    expect(codes(checkKnots([0, 1], 1, hostile as never))).toEqual(["invalid-ends"]);
  });

  it("checks the points of a spline of the general form as checkSpline does", () => {
    const s = { degree: 2, knots: [0, 1, 2, 3, 4], points: [[0], [1], [2]] };
    expect(codes(checkUnclamped(s))).toEqual(["point-count"]);
    expect(checkUnclamped(s)[0]!.message).toBe(
      "A degree-2 knot vector of length 5 carries 4 control points (m - D + 1 = 5 - 2 + 1), but 3 were given.",
    );
    expect(codes(checkUnclamped({ degree: 2, knots: [0, 1], points: [[0], [Number.NaN]] }))).toEqual([
      "invalid-knots",
      "point-not-finite",
    ]);
    expect(checkUnclamped(null)).toEqual(checkSpline(null));
  });
});

describe("clampEnds: the same curve in the lecture's form", () => {
  const floating: Spline = {
    degree: 3,
    knots: [0, 1, 2, 3, 4, 5, 6, 7, 8],
    points: [
      [0, 0],
      [1, 3],
      [3, 4],
      [4, 1],
      [6, 1],
      [7, 3],
      [8, 2],
    ],
  };

  it("inserts each end of the domain until it occurs D times and drops what lies beyond", () => {
    const c = clampEnds(floating);
    expect(c.spline.knots).toEqual([2, 2, 2, 3, 4, 5, 6, 6, 6]);
    expect(c.start).toEqual({ at: 2, multiplicity: 1, inserted: 2, dropped: 2 });
    expect(c.end).toEqual({ at: 6, multiplicity: 1, inserted: 2, dropped: 2 });
    expect(checkSpline(c.spline)).toEqual([]);
  });

  it("starts the uniform cubic at (p1 + 4 p2 + p3) / 6, inside the polygon", () => {
    const [p1, p2, p3] = floating.points as number[][];
    const start = p1!.map((x, i) => (x + 4 * p2![i]! + p3![i]!) / 6);
    expectClose(clampEnds(floating).spline.points[0]!, start);
  });

  it("leaves a spline of the lecture's form as it is", () => {
    const B: Spline = { degree: 3, knots: [0, 0, 0, 1, 2, 2, 4, 4, 4], points: floating.points };
    const c = clampEnds(B);
    expect(c.spline).toEqual(B);
    expect(c.start).toEqual({ at: 0, multiplicity: 3, inserted: 0, dropped: 0 });
  });

  it("refuses a spline that is not of the general form with the first problem", () => {
    expect(() => clampEnds({ degree: 3, knots: [0, 1, 2, 3], points: [[0], [1]] })).toThrow(/needs at least 6 knots/);
  });

  it("is the curve of de Boor's algorithm on the domain, for every general knot vector (property)", () => {
    const general = fc
      .record({
        degree: fc.integer({ min: 1, max: 4 }),
        lead: fc.array(fc.integer({ min: 1, max: 9 }), { minLength: 0, maxLength: 4 }),
        tail: fc.array(fc.integer({ min: 1, max: 9 }), { minLength: 0, maxLength: 4 }),
        u: fc.double({ min: 0, max: 1, noNaN: true }),
      })
      .chain(({ degree, lead, tail, u }) =>
        knotVectorArb(degree).chain((clamped) => {
          // Take the lecture's vector and spread out the knots before b_D and after b_(m-D+1).
          const k = clamped.slice();
          const m = k.length;
          for (let i = 0; i < degree - 1; i++) k[degree - 2 - i] = k[degree - 1 - i]! - (lead[i] ?? 0) / 4;
          for (let i = 0; i < degree - 1; i++) k[m - degree + 1 + i] = k[m - degree + i]! + (tail[i] ?? 0) / 4;
          const n = m - degree + 1;
          return fc
            .array(
              fc.tuple(fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: -10, max: 10, noNaN: true })),
              {
                minLength: n,
                maxLength: n,
              },
            )
            .map((pts) => ({ spline: { degree, knots: k, points: pts.map((p) => [...p]) }, u }));
        }),
      );
    fc.assert(
      fc.property(general, ({ spline, u }) => {
        expect(checkUnclamped(spline)).toEqual([]);
        const before = JSON.stringify(spline);
        const { spline: clamped, domain } = clampEnds(spline);
        expect(JSON.stringify(spline)).toBe(before);
        expect(checkSpline(clamped)).toEqual([]);
        expect([clamped.knots[0], clamped.knots[clamped.knots.length - 1]]).toEqual([domain.from, domain.to]);
        const t = Math.min(domain.to, domain.from + u * (domain.to - domain.from));
        expectClose(evaluate(clamped, t), deBoorGeneral(spline, t), magnitude(spline.points), 1e-9);
      }),
    );
  });
});

describe("periodicSpline: a closed curve", () => {
  const square = [
    [0, 0],
    [2, 0],
    [2, 2],
    [0, 2],
  ];

  it("repeats the first D points and lays uniform knots, the domain [0, N]", () => {
    const c = periodicSpline(square, 3);
    expect(c.wrapped).toEqual([0, 1, 2, 3, 0, 1, 2]);
    expect(c.spline.knots).toEqual([-2, -1, 0, 1, 2, 3, 4, 5, 6]);
    expect(c.spline.points).toEqual([...square, ...square.slice(0, 3)]);
    expect([c.domain.from, c.domain.to, c.period]).toEqual([0, 4, 4]);
  });

  it("closes with derivatives 0 to D - 1 equal at the seam, and the D-th not (in general)", () => {
    const P = [
      [0, 0],
      [3, 1],
      [4, 3],
      [1, 4],
      [-1, 2],
    ];
    for (const D of [1, 2, 3, 4]) {
      const { spline, domain } = periodicSpline(P, D);
      const clamped = clampEnds(spline).spline;
      for (let r = 0; r < D; r++) {
        expectClose(derivativeAt(clamped, domain.from, r), derivativeAt(clamped, domain.to, r), 10, 1e-10);
      }
      const jump = derivativeAt(clamped, domain.from, D).map((x, i) => x - derivativeAt(clamped, domain.to, D)[i]!);
      expect(Math.hypot(...jump)).toBeGreaterThan(1e-6);
    }
  });

  it("needs at least D points (and 2), and says how many to add", () => {
    expect(
      checkPeriodic(
        [
          [0, 0],
          [1, 1],
        ],
        3,
      ),
    ).toEqual([
      {
        code: "point-count",
        index: null,
        message:
          "A closed curve of degree 3 repeats its first 3 points, so it needs at least 3 control points; " +
          "it has 2: add 1.",
      },
    ]);
    expect(
      codes(
        checkPeriodic(
          [
            [0, 0],
            [1, Infinity],
            [2, 2],
          ],
          2,
        ),
      ),
    ).toEqual(["point-not-finite"]);
    expect(codes(checkPeriodic([[0, 0]], 0))).toEqual(["invalid-degree"]);
    expect(() => periodicSpline([[0, 0]], 1)).toThrow(/at least 2 control points/);
  });

  it("does not change the points it is given", () => {
    const P = [
      [0, 0],
      [1, 2],
      [3, 1],
    ];
    const copy = structuredClone(P);
    const c = periodicSpline(P, 2);
    expect(P).toEqual(copy);
    expect(c.spline.points[3]).not.toBe(P[0]);
  });
});

interface FreeCase {
  name: string;
  degree: number;
  knots: number[];
  points: number[][];
  domain: [number, number];
  params: number[];
  values: number[][];
  derivatives: Record<string, number[][]>;
}
interface PeriodicCase {
  name: string;
  degree: number;
  points: number[][];
  knots: number[];
  wrapped: number[][];
  params: number[];
  values: number[][];
  nextPeriod: number[][];
  seam: { start: number[][]; end: number[][] };
}
const ends = (fixtures as unknown as { ends: { free: FreeCase[]; periodic: PeriodicCase[] } }).ends;

describe("the general form agrees with scipy.interpolate.BSpline to 1e-12", () => {
  it("has fixtures of degrees 1 to 5, and closed curves of degrees 1 to 4", () => {
    expect(new Set(ends.free.map((c) => c.degree))).toEqual(new Set([1, 2, 3, 4, 5]));
    expect(new Set(ends.periodic.map((c) => c.degree))).toEqual(new Set([1, 2, 3, 4]));
  });

  describe.each(ends.free.map((c) => [c.name, c] as const))("%s", (_name, c) => {
    const spline: Spline = { degree: c.degree, knots: c.knots, points: c.points };
    const scale = magnitude(c.points);

    it("has SciPy's domain t[k] .. t[n], and clampEnds gives BSpline's values and derivatives on it", () => {
      const d = splineDomain(c.knots, c.degree, AT_MOST);
      expect([d.from, d.to]).toEqual(c.domain);
      const clamped = clampEnds(spline).spline;
      c.params.forEach((t, i) => expectClose(evaluate(clamped, t), c.values[i]!, scale));
      for (const [order, values] of Object.entries(c.derivatives)) {
        const dscale = Math.max(scale, magnitude(values));
        c.params.forEach((t, i) => expectClose(derivativeAt(clamped, t, Number(order)), values[i]!, dscale, 1e-10));
      }
    });
  });

  describe.each(ends.periodic.map((c) => [c.name, c] as const))("closed, %s", (_name, c) => {
    const scale = magnitude(c.points);
    it("builds SciPy's knots and wrapped points, its values, and the same values one period on", () => {
      const closed = periodicSpline(c.points, c.degree);
      expect(closed.spline.knots).toEqual(c.knots);
      expect(closed.spline.points).toEqual(c.wrapped);
      const clamped = clampEnds(closed.spline).spline;
      c.params.forEach((t, i) => expectClose(evaluate(clamped, t), c.values[i]!, scale));
      c.params.forEach((t, i) => expectClose(evaluate(clamped, t), c.nextPeriod[i]!, scale, 1e-10));
    });
    it("has SciPy's derivatives at both sides of the seam, equal up to order D - 1", () => {
      const { spline, domain } = periodicSpline(c.points, c.degree);
      const clamped = clampEnds(spline).spline;
      for (let r = 0; r <= c.degree; r++) {
        const dscale = Math.max(scale, magnitude(c.seam.start[r]!), magnitude(c.seam.end[r]!));
        expectClose(derivativeAt(clamped, domain.from, r), c.seam.start[r]!, dscale, 1e-10);
        expectClose(derivativeAt(clamped, domain.to, r), c.seam.end[r]!, dscale, 1e-10);
        if (r < c.degree) expectClose(c.seam.start[r]!, c.seam.end[r]!, dscale, 1e-10);
      }
    });
  });
});
