import fc from "fast-check";
import { describe, expect, it } from "vitest";
import * as kernel from "../../src/kernel/index.js";
import {
  SplineError,
  basis,
  checkInsertion,
  checkParameter,
  checkParameters,
  checkSpline,
  evaluate,
  evaluateMany,
  insertKnot,
  polynomialPieces,
  toBezier,
  type Spline,
} from "../../src/kernel/index.js";

/**
 * The kernel's contract on any input: it throws nothing but a SplineError, and what it returns holds
 * only finite numbers; evaluate, evaluateMany, basis and polynomialPieces agree where they accept.
 */

/** What f did: returned a value, or threw. */
type Outcome = { value: unknown } | { error: unknown };

function outcome(f: () => unknown): Outcome {
  try {
    return { value: f() };
  } catch (error) {
    return { error };
  }
}

/** Every number reachable in x (through arrays, typed arrays, objects and their getters) is finite. */
function expectFinite(x: unknown, path = "result", seen = new Set<unknown>()): void {
  if (typeof x === "number") {
    if (!Number.isFinite(x)) expect.fail(`${path} is ${x}`);
    return;
  }
  if (typeof x !== "object" || x === null || seen.has(x)) return;
  seen.add(x);
  if (ArrayBuffer.isView(x)) {
    expectFinite(Array.from(x as Float64Array), path, seen);
    return;
  }
  for (const key of Object.keys(x)) expectFinite((x as Record<string, unknown>)[key], `${path}.${key}`, seen);
}

/**
 * f either throws a SplineError or returns only finite numbers; the value when it returned. What f
 * was given and hands back as it was (the spline itself when nothing had to change) is not looked into.
 */
function contract(f: () => unknown, given: unknown[] = []): { value: unknown } | null {
  const result = outcome(f);
  if ("error" in result) {
    if (!(result.error instanceof SplineError)) expect.fail(`${f.toString()} threw ${String(result.error)}`);
    expect(result.error.message.length).toBeGreaterThan(10);
    return null;
  }
  expectFinite(result.value, f.toString(), new Set(given));
  return result;
}

/** When f throws, the SplineError of the first problem; when it returns, no problems at all. */
function expectAgreement(problems: kernel.SplineProblem[], f: () => unknown, allowed: string[] = []): void {
  const result = outcome(f);
  if ("value" in result) {
    expect(problems).toEqual([]);
    return;
  }
  expect(result.error).toBeInstanceOf(SplineError);
  const error = result.error as SplineError;
  if (problems.length === 0 && allowed.includes(error.code)) return;
  expect([error.code, error.message]).toEqual([problems[0]?.code, problems[0]?.message]);
}

/** Doubles with fast-check's edge cases (0, -0, the smallest and largest, infinities, NaN) and the bounds. */
const extreme = fc.oneof(
  fc.double(),
  fc.constantFrom(1e150, -1e150, 1.0000000000000002e150, 1e-300, 9.99e-301, 5e-324, 2.2250738585072014e-308, 1e308),
  fc.integer({ min: -5, max: 5 }),
);

/** Coordinates: mostly within the bound, at every scale, sometimes anything. */
const coordinate = fc.oneof(
  { arbitrary: fc.double({ min: -1e150, max: 1e150, noNaN: true }), weight: 4 },
  { arbitrary: fc.integer({ min: -10, max: 10 }), weight: 2 },
  extreme,
);

/** Sorted distinct finite values, with multiplicities D at the ends: knot vectors, often valid, at every scale. */
function knotsArb(degree: number): fc.Arbitrary<number[]> {
  const values = fc.oneof(
    fc.array(fc.double({ noNaN: true, noDefaultInfinity: true }), { minLength: 2, maxLength: 6 }),
    fc.array(fc.double({ min: -1e150, max: 1e150, noNaN: true }), { minLength: 2, maxLength: 6 }),
    // Knots as close as floating point allows: runs of neighbouring doubles around a base.
    fc.tuple(extreme, fc.array(fc.integer({ min: 0, max: 6 }), { minLength: 1, maxLength: 5 })).map(([base, steps]) => {
      const start = Number.isFinite(base) ? base : 0;
      const out = [start];
      for (const s of steps) out.push(nudge(out[out.length - 1]!, s));
      return out;
    }),
  );
  return fc
    .tuple(values, fc.array(fc.integer({ min: 1, max: degree }), { minLength: 6, maxLength: 6 }))
    .map(([raw, mults]) => {
      const distinct = [...new Set(raw.map((x) => (Object.is(x, -0) ? 0 : x)))].sort((a, b) => a - b);
      const knots: number[] = [];
      distinct.forEach((v, i) => {
        const mult = i === 0 || i === distinct.length - 1 ? degree : mults[i % 6]!;
        for (let r = 0; r < mult; r++) knots.push(v);
      });
      return knots;
    });
}

/** The double `steps` places above x (x itself for 0 steps). */
function nudge(x: number, steps: number): number {
  let y = x;
  for (let i = 0; i < steps; i++) {
    const next = y + Math.max(Math.abs(y) * Number.EPSILON, Number.MIN_VALUE);
    y = next === y ? y : next;
    if (!Number.isFinite(y)) return x;
  }
  return y;
}

/** A spline, valid or just outside the bounds, of degree 1..4 and dimension 1..3. */
const extremeSpline: fc.Arbitrary<Spline> = fc
  .record({ degree: fc.integer({ min: 1, max: 4 }), dim: fc.integer({ min: 1, max: 3 }) })
  .chain(({ degree, dim }) =>
    knotsArb(degree).chain((knots) =>
      fc
        .array(fc.array(coordinate, { minLength: dim, maxLength: dim }), {
          minLength: Math.max(1, knots.length - degree + 1),
          maxLength: Math.max(1, knots.length - degree + 1),
        })
        .map((points): Spline => ({ degree, knots, points })),
    ),
  );

/** Parameters for a spline: in its domain, its knots and ends, and anything. */
function parametersArb(s: Spline): fc.Arbitrary<number[]> {
  const a = s.knots[0] ?? 0;
  const b = s.knots[s.knots.length - 1] ?? 1;
  const inside =
    Number.isFinite(a) && Number.isFinite(b) && a <= b ? fc.double({ min: a, max: b, noNaN: true }) : fc.double();
  const one = fc.oneof(
    { arbitrary: inside, weight: 4 },
    { arbitrary: fc.constantFrom(...s.knots, a, b), weight: 3 },
    extreme,
  );
  return fc.array(one, { minLength: 1, maxLength: 8 });
}

const caseArb = extremeSpline.chain((spline) => parametersArb(spline).map((ts) => ({ spline, ts })));

/** The largest coordinate's magnitude, at least the smallest normal number. */
const scaleOf = (s: Spline) => Math.max(2.3e-308, ...s.points.flat().map(Math.abs));

/** |x - y| within tol of the scale, for every coordinate. */
function expectNear(x: ArrayLike<number>, y: ArrayLike<number>, scale: number, what: string, tol = 1e-10): void {
  expect(x.length).toBe(y.length);
  for (let c = 0; c < y.length; c++) {
    if (!(Math.abs(x[c]! - y[c]!) <= tol * scale + 1e-300)) expect.fail(`${what}: ${x[c]} differs from ${y[c]}`);
  }
}

/** The polynomial piece of polynomialPieces that evaluate uses at t: the one whose interval holds t on its left. */
function pieceAt(pieces: kernel.PolynomialPiece[], t: number): kernel.PolynomialPiece {
  for (let i = pieces.length - 1; i >= 0; i--) if (pieces[i]!.interval[0] <= t) return pieces[i]!;
  return pieces[0]!;
}

describe("at the extremes of floating point, the kernel refuses with a SplineError or computes finitely", () => {
  it("every function, on splines at every scale and at and beyond the bounds", () => {
    fc.assert(
      fc.property(caseArb, ({ spline, ts }) => {
        const t = ts[0]!;
        const D = spline.degree;
        contract(() => kernel.checkKnots(spline.knots, D));
        contract(() => checkSpline(spline));
        for (const f of [
          () => kernel.greville(spline.knots, D),
          () => kernel.breakpoints(spline.knots, D),
          () => kernel.distinctKnots(spline.knots, D),
          () => kernel.dimension(spline.knots, D),
          () => kernel.countDimension(spline.knots, D),
          () => kernel.knotRuns(spline.knots),
          () => kernel.multiplicity(spline.knots, t),
          () => kernel.support(spline.knots, D, 0),
          () => basis(spline.knots, D, t),
          () => evaluate(spline, t),
          () => evaluateMany(spline, ts),
          () => kernel.evaluateByInsertion(spline, t),
          () => insertKnot(spline, t),
          () => toBezier(spline),
          () => toBezier(spline, 1, 2),
          () => kernel.decouple(spline),
          () => kernel.withPoint(spline, 0, spline.points[spline.points.length - 1]!),
          () =>
            kernel.withPoint(
              spline,
              spline.points.length - 1,
              spline.points[0]!.map(() => t),
            ),
          () => polynomialPieces(spline),
          () => kernel.deCasteljau(spline.points, 0.5),
          () => kernel.monomialDerivativeRow(t, 1, D),
          ...Array.from({ length: D + 2 }, (_, order) => () => kernel.derivativeAt(spline, t, order)),
        ]) {
          contract(f);
        }
        const segments = contract(() => toBezier(spline));
        if (segments !== null) {
          for (const seg of segments.value as kernel.BezierSegment[]) {
            contract(() => kernel.segmentSpline(D, seg.interval, seg.points));
          }
        }
      }),
      { numRuns: 400 },
    );
  });

  it("the checks agree with the functions they check", () => {
    fc.assert(
      fc.property(caseArb, ({ spline, ts }) => {
        const t = ts[0]!;
        expectAgreement(checkSpline(spline), () => toBezier(spline));
        expectAgreement(checkParameter(spline, t), () => evaluate(spline, t));
        // basis needs the knots alone: it agrees with checkParameter on a spline of unit points.
        const knotProblems = kernel.checkKnots(spline.knots, spline.degree);
        const unit = { ...spline, points: spline.knots.slice(spline.degree - 1).map(() => [0]) };
        if (knotProblems.length > 0) expect(() => basis(spline.knots, spline.degree, t)).toThrow(SplineError);
        else expectAgreement(checkParameter(unit, t), () => basis(spline.knots, spline.degree, t));
        // Derivatives may be beyond floating point across close knots: then derivativeAt says so.
        expectAgreement(checkParameter(spline, t), () => kernel.derivativeAt(spline, t, 1), ["not-representable"]);
        expectAgreement(checkParameters(spline, ts), () => evaluateMany(spline, ts));
        expectAgreement(checkInsertion(spline, t), () => insertKnot(spline, t));
        const p = (spline.points[0] ?? [t]).map(() => t);
        expectAgreement(kernel.checkWithPoint(spline, 0, p), () => kernel.withPoint(spline, 0, p));
      }),
      { numRuns: 400 },
    );
  });

  it("evaluate, evaluateMany, basis, toBezier and polynomialPieces agree wherever they accept", () => {
    fc.assert(
      fc.property(caseArb, ({ spline, ts }) => {
        if (checkSpline(spline).length > 0) return;
        const inside = ts.filter((t) => checkParameter(spline, t).length === 0);
        if (inside.length === 0) return;
        const dim = spline.points[0]!.length;
        const scale = scaleOf(spline);
        const many = evaluateMany(spline, inside);
        const segments = toBezier(spline);
        const pieces = outcome(() => polynomialPieces(spline));
        inside.forEach((t, i) => {
          const value = evaluate(spline, t);
          expectFinite(value);
          expectNear(many.subarray(i * dim, i * dim + dim), value, scale, `evaluateMany at ${t}`);
          const w = basis(spline.knots, spline.degree, t);
          const combo = value.map((_, c) => spline.points.reduce((acc, p, j) => acc + w[j]! * p[c]!, 0));
          expectNear(combo, value, scale, `basis at ${t}`);
          const seg = segments.find(({ interval: [a, b] }) => a <= t && t <= b)!;
          const [a, b] = seg.interval;
          const s = Math.min(1, (t - a) / (b - a));
          expectNear(kernel.deCasteljau(seg.points, s).value, value, scale, `toBezier at ${t}`, 1e-9);
          if ("value" in pieces) {
            // Powers of t cancel, and tiny coefficients underflow: allow for a rounding error of |p| and
            // one of the smallest normal number, each grown by (1 + 2 (|a| + |t|) / (b - a))^D.
            const piece = pieceAt(pieces.value as kernel.PolynomialPiece[], t);
            const [pa, pb] = piece.interval;
            const growth = (1 + (2 * (Math.abs(pa) + Math.abs(t))) / (pb - pa)) ** spline.degree;
            const allowed = (scale + 2.3e-296) * growth * (spline.degree + 1) ** 2;
            if (!(allowed < 1e290)) return;
            const power = value.map((_, c) => piece.coefficients.reduceRight((acc, cj) => acc * t + cj[c]!, 0));
            expectNear(power, value, allowed, `polynomialPieces at ${t}`, 1e-12);
          }
        });
      }),
      { numRuns: 600 },
    );
  });
});

/** Any value, and the awkward ones: BigInt, null, Proxies that throw or are revoked, circular objects. */
function revoked(): object {
  const { proxy, revoke } = Proxy.revocable([0, 1], {});
  revoke();
  return proxy;
}

function circular(): unknown[] {
  const list: unknown[] = [0, 0, 1, 1];
  list.push(list);
  return list;
}

/** A Proxy of target whose every look, after the first `after`, throws. */
function throwing<T extends object>(target: T, after: number): T {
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
  });
}

const valid: Spline = { degree: 2, knots: [0, 0, 1, 2, 2], points: [[0], [1], [2], [3]] };

/**
 * Any value, and the awkward ones. Proxies are made inside the property (fast-check looks into what
 * it generates, and a revoked or throwing Proxy would throw at fast-check itself), so each is drawn
 * as a function that makes it, with a name for the report.
 */
const make = <T>(name: string, f: () => T) => Object.assign(f, { toString: () => name });
const awkward: fc.Arbitrary<() => unknown> = fc.oneof(
  fc
    .oneof(
      fc.anything({
        withBigInt: true,
        withBoxedValues: true,
        withNullPrototype: true,
        withSparseArray: true,
        withTypedArray: true,
      }),
      extreme,
      fc.constantFrom(null, undefined, 2n, -1n, "2", true, [2], { length: -1 }, { length: 2, 0: 1, 1: 2 }),
    )
    .map((v) => make(fc.stringify(v), () => v)),
  fc.constant(make("a revoked Proxy", revoked)),
  fc.constant(make("a circular list", circular)),
  fc.constant(make("a symbol", () => Symbol("s"))),
  fc.nat(12).map((after) => make(`knots throwing after ${after} looks`, () => throwing([0, 0, 1, 2, 2], after))),
  fc.nat(12).map((after) => make(`a spline throwing after ${after} looks`, () => throwing({ ...valid }, after))),
  fc
    .nat(12)
    .map((after) =>
      make(`points throwing after ${after} looks`, () => ({ ...valid, points: throwing([...valid.points], after) })),
    ),
  fc
    .constantFrom<() => ArrayBufferView>(
      () => new Int8Array(8),
      () => new Float32Array([0.5, 1]),
      () => new BigInt64Array(2),
      () => new Float64Array([0.5, 1.5]),
    )
    .map((f) => make(String(f), f)),
);

/** A spline with one part (or the whole) replaced by something awkward. */
const awkwardSpline: fc.Arbitrary<() => unknown> = fc.oneof(
  awkward,
  awkward.map((f) => make(`degree ${String(f)}`, () => ({ ...valid, degree: f() }))),
  awkward.map((f) => make(`knots ${String(f)}`, () => ({ ...valid, knots: f() }))),
  awkward.map((f) => make(`points ${String(f)}`, () => ({ ...valid, points: f() }))),
  fc
    .tuple(fc.nat(3), awkward)
    .map(([i, f]) =>
      make(`point ${i} ${String(f)}`, () => ({ ...valid, points: valid.points.map((q, j) => (j === i ? f() : q)) })),
    ),
  fc.constant(make("a valid spline", () => valid)),
);

describe("on BigInt, null, Proxies, circular objects and the like, it throws only SplineErrors", () => {
  it("whatever takes the place of any argument of any function", () => {
    fc.assert(
      fc.property(awkwardSpline, awkward, awkward, awkward, (makeS, makeX, makeY, makeZ) => {
        const [s, x, y, z] = [makeS(), makeX(), makeY(), makeZ()];
        const part = (key: keyof Spline) => {
          const read = outcome(() => (s as Spline)[key]);
          return "value" in read ? read.value : undefined;
        };
        const S = s as Spline;
        const knots = outcome(() => (s as Spline).knots);
        const k = ("value" in knots ? knots.value : s) as number[];
        const n = x as number;
        for (const f of [
          () => kernel.checkKnots(k, x),
          () => checkSpline(s),
          () => checkParameter(s, x),
          () => checkParameters(s, x, y),
          () => checkInsertion(s, x),
          () => kernel.knotRuns(k),
          () => kernel.multiplicity(k, n),
          () => kernel.breakpoints(k, n),
          () => kernel.distinctKnots(x as number[], 2),
          () => kernel.dimension(k, n),
          () => kernel.countDimension(x as number[], y as number),
          () => kernel.monomialDerivativeRow(n, y as number, z as number),
          () => kernel.greville(x as number[], 2),
          () => kernel.support(k, 2, n),
          () => insertKnot(S, n),
          () => evaluate(S, n),
          () => evaluateMany(S, x as number[], y as Float64Array),
          () => evaluateMany(valid, x as number[]),
          () => kernel.evaluateByInsertion(S, n),
          () => kernel.derivativeAt(S, n, y as number),
          () => kernel.derivativeAt(valid, 1, n),
          () => basis(k, 2, n),
          () => basis(x as number[], y as number, 1),
          () => toBezier(S),
          () => toBezier(valid, n, y as number),
          () => kernel.decouple(S),
          () => kernel.withPoint(S, n, y as number[]),
          () => kernel.withPoint(valid, 1, x as number[]),
          () => kernel.checkWithPoint(s, x, y),
          () => kernel.deCasteljau(x as number[][], y as number),
          () => kernel.deCasteljau([[0], [1]], n),
          () => polynomialPieces(S),
          () => kernel.segmentSpline(n, y as [number, number], z as number[][]),
          () => kernel.segmentSpline(1, [0, 1], x as number[][]),
        ]) {
          contract(f, [s, x, y, z, part("knots"), part("points")]);
        }
      }),
      { numRuns: 1500 },
    );
  });
});
