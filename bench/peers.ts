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
