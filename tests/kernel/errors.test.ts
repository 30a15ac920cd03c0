import { describe, expect, it } from "vitest";
import {
  SplineError,
  basis,
  deCasteljau,
  decouple,
  derivativeAt,
  evaluate,
  evaluateByInsertion,
  evaluateMany,
  insertKnot,
  toBezier,
  type Spline,
} from "../../src/kernel/index.js";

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

function refusal(f: () => unknown): SplineError {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(SplineError);
    return e as SplineError;
  }
  throw new Error("expected a SplineError, but nothing was thrown");
}

describe("malformed requests throw a SplineError with a clear message, never a wrong number", () => {
  it("a parameter outside the domain or not a number", () => {
    expect(refusal(() => evaluate(O, 4.5))).toMatchObject({
      code: "parameter-out-of-domain",
      message: "The parameter t = 4.5 lies outside the spline's domain [0, 4].",
    });
    expect(refusal(() => evaluate(O, -1e-9)).code).toBe("parameter-out-of-domain");
    expect(refusal(() => evaluate(O, Number.NaN))).toMatchObject({
      code: "parameter-not-finite",
      message: "The parameter t is NaN; it must be a finite number.",
    });
    expect(refusal(() => derivativeAt(O, Infinity, 1)).code).toBe("parameter-not-finite");
    expect(refusal(() => evaluateByInsertion(O, 5)).code).toBe("parameter-out-of-domain");
    expect(refusal(() => basis(O.knots, 3, 7)).code).toBe("parameter-out-of-domain");
    expect(refusal(() => evaluateMany(O, [0, 1, Number.NaN]))).toMatchObject({
      code: "parameter-not-finite",
      message: "Parameter 3 is NaN; it must be a finite number.",
    });
    expect(refusal(() => evaluateMany(O, [0, 9])).code).toBe("parameter-out-of-domain");
  });

  it("the wrong number of points for the knot vector", () => {
    const e = refusal(() => evaluate({ ...O, points: O.points.slice(1) }, 1));
    expect(e.code).toBe("point-count");
    expect(e.message).toBe(
      "A degree-3 knot vector of length 7 carries 5 control points (m - D + 1 = 7 - 3 + 1), but 4 were given.",
    );
  });

  it("points of mixed dimension, or with coordinates that are not numbers", () => {
    expect(
      refusal(() =>
        evaluate(
          {
            ...O,
            points: [
              [0, 0],
              [1, 2, 3],
              [2, -1],
              [3, 2],
              [4, 0],
            ],
          },
          1,
        ),
      ),
    ).toMatchObject({
      code: "point-dimension",
      message: "All control points must have the same number of coordinates: point 1 has 2, point 2 has 3.",
    });
    expect(
      refusal(() =>
        evaluate(
          {
            ...O,
            points: [
              [0, 0],
              [1, Number.NaN],
              [2, -1],
              [3, 2],
              [4, 0],
            ],
          },
          1,
        ),
      ),
    ).toMatchObject({
      code: "point-not-finite",
      message: "Coordinate 2 of control point 2 is NaN; it must be a finite number.",
    });
    expect(refusal(() => deCasteljau([[0, 0], [1]], 0.5)).code).toBe("point-dimension");
  });

  it("an invalid knot vector, with every problem attached", () => {
    const e = refusal(() =>
      toBezier({ degree: 3, knots: [0, 0, 0, 1, 2, 2, 3, 4, 4], points: [[0], [1], [2], [3], [4], [5], [6]] }),
    );
    expect(e.code).toBe("invalid-knots");
    expect(e.problems.map((p) => p.code)).toEqual(["end-multiplicity"]);
    expect(e.message).toMatch(/last knot \(4\) occurs twice/);
    expect(refusal(() => evaluate({ ...O, degree: 0 }, 1)).code).toBe("invalid-degree");
  });

  it("a knot inserted beyond multiplicity D, or at an end", () => {
    const full = { degree: 3, knots: [0, 0, 0, 2, 2, 2, 4, 4, 4], points: [[0], [1], [2], [3], [4], [5], [6]] };
    expect(refusal(() => insertKnot(full, 2))).toMatchObject({
      code: "multiplicity-full",
      message:
        "2 is already a knot and occurs 3 times, the most a degree-3 knot vector allows; it cannot be inserted again.",
    });
    expect(refusal(() => insertKnot(O, 0)).message).toMatch(/is an end of the domain/);
    expect(refusal(() => insertKnot(O, 7)).code).toBe("parameter-out-of-domain");
  });

  it("a derivative order that is not a whole number", () => {
    expect(refusal(() => derivativeAt(O, 1, -1)).code).toBe("invalid-order");
    expect(refusal(() => derivativeAt(O, 1, 1.5)).code).toBe("invalid-order");
  });

  it("a de Casteljau parameter outside [0, 1], or no points at all", () => {
    expect(refusal(() => deCasteljau([[0], [1]], 1.5)).code).toBe("parameter-out-of-domain");
    expect(refusal(() => deCasteljau([], 0.5)).code).toBe("no-points");
  });
});

describe("transformations return new values and never mutate their input", () => {
  it("insertKnot, evaluateByInsertion, decouple and toBezier leave the spline as it was", () => {
    const knots = [0, 0, 0, 1, 2.5, 4, 4, 4];
    const points = [
      [0, 1],
      [1, 3],
      [2, -2],
      [3, 1],
      [5, 0],
      [6, 2],
    ];
    const spline: Spline = Object.freeze({
      degree: 3,
      knots: Object.freeze([...knots]),
      points: Object.freeze(points.map((p) => Object.freeze([...p]))),
    });
    const results = [
      insertKnot(spline, 1.7),
      evaluateByInsertion(spline, 3),
      decouple(spline),
      toBezier(spline),
      evaluateMany(spline, [0, 1, 2]),
    ];
    expect(spline.knots).toEqual(knots);
    expect(spline.points).toEqual(points);
    const inserted = results[0] as ReturnType<typeof insertKnot>;
    expect(inserted.spline.knots).not.toBe(spline.knots);
    expect(inserted.spline.points).not.toBe(spline.points);
    // Every point of the new spline is a new array, equal to the old one where nothing changed.
    for (const p of inserted.spline.points) expect(spline.points).not.toContain(p);
    const [first, last] = inserted.changed!;
    expect([...inserted.spline.points.slice(0, first), ...inserted.spline.points.slice(last + 1)]).toEqual([
      ...points.slice(0, first),
      ...points.slice(last),
    ]);
  });

  it("a spline object built anew with other points is validated anew", () => {
    const first = evaluate(O, 2);
    const moved: Spline = { ...O, points: O.points.map(([x, y]) => [x!, y! + 1]) };
    const after = evaluate(moved, 2);
    expect(after[0]).toBeCloseTo(first[0]!, 12);
    expect(after[1]).toBeCloseTo(first[1]! + 1, 12);
    expect(() => evaluate({ ...O, points: [...O.points, [5, 5]] }, 2)).toThrow(SplineError);
  });
});

describe("support", () => {
  it("is [b_1, b_(D+1)-th padded knot] for the first basis function; refuses an index not there", async () => {
    const { support } = await import("../../src/kernel/index.js");
    expect(support([0, 0, 0, 2, 4, 4, 4], 3, 0)).toEqual([0, 2]);
    expect(support([0, 0, 0, 2, 4, 4, 4], 3, 2)).toEqual([0, 4]);
    expect(support([0, 0, 0, 2, 4, 4, 4], 3, 4)).toEqual([2, 4]);
    expect(() => support([0, 0, 0, 2, 4, 4, 4], 3, 5)).toThrow(
      "There is no basis function 5: this knot vector has 5, numbered 0 to 4.",
    );
  });
});

describe("messages tell numbers apart", () => {
  it("shows every digit of a parameter that would otherwise read like the end of the domain", () => {
    const b = 53;
    const spline: Spline = { degree: 1, knots: [0, b], points: [[0], [1]] };
    expect(() => evaluate(spline, 53.00000000000001)).toThrow(
      "The parameter t = 53.00000000000001 lies outside the spline's domain [0, 53].",
    );
    expect(() => evaluateMany(spline, [1, 53.00000000000001])).toThrow(
      "Parameter 2 (53.00000000000001) lies outside the spline's domain [0, 53].",
    );
  });
});
