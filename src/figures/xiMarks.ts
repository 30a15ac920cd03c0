import type { ScaleLinear } from "d3-scale";
import { formatFraction } from "./fraction.js";
import { r2, type G } from "./frame.js";
import { groups } from "./groups.js";
import { sub } from "./knotAxis.js";

/** Greville abscissae as small triangles on a horizontal line at pixel height y, labelled ξᵢ = value. */
export function xiMarks(g: G, x: ScaleLinear<number, number>, y: number, xi: readonly number[], first = 1): void {
  const marks = xi.map((v, i) => ({ v, i: i + first }));
  const m = groups(g, "xi-mark", marks, (mark) => {
    mark.append("path").attr("d", "M0,0 l-6,11 l12,0 z");
    mark.append("text").attr("y", 26).attr("text-anchor", "middle");
  });
  m.attr("transform", (d) => `translate(${r2(x(d.v))},${r2(y)})`);
  m.select("text").text((d) => `ξ${sub(d.i)}=${formatFraction(d.v)}`);
}
