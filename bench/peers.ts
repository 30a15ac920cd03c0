/**
 * The libraries a user could pick instead of the kernel, each wrapped as "build once, then
 * evaluate these parameters into a flat array". Each takes the lecture's knot vector and pads it
 * to its own convention where it needs to (all but rhino3dm, which is OpenNURBS and speaks the
 * lecture's convention directly).
 */
import { createRequire } from "node:module";
import type { Point } from "../src/kernel/index.js";

const require = createRequire(import.meta.url);

export interface Curve {
  degree: number;
  knots: readonly number[];
  points: readonly Point[];
}

/** Builds whatever the library needs once; the returned function evaluates parameters into out. */
export type Contender = (curve: Curve) => (ts: Float64Array, out: Float64Array) => void;

const padded = (k: readonly number[]) => [k[0]!, ...k, k[k.length - 1]!];

export const bSpline: Contender = ({ degree, knots, points }) => {
  const interpolate = require("b-spline") as (
    t: number,
    d: number,
    p: readonly Point[],
    k: number[],
    w?: number[],
    r?: number[],
  ) => number[];
  const U = padded(knots);
  const a = knots[0]!;
  const span = knots[knots.length - 1]! - a;
  const result = [0, 0];
  return (ts, out) => {
    for (let i = 0; i < ts.length; i++) {
      // b-spline takes t in [0, 1] and maps it onto the domain itself.
      interpolate((ts[i]! - a) / span, degree, points, U, undefined, result);
      out[2 * i] = result[0]!;
      out[2 * i + 1] = result[1]!;
    }
  };
};

export const nurbsLib: Contender = ({ degree, knots, points }) => {
  const nurbs = require("nurbs") as (o: object) => { evaluate(out: number[], t: number): number[] };
  const curve = nurbs({ points: points.map((p) => [...p]), degree, knots: [padded(knots)] });
  const result = [0, 0];
  return (ts, out) => {
    for (let i = 0; i < ts.length; i++) {
      curve.evaluate(result, ts[i]!);
      out[2 * i] = result[0]!;
      out[2 * i + 1] = result[1]!;
    }
  };
};

export const verbNurbs: Contender = ({ degree, knots, points }) => {
  // verb-nurbs 3.0.3 was built for browsers and reads `window` when it loads.
  const g = globalThis as { window?: unknown };
  g.window ??= globalThis;
  const verb = require("verb-nurbs") as {
    geom: {
      NurbsCurve: {
        byKnotsControlPointsWeights(d: number, k: number[], p: number[][]): { point(t: number): number[] };
      };
    };
  };
  const curve = verb.geom.NurbsCurve.byKnotsControlPointsWeights(
    degree,
    padded(knots),
    points.map((p) => [p[0]!, p[1]!, 0]),
  );
  return (ts, out) => {
    for (let i = 0; i < ts.length; i++) {
      const p = curve.point(ts[i]!);
      out[2 * i] = p[0]!;
      out[2 * i + 1] = p[1]!;
    }
  };
};

interface Rhino {
  NurbsCurve: new (
    dimension: number,
    rational: boolean,
    order: number,
    count: number,
  ) => {
    knots(): { set(i: number, k: number): void };
    points(): { set(i: number, p: number[]): void };
    pointAt(t: number): number[];
  };
}

let rhino: Rhino | undefined;

export async function loadRhino(): Promise<void> {
  const factory = require("rhino3dm") as () => Promise<Rhino>;
  rhino = await factory();
}

export const rhino3dm: Contender = ({ degree, knots, points }) => {
  if (rhino === undefined) throw new Error("call loadRhino() first");
  const curve = new rhino.NurbsCurve(3, false, degree + 1, points.length);
  const kl = curve.knots();
  knots.forEach((k, i) => kl.set(i, k)); // OpenNURBS: knot count = point count + degree - 1
  const pl = curve.points();
  points.forEach((p, i) => pl.set(i, [p[0]!, p[1]!, 0, 1])); // homogeneous, weight 1
  return (ts, out) => {
    for (let i = 0; i < ts.length; i++) {
      const p = curve.pointAt(ts[i]!);
      out[2 * i] = p[0]!;
      out[2 * i + 1] = p[1]!;
    }
  };
};

/** The operations that bench/operations.ts times, besides evaluateMany. */
export type Operation = "evaluate" | "derivative" | "basis" | "insertKnot" | "insertKnotSame" | "toBezier" | "decouple";

/** What a contender answers, in plain numbers, to compare with the kernel's answer. */
export type Answer = number | readonly Answer[];

/**
 * A contender bound to one curve and its parameters: `call(i)` does the timed work on parameter i
 * (or on the whole curve) and returns the library's own result; `answer(i)` does it again and gives
 * the result as the kernel writes it (knots in the lecture's convention, points as [x, y]).
 */
export interface Runner {
  call(i: number): unknown;
  answer(i: number): Answer;
}

export interface OperationPeer {
  name: string;
  make(curve: Curve, ts: Float64Array): Runner;
}

const plane = (p: readonly number[]) => [p[0]!, p[1]!];

interface VerbCurveData {
  degree: number;
  knots: number[];
  controlPoints: number[][];
}

interface Verb {
  core: { NurbsCurveData: new (degree: number, knots: number[], points: number[][]) => VerbCurveData };
  eval: {
    Eval: {
      curvePoint(c: VerbCurveData, u: number): number[];
      curveDerivatives(c: VerbCurveData, u: number, order: number): number[][];
      knotSpan(degree: number, u: number, knots: number[]): number;
      basisFunctionsGivenKnotSpanIndex(span: number, u: number, degree: number, knots: number[]): number[];
    };
    Modify: {
      curveKnotInsert(c: VerbCurveData, u: number, times: number): VerbCurveData;
      decomposeCurveIntoBeziers(c: VerbCurveData): VerbCurveData[];
    };
  };
}

function loadVerb(): Verb {
  const g = globalThis as { window?: unknown };
  g.window ??= globalThis;
  return require("verb-nurbs") as Verb;
}

/**
 * verb-nurbs on its own data (NurbsCurveData, plain [x, y] points: a non-rational curve, so verb's
 * evaluation needs no weights), through its evaluation functions, the fastest way it offers.
 */
function verbData(verb: Verb, { degree, knots, points }: Curve): VerbCurveData {
  return new verb.core.NurbsCurveData(degree, padded(knots), points.map(plane));
}

interface RhinoCurve {
  pointAt(t: number): number[];
  derivativeAt(t: number, count: number): number[][];
  duplicate(): RhinoCurve;
  makePiecewiseBezier(setEndWeightsToOne: boolean): boolean;
  knots(): { insertKnot(t: number, multiplicity: number): boolean; toList(): number[]; count: number };
  points(): { get(i: number): number[]; count: number };
  delete(): void;
}

/** A rhino3dm NurbsCurve of dimension 2, non-rational, in the lecture's convention. */
function rhinoCurve({ degree, knots, points }: Curve): RhinoCurve {
  if (rhino === undefined) throw new Error("call loadRhino() first");
  const R = rhino as unknown as { NurbsCurve: new (d: number, r: boolean, o: number, c: number) => RhinoCurve };
  const curve = new R.NurbsCurve(2, false, degree + 1, points.length);
  const kl = (curve as unknown as { knots(): { set(i: number, k: number): void } }).knots();
  knots.forEach((k, i) => kl.set(i, k));
  const pl = (curve as unknown as { points(): { set(i: number, p: number[]): void } }).points();
  points.forEach((p, i) => pl.set(i, [p[0]!, p[1]!, 0, 1]));
  return curve;
}

function rhinoPoints(curve: RhinoCurve): number[][] {
  const list = curve.points();
  return Array.from({ length: list.count }, (_, i) => plane(list.get(i)));
}

/** Bezier segments of a polygon whose interior knots all have multiplicity D: D + 1 points each, sharing ends. */
function segmentsOfPolygon(points: number[][], degree: number): number[][][] {
  const out: number[][][] = [];
  for (let s = 0; s + degree < points.length; s += degree) out.push(points.slice(s, s + degree + 1));
  return out;
}

const nurbsEval: OperationPeer = {
  name: "nurbs",
  make({ degree, knots, points }, ts) {
    const nurbs = require("nurbs") as (o: object) => { evaluate(out: number[], t: number): number[] };
    const curve = nurbs({ points: points.map((p) => [...p]), degree, knots: [padded(knots)] });
    const out = [0, 0];
    return { call: (i) => curve.evaluate(out, ts[i]!), answer: (i) => [...curve.evaluate([0, 0], ts[i]!)] };
  },
};

interface NurbsCurve {
  evaluator(order: number | null, isBasis?: boolean): (...args: unknown[]) => unknown;
  support(out: number[], t: number): number[];
}

function nurbsCurve({ degree, knots, points }: Curve): NurbsCurve {
  const nurbs = require("nurbs") as (o: object) => NurbsCurve;
  return nurbs({ points: points.map((p) => [...p]), degree, knots: [padded(knots)] });
}

const nurbsDerivative: OperationPeer = {
  name: "nurbs",
  make(c, ts) {
    const d = nurbsCurve(c).evaluator(1) as (out: number[], t: number) => number[];
    const out = [0, 0];
    return { call: (i) => d(out, ts[i]!), answer: (i) => [...d([0, 0], ts[i]!)] };
  },
};

const nurbsBasis: OperationPeer = {
  name: "nurbs",
  make(c, ts) {
    const curve = nurbsCurve(c);
    const b = curve.evaluator(null, true) as (t: number, i: number) => number;
    const n = c.points.length;
    const run = (i: number) => {
      const t = ts[i]!;
      const values = new Array<number>(n).fill(0);
      for (const j of curve.support([], t)) values[j] = b(t, j);
      return values;
    };
    return { call: run, answer: run };
  },
};

const bSplineEval: OperationPeer = {
  name: "b-spline",
  make({ degree, knots, points }, ts) {
    const interpolate = require("b-spline") as (
      t: number,
      d: number,
      p: readonly Point[],
      k: number[],
      w?: number[],
      r?: number[],
    ) => number[];
    const U = padded(knots);
    const a = knots[0]!;
    const span = knots[knots.length - 1]! - a;
    const out = [0, 0];
    const run = (i: number, into: number[]) => interpolate((ts[i]! - a) / span, degree, points, U, undefined, into);
    return { call: (i) => run(i, out), answer: (i) => [...run(i, [0, 0])] };
  },
};

function verbPeer(op: Operation): OperationPeer {
  return {
    name: "verb-nurbs",
    make(c, ts) {
      const verb = loadVerb();
      const data = verbData(verb, c);
      const { Eval, Modify } = verb.eval;
      const n = c.points.length;
      switch (op) {
        case "evaluate":
          return { call: (i) => Eval.curvePoint(data, ts[i]!), answer: (i) => Eval.curvePoint(data, ts[i]!) };
        case "derivative": {
          const run = (i: number) => Eval.curveDerivatives(data, ts[i]!, 1)[1]!;
          return { call: run, answer: run };
        }
        case "basis": {
          const run = (i: number) => {
            const t = ts[i]!;
            const span = Eval.knotSpan(c.degree, t, data.knots);
            const local = Eval.basisFunctionsGivenKnotSpanIndex(span, t, c.degree, data.knots);
            const values = new Array<number>(n).fill(0);
            for (let j = 0; j <= c.degree; j++) values[span - c.degree + j] = local[j]!;
            return values;
          };
          return { call: run, answer: run };
        }
        case "insertKnot":
        case "insertKnotSame":
          return {
            call: (i) => Modify.curveKnotInsert(data, ts[i]!, 1),
            answer: (i) => {
              const r = Modify.curveKnotInsert(data, ts[i]!, 1);
              return [r.knots.slice(1, -1), r.controlPoints];
            },
          };
        case "toBezier":
        case "decouple":
          return {
            call: () => Modify.decomposeCurveIntoBeziers(data),
            answer: () => Modify.decomposeCurveIntoBeziers(data).map((b) => b.controlPoints),
          };
      }
    },
  };
}

function rhinoPeer(op: Exclude<Operation, "basis">): OperationPeer {
  return {
    name: "rhino3dm",
    make(c, ts) {
      const curve = rhinoCurve(c);
      switch (op) {
        case "evaluate":
          return { call: (i) => curve.pointAt(ts[i]!), answer: (i) => plane(curve.pointAt(ts[i]!)) };
        case "derivative":
          return {
            call: (i) => curve.derivativeAt(ts[i]!, 1),
            answer: (i) => plane(curve.derivativeAt(ts[i]!, 1)[1]!),
          };
        case "insertKnot":
        case "insertKnotSame": {
          // OpenNURBS inserts in place: a copy of the curve each call, freed after use.
          const run = (i: number) => {
            const copy = curve.duplicate();
            copy.knots().insertKnot(ts[i]!, 1);
            return copy;
          };
          return {
            call: (i) => {
              const copy = run(i);
              copy.delete();
              return copy;
            },
            answer: (i) => {
              const copy = run(i);
              const answer = [copy.knots().toList(), rhinoPoints(copy)];
              copy.delete();
              return answer;
            },
          };
        }
        case "toBezier":
        case "decouple": {
          const run = () => {
            const copy = curve.duplicate();
            copy.makePiecewiseBezier(true);
            return copy;
          };
          return {
            call: () => {
              const copy = run();
              copy.delete();
              return copy;
            },
            answer: () => {
              const copy = run();
              const answer = segmentsOfPolygon(rhinoPoints(copy), c.degree);
              copy.delete();
              return answer;
            },
          };
        }
      }
    },
  };
}

/** Every library that offers `op`. */
export function operationPeers(op: Operation): OperationPeer[] {
  switch (op) {
    case "evaluate":
      return [nurbsEval, verbPeer(op), rhinoPeer(op), bSplineEval];
    case "derivative":
      return [nurbsDerivative, verbPeer(op), rhinoPeer(op)];
    case "basis":
      return [nurbsBasis, verbPeer(op)];
    default:
      return [verbPeer(op), rhinoPeer(op)];
  }
}
