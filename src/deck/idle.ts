/**
 * Work that can wait: after the next frame is painted, and in idle time (requestIdleCallback where
 * the browser has one, Safari has not: a timeout there).
 */

/** Calls `fn` soon after the next frame is painted (a task after the frame's animation callbacks). */
export function afterPaint(fn: () => void): void {
  requestAnimationFrame(() => setTimeout(fn, 0));
}

/** Calls `fn` when the browser is idle, at the latest after `timeout` ms. */
export function whenIdle(fn: () => void, timeout = 1000): void {
  if (typeof requestIdleCallback === "function") requestIdleCallback(() => fn(), { timeout });
  else setTimeout(fn, 50);
}
