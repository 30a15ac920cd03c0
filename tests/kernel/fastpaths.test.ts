import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  checkInsertion,
  checkSpline,
  derivativeAt,
  evaluate,
  insertKnot,
  type Spline,
} from "../../src/kernel/index.js";
import { splineAndParameterArb } from "../helpers.js";
import { fields } from "./insertionFields.js";

/**
 * The kernel takes shorter paths for the common cases (plane curves, cubics, plain arrays of
 * numbers). Each must give exactly the numbers of the general path: here the general path is the
 * same curve lifted into space (a third coordinate 0), which none of the shorter paths takes.
 */
const lifted = (s: Spline): Spline => ({ ...s, points: s.points.map((p) => [...p, 0]) });
const plane = splineAndParameterArb.map(({ spline, t }) => ({
  spline: { ...spline, points: spline.points.map((p) => [p[0]!, p[p.length - 1]! / 2]) },
  t,
}));

describe("the shorter paths give the numbers of the general one", () => {
  it("evaluate and derivativeAt in the plane (and for cubics) equal the same curve in space", () => {
    fc.assert(
      fc.property(plane, ({ spline, t }) => {
        const space = lifted(spline);
        expect(evaluate(spline, t)).toEqual(evaluate(space, t).slice(0, 2));
        for (let order = 0; order <= spline.degree + 1; order++) {
          expect(derivativeAt(spline, t, order)).toEqual(derivativeAt(space, t, order).slice(0, 2));
        }
      }),
      { numRuns: 400 },
    );
  });

  it("cubics in the plane, the lecture's common case, at every knot and in between", () => {
    const spline: Spline = {
      degree: 3,
      knots: [0, 0, 0, 0.5, 1, 1, 2.25, 3, 3, 3],
      points: [
        [0, 1],
        [1, 3],
        [2, -2],
        [3, 1],
        [5, 0],
        [6, 2],
        [7, 1],
        [8, 3],
      ],
    };
    const space = lifted(spline);
    for (let i = 0; i <= 60; i++) {
      const t = (3 * i) / 60;
      expect(evaluate(spline, t)).toEqual(evaluate(space, t).slice(0, 2));
      expect(derivativeAt(spline, t, 1)).toEqual(derivativeAt(space, t, 1).slice(0, 2));
    }
  });

  it("a spline checked in one pass and one checked entry by entry are the same spline", () => {
    // A typed array of knots and typed points take the general reading; plain arrays the quick one.
    fc.assert(
      fc.property(plane, ({ spline, t }) => {
        const general: Spline = {
          ...spline,
          knots: Float64Array.from(spline.knots) as unknown as number[],
          points: spline.points.map((p) => Float64Array.from(p) as unknown as number[]),
        };
        expect(checkSpline(general)).toEqual([]);
        expect(evaluate(general, t)).toEqual(evaluate({ ...spline }, t));
        if (checkInsertion(spline, t).length === 0) {
          expect(insertKnot(general, t).spline).toEqual(insertKnot({ ...spline }, t).spline);
        }
      }),
      { numRuns: 200 },
    );
  });

  it("insertKnot on a new spline equals insertKnot on a known one (its Greville abscissae kept), and in space", () => {
    fc.assert(
      fc.property(plane, ({ spline, t }) => {
        const known: Spline = { ...spline };
        const problems = checkInsertion(known, t);
        checkSpline(known); // now known: insertKnot takes its flat form
        const fresh = () => insertKnot({ degree: spline.degree, knots: spline.knots, points: spline.points }, t);
        if (problems.length > 0) {
          expect(fresh).toThrow(problems[0]!.message);
          return;
        }
        const a = fresh();
        const b = insertKnot(known, t);
        expect(fields(a)).toEqual(fields(b));
        // Again, from the abscissae the kernel kept: the lists it handed out are the caller's to change.
        const expected = { ...fields(b), grevilleBefore: [...b.grevilleBefore], grevilleAfter: [...b.grevilleAfter] };
        b.grevilleBefore.fill(NaN);
        b.grevilleAfter.fill(NaN);
        expect(fields(insertKnot(known, t))).toEqual(expected);
        // The new splines of both are known valid, and a second insertion into them agrees too.
        if (checkInsertion(b.spline, t).length === 0) {
          expect(fields(insertKnot(a.spline, t))).toEqual(fields(insertKnot(b.spline, t)));
        }
        // Lifted into space, the same insertion by the general path.
        const space = insertKnot(lifted(spline), t);
        expect(a.spline.knots).toEqual(space.spline.knots);
        expect(a.spline.points).toEqual(space.spline.points.map((p) => p.slice(0, 2)));
      }),
      { numRuns: 300 },
    );
  });
});
