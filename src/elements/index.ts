/**
 * The figure toolkit as HTML elements, for a course page's own text:
 *   <script type="module" src=".../bspline-elements.js"></script>
 *   <bspline-curve knots="0 0 0 2 4 4 4" degree="3" points="0,1 1,3 3,3.5 5,1 8,2"></bspline-curve>
 * Each element draws from the spline kernel in a shadow root, lays out at the width of the page's
 * flow, reads its attributes (knots, degree, points, t, step, steps, theme) with the kernel's checks,
 * and keeps its last valid state when one is refused (it says why, inside). Events: `change` after a
 * drag, `stepchange` after a step, both with the state as `detail`.
 */
import { BsplineBasis } from "./basis.js";
import { BsplineCurve } from "./curve.js";
import { BsplineDecouple } from "./decouple.js";
import { BsplineDimension } from "./dimension.js";
import { BsplineEvaluate } from "./evaluate.js";
import { BsplineInsert } from "./insert.js";

export { BsplineBasis, BsplineCurve, BsplineDecouple, BsplineDimension, BsplineEvaluate, BsplineInsert };

export const ELEMENTS = {
  "bspline-curve": BsplineCurve,
  "bspline-basis": BsplineBasis,
  "bspline-insert": BsplineInsert,
  "bspline-evaluate": BsplineEvaluate,
  "bspline-decouple": BsplineDecouple,
  "bspline-dimension": BsplineDimension,
} as const;

for (const [name, element] of Object.entries(ELEMENTS)) {
  if (customElements.get(name) === undefined) customElements.define(name, element);
}
