import { describe, expect, it } from "vitest";
import { SplineError, evaluate, evaluateMany, insertKnot, type Point, type Spline } from "../../src/kernel/index.js";

/** A spline whose knots and points count every read of an entry. */
function counted(n: number): { spline: Spline; reads: () => number } {
  let reads = 0;
  const degree = 3;
  const knots = [0, 0, ...Array.from({ length: n - 2 }, (_, i) => i), n - 3, n - 3];
  const points: Point[] = Array.from({ length: n }, (_, i) => [i, (i * 7) % 5]);
  const spy = <T extends object>(target: T): T =>
    new Proxy(target, {
      get(t, prop, receiver) {
        if (typeof prop === "string" && /^\d+$/.test(prop)) reads++;
        return Reflect.get(t, prop, receiver);
      },
    });
  return { spline: { degree, knots: spy(knots), points: spy(points) }, reads: () => reads };
}

describe("evaluate validates a spline once, not on every call", () => {
  it("reads no knot or point of the spline's own arrays after the first call", () => {
    const { spline, reads } = counted(200);
    evaluate(spline, 1.5);
    const afterFirst = reads();
    expect(afterFirst).toBeGreaterThan(200); // the first call read and checked everything
    for (let i = 0; i < 100; i++) evaluate(spline, (i * 197) / 100);
    evaluateMany(spline, [0, 50, 100, 197]);
    expect(reads()).toBe(afterFirst);
  });
});

describe("evaluateMany", () => {
  const spline: Spline = {
    degree: 2,
    knots: [0, 0, 1, 2, 2],
    points: [
      [0, 0],
      [1, 2],
      [2, 0],
      [3, 1],
    ],
  };

  it("writes into an array of the caller's when one is given, and returns it", () => {
    const into = new Float64Array(6);
    const result = evaluateMany(spline, [0, 1, 2], into);
    expect(result).toBe(into);
    expect(Array.from(into)).toEqual(Array.from(evaluateMany(spline, [0, 1, 2])));
  });

  it("refuses an output array that is too short", () => {
    expect(() => evaluateMany(spline, [0, 1, 2], new Float64Array(5))).toThrow(SplineError);
  });

  it("returns an empty array for no parameters", () => {
    expect(evaluateMany(spline, [])).toHaveLength(0);
  });
});

describe("a new spline on knots the kernel has checked", () => {
  it("has its points checked, not its knots (a drag makes a new spline per move on the same knots)", () => {
    const { spline, reads } = counted(200);
    insertKnot(spline, 1.5);
    const afterFirst = reads();
    // New spline objects on the same knots array, with new points each time: only the points are read.
    for (let i = 0; i < 5; i++) {
      const points = spline.points.map(([x, y]) => [x!, y! + i]);
      const before = reads();
      const ins = insertKnot({ degree: spline.degree, knots: spline.knots, points }, 2.5 + i);
      expect(reads() - before).toBe(0); // the counted knots array was not read again
      expect(ins.spline.points).toHaveLength(201);
    }
    expect(afterFirst).toBeGreaterThan(400);
  });

  it("checks the points of such a spline all the same, and notices a knots array of another length", () => {
    const knots = [0, 0, 0, 1, 2, 3, 3, 3];
    const points: Point[] = [0, 1, 2, 3, 4, 5].map((x) => [x, x * x]);
    evaluate({ degree: 3, knots, points }, 1);
    expect(() => evaluate({ degree: 3, knots, points: [...points.slice(0, 5), [NaN, 0]] }, 1)).toThrow(SplineError);
    expect(() => insertKnot({ degree: 3, knots, points: [...points.slice(0, 5), [0, Infinity]] }, 1.5)).toThrow(
      SplineError,
    );
    // Another degree is another knot vector: degree 2 needs ends of multiplicity 2.
    expect(() => evaluate({ degree: 2, knots, points: [...points, [6, 36]] }, 1)).toThrow(SplineError);
    knots.push(3);
    expect(() => evaluate({ degree: 3, knots, points: [...points, [6, 36]] }, 1)).toThrow(/occurs 4 times/);
  });
});
