import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  decouple,
  evaluateMany,
  insertKnot,
  knotRuns,
  toBezier,
  type Point,
  type Spline,
} from "../../src/kernel/index.js";
import { expectClose, magnitude, splineArb } from "../helpers.js";
import { fields } from "./insertionFields.js";

/** A step, or an insertion, with its getters read. */
const read = fields;

/** A cubic plane curve with n control points on the knots 0, 1, ..., n - 3 (ends three times). */
function long(n: number): Spline {
  const knots = [0, 0, ...Array.from({ length: n - 2 }, (_, i) => i), n - 3, n - 3];
  const points: Point[] = Array.from({ length: n }, (_, i) => [i, (i * 7) % 5]);
  return { degree: 3, knots, points };
}

describe("decouple keeps each step compactly and gives what insertKnot gives", () => {
  it("every step equals insertKnot on the spline of the step before, getters and all", () => {
    fc.assert(
      fc.property(splineArb, (spline) => {
        const run = decouple(spline);
        let current = spline;
        for (const step of run.steps) {
          const replay = insertKnot(current, step.t);
          expect(read(step)).toEqual(read(replay));
          current = replay.spline;
        }
        expect(run.spline).toEqual(current);
        if (run.steps.length === 0) expect(run.spline).toBe(spline);
        else expect(run.steps[run.steps.length - 1]!.spline).toBe(run.spline);
      }),
      { numRuns: 200 },
    );
  });

  it("a step holds its t, position, multiplicities and changed range; the rest is computed when read", () => {
    const run = decouple({
      degree: 3,
      knots: [0, 0, 0, 1, 2, 2, 4, 4, 4],
      points: [0, 1, 2, 3, 4, 5, 6].map((x) => [x]),
    });
    expect(run.steps.map((s) => [s.t, s.position, s.multiplicityBefore])).toEqual([
      [1, 4, 1],
      [1, 5, 2],
      [2, 8, 2],
    ]);
    // Getters of the steps' class, as of insertKnot's result: nothing made per step until read.
    for (const step of run.steps) {
      for (const key of ["spline", "grevilleBefore", "grevilleAfter", "weights"]) {
        expect(Object.getOwnPropertyDescriptor(step, key)).toBeUndefined();
        expect(typeof Object.getOwnPropertyDescriptor(Object.getPrototypeOf(step), key)!.get).toBe("function");
      }
    }
    expect(run.steps[1]!.spline.knots).toEqual([0, 0, 0, 1, 1, 1, 2, 2, 4, 4, 4]);
  });

  it("decouples 5,000 control points (it kept a whole spline per step: out of memory at 2,000)", () => {
    const spline = long(5000);
    const run = decouple(spline);
    expect(run.steps).toHaveLength(2 * 4996);
    expect(run.spline.points).toHaveLength(5000 + 2 * 4996);
    for (const k of [0, 4999, run.steps.length - 1]) {
      const before = k === 0 ? spline : run.steps[k - 1]!.spline;
      expect(read(run.steps[k]!)).toEqual(read(insertKnot(before, run.steps[k]!.t)));
    }
    expect(knotRuns(run.spline.knots).every((r) => r.multiplicity === 3)).toBe(true);
    const fast = toBezier(spline);
    expect(run.segments.map((s) => s.interval)).toEqual(fast.map((s) => s.interval));
    expectClose(
      run.segments.flatMap((s) => s.points.flat()),
      fast.flatMap((s) => s.points.flat()),
      magnitude(spline.points),
    );
    const ts = Array.from({ length: 1000 }, (_, i) => (i * 4997) / 999);
    expectClose(evaluateMany(run.spline, ts), evaluateMany(spline, ts), magnitude(spline.points));
  });
});
