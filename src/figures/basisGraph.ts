import type { ScaleLinear } from "d3-scale";
import { basis } from "../kernel/index.js";
import { r2, type G } from "./frame.js";
import { pieceColour } from "./palette.js";

/**
 * All basis functions of a knot vector, each its own colour, sampled with the kernel's `basis`;
 * optionally their sum, which is 1 everywhere. With onFocus, each can be pointed at or focused
 * (Tab), and onFocus(i) is called, onFocus(null) when it is left.
 */
export function basisGraph(
  g: G,
  o: {
    x: ScaleLinear<number, number>;
    y: ScaleLinear<number, number>;
    samples?: number;
    sum?: boolean;
    onFocus?(i: number | null): void;
  },
): {
  draw(knots: readonly number[], degree: number): { values: number[][]; ts: number[] };
  highlight(i: number | null): void;
} {
  const paths = g.append("g").attr("class", "basis-paths");
  // Basis functions that can be pointed at can be focused too: then the figure is a group of them.
  if (o.onFocus !== undefined) g.node()?.ownerSVGElement?.setAttribute("role", "group");
  const sumPath = g.append("path").attr("class", "basis-sum");
  return {
    draw(knots, degree) {
      const a = knots[0]!;
      const b = knots[knots.length - 1]!;
      const count = o.samples ?? 200;
      const ts = Array.from({ length: count + 1 }, (_, i) => (i === count ? b : a + ((b - a) * i) / count));
      const values = ts.map((t) => basis(knots, degree, t));
      const n = values[0]!.length;
      const lines = Array.from({ length: n }, (_, i) => ({
        i,
        d: ts.map((t, k) => `${k === 0 ? "M" : "L"}${r2(o.x(t))},${r2(o.y(values[k]![i]!))}`).join(""),
      }));
      paths
        .selectAll<SVGPathElement, (typeof lines)[number]>("path")
        .data(lines)
        .join((enter) => {
          const e = enter.append("path").attr("class", "basis");
          if (o.onFocus === undefined) return e;
          return e
            .attr("tabindex", 0)
            .attr("role", "button")
            .attr("aria-label", (l) => `basis function f${l.i}`)
            .on("mouseenter focus", (_e, l) => o.onFocus?.(l.i))
            .on("mouseleave blur", () => o.onFocus?.(null));
        })
        .attr("stroke", (l) => pieceColour(l.i))
        .attr("d", (l) => l.d);
      sumPath.attr(
        "d",
        o.sum === true
          ? ts
              .map((t, k) => `${k === 0 ? "M" : "L"}${r2(o.x(t))},${r2(o.y(values[k]!.reduce((s, v) => s + v, 0)))}`)
              .join("")
          : null,
      );
      return { values, ts };
    },
    highlight(i) {
      paths
        .selectAll<SVGPathElement, { i: number }>("path")
        .classed("focus", (l) => l.i === i)
        .classed("dim", (l) => i !== null && l.i !== i);
    },
  };
}
