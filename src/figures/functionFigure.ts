import { breakpoints, distinctKnots, greville, type Spline } from "../kernel/index.js";
import { axes } from "./axes.js";
import { controlPolygon, type XY } from "./controlPolygon.js";
import { formatFraction } from "./fraction.js";
import { frame, r2, type Frame } from "./frame.js";
import { sub } from "./knotAxis.js";
import { piecewiseGraph } from "./piecewiseGraph.js";

export interface FunctionFigureOptions {
  width: number;
  height: number;
  yDomain: [number, number];
  /** Called when a control value was dragged: the new values. */
  onChange(values: number[]): void;
  onEnd?(): void;
  /** Draw the control polygon over the Greville abscissae (default true). */
  polygon?: boolean;
  /** Show the control values without letting them be dragged. */
  readonly?: boolean;
  /** Which derivative to draw (0: f). */
  order?: number;
  yLabel?: string;
  margin?: { top: number; right: number; bottom: number; left: number };
  /** More layers, drawn above the graph and the polygon, for the slide's own marks. */
  layers?: readonly string[];
}

/**
 * The graph of a spline function: each polynomial piece in its own colour, the breakpoints
 * alpha_i, and the control values standing over their Greville abscissae, dragged up and down.
 */
export interface FunctionFigure {
  frame: Frame;
  draw(spline: Spline): void;
}

export function functionFigure(parent: HTMLElement, o: FunctionFigureOptions): FunctionFigure {
  const f = frame(parent, {
    width: o.width,
    height: o.height,
    x: [0, 1],
    y: o.yDomain,
    label: "",
    layers: ["axes", "breaks", "graph", "polygon", ...(o.layers ?? [])],
    margin: o.margin ?? { top: 14, right: 16, bottom: 26, left: 40 },
  });
  const ax = axes(f.layer("axes"), { x: f.x, y: f.y, yLabel: o.yLabel ?? "f", yTicks: 4 });
  const graph = piecewiseGraph(f.layer("graph"), { x: f.x, y: f.y, order: o.order ?? 0 });
  let current: Spline | null = null;
  const withPolygon = o.polygon ?? true;
  const polygon = withPolygon
    ? controlPolygon(f.layer("polygon"), {
        x: f.x,
        y: f.y,
        vertical: true,
        readonly: o.readonly === true,
        clamp: { x: [-Infinity, Infinity], y: o.yDomain },
        label: (i, p) => `control value ${i + 1} at ξ${sub(i + 1)} = ${formatFraction(p[0])}: ${p[1].toFixed(2)}`,
        onMove(i, to) {
          if (current === null) return;
          o.onChange(current.points.map((p, j) => (j === i ? to[1] : p[0]!)));
        },
        onEnd: () => o.onEnd?.(),
      })
    : null;
  return {
    frame: f,
    draw(spline) {
      current = spline;
      const alphas = distinctKnots(spline.knots, spline.degree);
      f.x.domain([alphas[0]!, alphas[alphas.length - 1]!]);
      ax.draw();
      const interior = new Set(breakpoints(spline.knots, spline.degree).map((b) => b.value));
      const lines = alphas.map((a, i) => ({ a, i, interior: interior.has(a) }));
      f.layer("breaks")
        .selectAll<SVGGElement, (typeof lines)[number]>("g.break")
        .data(lines)
        .join((enter) => {
          const g = enter.append("g").attr("class", "break");
          g.append("line").attr("class", "breakpoint-line");
          g.append("text").attr("class", "break-label").attr("text-anchor", "middle");
          return g;
        })
        .each((l, i, nodes) => {
          const g = nodes[i]!;
          const [y0, y1] = f.y.range() as [number, number];
          g.querySelector("line")!.setAttribute("x1", String(r2(f.x(l.a))));
          g.querySelector("line")!.setAttribute("x2", String(r2(f.x(l.a))));
          g.querySelector("line")!.setAttribute("y1", String(y0));
          g.querySelector("line")!.setAttribute("y2", String(y1));
          const t = g.querySelector("text")!;
          t.setAttribute("x", String(r2(f.x(l.a))));
          t.setAttribute("y", String(y1 - 2));
          t.textContent = `α${sub(l.i + 1)}`;
        });
      graph.draw(spline);
      if (polygon !== null) {
        const xi = greville(spline.knots, spline.degree);
        polygon.draw(spline.points.map((p, i): XY => [xi[i]!, p[0]!]));
      }
    },
  };
}
