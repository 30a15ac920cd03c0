import { KEY_HELP, actionOf, type DeckAction } from "./keys.js";
import { formatHash, parseHash } from "./location.js";
import { stepControls, type StepControls } from "./stepControls.js";
import type { SlideContext, SlideSpec, SlideView } from "./types.js";

export interface DeckOptions {
  /** ?embed: no chrome, for an iframe. */
  embed: boolean;
  /** ?only=N: slide N alone, with its steps (1-based). */
  only: number | null;
}

export interface DeckPosition {
  slide: number;
  step: number;
  slideCount: number;
  stepCount: number;
  title: string;
}

export interface Deck {
  goTo(slide: number, step?: number): void;
  step(step: number): void;
  next(): void;
  previous(): void;
  position(): DeckPosition;
  onChange(listener: (p: DeckPosition) => void): void;
  message(text: string): void;
}

interface Built {
  section: HTMLElement;
  view: SlideView | null;
  controls: StepControls | null;
}

const DESIGN = { landscape: [1280, 720], portrait: [720, 1280] } as const;

/** The slide engine: slides, steps, the URL hash, keys, touch, contents, help, go back. */
export function createDeck(host: HTMLElement, slides: readonly SlideSpec[], options: DeckOptions): Deck {
  const reduced = window.matchMedia("(prefers-reduced-motion: reduce)");
  const total = slides.length;
  const stepCounts = slides.map((s) => s.steps.length);
  const built: (Built | null)[] = slides.map(() => null);
  let current = { slide: options.only ?? 1, step: 0 };
  const visited: number[] = [];
  let jumping = false;
  /** While a link is being applied, a slide's own state changes must not rewrite the address. */
  let restoring = false;
  let handledHash: string | null = null;
  const listeners: ((p: DeckPosition) => void)[] = [];

  host.classList.add("deck");
  host.classList.toggle("embed", options.embed);
  host.innerHTML = `
    <header class="bar" role="navigation" aria-label="Deck">
      <button type="button" class="nav-title" title="Title page">B-Splines</button>
      <button type="button" class="nav-contents" aria-haspopup="dialog" title="Contents (O)">Contents</button>
      <button type="button" class="nav-previous" aria-label="Previous (←)">◀</button>
      <span class="nav-page" aria-live="off"></span>
      <button type="button" class="nav-next" aria-label="Next (→)">▶</button>
      <button type="button" class="nav-back" title="Go back to the slide you saw before">Go Back</button>
      <button type="button" class="nav-fullscreen" title="Full screen (F)">Full Screen</button>
      <button type="button" class="nav-help" aria-haspopup="dialog" title="Keys (?)">?</button>
    </header>
    <main class="viewport"><div class="stage"></div></main>
    <div class="announcer visually-hidden" aria-live="polite" aria-atomic="true"></div>
    <div class="toast" role="alert" hidden></div>
    <dialog class="contents-dialog" aria-labelledby="contents-title">
      <h2 id="contents-title">Contents</h2>
      <label class="contents-hint" for="contents-filter">Type to filter, Enter to go</label>
      <input id="contents-filter" type="search" autocomplete="off">
      <ol class="contents-list"></ol>
      <button type="button" class="dialog-close">Close</button>
    </dialog>
    <dialog class="help-dialog" aria-labelledby="help-title">
      <h2 id="help-title">Keys</h2>
      <table class="help-keys"><tbody>${KEY_HELP.map(([k, v]) => `<tr><th scope="row"><kbd>${k}</kbd></th><td>${v}</td></tr>`).join("")}</tbody></table>
      <p>On a touch screen, swipe left or right (not on a figure you drag). The address bar always links to this slide and step.</p>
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
  const stage = $<HTMLDivElement>(".stage");
  const viewport = $<HTMLElement>(".viewport");
  const announcer = $<HTMLDivElement>(".announcer");
  const toast = $<HTMLDivElement>(".toast");
  const contents = $<HTMLDialogElement>(".contents-dialog");
  const help = $<HTMLDialogElement>(".help-dialog");
  const gotoDialog = $<HTMLDialogElement>(".goto-dialog");
  const page = $<HTMLSpanElement>(".nav-page");

  // Contents: every slide, click or type to jump.
  const list = $<HTMLOListElement>(".contents-list");
  slides.forEach((s, i) => {
    const li = document.createElement("li");
    const b = document.createElement("button");
    b.type = "button";
    b.textContent = s.title;
    b.dataset.slide = String(i + 1);
    b.dataset.steps = String(s.steps.length);
    b.addEventListener("click", () => {
      contents.close();
      goTo(i + 1, 0);
    });
    li.append(b);
    list.append(li);
  });
  const filter = $<HTMLInputElement>("#contents-filter");
  const visibleItems = () =>
    [...list.querySelectorAll<HTMLButtonElement>("button")].filter((b) => !b.closest("li")!.hidden);
  filter.addEventListener("input", () => {
    const q = filter.value.trim().toLowerCase();
    list.querySelectorAll<HTMLButtonElement>("button").forEach((b) => {
      b.closest("li")!.hidden = q !== "" && !b.textContent.toLowerCase().includes(q) && b.dataset.slide !== q;
    });
  });
  filter.addEventListener("keydown", (e) => {
    if (e.key === "Enter") {
      e.preventDefault();
      visibleItems()[0]?.click();
    }
  });
  host
    .querySelectorAll<HTMLButtonElement>(".dialog-close")
    .forEach((b) => b.addEventListener("click", () => b.closest("dialog")!.close()));
  gotoDialog.querySelector("form")!.addEventListener("submit", (e) => {
    const input = $<HTMLInputElement>("#goto-number");
    const n = Number(input.value);
    if (!Number.isInteger(n) || n < 1 || n > total) {
      e.preventDefault();
      $<HTMLParagraphElement>(".goto-message").textContent =
        `There is no slide "${input.value}": type a number from 1 to ${total}.`;
      return;
    }
    goTo(n, 0);
  });

  $(".nav-title").addEventListener("click", () => goTo(1, 0));
  $(".nav-contents").addEventListener("click", () => openContents());
  $(".nav-previous").addEventListener("click", () => previous());
  $(".nav-next").addEventListener("click", () => next());
  $(".nav-back").addEventListener("click", () => goBack());
  $(".nav-fullscreen").addEventListener("click", () => toggleFullscreen());
  $(".nav-help").addEventListener("click", () => help.showModal());

  function context(index: number): SlideContext {
    return {
      duration: () => (reduced.matches || jumping ? 0 : 600),
      stateChanged: () => {
        if (index + 1 === current.slide && !restoring) writeHash(false);
      },
      announce,
      replay: () => {
        const b = built[index];
        if (index + 1 === current.slide && b?.controls?.playing() === true) showStep(index + 1, 1, true);
      },
      linkTo: (title) => {
        const i = slides.findIndex((s) => s.title === title);
        return i < 0 ? "#/1" : formatHash(i + 1, 0);
      },
    };
  }

  function build(index: number): Built {
    const existing = built[index];
    if (existing !== null && existing !== undefined) return existing;
    const spec = slides[index]!;
    const section = document.createElement("section");
    section.className = "slide";
    section.id = `slide-${index + 1}`;
    section.setAttribute("aria-labelledby", `slide-${index + 1}-title`);
    section.setAttribute("aria-roledescription", "slide");
    section.hidden = true;
    const h = document.createElement("h2");
    h.id = `slide-${index + 1}-title`;
    h.className = "slide-title";
    h.textContent = spec.title;
    h.tabIndex = -1;
    const body = document.createElement("div");
    body.className = "slide-body";
    section.append(h, body);
    stage.append(section);
    let controls: StepControls | null = null;
    if (spec.steps.length > 0) {
      controls = stepControls(spec.steps, { go: (k) => showStep(index + 1, k, true) });
      section.append(controls.element);
    }
    const b: Built = { section, view: null, controls };
    built[index] = b;
    b.view = spec.build(body, context(index));
    return b;
  }

  function render(animate: boolean): void {
    const index = current.slide - 1;
    const b = build(index);
    built.forEach((other, i) => {
      if (other !== null && i !== index) {
        other.section.hidden = true;
        other.controls?.pause();
      }
    });
    b.section.hidden = false;
    b.view?.show(current.step, animate);
    b.controls?.update(current.step);
    page.textContent = `${current.slide} / ${total}`;
    $<HTMLButtonElement>(".nav-back").disabled = visited.length === 0;
    const p = position();
    host.dataset.slide = String(p.slide);
    host.dataset.step = String(p.step);
    for (const l of listeners) l(p);
  }

  function position(): DeckPosition {
    const spec = slides[current.slide - 1]!;
    return {
      slide: current.slide,
      step: current.step,
      slideCount: total,
      stepCount: spec.steps.length,
      title: spec.title,
    };
  }

  function writeHash(push: boolean): void {
    const view = built[current.slide - 1]?.view;
    const hash = formatHash(current.slide, current.step, view?.state?.() ?? {});
    handledHash = hash;
    if (location.hash === hash) return;
    const url = `${location.pathname}${location.search}${hash}`;
    if (push) history.pushState(null, "", url);
    else history.replaceState(null, "", url);
  }

  function allowed(slide: number): boolean {
    return options.only === null || slide === options.only;
  }

  /**
   * Shows slide N at step S. fromHistory: the browser's Back/Forward or a link brought us here, so
   * the hash is already right. remember: the slide left goes onto the Go Back list.
   */
  function goTo(slide: number, step = 0, fromHistory = false, remember = !fromHistory): void {
    if (!allowed(slide) || slide < 1 || slide > total) return;
    const s = Math.max(0, Math.min(step, stepCounts[slide - 1]!));
    const changed = slide !== current.slide;
    if (changed && remember) visited.push(current.slide);
    current = { slide, step: s };
    jumping = true;
    render(false);
    jumping = false;
    if (!fromHistory) writeHash(changed);
    if (changed) {
      const spec = slides[slide - 1]!;
      announce(`Slide ${slide} of ${total}: ${spec.title}`);
      built[slide - 1]!.section.querySelector<HTMLElement>(".slide-title")!.focus({ preventScroll: true });
    }
  }

  function showStep(slide: number, step: number, animate: boolean): void {
    if (slide !== current.slide) return;
    current = { slide, step: Math.max(0, Math.min(step, stepCounts[slide - 1]!)) };
    render(animate);
    writeHash(false);
  }

  function next(): void {
    const count = stepCounts[current.slide - 1]!;
    if (current.step < count) showStep(current.slide, current.step + 1, true);
    else if (current.slide < total && options.only === null) goTo(current.slide + 1, 0);
  }

  function previous(): void {
    if (current.step > 0) showStep(current.slide, current.step - 1, true);
    else if (current.slide > 1 && options.only === null) goTo(current.slide - 1, stepCounts[current.slide - 2]);
  }

  function goBack(): void {
    const last = visited.pop();
    if (last === undefined) return;
    goTo(last, 0, false, false);
  }

  function openContents(): void {
    if (options.only !== null) return;
    filter.value = "";
    filter.dispatchEvent(new Event("input"));
    contents.showModal();
    list
      .querySelectorAll<HTMLButtonElement>("button")
      .forEach((b) => b.toggleAttribute("aria-current", b.dataset.slide === String(current.slide)));
    list
      .querySelector<HTMLButtonElement>(`button[data-slide="${current.slide}"]`)
      ?.setAttribute("aria-current", "page");
    filter.focus();
  }

  function toggleFullscreen(): void {
    if (document.fullscreenElement !== null) {
      void document.exitFullscreen();
      return;
    }
    if (!document.fullscreenEnabled) {
      message("Full screen is not allowed here: the page that embeds this deck must give its iframe allowfullscreen.");
      return;
    }
    host.requestFullscreen().catch(() => message("The browser refused full screen."));
  }

  function announce(text: string): void {
    announcer.textContent = "";
    // A fresh text node each time, so that the same words are announced again.
    requestAnimationFrame(() => (announcer.textContent = text));
  }

  let toastTimer: ReturnType<typeof setTimeout> | undefined;
  function message(text: string): void {
    toast.textContent = text;
    toast.hidden = false;
    if (toastTimer !== undefined) clearTimeout(toastTimer);
    toastTimer = setTimeout(() => (toast.hidden = true), 7000);
  }

  function act(action: DeckAction): void {
    switch (action) {
      case "next":
        return next();
      case "previous":
        return previous();
      case "first":
        return goTo(options.only ?? 1, 0);
      case "last":
        return goTo(options.only ?? total, 0);
      case "fullscreen":
        return toggleFullscreen();
      case "contents":
        return openContents();
      case "close":
        return openContents();
      case "goto":
        if (options.only !== null) return;
        $<HTMLInputElement>("#goto-number").value = "";
        $<HTMLParagraphElement>(".goto-message").textContent = "";
        gotoDialog.showModal();
        return;
      case "help":
        help.showModal();
        return;
    }
  }

  document.addEventListener("keydown", (e) => {
    if (e.defaultPrevented || isTyping(e.target) || host.querySelector("dialog[open]") !== null) return;
    const action = actionOf(e);
    if (action === null) return;
    if (action === "next" || action === "previous") {
      const t = e.target as Element | null;
      if (t?.closest?.("button, select, [role=button]") && (e.key === " " || e.key === "Spacebar")) return;
    }
    e.preventDefault();
    act(action);
  });

  // Touch: a horizontal swipe, except one that starts on something that is dragged or typed in.
  let touchStart: { x: number; y: number } | null = null;
  viewport.addEventListener(
    "touchstart",
    (e) => {
      const t = e.target as Element;
      touchStart = t.closest("[data-drag], input, select, textarea, .no-swipe")
        ? null
        : { x: e.touches[0]!.clientX, y: e.touches[0]!.clientY };
    },
    { passive: true },
  );
  viewport.addEventListener("touchend", (e) => {
    if (touchStart === null) return;
    const t = e.changedTouches[0]!;
    const dx = t.clientX - touchStart.x;
    const dy = t.clientY - touchStart.y;
    touchStart = null;
    if (Math.abs(dx) > 60 && Math.abs(dx) > 2 * Math.abs(dy)) (dx < 0 ? next : previous)();
  });

  // The 16:9 stage, scaled to the window; upright, a 9:16 stage on which slides stack.
  function fit(): void {
    const w = viewport.clientWidth;
    const h = viewport.clientHeight;
    const portrait = h > w * 1.1;
    const [W, H] = portrait ? DESIGN.portrait : DESIGN.landscape;
    const scale = Math.min(w / W, h / H);
    host.classList.toggle("portrait", portrait);
    stage.style.width = `${W}px`;
    stage.style.height = `${H}px`;
    stage.style.transform = `translate(${(w - W * scale) / 2}px, ${(h - H * scale) / 2}px) scale(${scale})`;
  }
  new ResizeObserver(fit).observe(viewport);
  fit();

  function fromHash(initial: boolean): void {
    // popstate and hashchange often come together for one navigation: read each address once.
    if (!initial && location.hash === handledHash) return;
    handledHash = location.hash;
    const parsed = parseHash(location.hash, stepCounts);
    if (!parsed.ok) {
      message(`${parsed.message} Showing slide ${current.slide} instead.`);
      if (initial) goTo(current.slide, 0, true);
      writeHash(false);
      return;
    }
    const { slide, step, params } = parsed.location;
    if (!allowed(slide)) {
      message(`This page shows slide ${options.only} only.`);
      if (initial) goTo(current.slide, 0, true);
      writeHash(false);
      return;
    }
    if (slide !== current.slide && !initial) visited.push(current.slide);
    // The link is the state: what it leaves out is the slide's default.
    const view = build(slide - 1).view;
    if (view?.restore !== undefined) {
      restoring = true;
      try {
        const problem = view.restore(params);
        if (problem !== null) message(problem);
      } finally {
        restoring = false;
      }
    }
    goTo(slide, step, true);
    writeHash(false);
    handledHash = location.hash;
  }
  window.addEventListener("popstate", () => fromHash(false));
  window.addEventListener("hashchange", () => fromHash(false));
  fromHash(true);
  // The deck is on screen (tests wait for this).
  host.dataset.ready = "true";

  return {
    goTo: (slide, step = 0) => goTo(slide, step),
    step: (k) => showStep(current.slide, k, true),
    next,
    previous,
    position,
    onChange: (l) => listeners.push(l),
    message,
  };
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
