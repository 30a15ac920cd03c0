import type { Spline } from "../kernel/index.js";
import { constrainToBox, type Box, type Constraint } from "./constrain.js";
import { curveLayer, type CurveLayer } from "./curve.js";
import type { Frame } from "./frame.js";
import { PLANE_BOX, planeFrame } from "./planeFrame.js";
import { draggablePoints, pointLayer, type PointLayer, type PointStyle } from "./points.js";
import { xys, type XY } from "./xy.js";

/** The two layers every plane figure has (the slide's own go under, between or over them). */
export type PlaneLayer = "curve" | "polygon";

interface PlaneFigureCommon {
  width?: number;
  height?: number;
  /** The box the figure shows (default PLANE_BOX), and its margins in pixels (default 12 all round). */
  box?: Box;
  margin?: { top: number; right: number; bottom: number; left: number };
  /** Layers between the curve (below) and the polygon (on top). */
  layers?: readonly string[];
  /** Layers under the curve, and over the polygon. */
  under?: readonly string[];
  over?: readonly string[];
  samplesPerSpan?: number;
  /** How point i is named in its accessible label (default p1, p2, ...). */
  name?: (i: number) => string;
  /** How the points look (and, overriding name, are named). */
  points?: PointStyle;
}

/** Points to look at only: not focusable, nothing to call back. */
export interface ReadonlyPlaneFigureOptions extends PlaneFigureCommon {
  readonly: true;
}

/** Points to drag, or to move with the arrow keys. */
export interface DraggablePlaneFigureOptions extends PlaneFigureCommon {
  readonly?: false;
  /** A point was dragged or moved with the keys to `to` (constrained). */
  onMove(i: number, to: XY): void;
  onEnd?(): void;
  /** Where a point may go; default constrainToBox(box). */
  constrain?: Constraint;
}

export type PlaneFigureOptions = ReadonlyPlaneFigureOptions | DraggablePlaneFigureOptions;

/** What one draw shows: layers to show or hide (those not named stay as they are), the points' style. */
export interface PlaneFigureDraw {
  visible?: Partial<Record<PlaneLayer, boolean>>;
  points?: PointStyle;
}

export interface PlaneFigure {
  frame: Frame;
  curve: CurveLayer;
  polygon: PointLayer;
  /** Draws the curve of the spline and its control polygon (its points, as figure points). */
  draw(spline: Spline, o?: PlaneFigureDraw): void;
  /** Shows or hides one layer: a PlaneLayer, or one of the slide's own. */
  show(layer: string, visible: boolean): void;
}

/**
 * The plane figure most slides share: the box [0, 8] × [0, 4] (or the one given), a curve drawn
 * with evaluateMany, and on top a control polygon whose points can be dragged or moved with the
 * keys (or, readonly, only looked at).
 */
export function planeFigure(parent: HTMLElement, o: PlaneFigureOptions): PlaneFigure {
  const f = planeFrame(parent, {
    width: o.width ?? 620,
    height: o.height ?? 420,
    layers: [...(o.under ?? []), "curve", ...(o.layers ?? []), "polygon", ...(o.over ?? [])],
    ...(o.box === undefined ? {} : { box: o.box }),
    ...(o.margin === undefined ? {} : { margin: o.margin }),
  });
  const curve = curveLayer(f.layer("curve"), { x: f.x, y: f.y, samplesPerSpan: o.samplesPerSpan ?? 60 });
  const name = o.name ?? ((i: number) => `p${i + 1}`);
  const style: PointStyle = {
    labelOf: (i, p) => `${name(i)} at (${p[0].toFixed(2)}, ${p[1].toFixed(2)})`,
    ...o.points,
  };
  let polygon: PointLayer;
  if (o.readonly === true) polygon = pointLayer(f.layer("polygon"), { x: f.x, y: f.y, ...o.points });
  else {
    const on = o;
    polygon = draggablePoints(f.layer("polygon"), {
      x: f.x,
      y: f.y,
      ...style,
      labelOf: style.labelOf!,
      constrain: on.constrain ?? constrainToBox(o.box ?? PLANE_BOX),
      onMove: (i, to) => on.onMove(i, to),
      ...(on.onEnd === undefined ? {} : { onEnd: () => on.onEnd!() }),
    });
  }
  return {
    frame: f,
    curve,
    polygon,
    show: (layer, visible) => f.show(layer, visible),
    draw(spline, d = {}) {
      for (const [layer, v] of Object.entries(d.visible ?? {})) f.show(layer, v);
      curve.draw(spline);
      polygon.draw(xys(spline.points), d.points);
    },
  };
}
