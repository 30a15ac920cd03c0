import type { ScaleLinear } from "d3-scale";
import { select } from "d3-selection";
import { pointerDrag } from "./drag.js";
import { r2, type G } from "./frame.js";

export type XY = [number, number];

export interface PolygonOptions {
  x: ScaleLinear<number, number>;
  y: ScaleLinear<number, number>;
  /** Called with the new position of point i while it is dragged or moved with the keys. */
  onMove(index: number, to: XY): void;
  /** Called once a drag or key move is over. */
  onEnd?(index: number): void;
  /** The accessible name of point i at p. */
  label(index: number, p: XY): string;
  /** Only vertical moves (the graph of a function over fixed abscissae). */
  vertical?: boolean;
  /** Points cannot leave this box (in math units). */
  clamp?: { x: [number, number]; y: [number, number] };
  /** Draw the polygon's edges. */
  edges?: boolean;
  className?: string;
  radius?: number;
  /** Points to look at, not to move: no handlers, not focusable. */
  readonly?: boolean;
}

/**
 * A control polygon whose points can be dragged with a pointer (mouse, pen, touch) and moved with
 * the arrow keys once focused (Shift for big moves). One pair of scales maps math to pixels.
 */
export interface PolygonLayer {
  draw(points: readonly XY[]): void;
  /** Moves only point i and its two edges. */
  update(points: readonly XY[], index: number): void;
}

export function controlPolygon(g: G, o: PolygonOptions): PolygonLayer {
  const radius = o.radius ?? 7;
  // A figure with points to focus is a group of controls, not a picture (which may hold none).
  if (o.readonly !== true) g.node()?.ownerSVGElement?.setAttribute("role", "group");
  const edges = g.append("polyline").attr("class", `polygon ${o.className ?? ""}`.trim());
  const handles = g.append("g").attr("class", "handles");
  let current: readonly XY[] = [];

  const clampTo = (p: XY): XY => {
    if (o.clamp === undefined) return p;
    const [x0, x1] = o.clamp.x;
    const [y0, y1] = o.clamp.y;
    return [Math.min(x1, Math.max(x0, p[0])), Math.min(y1, Math.max(y0, p[1]))];
  };

  function move(i: number, to: XY): void {
    const p = current[i]!;
    o.onMove(i, clampTo(o.vertical === true ? [p[0], to[1]] : to));
  }

  function bind(el: SVGCircleElement, i: number): void {
    pointerDrag(el, {
      start: () => el.classList.add("dragging"),
      move: (pt) => move(i, [o.x.invert(pt.x), o.y.invert(pt.y)]),
      end: () => {
        el.classList.remove("dragging");
        o.onEnd?.(i);
      },
    });
    el.addEventListener("keydown", (e) => {
      const [dx, dy] = (
        { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] } as Record<string, XY>
      )[e.key] ?? [0, 0];
      if (dx === 0 && dy === 0) return;
      if (o.vertical === true && dx !== 0) return;
      e.preventDefault();
      e.stopPropagation();
      const [x0, x1] = o.x.domain() as XY;
      const [y0, y1] = o.y.domain() as XY;
      const step = e.shiftKey ? 0.1 : 0.01;
      const p = current[i]!;
      move(i, [p[0] + dx * step * (x1 - x0), p[1] + dy * step * (y1 - y0)]);
      o.onEnd?.(i);
    });
  }

  function place(sel: ReturnType<typeof handles.selectAll<SVGCircleElement, XY>>): void {
    sel.attr("cx", (p) => r2(o.x(p[0]))).attr("cy", (p) => r2(o.y(p[1])));
    if (o.readonly !== true) sel.attr("aria-label", (p, i) => o.label(i, p));
  }

  function polyline(points: readonly XY[]): string {
    return points.map((p) => `${r2(o.x(p[0]))},${r2(o.y(p[1]))}`).join(" ");
  }

  return {
    draw(points) {
      current = points;
      edges.attr("points", o.edges === false ? "" : polyline(points));
      const sel = handles
        .selectAll<SVGCircleElement, XY>("circle")
        .data(points as XY[])
        .join((enter) =>
          o.readonly === true
            ? enter.append("circle").attr("class", "handle readonly").attr("r", radius)
            : enter
                .append("circle")
                .attr("class", "handle")
                .attr("r", radius)
                .attr("tabindex", 0)
                .attr("role", "button")
                .attr("aria-roledescription", "draggable point")
                .attr("data-drag", "")
                .each(function (_p, i) {
                  bind(this, i);
                }),
        );
      place(sel);
    },
    update(points, index) {
      current = points;
      edges.attr("points", o.edges === false ? "" : polyline(points));
      place(select(handles.selectAll<SVGCircleElement, XY>("circle").nodes()[index]!).datum(points[index]!) as never);
    },
  };
}
