import { distinctKnots, surfaceGrid, type Surface } from "../kernel/index.js";
import type { Quad } from "./surfaceView.js";

/** The isoline values of one direction: each distinct knot, and `between` more evenly spaced in each interval. */
export function isolineValues(knots: readonly number[], degree: number, between = 1): number[] {
  const values = distinctKnots(knots, degree);
  const out: number[] = [];
  values.forEach((a, k) => {
    const b = values[k + 1];
    out.push(a);
    if (b !== undefined) for (let s = 1; s <= between; s++) out.push(a + ((b - a) * s) / (between + 1));
  });
  return out;
}

/** A quadrilateral of the surface and the knot intervals (patch) it lies in. */
export interface SurfaceQuad extends Quad {
  patch: [number, number];
}

/**
 * The surface as quadrilaterals, from the kernel's values on a grid: `per` quads between two isolines
 * of `isolineValues(.., between)` in each direction; the edges on isolines are marked, so that the
 * quads drawn in painter's order draw the isolines too.
 */
export function surfaceQuads(surface: Surface, o: { between?: number; per?: number } = {}): SurfaceQuad[] {
  const per = o.per ?? 3;
  const lines = (knots: readonly number[], degree: number) => {
    const iso = isolineValues(knots, degree, o.between ?? 1);
    const ts: number[] = [];
    iso.forEach((a, k) => {
      const b = iso[k + 1];
      if (b === undefined) ts.push(a);
      else for (let s = 0; s < per; s++) ts.push(a + ((b - a) * s) / per);
    });
    return ts;
  };
  const us = lines(surface.knotsU, surface.degreeU);
  const vs = lines(surface.knotsV, surface.degreeV);
  const grid = surfaceGrid(surface, us, vs);
  const ku = distinctKnots(surface.knotsU, surface.degreeU);
  const kv = distinctKnots(surface.knotsV, surface.degreeV);
  const interval = (ks: number[], t: number) => Math.max(0, ks.findIndex((k, i) => i > 0 && t < k) - 1);
  const quads: SurfaceQuad[] = [];
  for (let b = 0; b + 1 < vs.length; b++) {
    for (let a = 0; a + 1 < us.length; a++) {
      quads.push({
        corners: [grid[b]![a]!, grid[b]![a + 1]!, grid[b + 1]![a + 1]!, grid[b + 1]![a]!],
        edges: [b % per === 0, (a + 1) % per === 0, (b + 1) % per === 0, a % per === 0],
        patch: [interval(ku, (us[a]! + us[a + 1]!) / 2), interval(kv, (vs[b]! + vs[b + 1]!) / 2)],
      });
    }
  }
  return quads;
}
