import type { ScaleLinear } from "d3-scale";
import { basis } from "../kernel/index.js";
import type { G } from "./frame.js";
import { polylinePath } from "./paths.js";
import { classesOf, strokeOf, type PieceStyle } from "./pieceStyle.js";

export interface BasisGraphOptions extends PieceStyle {
  x: ScaleLinear<number, number>;
  y: ScaleLinear<number, number>;
  samples?: number;
  /** Draw their sum too (a dashed line at 1). */
  sum?: boolean;
  onFocus?(i: number | null): void;
}

export interface BasisGraphDraw extends PieceStyle {
  /** Show the sum (drawn when the option sum is set) or hide it: its visibility attribute. */
  showSum?: boolean;
}

/**
 * All basis functions of a knot vector, each its own colour (or as colourOf says), sampled with
 * the kernel's `basis`; optionally their sum, which is 1 everywhere. With onFocus, each can be
 * pointed at or focused (Tab), and onFocus(i) is called, onFocus(null) when it is left.
 */
export interface BasisGraph {
  /** Draws them; returns the samples (ts) and the basis values at each. */
  draw(knots: readonly number[], degree: number, style?: BasisGraphDraw): { values: number[][]; ts: number[] };
  /** Basis function i stands out (the others dim); null: none does. */
  highlight(i: number | null): void;
}

export function basisGraph(g: G, o: BasisGraphOptions): BasisGraph {
  const paths = g.append("g").attr("class", "basis-paths");
  // Basis functions that can be pointed at can be focused too: then the figure is a group of them.
  if (o.onFocus !== undefined) g.node()?.ownerSVGElement?.setAttribute("role", "group");
  const sumPath = g.append("path").attr("class", "basis-sum");
  return {
    draw(knots, degree, override) {
      const style: BasisGraphDraw = override === undefined ? o : { ...o, ...override };
      const a = knots[0]!;
      const b = knots[knots.length - 1]!;
      const count = o.samples ?? 200;
      const ts = Array.from({ length: count + 1 }, (_, i) => (i === count ? b : a + ((b - a) * i) / count));
      const values = ts.map((t) => basis(knots, degree, t));
      const n = values[0]!.length;
      const lines = Array.from({ length: n }, (_, i) => ({
        i,
        d: polylinePath(
          ts.length,
          (k) => o.x(ts[k]!),
          (k) => o.y(values[k]![i]!),
        ),
      }));
      paths
        .selectAll<SVGPathElement, (typeof lines)[number]>("path")
        .data(lines)
        .join((enter) => {
          const e = enter.append("path").attr("class", (l) => classesOf("basis", style, l.i));
          if (o.onFocus === undefined) return e;
          return e
            .attr("tabindex", 0)
            .attr("role", "button")
            .attr("aria-label", (l) => `basis function f${l.i}`)
            .on("mouseenter focus", (_e, l) => o.onFocus?.(l.i))
            .on("mouseleave blur", () => o.onFocus?.(null));
        })
        .each(function (l) {
          // The style's classes and dash pattern, leaving focus and dim (set by highlight) alone.
          const keep = ["focus", "dim"].filter((c) => this.classList.contains(c));
          this.setAttribute("class", [classesOf("basis", style, l.i), ...keep].join(" "));
        })
        .attr("stroke", (l) => strokeOf(style, l.i))
        .attr("d", (l) => l.d);
      sumPath.attr(
        "d",
        o.sum === true
          ? polylinePath(
              ts.length,
              (k) => o.x(ts[k]!),
              (k) => o.y(values[k]!.reduce((s, v) => s + v, 0)),
            )
          : null,
      );
      if (style.showSum !== undefined) sumPath.attr("visibility", style.showSum ? "visible" : "hidden");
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
