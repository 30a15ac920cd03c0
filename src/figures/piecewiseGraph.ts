import type { ScaleLinear } from "d3-scale";
import { derivativeAt, segmentSpline, toBezier, type Spline } from "../kernel/index.js";
import type { G } from "./frame.js";
import { polylinePath } from "./paths.js";
import { classesOf, strokeOf, type PieceStyle } from "./pieceStyle.js";

export interface PiecewiseGraphOptions extends PieceStyle {
  x: ScaleLinear<number, number>;
  y: ScaleLinear<number, number>;
  /** Which derivative to draw: 0 for f itself. */
  order: number;
  samples?: number;
  /** Draw piece i from this colour index (default i), when no colourOf is given. */
  colourOffset?: number;
}

/** The values of the `order`-th derivative along each piece, ends included (left-hand at the right end). */
export function pieceSamples(
  spline: Spline,
  order: number,
  samples = 48,
): { interval: [number, number]; ts: number[]; values: number[] }[] {
  return toBezier(spline).map(({ interval, points }) => {
    const piece = segmentSpline(spline.degree, interval, points);
    const [a, b] = interval;
    const ts = Array.from({ length: samples + 1 }, (_, i) => (i === samples ? b : a + ((b - a) * i) / samples));
    return { interval, ts, values: ts.map((t) => derivativeAt(piece, t, order)[0]!) };
  });
}

/**
 * The graph of a spline function (points of dimension 1) or of one of its derivatives, one path
 * per polynomial piece, each in its own colour (or as the style says), so that a jump at a
 * breakpoint shows as one.
 */
export function piecewiseGraph(g: G, o: PiecewiseGraphOptions): { draw(spline: Spline, style?: PieceStyle): void } {
  return {
    draw(spline, override) {
      const style: PieceStyle = override === undefined ? o : { ...o, ...override };
      const pieces = pieceSamples(spline, o.order, o.samples);
      g.selectAll<SVGPathElement, (typeof pieces)[number]>("path.piece")
        .data(pieces)
        .join("path")
        .attr("class", (_p, i) => classesOf("piece", style, i, o.colourOffset))
        .attr("stroke", (_p, i) => strokeOf(style, i, o.colourOffset))
        .attr("d", (p) =>
          polylinePath(
            p.ts.length,
            (i) => o.x(p.ts[i]!),
            (i) => o.y(p.values[i]!),
          ),
        );
    },
  };
}
