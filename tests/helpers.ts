import fc from "fast-check";
import { expect } from "vitest";
import type { Spline } from "../src/kernel/index.js";

/** |actual - expected| <= tol * scale for every coordinate, with scale at least 1. */
export function expectClose(actual: ArrayLike<number>, expected: ArrayLike<number>, scale = 1, tol = 1e-12): void {
  expect(actual.length).toBe(expected.length);
  const s = Math.max(1, scale);
  for (let i = 0; i < expected.length; i++) {
    const diff = Math.abs(actual[i]! - expected[i]!);
    if (!(diff <= tol * s)) {
      expect.fail(`coordinate ${i}: ${actual[i]} differs from ${expected[i]} by ${diff} (allowed ${tol * s})`);
    }
  }
}

/** The largest absolute coordinate in a list of points or numbers. */
export function magnitude(values: readonly (readonly number[] | number)[]): number {
  let m = 0;
  for (const v of values) {
    if (typeof v === "number") m = Math.max(m, Math.abs(v));
    else for (const x of v) m = Math.max(m, Math.abs(x));
  }
  return m;
}

/** A valid knot vector of the lecture's convention: breakpoints with multiplicities. */
export function knotVectorArb(degree: number): fc.Arbitrary<number[]> {
  return fc
    .record({
      start: fc.integer({ min: -20, max: 20 }),
      gaps: fc.array(fc.integer({ min: 1, max: 40 }), { minLength: 1, maxLength: 8 }),
      mults: fc.array(fc.integer({ min: 1, max: degree }), { minLength: 8, maxLength: 8 }),
      unit: fc.constantFrom(1, 0.25, 0.1, 1 / 3),
    })
    .map(({ start, gaps, mults, unit }) => {
      const values = [start * unit];
      for (const g of gaps) values.push(values[values.length - 1]! + g * unit);
      const knots: number[] = [];
      values.forEach((v, i) => {
        const mult = i === 0 || i === values.length - 1 ? degree : mults[i - 1]!;
        for (let r = 0; r < mult; r++) knots.push(v);
      });
      return knots;
    });
}

const coordinate = fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true });

/** A valid spline: degree 1..5, dimension 1..3. */
export const splineArb: fc.Arbitrary<Spline> = fc
  .record({ degree: fc.integer({ min: 1, max: 5 }), dim: fc.integer({ min: 1, max: 3 }) })
  .chain(({ degree, dim }) =>
    knotVectorArb(degree).chain((knots) =>
      fc
        .array(fc.array(coordinate, { minLength: dim, maxLength: dim }), {
          minLength: knots.length - degree + 1,
          maxLength: knots.length - degree + 1,
        })
        .map((points): Spline => ({ degree, knots, points: points })),
    ),
  );

/** A spline together with a parameter in its domain (ends and knots included often). */
export const splineAndParameterArb: fc.Arbitrary<{ spline: Spline; t: number }> = splineArb.chain((spline) => {
  const a = spline.knots[0]!;
  const b = spline.knots[spline.knots.length - 1]!;
  return fc
    .oneof(fc.double({ min: a, max: b, noNaN: true }), fc.constantFrom(...spline.knots))
    .map((t) => ({ spline, t: Math.min(b, Math.max(a, t)) }));
});
