import type { ScaleLinear } from "d3-scale";
import { distinctKnots, evaluateMany, support, toBezier, withPoint, type Spline } from "../kernel/index.js";
import type { G } from "./frame.js";
import { bezierPath, polylinePath } from "./paths.js";

/**
 * A plane spline curve, split into chunks of knot spans (one path each) so that a redraw after one
 * control point moved rebuilds only the chunks on that point's support. Up to degree 3 each piece
 * is drawn exactly, as the SVG Bézier segment the kernel's toBezier gives; above, it is sampled
 * with evaluateMany. A redraw after one point moved asks the kernel for the spline drawn last with
 * that point moved (withPoint), so that of its Bezier pieces only the D + 1 on the point's support
 * are computed again, not all of them.
 */
export interface CurveLayer {
  /** Draws the whole curve. */
  draw(spline: Spline): void;
  /**
   * Redraws only the part of the curve that control point `index` influences: `spline` is the one
   * drawn last with that point moved (same degree, same knots array, the other points as they were).
   */
  update(spline: Spline, index: number): void;
  /** The path's d attributes, for tests and print. */
  paths(): string[];
}

export interface CurveOptions {
  x: ScaleLinear<number, number>;
  y: ScaleLinear<number, number>;
  /** Parameter samples per non-empty knot span, for degrees above 3 (lower ones are drawn exactly). */
  samplesPerSpan?: number;
  className?: string;
}

/** Knot spans per path element. */
const CHUNK_SPANS = 16;

interface Chunk {
  /** Its parameter interval. */
  from: number;
  to: number;
  /** Its first non-empty span, and how many it has. */
  first: number;
  spans: number;
  /** Samples, for degrees above 3. */
  ts: Float64Array | null;
  out: Float64Array | null;
}

export function curveLayer(g: G, o: CurveOptions): CurveLayer {
  const samples = o.samplesPerSpan ?? 24;
  let chunks: Chunk[] = [];

  function layout(spline: Spline): void {
    const distinct = distinctKnots(spline.knots, spline.degree);
    const sampled = spline.degree > 3;
    chunks = [];
    for (let s = 0; s + 1 < distinct.length; s += CHUNK_SPANS) {
      const spans = Math.min(CHUNK_SPANS, distinct.length - 1 - s);
      const chunk: Chunk = { from: distinct[s]!, to: distinct[s + spans]!, first: s, spans, ts: null, out: null };
      if (sampled) {
        const count = spans * samples + 1;
        const ts = new Float64Array(count);
        // Samples spread evenly over each span, knots included.
        let k = 0;
        for (let j = 0; j < spans; j++) {
          const a = distinct[s + j]!;
          const b = distinct[s + j + 1]!;
          for (let i = 0; i < samples; i++) ts[k++] = a + ((b - a) * i) / samples;
        }
        ts[k] = chunk.to;
        chunk.ts = ts;
        chunk.out = new Float64Array(count * 2);
      }
      chunks.push(chunk);
    }
  }

  function render(spline: Spline, which: (c: Chunk) => boolean): void {
    const sel = g
      .selectAll<SVGPathElement, Chunk>("path.curve")
      .data(chunks)
      .join("path")
      .attr("class", `curve ${o.className ?? ""}`.trim())
      .filter(which);
    if (spline.degree <= 3) {
      // Each chunk's pieces only: the kernel keeps the spline's Bezier points, so a range costs its length.
      sel.attr("d", (c) => bezierPath(toBezier(spline, c.first, c.first + c.spans), o.x, o.y));
    } else {
      sel.attr("d", (c) => {
        const out = evaluateMany(spline, c.ts!, c.out!);
        return polylinePath(
          c.ts!.length,
          (i) => o.x(out[2 * i]!),
          (i) => o.y(out[2 * i + 1]!),
        );
      });
    }
  }

  let shape = "";
  /** The spline drawn last, for `update` to derive the next one from. */
  let drawn: Spline | null = null;
  return {
    draw(spline) {
      const key = `${spline.degree}|${spline.knots.join(",")}`;
      if (key !== shape) {
        layout(spline);
        shape = key;
      }
      render(spline, () => true);
      drawn = spline;
    },
    update(spline, index) {
      // The spline drawn last with point `index` moved: the kernel recomputes only the pieces it moves.
      const last = drawn;
      const next =
        last !== null &&
        last.degree === spline.degree &&
        last.knots === spline.knots &&
        last.points.length === spline.points.length
          ? withPoint(last, index, spline.points[index]!)
          : spline;
      // Control point i acts on its basis function's support only.
      const [lo, hi] = support(spline.knots, spline.degree, index);
      render(next, (c) => c.to >= lo && c.from <= hi);
      drawn = next;
    },
    paths() {
      return g
        .selectAll<SVGPathElement, unknown>("path.curve")
        .nodes()
        .map((p) => p.getAttribute("d") ?? "");
    },
  };
}
