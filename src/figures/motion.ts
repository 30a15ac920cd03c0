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

/**
 * Calls frame(k) for k rising from 0 to 1 over `ms` milliseconds, once per animation frame, and
 * last with k = 1 (only that when ms is 0): for a figure that the kernel must compute again at
 * each frame (a curve whose knots move). It counts as a tween while it runs (data-animating).
 * Returns a function that stops it at once, at k = 1.
 */
export function animate(ms: number, frame: (k: number) => void): () => void {
  if (ms <= 0 || typeof requestAnimationFrame !== "function") {
    frame(1);
    return () => undefined;
  }
  active++;
  document.documentElement.dataset.animating = "true";
  let running = true;
  let start: number | null = null;
  const finish = () => {
    if (!running) return;
    running = false;
    frame(1);
    active = Math.max(0, active - 1);
    if (active === 0) document.documentElement.dataset.animating = "false";
  };
  const tick = (now: number) => {
    if (!running) return;
    start ??= now;
    const k = Math.min(1, (now - start) / ms);
    if (k >= 1) finish();
    else {
      frame(k);
      requestAnimationFrame(tick);
    }
  };
  frame(0);
  requestAnimationFrame(tick);
  return finish;
}
