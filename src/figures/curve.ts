import type { ScaleLinear } from "d3-scale";
import { distinctKnots, evaluateMany, support, type Spline } from "../kernel/index.js";
import { r2, type G } from "./frame.js";

/**
 * A spline curve drawn with evaluateMany, split into chunks of knot spans so that a redraw after
 * one control point moved recomputes only the chunks on that point's support.
 */
export interface CurveLayer {
  /** Draws the whole curve. */
  draw(spline: Spline): void;
  /** Redraws only the part of the curve that control point `index` influences. */
  update(spline: Spline, index: number): void;
  /** The path's d attributes, for tests and print. */
  paths(): string[];
}

export interface CurveOptions {
  x: ScaleLinear<number, number>;
  y: ScaleLinear<number, number>;
  /** Parameter samples per non-empty knot span. */
  samplesPerSpan?: number;
  /** Knot spans per path element. */
  spansPerChunk?: number;
  className?: string;
  /** For the graph of a function: x is the parameter, y the value (points of dimension 1). */
  graph?: boolean;
}

export function curveLayer(g: G, o: CurveOptions): CurveLayer {
  const samples = o.samplesPerSpan ?? 24;
  const chunkSpans = o.spansPerChunk ?? 16;
  let chunks: { from: number; to: number; ts: Float64Array; out: Float64Array }[] = [];

  function layout(spline: Spline): void {
    const distinct = distinctKnots(spline.knots, spline.degree);
    chunks = [];
    for (let s = 0; s + 1 < distinct.length; s += chunkSpans) {
      const from = distinct[s]!;
      const to = distinct[Math.min(s + chunkSpans, distinct.length - 1)]!;
      const spans = Math.min(chunkSpans, distinct.length - 1 - s);
      const count = spans * samples + 1;
      const ts = new Float64Array(count);
      // Samples spread evenly over each span, knots included.
      let k = 0;
      for (let j = 0; j < spans; j++) {
        const a = distinct[s + j]!;
        const b = distinct[s + j + 1]!;
        for (let i = 0; i < samples; i++) ts[k++] = a + ((b - a) * i) / samples;
      }
      ts[k] = to;
      chunks.push({ from, to, ts, out: new Float64Array(count * (o.graph === true ? 1 : 2)) });
    }
  }

  function pathOf(spline: Spline, c: (typeof chunks)[number]): string {
    evaluateMany(spline, c.ts, c.out);
    const n = c.ts.length;
    const parts = new Array<string>(n);
    for (let i = 0; i < n; i++) {
      const px = o.graph === true ? o.x(c.ts[i]!) : o.x(c.out[2 * i]!);
      const py = o.graph === true ? o.y(c.out[i]!) : o.y(c.out[2 * i + 1]!);
      parts[i] = `${i === 0 ? "M" : "L"}${r2(px)},${r2(py)}`;
    }
    return parts.join("");
  }

  function render(spline: Spline, which: (c: (typeof chunks)[number]) => boolean): void {
    const sel = g
      .selectAll<SVGPathElement, (typeof chunks)[number]>("path.curve")
      .data(chunks)
      .join("path")
      .attr("class", `curve ${o.className ?? ""}`.trim());
    sel.filter(which).attr("d", (c) => pathOf(spline, c));
  }

  let shape = "";
  return {
    draw(spline) {
      const key = `${spline.degree}|${spline.knots.join(",")}`;
      if (key !== shape) {
        layout(spline);
        shape = key;
      }
      render(spline, () => true);
    },
    update(spline, index) {
      // Control point i acts on its basis function's support only.
      const [lo, hi] = support(spline.knots, spline.degree, index);
      render(spline, (c) => c.to >= lo && c.from <= hi);
    },
    paths() {
      return g
        .selectAll<SVGPathElement, unknown>("path.curve")
        .nodes()
        .map((p) => p.getAttribute("d") ?? "");
    },
  };
}
