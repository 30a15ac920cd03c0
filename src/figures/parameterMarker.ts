import type { ScaleLinear } from "d3-scale";
import { formatFraction } from "./fraction.js";
import { arrowFraction, pointerDrag } from "./drag.js";
import { r2, type G } from "./frame.js";

/**
 * A parameter t on the axis: a triangle to drag with a pointer, or to move with the arrow keys
 * once focused (Shift for big moves); a vertical line marks it in the figure.
 */
export function parameterMarker(
  g: G,
  o: {
    x: ScaleLinear<number, number>;
    baseline: number;
    top: number;
    name?: string;
    onMove(t: number): void;
    onEnd?(): void;
    snap?: (t: number) => number;
  },
): { draw(t: number): void } {
  const name = o.name ?? "t";
  // A figure holding a control to focus is a group, not a picture.
  g.node()?.ownerSVGElement?.setAttribute("role", "group");
  const line = g.append("line").attr("class", "parameter-line");
  const handle = g
    .append("g")
    .attr("class", "parameter-handle")
    .attr("tabindex", 0)
    .attr("role", "slider")
    .attr("aria-label", `the parameter ${name}`);
  // What a finger can hit: the triangle and its label, and at least 44 px on a phone (in em of the label size).
  handle
    .append("rect")
    .attr("class", "parameter-hit")
    .attr("x", "-1.8em")
    .attr("y", "-0.7em")
    .attr("width", "3.6em")
    .attr("height", "3.6em")
    .attr("fill", "transparent");
  handle.append("path").attr("d", "M0,0 L-9,16 L9,16 Z");
  // Its name under the triangle, an em below it whatever the label size.
  const label = handle.append("text").attr("y", 16).attr("dy", "1em").attr("text-anchor", "middle");
  let current = 0;
  const clamp = (t: number) => {
    const [lo, hi] = o.x.domain() as [number, number];
    return Math.min(hi, Math.max(lo, o.snap ? o.snap(t) : t));
  };
  const node = handle.node()!;
  // Dragged by its tip on the axis: the grab offset is kept, so the marker does not jump to the pointer.
  pointerDrag(node, {
    origin: () => ({ x: o.x(current), y: o.baseline }),
    move: (pt) => o.onMove(clamp(o.x.invert(pt.x))),
    end: () => o.onEnd?.(),
  });
  node.addEventListener("keydown", (e) => {
    const [lo, hi] = o.x.domain() as [number, number];
    const small = arrowFraction(e) * (hi - lo);
    const to = (
      {
        ArrowLeft: current - small,
        ArrowDown: current - small,
        ArrowRight: current + small,
        ArrowUp: current + small,
        Home: lo,
        End: hi,
      } as Record<string, number>
    )[e.key];
    if (to === undefined) return;
    e.preventDefault();
    e.stopPropagation();
    o.onMove(clamp(to));
    o.onEnd?.();
  });
  return {
    draw(t) {
      current = t;
      const x = r2(o.x(t));
      line.attr("x1", x).attr("x2", x).attr("y1", o.top).attr("y2", o.baseline);
      const [lo, hi] = o.x.domain() as [number, number];
      handle
        .attr("transform", `translate(${x},${o.baseline})`)
        .attr("aria-valuemin", lo)
        .attr("aria-valuemax", hi)
        .attr("aria-valuenow", t)
        .attr("aria-valuetext", `${name} = ${formatFraction(t)}`);
      label.text(`${name} = ${formatFraction(t)}`);
    },
  };
}
