/** The lecture's formulas of one knot insertion (pages 17, 18), typeset from the kernel's trace. */
import { fractionTex } from "../figures/fraction.js";
import type { Insertion } from "../kernel/index.js";

/** "η_4 = 4/3 = 1/2 · 2/3 + 1/2 · 2" for each new abscissa that lies strictly between two old ones. */
export function etaTex(ins: Insertion): string[] {
  return ins.weights
    .filter((w) => w.left !== w.right)
    .map(
      (w) =>
        `\\eta_${w.index + 1} = ${fractionTex(w.eta)} = ${fractionTex(1 - w.weight)} \\cdot ` +
        `${fractionTex(ins.grevilleBefore[w.left]!)} + ${fractionTex(w.weight)} \\cdot ` +
        fractionTex(ins.grevilleBefore[w.right]!),
    );
}

/** "q_3 = 1/2 p_2 + 1/2 p_3" for each new point that is a true combination. */
export function qTex(ins: Insertion): string[] {
  return ins.weights
    .filter((w) => w.left !== w.right)
    .map(
      (w) =>
        `q_${w.index + 1} = ${fractionTex(1 - w.weight)}\\, p_${w.left + 1} + ` +
        `${fractionTex(w.weight)}\\, p_${w.right + 1}`,
    );
}
