import type { ScaleLinear } from "d3-scale";
import { r2, type G } from "./frame.js";
import { groups } from "./groups.js";
import type { XY } from "./xy.js";

export interface CasteljauLevelsOptions {
  x: ScaleLinear<number, number>;
  y: ScaleLinear<number, number>;
  /** The radius of each interpolated point. */
  r: number;
  /** The last level, of one point (f(t)): marked final, its point drawn with this radius (default: as the others). */
  final?: number;
}

/**
 * The levels of de Casteljau's construction, each the polyline through its interpolated points
 * (levels[0] is the first level after the polygon).
 */
export function casteljauLevels(g: G, o: CasteljauLevelsOptions): { draw(levels: readonly (readonly XY[])[]): void } {
  const px = (q: XY) => `${r2(o.x(q[0]))},${r2(o.y(q[1]))}`;
  return {
    draw(levels) {
      const lv = groups(g, "level", levels, (level) => {
        level.append("polyline");
      });
      if (o.final !== undefined) lv.classed("final", (l) => l.length === 1);
      lv.select("polyline").attr("points", (l) => l.map(px).join(" "));
      const final = o.final ?? o.r;
      lv.selectAll<SVGCircleElement, { q: XY; end: boolean }>("circle")
        .data((l) => l.map((q) => ({ q, end: l.length === 1 })))
        .join("circle")
        .attr("r", (d) => (d.end ? final : o.r))
        .attr("cx", (d) => r2(o.x(d.q[0])))
        .attr("cy", (d) => r2(o.y(d.q[1])));
    },
  };
}
