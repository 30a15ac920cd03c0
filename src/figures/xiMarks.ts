import type { ScaleLinear } from "d3-scale";
import { formatFraction } from "./fraction.js";
import { r2, type G } from "./frame.js";
import { groups } from "./groups.js";
import { sub } from "./knotAxis.js";

export interface XiMarksOptions {
  /** The index of the first abscissa (default 1: ξ₁, ξ₂, ...). */
  first?: number;
  /**
   * What each label says: "ξ₂=2/3" (default), only "ξ₂" where the axis's ticks give the values, or
   * nothing (a second figure on the same axis, whose labels the first one gives).
   */
  text?: "name=value" | "name" | "none";
  /**
   * How far under the axis (pixels) the labels' row begins; by default it is the row under the
   * tick labels that axes() writes 1.1em under the axis. A figure whose y axis goes on below the
   * line (negative values) passes the distance to the bottom of its plot, so the labels clear that
   * axis too.
   */
  row?: number;
}

/**
 * Greville abscissae as dots on a horizontal axis at pixel height y, each labelled below the axis's
 * tick labels, in a row of their own: the labels never sit on the ticks' values nor on the curves
 * above the axis.
 */
export function xiMarks(
  g: G,
  x: ScaleLinear<number, number>,
  y: number,
  xi: readonly number[],
  o: XiMarksOptions = {},
): void {
  const first = o.first ?? 1;
  const marks = xi.map((v, i) => ({ v, i: i + first }));
  const m = groups(g, "xi-mark", marks, (mark) => {
    mark.append("path").attr("d", "M-5,0a5,5 0 1,0 10,0a5,5 0 1,0 -10,0z");
    if (o.text !== "none") mark.append("text").attr("text-anchor", "middle");
  });
  m.attr("transform", (d) => `translate(${r2(x(d.v))},${r2(y)})`);
  m.select("text")
    .attr("y", r2(o.row ?? 0))
    .attr("dy", o.row === undefined ? "2.45em" : "1em");
  m.select("text").text((d) => (o.text === "name" ? `ξ${sub(d.i)}` : `ξ${sub(d.i)}=${formatFraction(d.v)}`));
}
