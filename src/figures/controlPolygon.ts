import type { ScaleLinear } from "d3-scale";
import { compose, constrainToBox, free, vertically, type Constraint } from "./constrain.js";
import type { G } from "./frame.js";
import { draggablePoints, pointLayer, type PointLayer } from "./points.js";
import type { XY } from "./xy.js";

export type { XY } from "./xy.js";
/** @deprecated Use PointLayer from ./points.js. */
export type PolygonLayer = PointLayer;

/** @deprecated Use draggablePoints or pointLayer (./points.js) and their options. */
export interface PolygonOptions {
  x: ScaleLinear<number, number>;
  y: ScaleLinear<number, number>;
  /** Called with the new position of point i while it is dragged or moved with the keys. */
  onMove(index: number, to: XY): void;
  /** Called once a drag or key move is over. */
  onEnd?(index: number): void;
  /** The accessible name of point i at p. */
  label(index: number, p: XY): string;
  /** @deprecated Use draggablePoints with constrain: vertically(). */
  vertical?: boolean;
  /** @deprecated Use draggablePoints with constrain: constrainToBox(box). */
  clamp?: { x: [number, number]; y: [number, number] };
  /** Draw the polygon's edges. */
  edges?: boolean;
  className?: string;
  radius?: number;
  /** @deprecated Use pointLayer, which has no handlers and needs no onMove. */
  readonly?: boolean;
}

/** The constraint the deprecated options vertical and clamp stood for (vertical first, then the box). */
function legacyConstraint(o: Pick<PolygonOptions, "vertical" | "clamp">): Constraint {
  return compose(
    ...(o.vertical === true ? [vertically()] : [free]),
    ...(o.clamp === undefined ? [] : [constrainToBox(o.clamp)]),
  );
}

/**
 * A control polygon whose points can be dragged, or (readonly) only looked at.
 * @deprecated Use draggablePoints or pointLayer from ./points.js.
 */
export function controlPolygon(g: G, o: PolygonOptions): PointLayer {
  const common = {
    x: o.x,
    y: o.y,
    ...(o.edges === undefined ? {} : { edges: o.edges }),
    ...(o.className === undefined ? {} : { className: o.className }),
    ...(o.radius === undefined ? {} : { radius: o.radius }),
  };
  if (o.readonly === true) return pointLayer(g, common);
  return draggablePoints(g, {
    ...common,
    constrain: legacyConstraint(o),
    labelOf: (i, p) => o.label(i, p),
    onMove: (i, to) => o.onMove(i, to),
    ...(o.onEnd === undefined ? {} : { onEnd: (i: number) => o.onEnd!(i) }),
  });
}
