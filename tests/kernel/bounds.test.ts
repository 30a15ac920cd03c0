import { describe, expect, it } from "vitest";
import {
  SplineError,
  basis,
  checkKnots,
  checkParameters,
  checkSpline,
  countDimension,
  deCasteljau,
  derivativeAt,
  dimension,
  evaluate,
  evaluateMany,
  greville,
  knotRuns,
  monomialDerivativeRow,
  multiplicity,
  polynomialPieces,
  segmentSpline,
  support,
  type Spline,
} from "../../src/kernel/index.js";
import { expectClose } from "../helpers.js";

/** The SplineError that f throws; fails when it throws anything else or returns. */
function refusal(f: () => unknown): SplineError {
  let thrown: unknown = null;
  try {
    f();
  } catch (e) {
    thrown = e;
  }
  expect(thrown).toBeInstanceOf(SplineError);
  return thrown as SplineError;
}

const expectFinite = (values: ArrayLike<number>) => {
  for (let i = 0; i < values.length; i++) expect(Number.isFinite(values[i])).toBe(true);
};

const unit = (knots: number[], degree: number, i: number): Spline => ({
  degree,
  knots,
  points: Array.from({ length: knots.length - degree + 1 }, (_, j) => [j === i ? 1 : 0]),
});

describe("checkKnots refuses knots that floating point cannot compute with", () => {
  it("knots beyond 1e150 in magnitude, one problem per knot", () => {
    const problems = checkKnots([-1e308, -1e308, -1e308, 1e308, 1e308, 1e308], 3);
    expect(problems.map((p) => [p.code, p.index])).toEqual([0, 1, 2, 3, 4, 5].map((i) => ["out-of-range", i]));
    expect(problems[2]!.message).toBe("Knots must lie between -1e150 and 1e150; knot 3 is -1e308.");
    expect(problems[3]!.message).toBe("Knots must lie between -1e150 and 1e150; knot 4 is 1e308.");
    expect(checkKnots([-1e150, -1e150, 1e150, 1e150], 2)).toEqual([]);
    expect(checkKnots([0, 0, 1.0000000000000002e150, 2e150, 2e150], 2)[0]!.code).toBe("out-of-range");
  });

  it("a domain narrower than 1e-300: its ends are too close to tell apart", () => {
    expect(checkKnots([0, 0, 0, 5e-324, 5e-324, 5e-324], 3)).toEqual([
      {
        code: "too-close",
        index: 3,
        message:
          "The knots 0 and 5e-324 are too close to tell apart in floating point: " +
          "the first and the last knot must lie at least 1e-300 apart.",
      },
    ]);
    expect(checkKnots([1e-300, 1e-300 + 1e-310], 1)[0]!.message).toMatch(
      /^The knots 1e-300 and 1\.0000000001e-300 are too close/,
    );
    expect(checkKnots([0, 1e-300], 1)).toEqual([]);
    // Inside the domain knots may lie as close as floating point allows (inserting a knot must stay possible).
    expect(checkKnots([0, 0, 0, 5e-324, 1, 1, 1], 3)).toEqual([]);
  });

  it("says the degree is the problem when it is a BigInt, for every function that takes one", () => {
    const degree = 3n as unknown as number;
    expect(checkKnots([0, 0, 0, 1, 1, 1], degree)).toEqual([
      { code: "invalid-degree", index: null, message: "The degree must be a whole number, at least 1; it is 3n." },
    ]);
    const knots = [0, 0, 0, 1, 1, 1];
    for (const f of [
      () => basis(knots, degree, 0.5),
      () => greville(knots, degree),
      () => dimension(knots, degree),
      () => support(knots, degree, 0),
      () => countDimension(knots, degree),
    ]) {
      const error = refusal(f);
      expect(error.code).toBe("invalid-degree");
      expect(error.message).toMatch(/it is 3n\.$/);
    }
  });

  it("keeps the degree's problem when the knots cannot be read either", () => {
    const knots = new Proxy([0, 0, 1, 1], {
      get(target, prop) {
        if (prop === "1") throw new Error("no");
        return Reflect.get(target, prop) as unknown;
      },
    });
    expect(checkKnots(knots, 3n).map((p) => p.code)).toEqual(["invalid-degree", "unreadable"]);
  });
});

describe("control points beyond 1e150 are refused", () => {
  it("by checkSpline, evaluate, evaluateMany and deCasteljau, with the same message", () => {
    const big: Spline = { degree: 3, knots: [0, 0, 0, 1, 1, 1], points: [[1e308], [-1e308], [1e308], [-1e308]] };
    const message = "Coordinates must lie between -1e150 and 1e150; coordinate 1 of control point 1 is 1e308.";
    expect(checkSpline(big)[0]).toEqual({ code: "point-out-of-range", index: 0, message });
    // evaluateMany gave NaN here (its power form overflowed) where evaluate gave a number.
    expect(refusal(() => evaluateMany(big, [0.5])).message).toBe(message);
    expect(refusal(() => evaluate(big, 0.5)).message).toBe(message);
    expect(refusal(() => deCasteljau(big.points, 0.5)).message).toBe(message);
  });

  it("and at the bound evaluate and evaluateMany agree, also in the power form of degree 6", () => {
    const points = [1e150, -1e150, 1e150, -1e150, 1e150, -1e150, 1e150].map((x) => [x]);
    const spline: Spline = {
      degree: 6,
      knots: [...Array<number>(6).fill(-1e150), ...Array<number>(6).fill(1e150)],
      points,
    };
    const ts = [-1e150, -3e149, 0, 1e-300, 7e149, 1e150];
    const many = evaluateMany(spline, ts);
    expectFinite(many);
    ts.forEach((t, i) => expectClose([many[i]!], evaluate(spline, t), 1e150, 1e-12));
  });
});

describe("a knot span as narrow as floating point allows, inside a normal domain", () => {
  const knots = [0, 0, 0, 1e-310, 1, 1, 1];

  it("basis stays finite and sums to 1 (it gave Infinity)", () => {
    for (const t of [0, 5e-324, 5e-311, 1e-310, 0.5, 1]) {
      const values = basis(knots, 3, t);
      expectFinite(values);
      expect(values.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 12);
      values.forEach((v, i) => expectClose([v], evaluate(unit(knots, 3, i), t), 1, 1e-12));
    }
    expectFinite(basis([0, 0, 0, 5e-324, 1, 1, 1], 3, 0));
  });

  it("evaluateMany agrees with evaluate inside the narrow piece (it read the piece at its start)", () => {
    const spline: Spline = { degree: 1, knots: [0, 1e-310, 1], points: [[0], [1], [1]] };
    expect(evaluate(spline, 5e-311)[0]).toBeCloseTo(0.5, 12);
    expect(evaluateMany(spline, [5e-311])[0]).toBeCloseTo(0.5, 12);
    expect(Array.from(evaluateMany(spline, [0, 5e-311, 1e-310, 0.5]))).toEqual(
      [0, 5e-311, 1e-310, 0.5].map((t) => evaluate(spline, t)[0]),
    );
  });

  it("derivativeAt refuses a derivative beyond floating point, with code not-representable", () => {
    const spline: Spline = { degree: 1, knots: [0, 5e-324, 1], points: [[0], [1], [1]] };
    expect(refusal(() => derivativeAt(spline, 0, 1))).toMatchObject({
      code: "not-representable",
      message:
        "The 1st derivative at t = 0 is beyond floating point (larger than 1.8e308): the knots near t lie too " +
        "close together for the size of the control points.",
    });
    expect(derivativeAt(spline, 0.5, 1)).toEqual([0]);
  });
});

describe("sums, powers and factorials that overflowed", () => {
  it("greville sums D knots of at most 1e150 (it gave Infinity for 1e308)", () => {
    expect(refusal(() => greville([1e308, 1e308, 1e308, 1.7e308, 1.7e308, 1.7e308], 3)).code).toBe("invalid-knots");
    const xi = greville(
      [1e150, 1e150, 1e150, 1e150, 1e150, 1e150].map((x, i) => (i < 3 ? -x : x)),
      3,
    );
    expectFinite(xi);
    expect(xi[0]).toBe(-1e150);
  });

  it("derivatives of degree 200 apply D(D-1)... level by level (D! alone is infinite)", () => {
    const D = 200;
    const spline: Spline = {
      degree: D,
      knots: [...Array<number>(D).fill(0), ...Array<number>(D).fill(1000)],
      points: Array.from({ length: D + 1 }, (_, i) => [i % 2]),
    };
    for (const order of [1, 100, 199, 200]) expectFinite(derivativeAt(spline, 500, order));
  });

  it("pieces and relations in powers of t refuse coefficients that floating point cannot hold", () => {
    // On [0, 1e-300] the coefficient of t^3 is about 1e900; on [0, 1e120] it is about 1e-360, which
    // underflows although its term still matters at t = 1e120.
    const close: Spline = { degree: 3, knots: [0, 0, 0, 1e-300, 1, 1, 1], points: [[0], [1], [0], [1], [0]] };
    expect(refusal(() => polynomialPieces(close))).toMatchObject({
      code: "not-representable",
      message:
        "Written in powers of t, the piece on [0, 1e-300] has coefficients that floating point cannot hold " +
        "(beyond 1.8e308, or below 2.2e-308 where they still matter); toBezier gives the same piece as Bezier " +
        "points, which stay finite.",
    });
    const far: Spline = { degree: 3, knots: [0, 0, 0, 1e120, 1e150, 1e150, 1e150], points: [[0], [1], [2], [0], [1]] };
    expect(refusal(() => polynomialPieces(far)).message).toMatch(/the piece on \[0, 1e120\]/);
    const large: Spline = { ...far, knots: [0, 0, 0, 1e40, 1e50, 1e50, 1e50] };
    for (const piece of polynomialPieces(large)) for (const c of piece.coefficients) expectFinite(c);
    expectFinite(countDimension(large.knots, 3).junctions.flatMap((j) => j.relations.flatMap((r) => r.coefficients)));
    // The relations at 1e120 hold 1e120^3 (it gave Infinity).
    expect(refusal(() => countDimension(far.knots, 3))).toMatchObject({ code: "not-representable" });
    expect(refusal(() => monomialDerivativeRow(1e200, 0, 3)).code).toBe("not-representable");
    expect(monomialDerivativeRow(2, 1, 3)).toEqual([0, 1, 4, 12]);
  });
});

describe("parameters, buffers and other arguments that are not what they should be", () => {
  const spline: Spline = { degree: 2, knots: [0, 0, 1, 2, 2], points: [[0], [1], [2], [3]] };

  it("evaluateMany refuses parameters that are not numbers (it took '2', null, true and [2])", () => {
    for (const [t, shown] of [
      ["2", '"2"'],
      [null, "null"],
      [true, "true"],
      [[2], "[2]"],
      [2n, "2n"],
      [undefined, "nothing"],
    ] as const) {
      expect(refusal(() => evaluateMany(spline, [1, t as unknown as number]))).toMatchObject({
        code: "parameter-not-finite",
        message: `Parameter 2 is ${shown}; it must be a finite number.`,
      });
    }
    expect(refusal(() => evaluateMany(spline, new BigInt64Array(1) as unknown as number[])).code).toBe(
      "parameter-not-finite",
    );
  });

  it("evaluateMany refuses a list of parameters that is not one (it threw TypeError and RangeError)", () => {
    for (const ts of [null, undefined, { length: -1 }, { length: 2, 0: 1, 1: 1 }, "12", 3]) {
      expect(refusal(() => evaluateMany(spline, ts as unknown as number[]))).toMatchObject({
        code: "invalid-parameters",
      });
    }
    expect(refusal(() => evaluateMany(spline, null as unknown as number[])).message).toBe(
      "The parameters must be a list of numbers (an array or a typed array); they are null.",
    );
    const throwing = new Proxy([1, 1], {
      get(target, prop) {
        if (prop === "1") throw new Error("no");
        return Reflect.get(target, prop) as unknown;
      },
    });
    expect(refusal(() => evaluateMany(spline, throwing)).message).toBe(
      "The parameters could not be read as a list of numbers.",
    );
  });

  it("evaluateMany writes only into a Float64Array of its own (it truncated into an Int8Array)", () => {
    expect(refusal(() => evaluateMany(spline, [1, 2], new Int8Array(10) as unknown as Float64Array))).toMatchObject({
      code: "invalid-output",
      message: "The output array must be a Float64Array; it is an Int8Array.",
    });
    expect(refusal(() => evaluateMany(spline, [1, 2], null as unknown as Float64Array)).code).toBe("invalid-output");
    expect(refusal(() => evaluateMany(spline, [1, 2], new Float64Array(1))).message).toBe(
      "The output array holds 1 numbers; 2 points of dimension 1 need 2.",
    );
    const shared = new Float64Array([0.5, 1, 1.5]);
    expect(refusal(() => evaluateMany(spline, shared, shared)).message).toMatch(
      /shares its memory with the parameters/,
    );
    expect(refusal(() => evaluateMany(spline, shared.subarray(0, 2), shared.subarray(1))).code).toBe("invalid-output");
    expect(Array.from(evaluateMany(spline, shared.subarray(0, 1), shared.subarray(1, 2)))).toEqual(
      evaluate(spline, 0.5),
    );
  });

  it("checkParameters lists what evaluateMany refuses, the first being what it throws", () => {
    expect(checkParameters(spline, [0, 1, 2])).toEqual([]);
    expect(checkParameters(spline, [0, "1", 9], new Int8Array(3)).map((p) => [p.code, p.index])).toEqual([
      ["invalid-output", null],
      ["parameter-not-finite", 1],
      ["parameter-out-of-domain", 2],
    ]);
    expect(checkParameters(null, null).map((p) => p.code)).toEqual(["invalid-spline", "invalid-parameters"]);
  });

  it("the other functions refuse with a SplineError what they threw TypeError or RangeError on", () => {
    const revoked = Proxy.revocable([], {});
    revoked.revoke();
    for (const f of [
      () => polynomialPieces(null as unknown as Spline),
      () => knotRuns(null as unknown as number[]),
      () => multiplicity(null as unknown as number[], 1),
      () => multiplicity([0, 1], "1" as unknown as number),
      () => segmentSpline(-1, [0, 1], []),
      () => segmentSpline(3, null as unknown as [number, number], [[0], [1], [2], [3]]),
      () => segmentSpline(1, [0, 5e-324], [[0], [1]]),
      () => support([0, 0, 1, 1], 2, Symbol("i") as unknown as number),
      () => deCasteljau(revoked.proxy, 0.5),
      () => monomialDerivativeRow("1" as never, 0, 2),
      () => monomialDerivativeRow(1, 0, 1e9),
    ]) {
      refusal(f);
    }
    expect(knotRuns([0, 0, 1])).toEqual([
      { value: 0, index: 0, multiplicity: 2 },
      { value: 1, index: 2, multiplicity: 1 },
    ]);
    expect(multiplicity([0, 0, 1], 0)).toBe(2);
  });
});
