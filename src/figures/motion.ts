import type { BaseType, Selection } from "d3-selection";
import "d3-transition";

/** Tweens running now; while there are any, <html data-animating="true"> (tests wait on it). */
let active = 0;

export type Attributes<D> = Record<string, (d: D, i: number) => string | number | null>;

/**
 * Moves a selection to new attributes: tweened over `ms` (d3-transition), or at once when ms is
 * 0. The end state is the same either way; only the path there differs.
 */
export function tween<E extends BaseType, D>(
  selection: Selection<E, D, BaseType, unknown>,
  ms: number,
  attrs: Attributes<D>,
  delay?: (d: D, i: number) => number,
): void {
  selection.interrupt();
  if (ms <= 0 || selection.empty()) {
    for (const [name, value] of Object.entries(attrs)) selection.attr(name, value);
    return;
  }
  const t = selection.transition().duration(ms);
  if (delay !== undefined) t.delay(delay);
  for (const [name, value] of Object.entries(attrs)) t.attr(name, value);
  active++;
  document.documentElement.dataset.animating = "true";
  const done = () => {
    active = Math.max(0, active - 1);
    if (active === 0) document.documentElement.dataset.animating = "false";
  };
  t.end().then(done, done);
}
