import { controlPolygon, type PolygonLayer, type XY } from "./controlPolygon.js";
import { curveLayer, type CurveLayer } from "./curve.js";
import { frame, type Frame } from "./frame.js";

export interface PlaneFigureOptions {
  width?: number;
  height?: number;
  /** Layers between the curve (below) and the polygon (on top). */
  layers?: readonly string[];
  /** Layers under the curve, and over the polygon. */
  under?: readonly string[];
  over?: readonly string[];
  samplesPerSpan?: number;
  /** How point i is named in its accessible label (default p1, p2, ...). */
  name?: (i: number) => string;
  /** A point was dragged or moved with the keys to `to`. */
  onMove(i: number, to: XY): void;
  onEnd?(): void;
  /** Points to look at only. */
  readonly?: boolean;
}

/**
 * The plane figure most slides share: the box [0, 8] × [0, 4], a curve drawn with evaluateMany,
 * and on top a control polygon whose points can be dragged or moved with the keys.
 */
export function planeFigure(
  parent: HTMLElement,
  o: PlaneFigureOptions,
): { frame: Frame; curve: CurveLayer; polygon: PolygonLayer } {
  const f = frame(parent, {
    width: o.width ?? 620,
    height: o.height ?? 420,
    x: [0, 8],
    y: [0, 4],
    label: "",
    layers: [...(o.under ?? []), "curve", ...(o.layers ?? []), "polygon", ...(o.over ?? [])],
    margin: { top: 12, right: 12, bottom: 12, left: 12 },
  });
  const curve = curveLayer(f.layer("curve"), { x: f.x, y: f.y, samplesPerSpan: o.samplesPerSpan ?? 60 });
  const name = o.name ?? ((i: number) => `p${i + 1}`);
  const polygon = controlPolygon(f.layer("polygon"), {
    x: f.x,
    y: f.y,
    clamp: { x: [0, 8], y: [0, 4] },
    readonly: o.readonly === true,
    label: (i, p) => `${name(i)} at (${p[0].toFixed(2)}, ${p[1].toFixed(2)})`,
    onMove: (i, to) => o.onMove(i, to),
    ...(o.onEnd === undefined ? {} : { onEnd: () => o.onEnd!() }),
  });
  return { frame: f, curve, polygon };
}
