import type { ScaleLinear } from "d3-scale";
import { r2, type G } from "./frame.js";
import { groups } from "./groups.js";

/** Where a basis function is highest, in math units, from the samples basisGraph.draw returns. */
export interface Peak {
  i: number;
  x: number;
  y: number;
}

/** The highest sample of each basis function (values[k][i] is function i at ts[k]). Pure. */
export function peaksOf(ts: readonly number[], values: readonly (readonly number[])[]): Peak[] {
  const n = values[0]?.length ?? 0;
  return Array.from({ length: n }, (_, i) => {
    let best = 0;
    for (let k = 1; k < ts.length; k++) if (values[k]![i]! > values[best]![i]!) best = k;
    return { i, x: ts[best]!, y: values[best]![i]! };
  });
}

/**
 * Each basis function's name over its highest point, so that the functions differ by more than
 * colour: above the peak, or beside it where the peak is at an end of the domain (its curve falls
 * away from there), in em of the figure's labels whatever their size.
 */
export function basisNames(
  g: G,
  o: { x: ScaleLinear<number, number>; y: ScaleLinear<number, number> },
  peaks: readonly Peak[],
  name: (i: number) => string,
): void {
  const [a, b] = o.x.domain() as [number, number];
  const end = (p: Peak) => (Math.abs(p.x - a) < 1e-9 ? "left" : Math.abs(p.x - b) < 1e-9 ? "right" : null);
  groups(g, "basis-name", peaks, (e) => e.append("text").attr("class", "point-label"))
    .select("text")
    .attr("x", (p) => r2(o.x(p.x)))
    .attr("y", (p) => r2(o.y(p.y)))
    .attr("dx", (p) => (end(p) === "left" ? "0.5em" : end(p) === "right" ? "-0.5em" : "0"))
    .attr("dy", "-0.45em")
    .attr("text-anchor", (p) => (end(p) === "left" ? "start" : end(p) === "right" ? "end" : "middle"))
    .text((p) => name(p.i));
}
