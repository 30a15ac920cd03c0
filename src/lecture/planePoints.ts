/** The state of a slide whose reader drags control points in the plane. Pure. */
import { points, type Codec } from "../deck/codecs.js";
import { PLANE_BOX } from "../figures/planeFrame.js";
import type { XY } from "../figures/xy.js";

/**
 * Control points in the box of every plane figure, starting from `initial` (as many, or a range
 * of counts): "x,y;x,y" in a link, a point outside moved to the box's edge.
 */
export function planePoints(
  initial: readonly XY[],
  o: { what?: string; count?: readonly [number, number] } = {},
): Codec<readonly XY[]> {
  return points({
    what: o.what ?? "the control polygon",
    initial,
    ...(o.count === undefined ? {} : { count: o.count }),
    box: PLANE_BOX,
  });
}
