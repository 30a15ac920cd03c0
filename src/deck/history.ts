/**
 * The location controller: the only part of the deck that reads or writes the address. Writes
 * are coalesced and made after the next paint, so a key press paints first; the steps of one
 * slide taken within a frame write its entry once. While a pointer is down (a drag: a new state
 * at every pointer move), changes in place wait for it to come up, and the last state is written
 * then: history.replaceState costs about as much as redrawing the figure, and the address shows
 * no state the drag only passed through. While a write waits, the root element says so
 * (data-address="pending"; tests read the address after it). Addresses that the page did not
 * write itself (a link, Back, Forward, a typed hash) are handed to `onVisit`, each once.
 *
 * Browsers ration the address: Safari throws after 100 writes in 10 seconds, Chrome ignores what
 * comes after 200, and a reader who holds → down steps some 30 times a second. So the deck keeps to
 * a ration of its own: WRITE_BURST writes at once, then WRITE_RATE a second (a token bucket: at
 * most 90 in any 10 s); a write beyond it waits, and is then made with the newest address. One the
 * browser refuses anyway (Safari's exception) is tried once more a second later, never thrown into
 * the key that made it.
 */
import { afterPaint } from "./idle.js";

/** The writes the deck may make at once, and how many it may make a second beyond those. */
export const WRITE_BURST = 40;
export const WRITE_RATE = 5;
/** How long a write the browser refused waits before it is tried again (once). */
const RETRY_REFUSED = 1000;

export interface LocationController {
  /** Asks for the address to become `hash`, as a new history entry or in place of this one. */
  write(hash: string, history: "push" | "replace"): void;
  /** Makes any pending write now (before the page unloads, or before reading the address). */
  flush(): void;
  /** The address now (a pending write counts as done). */
  current(): string;
}

export function locationController(onVisit: (hash: string) => void): LocationController {
  let pending: { hash: string; push: boolean } | null = null;
  let scheduled = false;
  let timer: ReturnType<typeof setTimeout> | undefined;
  /** The last address this page wrote or was handed: an event for it is not a visit. */
  let known = location.hash;
  const root = document.documentElement;
  /** The pointers down now (a mouse button, fingers, a pen). */
  const down = new Set<number>();

  const settle = () => {
    scheduled = false;
    clearTimeout(timer);
    if (root.dataset.address === "pending") root.dataset.address = "written";
  };

  /** The writes the ration allows now (one each), as of `filled`; and how many in a row were refused. */
  let tokens = WRITE_BURST;
  let filled = performance.now();
  let refused = 0;
  const allowed = () => {
    const now = performance.now();
    tokens = Math.min(WRITE_BURST, tokens + ((now - filled) * WRITE_RATE) / 1000);
    filled = now;
    return tokens;
  };

  /** The pending write, now; unless `now` is false and the ration has none left (then when it has). */
  const flush = (now = true) => {
    if (pending !== null && !now && allowed() < 1) return later(((1 - tokens) * 1000) / WRITE_RATE);
    settle();
    if (pending === null) return;
    const { hash, push } = pending;
    pending = null;
    if (location.hash === hash) {
      known = hash;
      return;
    }
    const url = `${location.pathname}${location.search}${hash}`;
    try {
      if (push) history.pushState(null, "", url);
      else history.replaceState(null, "", url);
      known = hash;
      allowed();
      tokens -= 1;
      refused = 0;
    } catch {
      // Refused (Safari over its ration, or a frame that may not write): once more, a second later.
      if (refused++ === 0) {
        pending = { hash, push };
        later(RETRY_REFUSED);
      }
    }
  };

  /** The pending write in `ms` milliseconds (or with a newer address, if one comes first). */
  const later = (ms: number) => {
    scheduled = true;
    root.dataset.address = "pending";
    clearTimeout(timer);
    timer = setTimeout(() => flush(false), ms);
  };

  /** After the frame that shows the move is painted (and soon, in a tab that does not paint). */
  const schedule = () => {
    scheduled = true;
    root.dataset.address = "pending";
    afterPaint(() => flush(false));
    clearTimeout(timer);
    timer = setTimeout(() => flush(false), 250);
  };

  const visit = () => {
    if (location.hash === known) return;
    // The reader went somewhere: a write still pending would undo that.
    pending = null;
    settle();
    known = location.hash;
    onVisit(location.hash);
  };
  // Back and Forward may bring both events, a typed hash only hashchange: each address is read once.
  window.addEventListener("popstate", visit);
  window.addEventListener("hashchange", visit);
  window.addEventListener("pagehide", () => flush());
  window.addEventListener("pointerdown", (e) => down.add(e.pointerId), { capture: true, passive: true });
  const up = (e: PointerEvent) => {
    down.delete(e.pointerId);
    // The gesture is over: its last state (which may come with the next frame) is written after the paint.
    if (down.size === 0 && pending !== null) schedule();
  };
  window.addEventListener("pointerup", up, { capture: true, passive: true });
  window.addEventListener("pointercancel", up, { capture: true, passive: true });
  // A button let go outside the window is up as soon as the pointer moves with none down, or the window loses focus.
  window.addEventListener("pointermove", (e) => e.buttons === 0 && down.has(e.pointerId) && up(e), {
    capture: true,
    passive: true,
  });
  window.addEventListener("blur", () => {
    down.clear();
    if (pending !== null && !scheduled) schedule();
  });

  return {
    write(hash, mode) {
      // A new entry after a pending write: that one is made first, so the entry it was for keeps it.
      if (mode === "push" && pending !== null) flush(false);
      pending = { hash, push: mode === "push" || (pending?.push ?? false) };
      if (scheduled) return;
      if (!pending.push && down.size > 0) {
        // Until the pointer comes up.
        root.dataset.address = "pending";
        return;
      }
      schedule();
    },
    flush: () => flush(),
    current: () => pending?.hash ?? location.hash,
  };
}
