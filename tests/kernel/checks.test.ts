import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  SplineError,
  checkInsertion,
  checkKnots,
  checkParameter,
  checkSpline,
  derivativeAt,
  evaluate,
  insertKnot,
  toBezier,
  type Spline,
  type SplineProblem,
} from "../../src/kernel/index.js";
import { splineArb } from "../helpers.js";

const O: Spline = {
  degree: 3,
  knots: [0, 0, 0, 2, 4, 4, 4],
  points: [
    [0, 0],
    [1, 2],
    [2, -1],
    [3, 2],
    [4, 0],
  ],
};

const full: Spline = {
  degree: 3,
  knots: [0, 0, 0, 2, 2, 2, 4, 4, 4],
  points: [[0], [1], [2], [3], [4], [5], [6]],
};

const codes = (problems: SplineProblem[]) => problems.map((p) => [p.code, p.index]);

/** What f threw, or null when it returned. */
function thrownBy(f: () => unknown): unknown {
  try {
    f();
    return null;
  } catch (e) {
    return e;
  }
}

/** problems is [] exactly when f returns; otherwise f throws the SplineError of the first problem. */
function expectAgreement(problems: SplineProblem[], f: () => unknown): void {
  const thrown = thrownBy(f);
  if (problems.length === 0) {
    expect(thrown).toBeNull();
    return;
  }
  expect(thrown).toBeInstanceOf(SplineError);
  const error = thrown as SplineError;
  expect(error.message).toBe(problems[0]!.message);
  expect(error.code).toBe(problems[0]!.code);
  expect(error.problems).toEqual(problems[0]!.knotProblems ?? []);
}

/** Every problem has a code, a sensible index and a message of some words. */
function expectWellFormed(problems: unknown): void {
  expect(Array.isArray(problems)).toBe(true);
  for (const p of problems as SplineProblem[]) {
    expect(typeof p.code).toBe("string");
    expect(typeof p.message).toBe("string");
    expect(p.message.length).toBeGreaterThan(10);
    expect(p.index === null || (Number.isInteger(p.index) && p.index >= 0)).toBe(true);
  }
}

/** The spline as given, or broken in one of the ways a student's input can be. */
function brokenArb(s: Spline): fc.Arbitrary<unknown> {
  const n = s.points.length;
  const withPoint = (i: number, p: unknown) => ({ ...s, points: s.points.map((q, j) => (j === i ? p : q)) });
  return fc.oneof(
    { arbitrary: fc.constant(s), weight: 4 },
    fc.constant({ ...s, points: s.points.slice(1) }),
    fc.constant({ ...s, points: [...s.points, s.points[0]!] }),
    fc.constant({ ...s, points: [] }),
    fc
      .tuple(fc.nat(n - 1), fc.constantFrom(Number.NaN, Infinity, "1", null, undefined, 1n))
      .map(([i, x]) => withPoint(i, [x, ...s.points[i]!.slice(1)])),
    fc.nat(n - 1).map((i) => withPoint(i, [...s.points[i]!, 0])),
    fc.nat(n - 1).map((i) => withPoint(i, "point")),
    fc.constantFrom(0, 2.5, -1, "3", Number.NaN, undefined).map((degree) => ({ ...s, degree })),
    fc.constant({ ...s, degree: s.degree + 1 }),
    fc.constant({ ...s, knots: [...s.knots].reverse() }),
    fc.constant({ ...s, knots: s.knots.slice(1), points: s.points.slice(1) }),
    fc.constant({ ...s, knots: s.knots.map((k, i) => (i === 1 ? Number.NaN : k)) }),
    fc.constant({ ...s, knots: Float64Array.from(s.knots) }),
    fc.constant({ ...s, points: "points" }),
    fc.constant({ degree: s.degree, knots: s.knots }),
    fc.constantFrom(null, undefined, 3, "spline", [s]),
  );
}

/** A parameter for s: often in its domain or on a knot, sometimes outside, sometimes not a number. */
function parameterArb(s: Spline): fc.Arbitrary<unknown> {
  const a = s.knots[0]!;
  const b = s.knots[s.knots.length - 1]!;
  const margin = (b - a) / 4;
  return fc.oneof(
    { arbitrary: fc.double({ min: a, max: b, noNaN: true }), weight: 3 },
    { arbitrary: fc.constantFrom(...s.knots), weight: 3 },
    fc.double({ min: a - margin, max: b + margin, noNaN: true }),
    fc.constantFrom(a - 1e-9, b + 1e-9, Number.NaN, Infinity, -Infinity, "1", undefined, null, 1n, [a]),
  );
}

const caseArb = splineArb.chain((s) => fc.tuple(brokenArb(s), parameterArb(s)));

const hostileValue = fc.anything({
  withBigInt: true,
  withBoxedValues: true,
  withDate: true,
  withMap: true,
  withSet: true,
  withNullPrototype: true,
  withSparseArray: true,
  withTypedArray: true,
});

/** A spline-shaped object whose parts are anything. */
const hostileSpline = fc.oneof(
  hostileValue,
  fc.record({ degree: hostileValue, knots: hostileValue, points: hostileValue }),
  fc.record({
    degree: fc.constant(2),
    knots: fc.constant([0, 0, 1, 2, 2]),
    points: fc.array(fc.oneof(hostileValue, fc.array(hostileValue)), { minLength: 4, maxLength: 4 }),
  }),
);

/** A Proxy that throws on every look, and one whose every look throws after `after` of them. */
function throwing<T extends object>(target: T, after = 0): T {
  let looks = 0;
  const trap = () => {
    if (looks++ >= after) throw new Error("no");
  };
  return new Proxy(target, {
    get(t, prop) {
      trap();
      return Reflect.get(t, prop) as unknown;
    },
    has(t, prop) {
      trap();
      return Reflect.has(t, prop);
    },
    ownKeys(t) {
      trap();
      return Reflect.ownKeys(t);
    },
    getOwnPropertyDescriptor(t, prop) {
      trap();
      return Reflect.getOwnPropertyDescriptor(t, prop);
    },
    getPrototypeOf(t) {
      trap();
      return Reflect.getPrototypeOf(t);
    },
  });
}

function revoked(): object {
  const { proxy, revoke } = Proxy.revocable({}, {});
  revoke();
  return proxy;
}

function circular(): Record<string, unknown> {
  const spline: Record<string, unknown> = { degree: 2, knots: [0, 0, 1, 1] };
  const point: unknown[] = [0];
  point.push(point);
  spline.points = [point, spline, [1]];
  spline.self = spline;
  return spline;
}

const checks = [
  (s: unknown, t: unknown) => checkSpline(s).concat(checkParameter(s, t)),
  (s: unknown, t: unknown) => checkInsertion(s, t),
];

describe("checkInsertion", () => {
  it("returns [] for a knot that insertKnot accepts", () => {
    expect(checkInsertion(O, 1)).toEqual([]);
    expect(checkInsertion(O, 2)).toEqual([]);
    expect(checkInsertion(full, 1)).toEqual([]);
  });

  it("says when a knot already occurs as often as the degree allows", () => {
    expect(checkInsertion(full, 2)).toEqual([
      {
        code: "multiplicity-full",
        index: null,
        message:
          "2 is already a knot and occurs 3 times, the most a degree-3 knot vector allows; " +
          "it cannot be inserted again.",
      },
    ]);
    expect(checkInsertion(O, 0)[0]!.message).toBe(
      "0 is an end of the domain and occurs 3 times, the most a degree-3 knot vector allows; " +
        "it cannot be inserted again.",
    );
    const twice = insertKnot(insertKnot(O, 2).spline, 2).spline;
    expect(codes(checkInsertion(twice, 2))).toEqual([["multiplicity-full", null]]);
  });

  it("says when the new knot lies outside the domain or is not a number", () => {
    expect(checkInsertion(O, 7)).toEqual([
      {
        code: "parameter-out-of-domain",
        index: null,
        message: "The parameter of the new knot = 7 lies outside the spline's domain [0, 4].",
      },
    ]);
    expect(checkInsertion(O, "1")).toEqual([
      {
        code: "parameter-not-finite",
        index: null,
        message: 'The parameter of the new knot is "1"; it must be a finite number.',
      },
    ]);
    expect(checkInsertion(O, 10n)[0]!.message).toBe(
      "The parameter of the new knot is 10n; it must be a finite number.",
    );
  });

  it("is [] exactly when insertKnot succeeds, and otherwise starts with the refusal insertKnot throws", () => {
    fc.assert(
      fc.property(caseArb, ([s, t]) => {
        const problems = checkInsertion(s, t);
        expectWellFormed(problems);
        expectAgreement(problems, () => insertKnot(s as Spline, t as number));
      }),
      { numRuns: 1500 },
    );
  });
});

describe("checkParameter", () => {
  it("returns [] for a parameter in the domain, both ends included", () => {
    for (const t of [0, 1, 2, 3.9, 4]) expect(checkParameter(O, t)).toEqual([]);
  });

  it("says when t lies outside the domain or is not a finite number", () => {
    expect(checkParameter(O, 4.5)).toEqual([
      {
        code: "parameter-out-of-domain",
        index: null,
        message: "The parameter t = 4.5 lies outside the spline's domain [0, 4].",
      },
    ]);
    expect(checkParameter(O, Number.NaN)).toEqual([
      { code: "parameter-not-finite", index: null, message: "The parameter t is NaN; it must be a finite number." },
    ]);
    expect(checkParameter(O, undefined)[0]!.message).toBe("The parameter t is nothing; it must be a finite number.");
  });

  it("lists the spline's own problems first, then the parameter's", () => {
    const problems = checkParameter({ ...O, knots: [0, 0, 1, 2, 2, 2, 2] }, Infinity);
    expect(codes(problems)).toEqual([
      ["invalid-knots", null],
      ["parameter-not-finite", null],
    ]);
    expect(problems[0]!.knotProblems).toEqual(checkKnots([0, 0, 1, 2, 2, 2, 2], 3));
    expect(codes(checkParameter({ ...O, points: O.points.slice(1) }, 9))).toEqual([
      ["point-count", null],
      ["parameter-out-of-domain", null],
    ]);
  });

  it("is [] exactly when evaluate succeeds, and otherwise starts with the refusal evaluate throws", () => {
    fc.assert(
      fc.property(caseArb, ([s, t]) => {
        const problems = checkParameter(s, t);
        expectWellFormed(problems);
        expectAgreement(problems, () => evaluate(s as Spline, t as number));
        expectAgreement(problems, () => derivativeAt(s as Spline, t as number, 1));
      }),
      { numRuns: 1500 },
    );
  });
});

describe("checkSpline", () => {
  it("returns [] for a valid spline", () => {
    expect(checkSpline(O)).toEqual([]);
    expect(checkSpline(full)).toEqual([]);
  });

  it("lists every problem of the points, saying which point, counted from 1 in the message", () => {
    const points = [[0, 0], [1, Number.NaN], [2], [3, "3"]];
    expect(checkSpline({ ...O, points })).toEqual([
      {
        code: "point-count",
        index: null,
        message:
          "A degree-3 knot vector of length 7 carries 5 control points (m - D + 1 = 7 - 3 + 1), but 4 were given.",
      },
      {
        code: "point-not-finite",
        index: 1,
        message: "Coordinate 2 of control point 2 is NaN; it must be a finite number.",
      },
      {
        code: "point-dimension",
        index: 2,
        message: "All control points must have the same number of coordinates: point 1 has 2, point 3 has 1.",
      },
      {
        code: "point-not-finite",
        index: 3,
        message: 'Coordinate 2 of control point 4 is "3"; it must be a finite number.',
      },
    ]);
  });

  it("refuses what is not a spline at all, and a wrong degree with its own code", () => {
    expect(checkSpline(null)).toEqual([
      { code: "invalid-spline", index: null, message: "A spline needs a degree, a knot vector and control points." },
    ]);
    expect(codes(checkSpline({ degree: 3, knots: O.knots }))).toEqual([["invalid-spline", null]]);
    expect(checkSpline({ ...O, degree: 0 })[0]).toMatchObject({
      code: "invalid-degree",
      message: "The degree must be a whole number, at least 1; it is 0.",
    });
  });

  it("is [] exactly when toBezier succeeds, and otherwise starts with the refusal toBezier throws", () => {
    fc.assert(
      fc.property(caseArb, ([s]) => {
        const problems = checkSpline(s);
        expectWellFormed(problems);
        expectAgreement(problems, () => toBezier(s as Spline));
      }),
      { numRuns: 500 },
    );
  });
});

describe("the checks never throw", () => {
  it("whatever they are given, and they still agree with the functions they check", () => {
    fc.assert(
      fc.property(hostileSpline, hostileValue, (s, t) => {
        for (const check of checks) expectWellFormed(check(s, t));
        expectAgreement(checkInsertion(s, t), () => insertKnot(s as Spline, t as number));
        expectAgreement(checkParameter(s, t), () => evaluate(s as Spline, t as number));
      }),
      { numRuns: 2000 },
    );
  });

  it("on BigInts, circular objects and revoked Proxies", () => {
    for (const s of [1n, O, circular(), revoked(), { ...O, points: [[0n, 0], ...O.points.slice(1)] }]) {
      for (const t of [1n, circular(), revoked(), [1]] as unknown[]) {
        for (const check of checks) expectWellFormed(check(s, t));
        expectAgreement(checkInsertion(s, t), () => insertKnot(s as Spline, t as number));
      }
    }
    expect(codes(checkSpline(circular()))).toEqual([
      ["point-not-finite", 0],
      ["point-dimension", 1],
      ["point-dimension", 2],
    ]);
    expect(checkSpline(circular())[0]!.message).toBe(
      "Coordinate 2 of control point 1 is a list; it must be a finite number.",
    );
    expect(checkParameter(O, revoked())[0]!.message).toBe("The parameter t is an object; it must be a finite number.");
  });

  it("on Proxies that throw, and insertKnot refuses those with the same SplineError", () => {
    const hostile = [
      throwing({ ...O }),
      { ...O, knots: throwing([...O.knots]) },
      { ...O, points: throwing([...O.points]) },
      { ...O, points: [O.points[0], throwing([1, 2]), ...O.points.slice(2)] },
    ];
    for (const s of hostile) {
      const problems = checkInsertion(s, 1);
      expect(problems[0]!.code).toMatch(/^invalid-(spline|knots)$/);
      expectAgreement(problems, () => insertKnot(s as Spline, 1));
    }
    expect(checkSpline(throwing({}))).toEqual([
      {
        code: "invalid-spline",
        index: null,
        message: "The spline could not be read as a degree, a knot vector and control points.",
      },
    ]);
  });

  it("on Proxies that answer some looks and then throw", () => {
    for (let after = 0; after < 120; after++) {
      for (const make of [
        () => throwing({ ...full }, after),
        () => ({ ...full, knots: throwing([...full.knots], after) }),
        () => ({ ...full, points: throwing([...full.points], after) }),
      ]) {
        expectWellFormed(checkSpline(make()));
        expectWellFormed(checkParameter(make(), 1));
        expectWellFormed(checkInsertion(make(), 2));
        expectWellFormed(checkInsertion(make(), throwing({}, after)));
      }
    }
  });
});
