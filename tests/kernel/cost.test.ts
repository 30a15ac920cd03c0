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
    // The first call read and checked everything, each knot and each point once.
    expect(afterFirst).toBe(spline.knots.length + spline.points.length);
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
  it("reads each knot once, compared with the kernel's copy (a drag: a new spline per move, the same knots)", () => {
    const { spline, reads } = counted(200);
    insertKnot(spline, 1.5);
    for (let i = 0; i < 5; i++) {
      const points = spline.points.map(([x, y]) => [x!, y! + i]);
      const before = reads();
      const ins = insertKnot({ degree: spline.degree, knots: spline.knots, points }, 2.5 + i);
      expect(reads() - before).toBe(spline.knots.length);
      expect(ins.spline.points).toHaveLength(201);
    }
  });

  it("notices a knots array edited in place since, and checks the points all the same", () => {
    const knots = [0, 0, 0, 1, 2, 3, 3, 3];
    const points: Point[] = [0, 1, 2, 3, 4, 5].map((x) => [x, x * x]);
    const before = evaluate({ degree: 3, knots, points }, 1.5);
    expect(() => evaluate({ degree: 3, knots, points: [...points.slice(0, 5), [NaN, 0]] }, 1)).toThrow(SplineError);
    // Another degree is another knot vector: degree 2 needs ends of multiplicity 2.
    expect(() => evaluate({ degree: 2, knots, points: [...points, [6, 36]] }, 1)).toThrow(SplineError);
    knots[3] = 1.25; // still valid, and another curve
    const after = evaluate({ degree: 3, knots, points }, 1.5);
    expect(after).toEqual(evaluate({ degree: 3, knots: [...knots], points }, 1.5));
    expect(after).not.toEqual(before);
    knots[3] = 5; // no longer in order
    expect(() => evaluate({ degree: 3, knots, points }, 1.5)).toThrow(/is smaller than knot 4/);
    knots[3] = 1;
    knots.push(3);
    expect(() => evaluate({ degree: 3, knots, points: [...points, [6, 36]] }, 1)).toThrow(/occurs 4 times/);
  });
});
