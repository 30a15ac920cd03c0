import type { Insertion } from "../../src/kernel/index.js";

/**
 * An insertion as a plain object of its nine fields, each read by name: the construction
 * (grevilleBefore, grevilleAfter, weights) is read through getters, which a spread leaves out.
 */
export function fields(ins: Insertion): Insertion {
  return {
    spline: ins.spline,
    t: ins.t,
    position: ins.position,
    multiplicityBefore: ins.multiplicityBefore,
    multiplicityAfter: ins.multiplicityAfter,
    grevilleBefore: ins.grevilleBefore,
    grevilleAfter: ins.grevilleAfter,
    weights: ins.weights,
    changed: ins.changed,
  };
}
