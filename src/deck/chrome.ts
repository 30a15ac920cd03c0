/**
 * The deck's chrome: the lecture's bar (title, contents, N / M, Go Back, Full Screen, View, help), its
 * dialogs (the overview of every slide with a filter, go to, view, keys), the message toast and the
 * screen-reader announcer. It shows what it is told and reports what the reader asks for; it decides nothing.
 */
import { KEY_HELP } from "./keys.js";
import { createOverview } from "./overview.js";
import type { Slide } from "./slide.js";
import { createViewDialog, type View } from "./view.js";

export interface ChromeActions {
  goTo(slide: number): void;
  next(): void;
  previous(): void;
  back(): void;
  fullscreen(): void;
  /** The edits the reader made on slide n, for its thumbnail in the overview. */
  params(slide: number): Record<string, string>;
  /** The theme and the back-row zoom, which the View dialog sets. */
  view: View;
}

export interface Chrome {
  /** The 16:9 stage the slides are mounted on, and the viewport it is scaled into. */
  readonly stage: HTMLElement;
  readonly viewport: HTMLElement;
  /** Shows where the deck is. */
  update(slide: number, canGoBack: boolean): void;
  /** A message for the reader, until it is dismissed, replaced or a valid state follows. */
  message(text: string): void;
  clearMessage(): void;
  announce(text: string): void;
  openContents(): void;
  openGoto(): void;
  openHelp(): void;
  openView(): void;
  closeDialogs(): void;
  dialogOpen(): boolean;
}

const MESSAGE_MS = 7000;

export function createChrome(host: HTMLElement, slides: readonly Slide[], on: ChromeActions): Chrome {
  const total = slides.length;
  const keys = KEY_HELP.map(([k, v]) => `<tr><th scope="row"><kbd>${k}</kbd></th><td>${v}</td></tr>`).join("");
  host.innerHTML = `
    <header class="bar" role="navigation" aria-label="Deck">
      <button type="button" class="nav-title" title="Title page">B-Splines</button>
      <button type="button" class="nav-contents" aria-haspopup="dialog" aria-label="Contents" title="All slides (O)"
        ><span class="long">Contents</span><span class="short" aria-hidden="true">☰</span></button>
      <button type="button" class="nav-previous" aria-label="Previous (←)">◀</button>
      <span class="nav-page" aria-live="off"></span>
      <button type="button" class="nav-next" aria-label="Next (→)">▶</button>
      <button type="button" class="nav-back" aria-label="Go Back" title="Go back to the slide you saw before"
        ><span class="long">Go Back</span><span class="short" aria-hidden="true">↩</span></button>
      <button type="button" class="nav-fullscreen" aria-label="Full Screen" title="Full screen (F)"
        ><span class="long">Full Screen</span
        ><svg class="short" aria-hidden="true" viewBox="0 0 16 16" width="18" height="18"
          ><path d="M1 5V1h4M11 1h4v4M15 11v4h-4M5 15H1v-4" fill="none" stroke="currentColor" stroke-width="2"
        /></svg></button>
      <button type="button" class="nav-view" aria-haspopup="dialog" aria-label="View"
        title="Theme and size of the figure labels (T, + −)"
        ><span class="long">View</span><span class="short" aria-hidden="true">◐</span></button>
      <button type="button" class="nav-help" aria-haspopup="dialog" title="Keys (?)">?</button>
    </header>
    <main class="viewport"><div class="stage"></div></main>
    <div class="announcer visually-hidden" aria-live="polite" aria-atomic="true"></div>
    <div class="toast" role="alert" hidden></div>
    <dialog class="help-dialog" aria-labelledby="help-title">
      <h2 id="help-title">Keys</h2>
      <table class="help-keys"><tbody>${keys}</tbody></table>
      <p>On a touch screen, swipe left or right (not on a figure you drag).
        The address bar always links to this slide and step.</p>
      <button type="button" class="dialog-close">Close</button>
    </dialog>
    <dialog class="goto-dialog" aria-labelledby="goto-title">
      <form method="dialog" novalidate>
        <h2 id="goto-title">Go to slide</h2>
        <label for="goto-number">Slide number (1 to ${total})</label>
        <input id="goto-number" type="number" min="1" max="${total}" step="1" required>
        <p class="goto-message" role="status"></p>
        <button type="submit">Go</button> <button type="button" class="dialog-close">Cancel</button>
      </form>
    </dialog>`;
  const $ = <T extends Element>(sel: string) => host.querySelector<T>(sel)!;
  const help = $<HTMLDialogElement>(".help-dialog");
  const gotoDialog = $<HTMLDialogElement>(".goto-dialog");
  const gotoInput = $<HTMLInputElement>("#goto-number");
  const gotoMessage = $<HTMLParagraphElement>(".goto-message");
  const toast = $<HTMLDivElement>(".toast");
  const announcer = $<HTMLDivElement>(".announcer");
  let current = 1;
  const overview = createOverview(host, slides, { goTo: (n) => on.goTo(n), params: (n) => on.params(n) });
  const contents = overview.dialog;
  const viewDialog = createViewDialog(host, on.view);
  host.querySelectorAll<HTMLButtonElement>(".dialog-close").forEach((b) => {
    b.addEventListener("click", () => b.closest("dialog")!.close());
  });
  gotoDialog.querySelector("form")!.addEventListener("submit", (e) => {
    const n = Number(gotoInput.value);
    if (!Number.isInteger(n) || n < 1 || n > total) {
      e.preventDefault();
      gotoMessage.textContent = `There is no slide "${gotoInput.value}": type a number from 1 to ${total}.`;
      return;
    }
    on.goTo(n);
  });
  $(".nav-title").addEventListener("click", () => on.goTo(1));
  $(".nav-contents").addEventListener("click", () => chrome.openContents());
  $(".nav-previous").addEventListener("click", () => on.previous());
  $(".nav-next").addEventListener("click", () => on.next());
  $(".nav-back").addEventListener("click", () => on.back());
  $(".nav-fullscreen").addEventListener("click", () => on.fullscreen());
  $(".nav-help").addEventListener("click", () => chrome.openHelp());
  $(".nav-view").addEventListener("click", () => chrome.openView());

  let toastTimer: ReturnType<typeof setTimeout> | undefined;
  const chrome: Chrome = {
    stage: $<HTMLElement>(".stage"),
    viewport: $<HTMLElement>(".viewport"),
    update(slide, canGoBack) {
      current = slide;
      $<HTMLSpanElement>(".nav-page").textContent = `${slide} / ${total}`;
      $<HTMLButtonElement>(".nav-back").disabled = !canGoBack;
    },
    message(text) {
      toast.textContent = text;
      toast.hidden = false;
      if (toastTimer !== undefined) clearTimeout(toastTimer);
      toastTimer = setTimeout(() => chrome.clearMessage(), MESSAGE_MS);
    },
    clearMessage() {
      toast.hidden = true;
      toast.textContent = "";
    },
    announce(text) {
      announcer.textContent = "";
      // A fresh text node each time, so that the same words are announced again.
      requestAnimationFrame(() => (announcer.textContent = text));
    },
    openContents: () => overview.open(current),
    openGoto() {
      gotoInput.value = "";
      gotoMessage.textContent = "";
      gotoDialog.showModal();
    },
    openHelp: () => help.showModal(),
    openView: () => viewDialog.open(),
    closeDialogs() {
      for (const d of [contents, help, gotoDialog, viewDialog.dialog]) if (d.open) d.close();
    },
    dialogOpen: () => host.querySelector("dialog[open]") !== null,
  };
  return chrome;
}
