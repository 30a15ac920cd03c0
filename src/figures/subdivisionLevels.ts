/**
 * The levels of a subdivision on a plane figure: the polygons of the levels before, dashed (layer
 * "older"); the polygon of the level shown ("level"); and its points ("cuts"), those the insertions
 * make ringed. The figure's frame has the three layers; the slide says what each level is.
 */
import type { Point } from "../kernel/index.js";
import { r2, type Frame } from "./frame.js";
import { groups } from "./groups.js";
import { xy, type XY } from "./xy.js";

/** A point of the level shown: a cut point, or (ringed) one the insertions make. */
export interface LevelMark {
  q: XY;
  inserted: boolean;
}

/** A polygon as SVG polyline points in the frame's pixels. */
export const polylineOf = (f: Frame, points: readonly Point[]): string =>
  points.map((p) => `${r2(f.x(p[0]!))},${r2(f.y(p[1]!))}`).join(" ");

/** The marks of points, as cut points or as inserted ones. */
export const marksOf = (points: readonly Point[], inserted: boolean): LevelMark[] =>
  points.map((q) => ({ q: xy(q), inserted }));

export function subdivisionLevels(f: Frame): {
  draw(o: {
    older: readonly (readonly Point[])[];
    current: readonly Point[] | null;
    marks: readonly LevelMark[];
  }): void;
} {
  return {
    draw({ older, current, marks }) {
      f.layer("older")
        .selectAll("polyline")
        .data(older)
        .join("polyline")
        .attr("class", "history-polygon")
        .attr("points", (p) => polylineOf(f, p));
      f.layer("level")
        .selectAll("polyline")
        .data(current === null ? [] : [current])
        .join("polyline")
        .attr("class", "level-polygon")
        .attr("points", (p) => polylineOf(f, p));
      const dots = groups(f.layer("cuts"), "cut-point", marks, (g) => g.append("circle"));
      dots.classed("inserted", (m) => m.inserted);
      dots
        .select("circle")
        .attr("r", (m) => (m.inserted ? 8 : 4.5))
        .attr("cx", (m) => r2(f.x(m.q[0])))
        .attr("cy", (m) => r2(f.y(m.q[1])));
    },
  };
}
