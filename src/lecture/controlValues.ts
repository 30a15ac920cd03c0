/** The state of a slide whose reader drags a spline function's control values. Pure. */
import { numbers, type Codec } from "../deck/codecs.js";

/**
 * The control values, as many as `initial` (the lecture's), each within `range` (the figure's
 * y range): "2.6,0.8,...", 3 decimals, in the link key of its name in the schema.
 */
export function controlValues(initial: readonly number[], range: readonly [number, number]): Codec<readonly number[]> {
  return numbers({ what: "the control values", initial, length: initial.length, min: range[0], max: range[1] });
}
