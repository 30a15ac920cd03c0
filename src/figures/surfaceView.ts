import { scaleLinear } from "d3-scale";
import { pointerDrag } from "./drag.js";
import { frame, r2, type Frame } from "./frame.js";
import { keepPlaced, placeLabel } from "./labelSpot.js";
import { draggablePoints, type PointLayer } from "./points.js";
import type { XY } from "./xy.js";

/** A point in space. */
export type XYZ = readonly [number, number, number];

/** The view: turned by `turn` degrees about the vertical axis, looked at from `tilt` degrees above. */
export interface View {
  turn: number;
  tilt: number;
}

/** The orthographic projection of a view: screen x, screen y (up) and depth (larger is farther). */
export interface Projection {
  (p: readonly number[]): [number, number, number];
  /** The screen's right and up directions in space. */
  right: XYZ;
  up: XYZ;
}

/** The projection of a view: orthographic, the vertical axis z up on screen unless seen from straight above. */
export function projection(view: View): Projection {
  const th = (view.turn * Math.PI) / 180;
  const ph = (view.tilt * Math.PI) / 180;
  const [c, s, cp, sp] = [Math.cos(th), Math.sin(th), Math.cos(ph), Math.sin(ph)];
  const right: XYZ = [c, -s, 0];
  const up: XYZ = [s * sp, c * sp, cp];
  const f = ((p: readonly number[]) => {
    const [x, y, z] = [p[0]!, p[1]!, p[2]!];
    const y1 = s * x + c * y;
    return [c * x - s * y, y1 * sp + z * cp, y1 * cp - z * sp];
  }) as Projection;
  f.right = right;
  f.up = up;
  return f;
}

/** One filled quadrilateral of the surface, with the edges of it that lie on isolines. */
export interface Quad {
  corners: readonly (readonly number[])[];
  /** Which of the four edges (corner k to k + 1) to stroke as an isoline. */
  edges: readonly boolean[];
  className?: string;
}

/** A curve in space, drawn over the surface. */
export interface SpaceLine {
  points: readonly (readonly number[])[];
  className: string;
}

/** A marked point in space with an optional name. */
export interface SpaceMark {
  at: readonly number[];
  className: string;
  text?: string;
  radius?: number;
}

export interface SurfaceViewOptions {
  width: number;
  height: number;
  /** Half the width of the box of space shown, around `center`: it fits at every turn. */
  radius: number;
  center: XYZ;
  label: string;
  /** The accessible name of net point k (row-major). */
  nameOf(k: number, p: XYZ): string;
  /** A net point was dragged or moved with the keys: its new position. */
  onMove(k: number, to: XYZ): void;
  /** The view was turned (by dragging the background or with the keys on it). */
  onTurn(view: View): void;
}

export interface SurfaceDraw {
  view: View;
  /** The control net, rows of points. */
  net: readonly (readonly XYZ[])[];
  /** Net points that can be dragged (default all). */
  draggable?: boolean;
  /** Text beside net point k (row-major), or null. */
  textOf?: (k: number) => string | null;
  classOf?: (k: number) => string | null;
  quads: readonly Quad[];
  lines: readonly SpaceLine[];
  marks: readonly SpaceMark[];
  /** Fill the quads (the surface) or only stroke their isoline edges. */
  filled: boolean;
}

export interface SurfaceView {
  frame: Frame;
  draw(d: SurfaceDraw): void;
}

/** Degrees turned per pixel dragged, and per key press (Shift: more). */
const PER_PIXEL = 0.4;
const PER_KEY = 5;

/**
 * A surface in space in an orthographic view: the surface as quadrilaterals in painter's order
 * (farthest first, shaded by how squarely they face the viewer), curves and marks over it, and the
 * control net on top. Dragging the background turns the view (so do the arrow keys on it, once
 * focused); a net point drags in the plane of the screen, or in height with Shift held (and moves
 * with the arrow keys, Page Up and Page Down changing its height).
 */
export function surfaceView(parent: HTMLElement, o: SurfaceViewOptions): SurfaceView {
  const aspect = o.height / o.width;
  const f = frame(parent, {
    width: o.width,
    height: o.height,
    margin: { top: 8, right: 8, bottom: 8, left: 8 },
    x: [-o.radius, o.radius],
    y: [-o.radius * aspect, o.radius * aspect],
    label: o.label,
    layers: ["turn", "surface", "lines", "net", "marks"],
  });
  f.svg.classed("surface-view", true);
  let view: View = { turn: 0, tilt: 30 };
  let proj = projection(view);
  let net: readonly XYZ[] = [];
  let shift = false;
  const keepShift = (e: PointerEvent | KeyboardEvent) => (shift = e.shiftKey);
  f.svg.node()!.addEventListener("pointerdown", keepShift, true);
  f.svg.node()!.addEventListener("pointermove", keepShift, true);
  const screen = (p: readonly number[]): XY => {
    const [x, y] = proj([p[0]! - o.center[0], p[1]! - o.center[1], p[2]! - o.center[2]]);
    return [x, y];
  };

  // The background: drag it (or use the arrow keys on it) to turn the view.
  const bg = f
    .layer("turn")
    .append("rect")
    .attr("class", "turn-surface")
    .attr("width", o.width)
    .attr("height", o.height)
    .attr("tabindex", 0)
    .attr("role", "button")
    .attr("aria-roledescription", "view")
    .attr("aria-label", "Turn the view: drag, or use the arrow keys");
  let start: View = view;
  pointerDrag(bg.node()!, {
    origin: () => ({ x: 0, y: 0 }),
    start: () => (start = view),
    move: (to) => o.onTurn(turned(start, to.x * PER_PIXEL, -to.y * PER_PIXEL)),
    clickDistance: 2,
  });
  bg.on("keydown", (e: KeyboardEvent) => {
    const by = e.shiftKey ? 3 * PER_KEY : PER_KEY;
    const d: Record<string, [number, number]> = {
      ArrowLeft: [-by, 0],
      ArrowRight: [by, 0],
      ArrowUp: [0, by],
      ArrowDown: [0, -by],
    };
    const step = d[e.key];
    if (step === undefined) return;
    e.preventDefault();
    e.stopPropagation();
    o.onTurn(turned(view, step[0], step[1]));
  });

  // The net: points dragged in screen units (the x and y scales of the frame), turned back into space.
  const sx = scaleLinear().domain(f.x.domain()).range(f.x.range());
  const sy = scaleLinear().domain(f.y.domain()).range(f.y.range());
  let draggable = true;
  const points: PointLayer = draggablePoints(f.layer("net"), {
    x: sx,
    y: sy,
    edges: false,
    labelOf: (k) => o.nameOf(k, net[k]!),
    onMove(k, to) {
      if (!draggable) return;
      const p = net[k]!;
      const [x0, y0] = screen(p);
      const [dx, dy] = [to[0] - x0, to[1] - y0];
      if (shift) {
        // Height only: the screen's vertical travel, as far as z shows on screen.
        const dz = dy / Math.max(0.2, proj.up[2]);
        o.onMove(k, [p[0], p[1], p[2] + dz]);
      } else {
        const { right: R, up: U } = proj;
        o.onMove(k, [p[0] + dx * R[0] + dy * U[0], p[1] + dx * R[1] + dy * U[1], p[2] + dx * R[2] + dy * U[2]]);
      }
    },
  });
  // Page Up and Page Down on a focused point: its height.
  f.layer("net").on("keydown", (e: KeyboardEvent) => {
    if (e.key !== "PageUp" && e.key !== "PageDown") return;
    const handles = [...f.layer("net").node()!.querySelectorAll(".handles circle")];
    const k = handles.indexOf(e.target as Element);
    if (k < 0 || !draggable) return;
    e.preventDefault();
    e.stopPropagation();
    const p = net[k]!;
    const dz = ((e.key === "PageUp" ? 1 : -1) * o.radius) / (e.shiftKey ? 5 : 25);
    o.onMove(k, [p[0], p[1], p[2] + dz]);
  });
  // The net's lines: each row and each column of the net, under the points.
  const netLines = f.layer("net").insert("g", ":first-child").attr("class", "net-lines");

  return {
    frame: f,
    draw(d) {
      view = d.view;
      proj = projection(view);
      draggable = d.draggable !== false;
      net = d.net.flat();
      const rows = d.net;
      const cols = (rows[0] ?? []).map((_, i) => rows.map((r) => r[i]!));
      const path = (pts: readonly (readonly number[])[]) =>
        pts.map((p, i) => `${i === 0 ? "M" : "L"}${r2(f.x(screen(p)[0]))},${r2(f.y(screen(p)[1]))}`).join("");
      netLines
        .selectAll("path")
        .data([...rows, ...cols])
        .join("path")
        .attr("class", "net-line")
        .attr("d", path);
      // A net one cannot drag (one the kernel derived) is drawn as marks, not as controls.
      points.draw(draggable ? net.map((p) => screen(p)) : [], {
        textOf: (k) => d.textOf?.(k) ?? null,
        classOf: (k) => d.classOf?.(k) ?? null,
      });
      const fixedNet: SpaceMark[] = draggable
        ? []
        : net.map((p, k) => ({ at: p, className: `net-point ${d.classOf?.(k) ?? ""}`.trim(), radius: 4.5 }));
      // The surface, farthest quadrilateral first.
      const sorted = paintersOrder(d.quads, proj, o.center);
      const quads = f
        .layer("surface")
        .classed("filled", d.filled)
        .selectAll<SVGGElement, (typeof sorted)[number]>("g.quad")
        .data(sorted)
        .join((enter) => {
          const g = enter.append("g").attr("class", "quad");
          g.append("path").attr("class", "quad-fill");
          g.append("path").attr("class", "quad-edges");
          return g;
        });
      quads.attr("class", (s) => `quad ${s.q.className ?? ""}`.trim());
      quads
        .select(".quad-fill")
        .attr("d", (s) => `${path(s.q.corners)}Z`)
        .attr("fill-opacity", (s) => r2(0.25 + 0.6 * facing(s.q.corners, proj)));
      quads
        .select(".quad-edges")
        .attr("d", (s) =>
          s.q.edges
            .map((on, k) => (on ? path([s.q.corners[k]!, s.q.corners[(k + 1) % s.q.corners.length]!]) : ""))
            .join(""),
        );
      f.layer("lines")
        .selectAll("path")
        .data(d.lines)
        .join("path")
        .attr("class", (l) => l.className)
        .attr("d", (l) => path(l.points));
      const marks = f
        .layer("marks")
        .selectAll<SVGGElement, SpaceMark>("g.mark")
        .data([...fixedNet, ...d.marks])
        .join((enter) => {
          const g = enter.append("g").attr("class", "mark");
          g.append("circle");
          g.append("text").attr("class", "point-label").attr("dominant-baseline", "central");
          return g;
        });
      marks
        .select("circle")
        .attr("class", (m) => m.className)
        .attr("r", (m) => m.radius ?? 6)
        .attr("cx", (m) => r2(f.x(screen(m.at)[0])))
        .attr("cy", (m) => r2(f.y(screen(m.at)[1])));
      const names = marks.select<SVGTextElement>("text").text((m) => m.text ?? "");
      // Each name beside its point, where it meets no curve and no other name.
      keepPlaced(f.svg.node(), "surface-marks", () =>
        names.each(function (m) {
          if (m.text === undefined || m.text === "") return;
          const [x, y] = screen(m.at);
          placeLabel(this, [f.x(x), f.y(y)], { prefer: [1, -1], clear: (m.radius ?? 6) + 4 });
        }),
      );
    },
  };
}

/** The quadrilaterals in painter's order: the farthest (largest mean depth of its corners) first. */
export function paintersOrder<Q extends Quad>(quads: readonly Q[], proj: Projection, center: XYZ) {
  const depth = (q: Q) => q.corners.reduce((a, p) => a + proj(shifted(p, center))[2], 0) / q.corners.length;
  return quads.map((q) => ({ q, depth: depth(q) })).sort((a, b) => b.depth - a.depth);
}

function shifted(p: readonly number[], c: XYZ): number[] {
  return [p[0]! - c[0], p[1]! - c[1], p[2]! - c[2]];
}

/** How squarely a quadrilateral faces the viewer, 0 (edge on) to 1: |n . view direction|. */
function facing(corners: readonly (readonly number[])[], proj: Projection): number {
  const [a, b, c, d] = corners as [number[], number[], number[], number[]];
  const e = [c[0]! - a[0]!, c[1]! - a[1]!, c[2]! - a[2]!];
  const g = [d[0]! - b[0]!, d[1]! - b[1]!, d[2]! - b[2]!];
  const n = [e[1]! * g[2]! - e[2]! * g[1]!, e[2]! * g[0]! - e[0]! * g[2]!, e[0]! * g[1]! - e[1]! * g[0]!];
  const len = Math.hypot(n[0]!, n[1]!, n[2]!);
  if (len < 1e-12) return 0;
  // The direction of view is right x up.
  const [R, U] = [proj.right, proj.up];
  const w = [R[1] * U[2] - R[2] * U[1], R[2] * U[0] - R[0] * U[2], R[0] * U[1] - R[1] * U[0]];
  return Math.abs(n[0]! * w[0]! + n[1]! * w[1]! + n[2]! * w[2]!) / len;
}

/** A view turned by dTurn and tilted by dTilt degrees: the turn wraps around, the tilt stays in 0..90. */
export function turned(v: View, dTurn: number, dTilt: number): View {
  let turn = Math.round(v.turn + dTurn);
  turn = ((((turn + 180) % 360) + 360) % 360) - 180;
  const tilt = Math.round(Math.min(90, Math.max(0, v.tilt + dTilt)));
  return { turn, tilt };
}
