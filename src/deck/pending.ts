/**
 * What is on screen but not complete yet: a slide whose code is still loading (lazySlides.ts), a
 * formula waiting for KaTeX (figures/math.ts). The deck says it is ready only when the slide on
 * screen has none (deck.ts).
 */
import { texPending } from "../figures/math.js";

const work = new WeakMap<Element, Promise<unknown>>();

/** `el` is incomplete until `done` settles (it is marked data-pending meanwhile). */
export function pendingUntil(el: HTMLElement, done: Promise<unknown>): void {
  el.dataset.pending = "";
  const settled = done.then(
    () => undefined,
    () => undefined,
  );
  work.set(el, settled);
  void settled.then(() => {
    if (work.get(el) !== settled) return;
    work.delete(el);
    delete el.dataset.pending;
  });
}

/** null when `root` is complete, else a promise that what it waits for now is done (check again then). */
export function whenComplete(root: HTMLElement): Promise<void> | null {
  const waits: Promise<unknown>[] = [];
  for (const el of [root, ...root.querySelectorAll<HTMLElement>("[data-pending]")]) {
    const w = work.get(el);
    if (w !== undefined) waits.push(w);
  }
  const formulas = texPending(root);
  if (formulas !== null) waits.push(formulas);
  return waits.length === 0 ? null : Promise.all(waits).then(() => undefined);
}
