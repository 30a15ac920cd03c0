import type { XY } from "./xy.js";

/**
 * Where a dragged point may go: given the point's index, the position the pointer (or an arrow
 * key) proposes and all points as they are now, the position it takes. Pure; in math units.
 */
export type Constraint = (index: number, proposed: XY, current: readonly XY[]) => XY;

/** A box in math units: x from x[0] to x[1], y from y[0] to y[1]. */
export interface Box {
  x: readonly [number, number];
  y: readonly [number, number];
}

const clampTo = (v: number, [lo, hi]: readonly [number, number]): number => Math.min(hi, Math.max(lo, v));

/** No constraint: the point goes where it is pulled. */
export const free: Constraint = (_i, proposed) => proposed;

/** Keeps the point inside the box. */
export function constrainToBox(box: Box): Constraint {
  return (_i, [x, y]) => [clampTo(x, box.x), clampTo(y, box.y)];
}

/** Only up and down: the point keeps its x; y stays within box.y when a box is given. */
export function vertically(box?: Pick<Box, "y"> & Partial<Box>): Constraint {
  return (i, [x, y], current) => [current[i]?.[0] ?? x, box === undefined ? y : clampTo(y, box.y)];
}

/** Only left and right: the point keeps its y; x stays within box.x when a box is given. */
export function horizontally(box?: Pick<Box, "x"> & Partial<Box>): Constraint {
  return (i, [x, y], current) => [box === undefined ? x : clampTo(x, box.x), current[i]?.[1] ?? y];
}

/** One number rounded to a multiple of step (exactly, when 1/step is a whole number: 0.05, 0.25). */
export function snapValue(v: number, step: number): number {
  if (!(step > 0)) return v;
  const inverse = 1 / step;
  const r = Number.isInteger(inverse) ? Math.round(v * inverse) / inverse : Math.round(v / step) * step;
  return r === 0 ? 0 : r;
}

/** Rounds the point to a grid: one step for both coordinates, or [xStep, yStep] (0: that one free). */
export function snap(step: number | readonly [number, number]): Constraint {
  const [sx, sy] = typeof step === "number" ? [step, step] : step;
  return (_i, [x, y]) => [snapValue(x, sx), snapValue(y, sy)];
}

/** The constraints one after the other, left to right: compose(snap(0.1), constrainToBox(box)). */
export function compose(...constraints: readonly Constraint[]): Constraint {
  return (i, proposed, current) => constraints.reduce((p, c) => c(i, p, current), proposed);
}
