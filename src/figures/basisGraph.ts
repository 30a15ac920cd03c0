import type { ScaleLinear } from "d3-scale";
import { basis } from "../kernel/index.js";
import { r2, type G } from "./frame.js";
import { pieceColour } from "./palette.js";

/**
 * All basis functions of a knot vector, each its own colour, sampled with the kernel's `basis`;
 * optionally their sum, which is 1 everywhere. Hovering or focusing one calls onFocus(i).
 */
export function basisGraph(
  g: G,
  o: { x: ScaleLinear<number, number>; y: ScaleLinear<number, number>; samples?: number; sum?: boolean; onFocus?(i: number | null): void },
): { draw(knots: readonly number[], degree: number): { values: number[][]; ts: number[] }; highlight(i: number | null): void } {
  const paths = g.append("g").attr("class", "basis-paths");
  const sumPath = g.append("path").attr("class", "basis-sum");
  return {
    draw(knots, degree) {
      const a = knots[0]!;
      const b = knots[knots.length - 1]!;
      const count = o.samples ?? 200;
      const ts = Array.from({ length: count + 1 }, (_, i) => (i === count ? b : a + ((b - a) * i) / count));
      const values = ts.map((t) => basis(knots, degree, t));
      const n = values[0]!.length;
      const lines = Array.from({ length: n }, (_, i) => ({ i, d: ts.map((t, k) => `${k === 0 ? "M" : "L"}${r2(o.x(t))},${r2(o.y(values[k]![i]!))}`).join("") }));
      const sel = paths
        .selectAll<SVGPathElement, (typeof lines)[number]>("path")
        .data(lines)
        .join((enter) =>
          enter
            .append("path")
            .attr("class", "basis")
            .on("mouseenter", (_e, l) => o.onFocus?.(l.i))
            .on("mouseleave", () => o.onFocus?.(null)),
        )
        .attr("stroke", (l) => pieceColour(l.i))
        .attr("d", (l) => l.d);
      void sel;
      sumPath.attr("d", o.sum === true ? ts.map((t, k) => `${k === 0 ? "M" : "L"}${r2(o.x(t))},${r2(o.y(values[k]!.reduce((s, v) => s + v, 0)))}`).join("") : null);
      return { values, ts };
    },
    highlight(i) {
      paths.selectAll<SVGPathElement, { i: number }>("path").classed("focus", (l) => l.i === i).classed("dim", (l) => i !== null && l.i !== i);
    },
  };
}
