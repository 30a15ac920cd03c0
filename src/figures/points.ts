import type { ScaleLinear } from "d3-scale";
import { select } from "d3-selection";
import type { Constraint } from "./constrain.js";
import { arrowDirection, arrowFraction, pointerDrag } from "./drag.js";
import { r2, type G } from "./frame.js";
import type { XY } from "./xy.js";

/**
 * How each point looks and is named, as functions of (index, point): given as options of a point
 * layer, or for one draw as its second argument (which wins, key by key).
 */
export interface PointStyle {
  /** Classes of point i besides `handle`, space-separated (e.g. "free", "faded", "junction"). */
  classOf?: (index: number, p: XY) => string | null | undefined;
  /** Points to highlight: they get the class `highlight`. */
  highlight?: Iterable<number>;
  /** The accessible name of point i (required, in effect, for draggable points). */
  labelOf?: (index: number, p: XY) => string;
  /** A text drawn next to point i ("p₁", "q₃"), off the polygon; none when null or "". */
  textOf?: (index: number, p: XY) => string | null | undefined;
  /** The polygon is closed (a leg from the last point back to the first): the ends' texts go off both legs. */
  closed?: boolean;
}

export interface PointLayerOptions extends PointStyle {
  x: ScaleLinear<number, number>;
  y: ScaleLinear<number, number>;
  /** Draw the polygon's edges (default true). */
  edges?: boolean;
  /** More classes of the polygon's edges. */
  className?: string;
  radius?: number;
}

export interface DraggablePointsOptions extends PointLayerOptions {
  /** Where a dragged (or key-moved) point may go; default: anywhere. */
  constrain?: Constraint;
  /** Called with the constrained new position of point i while it is dragged or moved with the keys. */
  onMove(index: number, to: XY): void;
  /** Called once a drag or a key move is over. */
  onEnd?(index: number): void;
  /** The accessible name of point i. */
  labelOf(index: number, p: XY): string;
}

/** A control polygon's points and edges. */
export interface PointLayer {
  /** Draws all points; style overrides the layer's own style for this draw, key by key. */
  draw(points: readonly XY[], style?: PointStyle): void;
  /** Moves only point i (and its edges and the labels around it); the style of the last draw stays. */
  update(points: readonly XY[], index: number): void;
}

/** Where the text label of a point goes, in pixels, and how it is anchored there. */
export interface LabelPlace {
  x: number;
  y: number;
  anchor: "start" | "middle" | "end";
}

/**
 * The place for point i's label, `distance` pixels off the point, away from its neighbours in the
 * polygon (along the outer bisector of its two edges; at an end, straight away from the one
 * neighbour, or, when the polygon is closed, off its two legs as anywhere else), so that it sits
 * outside the corner the curve cuts. Pixel coordinates (y down). Pure.
 */
export function labelPlace(pixels: readonly XY[], i: number, distance: number, closed = false): LabelPlace {
  const p = pixels[i]!;
  const unit = (q: XY | undefined): XY | null => {
    if (q === undefined) return null;
    const dx = q[0] - p[0];
    const dy = q[1] - p[1];
    const l = Math.hypot(dx, dy);
    return l < 1e-9 ? null : [dx / l, dy / l];
  };
  const n = pixels.length;
  const a = unit(pixels[closed && n > 2 ? (i - 1 + n) % n : i - 1]);
  const b = unit(pixels[closed && n > 2 ? (i + 1) % n : i + 1]);
  let d: XY;
  if (a === null && b === null) d = [0, -1];
  else if (a === null || b === null) {
    const u = (a ?? b)!;
    d = [-u[0], -u[1]];
  } else {
    const s: XY = [-(a[0] + b[0]), -(a[1] + b[1])];
    const l = Math.hypot(s[0], s[1]);
    if (l > 1e-6) d = [s[0] / l, s[1] / l];
    else {
      // A straight run through the point: to the side, upwards on screen (or right, if it is vertical).
      const n: XY = [a[1], -a[0]];
      d = n[1] < -1e-9 || (Math.abs(n[1]) <= 1e-9 && n[0] > 0) ? n : [-n[0], -n[1]];
    }
  }
  const anchor = d[0] > 0.38 ? "start" : d[0] < -0.38 ? "end" : "middle";
  return { x: r2(p[0] + d[0] * distance), y: r2(p[1] + d[1] * distance), anchor };
}

const MANAGED = new WeakMap<Element, string[]>();

/** Sets the classes a style gives an element, leaving every other class (handle, dragging, ...) alone. */
function setClasses(el: Element, classes: string[]): void {
  const before = MANAGED.get(el);
  if (before === undefined && classes.length === 0) return;
  if (before !== undefined) el.classList.remove(...before);
  if (classes.length > 0) el.classList.add(...classes);
  MANAGED.set(el, classes);
}

function pointLayerCore(g: G, o: PointLayerOptions, interactive: DraggablePointsOptions | null): PointLayer {
  const radius = o.radius ?? 7;
  const edges = g.append("polyline").attr("class", `polygon ${o.className ?? ""}`.trim());
  const handles = g.append("g").attr("class", "handles");
  // Over the points one can drag, a larger unseen circle each that a finger can hit (deck.css sizes it).
  const hits = interactive === null ? null : g.append("g").attr("class", "handle-hits").attr("aria-hidden", "true");
  let texts: G | null = null;
  let current: readonly XY[] = [];
  let style: PointStyle = o;
  const pixel = (p: XY): XY => [r2(o.x(p[0])), r2(o.y(p[1]))];
  const polyline = (points: readonly XY[]) =>
    o.edges === false ? "" : points.map((p) => pixel(p).join(",")).join(" ");

  function restyle(el: SVGCircleElement, i: number, p: XY, highlighted: ReadonlySet<number>): void {
    const classes = (style.classOf?.(i, p) ?? "").split(/\s+/).filter((c) => c !== "");
    if (highlighted.has(i)) classes.push("highlight");
    setClasses(el, classes);
    const label = style.labelOf?.(i, p);
    if (label !== undefined) el.setAttribute("aria-label", label);
    if (interactive === null && label !== undefined) el.setAttribute("role", "img");
  }

  function place(el: SVGCircleElement, p: XY): void {
    const [cx, cy] = pixel(p);
    el.setAttribute("cx", String(cx));
    el.setAttribute("cy", String(cy));
  }

  /** The hit circles, one over each point. */
  function placeHits(points: readonly XY[]): void {
    if (hits === null || interactive === null) return;
    const nodes = handles.selectAll<SVGCircleElement, XY>("circle").nodes();
    const sel = hits
      .selectAll<SVGCircleElement, XY>("circle")
      .data(points)
      .join((enter) =>
        enter
          .append("circle")
          .attr("class", "handle-hit")
          .each(function (_p, i) {
            bind(nodes[i]!, i, interactive, this);
          }),
      );
    sel.each(function (p) {
      place(this, p);
    });
  }

  /** The text labels, all of them or those of the given points. */
  function drawTexts(only?: readonly number[]): void {
    const textOf = style.textOf;
    if (textOf === undefined && texts === null) return;
    texts ??= g.append("g").attr("class", "point-labels");
    const pixels = current.map(pixel);
    const data = current.map((p, i) => ({ i, text: textOf?.(i, p) ?? "" })).filter((d) => d.text !== "");
    const sel = texts
      .selectAll<SVGTextElement, (typeof data)[number]>("text.point-label")
      .data(data, (d) => String(d.i))
      .join("text")
      .attr("class", "point-label")
      .attr("dominant-baseline", "central");
    (only === undefined ? sel : sel.filter((d) => only.includes(d.i)))
      .each(function (d) {
        const at = labelPlace(pixels, d.i, radius + 9, style.closed === true);
        this.setAttribute("x", String(at.x));
        this.setAttribute("y", String(at.y));
        this.setAttribute("text-anchor", at.anchor);
      })
      .text((d) => d.text);
  }

  function bind(el: SVGCircleElement, i: number, on: DraggablePointsOptions, hit: SVGCircleElement): void {
    const constrain = on.constrain ?? ((_i: number, p: XY) => p);
    const move = (to: XY) => on.onMove(i, constrain(i, to, current));
    pointerDrag(el, {
      origin: () => ({ x: Number(el.getAttribute("cx")), y: Number(el.getAttribute("cy")) }),
      move: (to) => move([o.x.invert(to.x), o.y.invert(to.y)]),
      end: () => on.onEnd?.(i),
      target: hit,
    });
    el.addEventListener("keydown", (e) => {
      const dir = arrowDirection(e.key);
      const p = current[i];
      if (dir === null || p === undefined) return;
      const [x0, x1] = o.x.domain() as [number, number];
      const [y0, y1] = o.y.domain() as [number, number];
      const step = arrowFraction(e);
      const by = (sign: number): XY => [
        p[0] + sign * dir[0] * step * (x1 - x0),
        p[1] + sign * dir[1] * step * (y1 - y0),
      ];
      const to = constrain(i, by(1), current);
      const same = (q: XY) => Math.abs(q[0] - p[0]) < 1e-12 && Math.abs(q[1] - p[1]) < 1e-12;
      // A direction the constraint locks (neither way moves the point) is left to the page: for a
      // point that only moves up and down, Left and Right still turn the slides.
      if (same(to) && same(constrain(i, by(-1), current))) return;
      e.preventDefault();
      e.stopPropagation();
      on.onMove(i, to);
      on.onEnd?.(i);
    });
  }

  return {
    draw(points, override) {
      current = points;
      style = override === undefined ? o : { ...o, ...override };
      const highlighted = new Set(style.highlight ?? []);
      edges.attr("points", polyline(points));
      handles
        .selectAll<SVGCircleElement, XY>("circle")
        .data(points)
        .join((enter) =>
          interactive === null
            ? enter.append("circle").attr("class", "handle readonly").attr("r", radius)
            : enter
                .append("circle")
                .attr("class", "handle")
                .attr("r", radius)
                .attr("tabindex", 0)
                .attr("role", "button")
                .attr("aria-roledescription", "draggable point")
                .attr("data-drag", ""),
        )
        .each(function (p, i) {
          place(this, p);
          restyle(this, i, p, highlighted);
        });
      placeHits(points);
      drawTexts();
    },
    update(points, index) {
      current = points;
      edges.attr("points", polyline(points));
      const el = handles.selectAll<SVGCircleElement, XY>("circle").nodes()[index];
      const p = points[index];
      if (el === undefined || p === undefined) return;
      select(el).datum(p);
      place(el, p);
      const hit = hits?.selectAll<SVGCircleElement, XY>("circle").nodes()[index];
      if (hit !== undefined) place(hit, p);
      restyle(el, index, p, new Set(style.highlight ?? []));
      drawTexts([index - 1, index, index + 1]);
    },
  };
}

/**
 * Points to look at, not to move: no handlers, not focusable, nothing to call back. With labelOf
 * each is an image with that name (inside a figure that is a group); otherwise it is decoration.
 */
export function pointLayer(g: G, o: PointLayerOptions): PointLayer {
  return pointLayerCore(g, o, null);
}

/**
 * A control polygon whose points can be dragged with a pointer (mouse, pen, touch) and moved with
 * the arrow keys once focused (1% of the domain, with Shift 10%), each move through `constrain`.
 * The figure becomes a group of controls.
 */
export function draggablePoints(g: G, o: DraggablePointsOptions): PointLayer {
  g.node()?.ownerSVGElement?.setAttribute("role", "group");
  return pointLayerCore(g, o, o);
}
