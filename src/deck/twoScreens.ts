/**
 * Two windows of one deck, the audience's (on the projector) and the presenter's (on the laptop):
 * each tells the other where it is, as its address (slide, step and edits), and follows the
 * other's; a window that opens asks where the others are. The black or white screen (B . W)
 * shows in both, and any key or a click brings the slide back in both.
 */
import type { Deck } from "./deck.js";
import "../styles/presenter.css";
import { deckChannel, type DeckMessage } from "./sync.js";

export type BlankMode = "black" | "white" | null;

export interface TwoScreensOptions {
  /** The audience's window opens the presenter's with S; the presenter's window is one already. */
  role: "audience" | "presenter";
  /** What the black screen covers: the whole deck (audience), the large slide (presenter). */
  blankOver: HTMLElement;
  /** Told when the screen is blanked or comes back (the presenter shows it). */
  onBlank?: (mode: BlankMode) => void;
}

export interface TwoScreens {
  blank(): BlankMode;
  setBlank(mode: BlankMode): void;
}

/** The presenter's window, for a page at `href` showing `hash`: the same page with ?presenter. */
export function presenterAddress(href: string, hash: string): string {
  const url = new URL(href);
  url.search = "?presenter";
  url.hash = hash;
  return url.href;
}

/** The presenter's window has this name, so that S finds it again rather than opening another. */
export const PRESENTER_WINDOW = "bspline-presenter";
const MODIFIERS = new Set(["Shift", "Control", "Alt", "Meta", "AltGraph", "CapsLock", "Fn", "OS"]);

export function twoScreens(deck: Deck, options: TwoScreensOptions): TwoScreens {
  /** The last address this window was sent or sent itself: writing it again tells nothing new. */
  let known = deck.address();
  let blank: BlankMode = null;

  const cover = document.createElement("div");
  cover.className = `blackout blackout-${options.role}`;
  cover.hidden = true;
  cover.setAttribute("role", "status");
  const words = document.createElement("p");
  words.className = options.role === "presenter" ? "blackout-words" : "visually-hidden";
  cover.append(words);
  options.blankOver.append(cover);

  // Every window of the deck says hello when it opens, and is told the position by those open
  // already: until one has, no other listens, and positions are not sent (a drag makes one at
  // every pointer move). The pen's and the view's messages may come from this very window.
  let alone = true;
  const channel = deckChannel((m) => {
    if (m.kind === "hello" || m.kind === "position") alone = false;
    receive(m);
  });

  function setBlank(mode: BlankMode, tell = true): void {
    if (mode === blank) return;
    blank = mode;
    cover.hidden = mode === null;
    cover.dataset.mode = mode ?? "";
    const screen = options.role === "presenter" ? "The audience sees a" : "A";
    words.textContent = mode === null ? "" : `${screen} ${mode} screen. Any key, or a click, brings the slide back.`;
    options.onBlank?.(mode);
    if (tell) channel.post({ kind: "blank", mode });
  }

  function receive(m: DeckMessage): void {
    switch (m.kind) {
      case "position":
        if (m.hash === deck.address()) return;
        known = m.hash;
        deck.apply(m.hash);
        return;
      case "blank":
        return setBlank(m.mode, false);
      case "hello":
        channel.post({ kind: "position", hash: deck.address() });
        if (blank !== null) channel.post({ kind: "blank", mode: blank });
        return;
      default:
        // The pen's and the laser's messages are theirs.
        return;
    }
  }

  deck.onAddress((hash) => {
    if (hash === known || alone) return;
    known = hash;
    channel.post({ kind: "position", hash });
  });

  // While the screen is blank, the key that brings the slide back does nothing else.
  window.addEventListener(
    "keydown",
    (e) => {
      if (blank === null || MODIFIERS.has(e.key)) return;
      e.preventDefault();
      e.stopImmediatePropagation();
      if (!e.repeat) setBlank(null);
    },
    { capture: true },
  );
  cover.addEventListener("click", () => setBlank(null));

  deck.onScreenKey("black", () => setBlank("black"));
  deck.onScreenKey("white", () => setBlank("white"));
  let presenter: Window | null = null;
  deck.onScreenKey("presenter", () => {
    if (options.role === "presenter") {
      deck.message("This is the presenter view; the audience's window follows it.");
      return;
    }
    presenter = openPresenter(presenter, presenterAddress(location.href, deck.address()));
    if (presenter === null) {
      const url = presenterAddress(location.href, deck.address());
      deck.message(`The browser blocked the presenter window. Allow pop-ups for this page, or open ${url}`);
    }
  });

  channel.post({ kind: "hello" });
  return { blank: () => blank, setBlank: (mode) => setBlank(mode) };
}

/**
 * The presenter's window: the one open already is brought to the front (not reloaded, so that its
 * clock keeps running), else a new one. Null when the browser blocks it.
 */
function openPresenter(open: Window | null, url: string): Window | null {
  if (open !== null && !open.closed) {
    open.focus();
    return open;
  }
  // A window of that name left by an earlier visit of this page is found by name, not reloaded.
  const w = window.open("", PRESENTER_WINDOW, "popup,width=1280,height=800");
  if (w === null) return null;
  let fresh = true;
  try {
    fresh = w.location.href === "about:blank";
  } catch {
    // Not ours to read: it is open elsewhere; send it to the presenter view.
  }
  if (fresh) w.location.replace(url);
  w.focus();
  return w;
}
