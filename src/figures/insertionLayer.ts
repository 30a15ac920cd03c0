import type { ScaleLinear } from "d3-scale";
import type { InsertionWeight } from "../kernel/index.js";
import { formatFraction } from "./fraction.js";
import { r2, type G } from "./frame.js";
import { groups } from "./groups.js";
import { tween } from "./motion.js";
import type { XY } from "./xy.js";

export interface InsertionFrame {
  /** The polygon before the insertion, as drawn (for a function: [xi_i, p_i]). */
  before: readonly XY[];
  /** The polygon after it. */
  after: readonly XY[];
  /** The kernel's trace: which old points each new one combines, with which weight. */
  weights: readonly InsertionWeight[];
}

/** Parts of an insertion to show or hide (their visibility attribute); those not named are left as they are. */
export interface InsertionVisibility {
  oldPolygon?: boolean;
  newPolygon?: boolean;
}

/**
 * One knot insertion drawn from the kernel's trace: the old polygon dashed, the new one solid;
 * each new point that is a true combination slides from its left old neighbour into place along
 * the old edge, labelled with its convex weights as exact fractions.
 */
export function insertionLayer(
  g: G,
  o: { x: ScaleLinear<number, number>; y: ScaleLinear<number, number>; labels?: boolean },
): {
  draw(frame: InsertionFrame | null, ms: number, visible?: InsertionVisibility): void;
} {
  const oldLine = g.append("polyline").attr("class", "old-polygon");
  const newLine = g.append("polyline").attr("class", "new-polygon");
  const points = g.append("g").attr("class", "new-points");
  const px = (p: XY) => `${r2(o.x(p[0]))},${r2(o.y(p[1]))}`;
  return {
    draw(frame, ms, visible = {}) {
      const visibility = (v: boolean) => (v ? "visible" : "hidden");
      if (visible.oldPolygon !== undefined) oldLine.attr("visibility", visibility(visible.oldPolygon));
      if (visible.newPolygon !== undefined) newLine.attr("visibility", visibility(visible.newPolygon));
      if (frame === null) {
        oldLine.attr("points", "");
        newLine.attr("points", "");
        points.selectAll("*").remove();
        return;
      }
      oldLine.attr("points", frame.before.map(px).join(" "));
      newLine.attr("points", frame.after.map(px).join(" "));
      const data = frame.weights.map((w, i) => ({
        w,
        at: frame.after[i]!,
        from: frame.before[w.left]!,
        mixed: w.left !== w.right,
      }));
      const sel = groups(points, "q", data, (e) => {
        e.append("circle").attr("r", 6);
        e.append("text").attr("class", "weight-label").attr("text-anchor", "middle");
      }).classed("mixed", (d) => d.mixed);
      const circles = sel.select<SVGCircleElement>("circle");
      // Mixed points start where their left neighbour was and slide into place.
      if (ms > 0)
        circles
          .filter((d) => d.mixed)
          .attr("cx", (d) => r2(o.x(d.from[0])))
          .attr("cy", (d) => r2(o.y(d.from[1])));
      tween(circles, ms, { cx: (d) => r2(o.x(d.at[0])), cy: (d) => r2(o.y(d.at[1])) });
      sel
        .select("text")
        .attr("x", (d) => r2(o.x(d.at[0])))
        .attr("y", (d) => r2(o.y(d.at[1]) - 14))
        .text((d) =>
          o.labels === false || !d.mixed
            ? ""
            : `${formatFraction(1 - d.w.weight)}·p${d.w.left + 1} + ${formatFraction(d.w.weight)}·p${d.w.right + 1}`,
        );
    },
  };
}
