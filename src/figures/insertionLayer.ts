import type { ScaleLinear } from "d3-scale";
import type { InsertionWeight } from "../kernel/index.js";
import { formatFraction } from "./fraction.js";
import { r2, type G } from "./frame.js";
import { groups } from "./groups.js";
import { tween } from "./motion.js";
import { keepPlaced, placeLabel } from "./labelSpot.js";
import { labelPlace } from "./points.js";
import type { XY } from "./xy.js";

export interface InsertionFrame {
  /** The polygon before the insertion, as drawn (for a function: [xi_i, p_i]). */
  before: readonly XY[];
  /** The polygon after it. */
  after: readonly XY[];
  /** The kernel's trace: which old points each new one combines, with which weight. */
  weights: readonly InsertionWeight[];
  /**
   * The whole new polygon, when `after` shows only some of its points (those of `weights`): labels
   * placed "outside" keep off its corners, point `w.index` of it.
   */
  outline?: readonly XY[];
}

/** Parts of an insertion to show or hide (their visibility attribute); those not named are left as they are. */
export interface InsertionVisibility {
  oldPolygon?: boolean;
  newPolygon?: boolean;
}

export interface InsertionLayerOptions {
  x: ScaleLinear<number, number>;
  y: ScaleLinear<number, number>;
  /** Label the new points (default true); false draws no labels at all. */
  labels?: boolean;
  /**
   * The label of new point `w.index` (default: the weights of a true combination, "1/2·p2 + 1/2·p3",
   * and nothing for a point that is an old one); "" for none.
   */
  labelOf?: (w: InsertionWeight) => string;
  /**
   * Where a label goes: "above" its point (default), or "outside" the corner the new polygon makes
   * there, away from its neighbours (where the curve is not: it runs inside the polygon's corners).
   */
  place?: "above" | "outside";
}

/** The default label of a new point: its weights, for a true combination. */
export const weightsLabel = (w: InsertionWeight): string =>
  w.left === w.right
    ? ""
    : `${formatFraction(1 - w.weight)}·p${w.left + 1} + ${formatFraction(w.weight)}·p${w.right + 1}`;

/**
 * One knot insertion drawn from the kernel's trace: the old polygon dashed, the new one solid;
 * each new point that is a true combination slides from its left old neighbour into place along
 * the old edge, labelled with its convex weights as exact fractions.
 */
export function insertionLayer(
  g: G,
  o: InsertionLayerOptions,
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
        keepPlaced(g.node()!.ownerSVGElement, "insertion-labels", () => undefined);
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
      const labelOf = o.labelOf ?? weightsLabel;
      const texts = sel.select<SVGTextElement>("text").text((d) => (o.labels === false ? "" : labelOf(d.w)));
      if (o.place === "outside") {
        const outline = frame.outline ?? frame.after;
        const pixels = outline.map((p): XY => [o.x(p[0]), o.y(p[1])]);
        const nodes = texts.nodes();
        const circleNodes = circles.nodes();
        const place = () => {
          const placed = new Set<SVGTextElement>();
          texts.each(function (d, i) {
            // Off the corner the new polygon makes here, then round it to where nothing is in the way.
            const k = frame.outline === undefined ? i : d.w.index;
            const p = pixels[k]!;
            const far = labelPlace(pixels, k, 100);
            const prefer: XY = [(far.x - p[0]) / 100, (far.y - p[1]) / 100];
            placeLabel(this, [o.x(d.at[0]), o.y(d.at[1])], {
              prefer,
              clear: 9,
              skip: (t) => nodes.includes(t) && !placed.has(t),
              // The new points may still be sliding into place: they are in the way where they end.
              skipCircle: (c) => circleNodes.includes(c),
              points: data.map((e): [XY, number] => [[o.x(e.at[0]), o.y(e.at[1])], 6]),
            });
            placed.add(this);
          });
        };
        keepPlaced(g.node()!.ownerSVGElement, "insertion-labels", place);
      } else texts.attr("x", (d) => r2(o.x(d.at[0]))).attr("y", (d) => r2(o.y(d.at[1]) - 14));
    },
  };
}
