import { basis, breakpoints, distinctKnots, evaluateMany, greville, type Spline } from "../kernel/index.js";
import { axes } from "./axes.js";
import { vertically, type Constraint } from "./constrain.js";
import { formatFraction } from "./fraction.js";
import { frame, r2, type Frame } from "./frame.js";
import { groups } from "./groups.js";
import { sub } from "./knotAxis.js";
import { piecewiseGraph } from "./piecewiseGraph.js";
import type { PieceStyle } from "./pieceStyle.js";
import { draggablePoints, pointLayer, type PointLayer, type PointStyle } from "./points.js";
import { overGreville, type XY } from "./xy.js";

/** The layers of a function figure, back to front (the slide's own follow them). */
export type FunctionLayer = "axes" | "breaks" | "graph" | "polygon";

interface FunctionFigureCommon {
  width: number;
  height: number;
  yDomain: [number, number];
  /** Draw the control polygon over the Greville abscissae (default true). */
  polygon?: boolean;
  /**
   * Where the points stand: the control values over their Greville abscissae, joined by the
   * polygon ("polygon", the default), or on the graph itself at the same abscissae, without
   * edges ("graph": for a slide before the control polygon is introduced). Dragging a point on
   * the graph pulls the graph there: its control value changes so that f follows the pointer.
   */
  handles?: "polygon" | "graph";
  /** Which derivative to draw (0: f). */
  order?: number;
  yLabel?: string;
  /** Where to put the x ticks, from the spline drawn (default: the scale's own ticks). */
  xTicks?: (spline: Spline) => readonly number[];
  /** Where to put the y ticks, or about how many (default 4). */
  yTicks?: readonly number[] | number;
  /** Name the breakpoint lines alpha_1, alpha_2, ... (default true). */
  breakLabels?: boolean;
  margin?: { top: number; right: number; bottom: number; left: number };
  /** More layers, drawn above the graph and the polygon, for the slide's own marks. */
  layers?: readonly string[];
  /** Layers for the slide's own marks under the graph (over the axes and breakpoint lines). */
  under?: readonly string[];
  /** How the control values look and are named (default name: "control value i at ξᵢ = ...: v"). */
  points?: PointStyle;
  /** How the polynomial pieces are drawn (default: each in its own colour). */
  pieces?: PieceStyle;
}

/** Control values to look at only: not focusable, nothing to call back. */
export interface ReadonlyFunctionFigureOptions extends FunctionFigureCommon {
  readonly: true;
}

/** Control values dragged up and down (or moved with the arrow keys). */
export interface DraggableFunctionFigureOptions extends FunctionFigureCommon {
  readonly?: false;
  /** Called when a control value was dragged: the new values. */
  onChange(values: number[]): void;
  onEnd?(): void;
  /** Where a control value may go; default vertically({ y: yDomain }). */
  constrain?: Constraint;
}

export type FunctionFigureOptions = ReadonlyFunctionFigureOptions | DraggableFunctionFigureOptions;

/** What one draw shows: layers to show or hide (those not named stay as they are), and styles. */
export interface FunctionFigureDraw {
  visible?: Partial<Record<FunctionLayer, boolean>>;
  points?: PointStyle;
  pieces?: PieceStyle;
}

/**
 * The graph of a spline function: each polynomial piece in its own colour, the breakpoints
 * alpha_i, and the control values standing over their Greville abscissae, dragged up and down.
 */
export interface FunctionFigure {
  frame: Frame;
  draw(spline: Spline, o?: FunctionFigureDraw): void;
  /** Shows or hides one layer: a FunctionLayer, or one of the slide's own. */
  show(layer: string, visible: boolean): void;
}

export function functionFigure(parent: HTMLElement, o: FunctionFigureOptions): FunctionFigure {
  const f = frame(parent, {
    width: o.width,
    height: o.height,
    x: [0, 1],
    y: o.yDomain,
    label: "",
    // The breakpoints' lines under the axes: their values and names are read over them.
    layers: ["breaks", "axes", ...(o.under ?? []), "graph", "polygon", ...(o.layers ?? [])],
    margin: o.margin ?? { top: 14, right: 16, bottom: 26, left: 40 },
  });
  const ax = axes(f.layer("axes"), {
    x: f.x,
    y: f.y,
    yLabel: o.yLabel ?? "f",
    yTicks: o.yTicks ?? 4,
    ...(o.xTicks === undefined ? {} : { xTicks: () => (current === null ? [] : o.xTicks!(current)) }),
  });
  const graph = piecewiseGraph(f.layer("graph"), { x: f.x, y: f.y, order: o.order ?? 0, ...o.pieces });
  let current: Spline | null = null;
  const onGraph = o.handles === "graph";
  const style: PointStyle = {
    labelOf: onGraph
      ? (_, p) => `the graph of f at t = ${formatFraction(p[0])}: ${p[1].toFixed(2)}`
      : (i, p) => `control value ${i + 1} at ξ${sub(i + 1)} = ${formatFraction(p[0])}: ${p[1].toFixed(2)}`,
    ...o.points,
  };
  /** The points as drawn: over the Greville abscissae, at the control values or on the graph. */
  const pointsOf = (spline: Spline): XY[] => {
    const at = overGreville(spline);
    if (!onGraph) return at;
    const f = evaluateMany(
      spline,
      at.map((p) => p[0]),
    );
    return at.map((p, i): XY => [p[0], f[i]!]);
  };
  /** The control values that put f(ξᵢ) at y, changing only value i (kept within the figure's range). */
  const pulled = (spline: Spline, i: number, y: number): number[] => {
    const values = spline.points.map((p) => p[0]!);
    if (!onGraph) return values.map((v, j) => (j === i ? y : v));
    const xi = greville(spline.knots, spline.degree)[i]!;
    const weight = basis(spline.knots, spline.degree, xi)[i]!;
    const now = evaluateMany(spline, [xi])[0]!;
    const [lo, hi] = [Math.min(...o.yDomain), Math.max(...o.yDomain)];
    return values.map((v, j) => (j === i ? Math.min(hi, Math.max(lo, v + (y - now) / weight)) : v));
  };
  const layer = f.layer("polygon");
  let polygon: PointLayer | null = null;
  if (o.polygon !== false) {
    if (o.readonly === true) {
      // Values only to look at carry no names unless the slide gives them.
      polygon = pointLayer(layer, { x: f.x, y: f.y, edges: !onGraph, ...o.points });
    } else {
      const on = o;
      polygon = draggablePoints(layer, {
        x: f.x,
        y: f.y,
        edges: !onGraph,
        ...style,
        labelOf: style.labelOf!,
        constrain: on.constrain ?? vertically({ y: o.yDomain }),
        onMove(i, to) {
          if (current === null) return;
          on.onChange(pulled(current, i, to[1]));
        },
        onEnd: () => on.onEnd?.(),
      });
    }
  }
  return {
    frame: f,
    show: (layer, visible) => f.show(layer, visible),
    draw(spline, d = {}) {
      current = spline;
      for (const [name, v] of Object.entries(d.visible ?? {})) f.show(name, v);
      const alphas = distinctKnots(spline.knots, spline.degree);
      f.x.domain([alphas[0]!, alphas[alphas.length - 1]!]);
      ax.draw();
      const interior = new Set(breakpoints(spline.knots, spline.degree).map((b) => b.value));
      const lines = alphas.map((a, i) => ({ a, i, interior: interior.has(a) }));
      groups(f.layer("breaks"), "break", lines, (g) => {
        g.append("line").attr("class", "breakpoint-line");
        g.append("text").attr("class", "break-label").attr("text-anchor", "middle");
      }).each((l, i, nodes) => {
        const g = nodes[i]!;
        const [y0, y1] = f.y.range() as [number, number];
        g.querySelector("line")!.setAttribute("x1", String(r2(f.x(l.a))));
        g.querySelector("line")!.setAttribute("x2", String(r2(f.x(l.a))));
        g.querySelector("line")!.setAttribute("y1", String(y0));
        g.querySelector("line")!.setAttribute("y2", String(y1));
        const t = g.querySelector("text")!;
        t.setAttribute("x", String(r2(f.x(l.a))));
        // Above the plot, an em off its top, whatever the label's size.
        t.setAttribute("y", String(y1));
        t.setAttribute("dy", "-0.35em");
        t.textContent = o.breakLabels === false ? "" : `α${sub(l.i + 1)}`;
      });
      graph.draw(spline, d.pieces);
      polygon?.draw(pointsOf(spline), d.points);
    },
  };
}
