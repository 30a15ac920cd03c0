import type { ScaleLinear } from "d3-scale";
import { derivativeAt, segmentSpline, toBezier, type Spline } from "../kernel/index.js";
import { r2, type G } from "./frame.js";
import { pieceColour } from "./palette.js";

export interface PiecewiseGraphOptions {
  x: ScaleLinear<number, number>;
  y: ScaleLinear<number, number>;
  /** Which derivative to draw: 0 for f itself. */
  order: number;
  samples?: number;
  /** Draw piece i from this colour index (default i). */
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
 * per polynomial piece, each in its own colour, so that a jump at a breakpoint shows as one.
 */
export function piecewiseGraph(g: G, o: PiecewiseGraphOptions): { draw(spline: Spline): void } {
  return {
    draw(spline) {
      const pieces = pieceSamples(spline, o.order, o.samples);
      g.selectAll<SVGPathElement, (typeof pieces)[number]>("path.piece")
        .data(pieces)
        .join("path")
        .attr("class", "piece")
        .attr("stroke", (_p, i) => pieceColour(i + (o.colourOffset ?? 0)))
        .attr("d", (p) => p.ts.map((t, i) => `${i === 0 ? "M" : "L"}${r2(o.x(t))},${r2(o.y(p.values[i]!))}`).join(""));
    },
  };
}
