import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  SplineError,
  checkWithPoint,
  decouple,
  evaluate,
  evaluateMany,
  insertKnot,
  toBezier,
  withPoint,
  type Point,
  type Spline,
} from "../../src/kernel/index.js";
import { splineArb } from "../helpers.js";
import { fields } from "./insertionFields.js";

/** The spline with point i replaced, built anew: what withPoint must agree with. */
const moved = (s: Spline, i: number, p: Point): Spline => ({
  degree: s.degree,
  knots: s.knots,
  points: s.points.map((q, j) => (j === i ? p : q)),
});

/** A cubic plane curve with n control points on the knots 0, 1, ..., n - 3 (ends three times). */
function long(n: number): Spline {
  const knots = [0, 0, ...Array.from({ length: n - 2 }, (_, i) => i), n - 3, n - 3];
  const points: Point[] = Array.from({ length: n }, (_, i) => [i, (i * 7) % 5]);
  return { degree: 3, knots, points };
}

function refusal(f: () => unknown): SplineError {
  try {
    f();
  } catch (e) {
    if (e instanceof SplineError) return e;
    throw e;
  }
  throw new Error("it did not refuse");
}

const sample = (s: Spline, count = 41) => {
  const a = s.knots[0]!;
  const b = s.knots[s.knots.length - 1]!;
  return Array.from({ length: count }, (_, i) => Math.min(b, a + ((b - a) * i) / (count - 1)));
};

describe("withPoint", () => {
  it("gives the spline with one point moved: the same pieces, values and points as one built anew", () => {
    fc.assert(
      fc.property(
        splineArb,
        fc.nat(),
        fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 3, maxLength: 3 }),
        fc.boolean(),
        (spline, at, coordinates, warm) => {
          const i = at % spline.points.length;
          const p = coordinates.slice(0, spline.points[0]!.length);
          // With the old spline's pieces computed (as a figure has them) and without.
          if (warm) {
            toBezier(spline);
            evaluateMany(spline, [spline.knots[0]!]);
          }
          const next = withPoint(spline, i, p);
          const fresh = moved(spline, i, p);
          expect(next).toEqual(fresh);
          expect(toBezier(next)).toEqual(toBezier(fresh));
          expect(Array.from(evaluateMany(next, sample(spline)))).toEqual(
            Array.from(evaluateMany(fresh, sample(spline))),
          );
          for (const t of sample(spline, 7)) expect(evaluate(next, t)).toEqual(evaluate(fresh, t));
          // The old spline, its pieces handed on, still gives its own.
          expect(toBezier(spline)).toEqual(toBezier({ ...spline }));
        },
      ),
      { numRuns: 300 },
    );
  });

  it("follows a drag: many moves in a row agree with the spline built anew at the end", () => {
    const start = long(200);
    let current = start;
    toBezier(current);
    evaluateMany(current, [0]);
    const points = start.points.map((p) => [...p]);
    for (let k = 0; k < 60; k++) {
      const i = (k * 37) % 200;
      const p = [i + Math.sin(k), 2 + Math.cos(k)];
      points[i] = p;
      current = withPoint(current, i, p);
      const j = Math.floor(k / 3);
      expect(toBezier(current, j, j + 3)).toEqual(toBezier({ ...start, points }, j, j + 3));
    }
    expect(toBezier(current)).toEqual(toBezier({ ...start, points }));
    const ts = sample(start, 301);
    expect(Array.from(evaluateMany(current, ts))).toEqual(Array.from(evaluateMany({ ...start, points }, ts)));
  });

  it("above degree 6 (de Casteljau on the Bezier points) and in space as well", () => {
    const knots = [...Array<number>(8).fill(0), 1, 2, 3, ...Array<number>(8).fill(4)];
    const spline: Spline = { degree: 8, knots, points: Array.from({ length: 12 }, (_, i) => [i, i % 3, i % 2]) };
    const ts = sample(spline, 101);
    evaluateMany(spline, ts);
    const next = withPoint(spline, 5, [1, 2, 3]);
    const fresh = moved(spline, 5, [1, 2, 3]);
    expect(toBezier(next)).toEqual(toBezier(fresh));
    expect(Array.from(evaluateMany(next, ts))).toEqual(Array.from(evaluateMany(fresh, ts)));
  });

  it("keeps the knots array, makes the points fresh arrays, and leaves the old spline as it was", () => {
    const spline: Spline = Object.freeze({
      degree: 2,
      knots: Object.freeze([0, 0, 1, 2, 2]),
      points: Object.freeze(
        [
          [0, 0],
          [1, 2],
          [2, 0],
          [3, 1],
        ].map((p) => Object.freeze(p)),
      ),
    });
    const p = [5, 5];
    const next = withPoint(spline, 1, p);
    expect(next.knots).toBe(spline.knots);
    expect(next.points).not.toBe(spline.points);
    expect(next.points[1]).toEqual([5, 5]);
    expect(next.points[1]).not.toBe(p);
    expect(next.points[0]).not.toBe(spline.points[0]);
    expect(spline.points[1]).toEqual([1, 2]);
  });

  it("reads nothing of the old spline's arrays: it is known already", () => {
    let reads = 0;
    const spy = <T extends object>(target: T): T =>
      new Proxy(target, {
        get(t, prop, receiver) {
          if (typeof prop === "string" && /^\d+$/.test(prop)) reads++;
          return Reflect.get(t, prop, receiver);
        },
      });
    const base = long(100);
    const spline = { degree: 3, knots: spy([...base.knots]), points: spy(base.points.map((q) => [...q])) };
    toBezier(spline);
    const before = reads;
    let current: Spline = spline;
    for (let k = 0; k < 10; k++) current = withPoint(current, 50 + k, [k, k]);
    toBezier(current, 40, 60);
    expect(reads).toBe(before);
  });

  it("refuses an index or a point it cannot use, as checkWithPoint says", () => {
    const s = long(10);
    const cases: [unknown, unknown, string, RegExp][] = [
      [10, [0, 0], "point-count", /There is no control point 10: this spline has 10, numbered 0 to 9\./],
      [1.5, [0, 0], "point-count", /There is no control point 1\.5/],
      [-1, [0, 0], "point-count", /There is no control point -1/],
      [2, [0], "point-dimension", /control point 3 must be a list of 2 coordinates.*a list of 1/],
      [2, "no", "point-dimension", /must be a list of 2 coordinates/],
      [2, [0, Number.NaN], "point-not-finite", /Coordinate 2 of control point 3 is NaN/],
      [2, [1e200, 0], "point-out-of-range", /Coordinates must lie between -1e150 and 1e150/],
    ];
    for (const [i, p, code, message] of cases) {
      const error = refusal(() => withPoint(s, i as number, p as Point));
      expect(error.code).toBe(code);
      expect(error.message).toMatch(message);
      expect(checkWithPoint(s, i, p)[0]).toMatchObject({ code, message: error.message });
    }
    expect(checkWithPoint(s, 2, [1, 1])).toEqual([]);
    const invalid = { ...s, knots: [0, 1] };
    expect(refusal(() => withPoint(invalid, 0, [0, 0])).code).toBe("invalid-knots");
    expect(checkWithPoint(invalid, 0, [0, 0])[0]!.code).toBe("invalid-knots");
  });
});

describe("toBezier with a range of segments", () => {
  it("gives the segments first .. end - 1, as slice would, and refuses what is not a whole number", () => {
    const s = long(30);
    const all = toBezier(s);
    expect(all).toHaveLength(27);
    expect(toBezier(s, 3, 9)).toEqual(all.slice(3, 9));
    expect(toBezier(s, 20)).toEqual(all.slice(20));
    expect(toBezier(s, 25, 100)).toEqual(all.slice(25));
    expect(toBezier(s, 9, 3)).toEqual([]);
    expect(toBezier(s, 0, 0)).toEqual([]);
    for (const bad of [-1, 1.5, Number.NaN, "2", Infinity]) {
      expect(refusal(() => toBezier(s, bad as number)).code).toBe("invalid-parameters");
      expect(refusal(() => toBezier(s, 0, bad as number)).code).toBe("invalid-parameters");
    }
  });
});

describe("traces are built when they are read", () => {
  it("insertKnot's construction is computed once, on first read, and equals decouple's step", () => {
    const s = long(100);
    const ins = insertKnot(s, 40.5);
    // Getters of the result's class: nothing to define per insertion, nothing made until read.
    for (const key of ["grevilleBefore", "grevilleAfter", "weights"]) {
      expect(Object.getOwnPropertyDescriptor(ins, key)).toBeUndefined();
      expect(typeof Object.getOwnPropertyDescriptor(Object.getPrototypeOf(ins), key)!.get).toBe("function");
    }
    expect(ins.weights).toBe(ins.weights);
    expect(ins.grevilleAfter).toBe(ins.grevilleAfter);
    expect(ins.weights.map((w) => w.eta)).toEqual(ins.grevilleAfter);
    expect(fields(ins)).toEqual(fields(insertKnot({ ...s }, 40.5)));
  });

  it("decouple's steps are made when first read, and then kept", () => {
    const run = decouple(long(50));
    expect(typeof Object.getOwnPropertyDescriptor(run, "steps")!.get).toBe("function");
    expect(run.steps).toBe(run.steps);
    expect(run.steps).toHaveLength(2 * 46);
    expect(run.steps[run.steps.length - 1]!.spline).toBe(run.spline);
  });
});
