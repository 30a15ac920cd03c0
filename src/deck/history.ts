/**
 * The location controller: the only part of the deck that reads or writes the address. Writes
 * are coalesced and made after the next paint, so a key press paints first; the steps of one
 * slide taken within a frame write its entry once. Addresses that the page did not write
 * itself (a link, Back, Forward, a typed hash) are handed to `onVisit`, each once.
 */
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
  /** The last address this page wrote or was handed: an event for it is not a visit. */
  let known = location.hash;

  const flush = () => {
    scheduled = false;
    if (pending === null) return;
    const { hash, push } = pending;
    pending = null;
    known = hash;
    if (location.hash === hash) return;
    const url = `${location.pathname}${location.search}${hash}`;
    if (push) history.pushState(null, "", url);
    else history.replaceState(null, "", url);
  };

  const visit = () => {
    if (location.hash === known) return;
    // The reader went somewhere: a write still pending would undo that.
    pending = null;
    known = location.hash;
    onVisit(location.hash);
  };
  // Back and Forward may bring both events, a typed hash only hashchange: each address is read once.
  window.addEventListener("popstate", visit);
  window.addEventListener("hashchange", visit);
  window.addEventListener("pagehide", flush);

  return {
    write(hash, mode) {
      // A new entry after a pending write: that one is made first, so the entry it was for keeps it.
      if (mode === "push" && pending !== null) flush();
      pending = { hash, push: mode === "push" || (pending?.push ?? false) };
      if (scheduled) return;
      scheduled = true;
      // After the frame that shows the move is painted (and soon, in a tab that does not paint).
      requestAnimationFrame(() => setTimeout(flush, 0));
      setTimeout(flush, 250);
    },
    flush,
    current: () => pending?.hash ?? location.hash,
  };
}
