import { decouple, type Decoupling } from "./bezier.js";
import { distinctKnots } from "./breakpoints.js";
import { assertSurface, rowCurve, transposed, type Surface } from "./surface.js";
import type { Point } from "./types.js";

/** One Bezier patch of a decoupled surface: its parameter rectangle and its (Dv + 1) x (Du + 1) net. */
export interface BezierPatch {
  u: [number, number];
  v: [number, number];
  /** points[j][i], as in a Surface: on the rectangle, S is the tensor-product Bezier patch of this net. */
  points: Point[][];
}

/** A surface decoupled into Bezier patches, the curve decoupling done in u, then in v. */
export interface SurfaceDecoupling {
  /** Every row of the net decoupled in u (each interior u-knot raised to multiplicity Du). */
  inU: Decoupling[];
  /** The surface after that first sweep: the same surface, Bezier in u. */
  halfway: Surface;
  /** Every column of `halfway` decoupled in v. */
  inV: Decoupling[];
  /** The surface with every interior knot of multiplicity its degree, in both directions. */
  surface: Surface;
  /** Its Bezier patches, row of patches by row (v), each row left to right (u). */
  patches: BezierPatch[];
}

/**
 * "Insert each knot so that its multiplicity becomes D; now read off the control points of each
 * segment", in both directions: the lecture's decoupling applied to each row (in u), then to each
 * column of the result (in v). The surface is unchanged; the input is not mutated.
 */
export function decoupleSurface(surface: Surface): SurfaceDecoupling {
  assertSurface(surface);
  const inU = surface.points.map((_, j) => decouple(rowCurve(surface, j)));
  const halfway: Surface = {
    ...surface,
    knotsU: inU[0]!.spline.knots,
    points: inU.map((d) => d.spline.points),
  };
  const flipped = transposed(halfway);
  const inV = flipped.points.map((_, i) => decouple(rowCurve(flipped, i)));
  const done = transposed({ ...flipped, knotsU: inV[0]!.spline.knots, points: inV.map((d) => d.spline.points) });
  const { degreeU: Du, degreeV: Dv } = surface;
  const us = distinctKnots(surface.knotsU, Du);
  const vs = distinctKnots(surface.knotsV, Dv);
  const patches: BezierPatch[] = [];
  for (let b = 0; b + 1 < vs.length; b++) {
    for (let a = 0; a + 1 < us.length; a++) {
      const points = Array.from({ length: Dv + 1 }, (_, j) =>
        Array.from({ length: Du + 1 }, (_, i) => [...done.points[b * Dv + j]![a * Du + i]!]),
      );
      patches.push({ u: [us[a]!, us[a + 1]!], v: [vs[b]!, vs[b + 1]!], points });
    }
  }
  return { inU, halfway, inV, surface: done, patches };
}
