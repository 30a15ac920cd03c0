/**
 * The deck's input: keys on the document and horizontal swipes on the stage. Keys typed into a
 * field, and keys a focused control uses itself, are left alone.
 */
import { actionOf, type DeckAction } from "./keys.js";

export function bindKeys(o: { blocked(): boolean; act(action: DeckAction): void }): void {
  document.addEventListener("keydown", (e) => {
    if (e.defaultPrevented || isTyping(e.target) || o.blocked()) return;
    const action = actionOf(e);
    if (action === null) return;
    const onButton = e.target instanceof Element && e.target.closest("button, select, [role=button]") !== null;
    if (onButton && (e.key === " " || e.key === "Spacebar")) return;
    e.preventDefault();
    o.act(action);
  });
}

/** A horizontal swipe, except one that starts on something that is dragged or typed in. */
export function bindSwipe(area: HTMLElement, on: { next(): void; previous(): void }): void {
  let start: { x: number; y: number } | null = null;
  area.addEventListener(
    "touchstart",
    (e) => {
      const t = e.target as Element;
      const touch = e.touches[0]!;
      start = t.closest("[data-drag], input, select, textarea, .no-swipe")
        ? null
        : { x: touch.clientX, y: touch.clientY };
    },
    { passive: true },
  );
  area.addEventListener("touchend", (e) => {
    if (start === null) return;
    const t = e.changedTouches[0]!;
    const dx = t.clientX - start.x;
    const dy = t.clientY - start.y;
    start = null;
    if (Math.abs(dx) > 60 && Math.abs(dx) > 2 * Math.abs(dy)) {
      if (dx < 0) on.next();
      else on.previous();
    }
  });
}

function isTyping(target: EventTarget | null): boolean {
  if (!(target instanceof Element)) return false;
  // Sliders and radio buttons use the arrow keys themselves; buttons and checkboxes do not.
  if (target instanceof HTMLInputElement) return !["button", "checkbox", "submit"].includes(target.type);
  return (
    target instanceof HTMLTextAreaElement ||
    target instanceof HTMLSelectElement ||
    (target as HTMLElement).isContentEditable
  );
}
