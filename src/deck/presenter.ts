/**
 * The presenter view (`?presenter`, or S in the deck): for the lecturer's own screen. The slide on
 * the audience's screen, large and live (a point dragged here moves there); the next step, small;
 * the slide's notes; the time since the lecture began (with pause and reset) and the clock. It
 * follows the audience's window and leads it (twoScreens.ts).
 */
import { slidePage } from "./slidePage.js";
import { prose } from "../figures/math.js";
import { createDeck, type Deck, type DeckPosition } from "./deck.js";
import { formatHash, parseHash } from "./location.js";
import type { MountedSlide, Slide, SlideEnv } from "./slide.js";
import { PRESENTER_WINDOW, twoScreens, type BlankMode } from "./twoScreens.js";

/** Elapsed time as m:ss, or h:mm:ss from an hour on. */
export function formatElapsed(ms: number): string {
  const s = Math.max(0, Math.floor(ms / 1000));
  const two = (n: number) => String(n).padStart(2, "0");
  const [h, m] = [Math.floor(s / 3600), Math.floor((s % 3600) / 60)];
  return h > 0 ? `${h}:${two(m)}:${two(s % 60)}` : `${m}:${two(s % 60)}`;
}

/** The notes of a slide as paragraphs (blank lines between them), each with its TeX. */
export function notesOf(slide: Slide): HTMLElement[] {
  return slide.notes
    .split(/\n\s*\n/)
    .map((p) => p.replace(/\s+/g, " ").trim())
    .filter((p) => p !== "")
    .map((p) => prose(p));
}

export function createPresenter(app: HTMLElement, slides: readonly Slide[]): Deck {
  document.title = `Presenter view — ${document.title}`;
  // S in the audience's window finds this window by its name instead of opening another.
  window.name = PRESENTER_WINDOW;
  document.documentElement.classList.add("presenter-mode");
  app.classList.add("presenter");
  app.innerHTML = `
    <header class="presenter-bar">
      <p class="presenter-where" aria-live="polite"></p>
      <p class="presenter-blank" hidden></p>
      <div class="presenter-timer" role="group" aria-label="Time">
        <span class="presenter-label">Elapsed</span>
        <time class="presenter-elapsed" aria-label="Elapsed time">0:00</time>
        <button type="button" class="presenter-pause" aria-pressed="false">Pause</button>
        <button type="button" class="presenter-reset">Reset</button>
        <span class="presenter-label">Clock</span>
        <time class="presenter-clock"></time>
      </div>
    </header>
    <section class="presenter-current" aria-label="On the audience's screen now">
      <div class="presenter-deck"></div>
    </section>
    <section class="presenter-next" aria-labelledby="presenter-next-title">
      <h2 id="presenter-next-title" class="presenter-heading"></h2>
      <div class="presenter-next-view">
        <div class="presenter-next-stage" inert></div>
        <p class="presenter-end" hidden>The end of the lecture.</p>
      </div>
    </section>
    <section class="presenter-notes" aria-labelledby="presenter-notes-title">
      <h2 id="presenter-notes-title" class="presenter-heading"></h2>
      <div class="presenter-notes-text" tabindex="0" title="The notes (↑ ↓ scroll them)"></div>
    </section>`;
  const $ = <T extends Element>(sel: string) => app.querySelector<T>(sel)!;
  const current = $<HTMLElement>(".presenter-current");
  const deck = createDeck($<HTMLElement>(".presenter-deck"), slides, { embed: false, only: null });
  twoScreens(deck, { role: "presenter", blankOver: current, onBlank: showBlank });

  const where = $<HTMLParagraphElement>(".presenter-where");
  const blankNote = $<HTMLParagraphElement>(".presenter-blank");
  const nextTitle = $<HTMLHeadingElement>("#presenter-next-title");
  const preview = nextPreview($<HTMLElement>(".presenter-next-stage"), slides);
  const end = $<HTMLParagraphElement>(".presenter-end");
  const notesTitle = $<HTMLHeadingElement>("#presenter-notes-title");
  const notes = $<HTMLDivElement>(".presenter-notes-text");
  let notesOfSlide = 0;

  function showBlank(mode: BlankMode): void {
    blankNote.hidden = mode === null;
    blankNote.textContent = mode === null ? "" : `The audience sees ${mode}: any key brings the slide back.`;
    app.dataset.blank = mode ?? "";
  }

  /** The next step's preview: the same deck, embedded, at the next position with its edits. */
  function showNext(p: DeckPosition): void {
    const next =
      p.step < p.stepCount
        ? { slide: p.slide, step: p.step + 1 }
        : p.slide < p.slideCount
          ? { slide: p.slide + 1, step: 0 }
          : null;
    preview.element.hidden = next === null;
    end.hidden = next !== null;
    if (next === null) {
      nextTitle.textContent = "Next: nothing, this is the end";
      return;
    }
    const slide = slides[next.slide - 1]!;
    nextTitle.textContent =
      next.slide === p.slide
        ? `Next: step ${next.step} of ${slide.steps.length}, ${slide.steps[next.step - 1]}`
        : `Next: slide ${next.slide}, ${slide.title}`;
    preview.show(deck.address(next.slide, next.step));
  }

  function showNotes(p: DeckPosition): void {
    if (p.slide === notesOfSlide) return;
    notesOfSlide = p.slide;
    notesTitle.textContent = `Notes: slide ${p.slide}, ${p.title}`;
    const paragraphs = notesOf(slides[p.slide - 1]!);
    notes.replaceChildren(...(paragraphs.length > 0 ? paragraphs : [prose("No notes for this slide.")]));
    notes.scrollTop = 0;
  }

  function update(p: DeckPosition): void {
    const steps = p.stepCount === 0 ? "no steps" : `step ${p.step} of ${p.stepCount}`;
    where.textContent = `Slide ${p.slide} of ${p.slideCount}, ${steps}: ${p.title}`;
    app.dataset.slide = String(p.slide);
    app.dataset.step = String(p.step);
    showNotes(p);
    showNext(p);
  }
  deck.onChange(update);
  // Edits change the next step too (it shows them); while a point is dragged, a few times a second.
  let later: ReturnType<typeof setTimeout> | undefined;
  deck.onAddress(() => {
    if (later === undefined) later = setTimeout(() => ((later = undefined), showNext(deck.position())), 150);
  });
  update(deck.position());
  startTimer(app);
  return deck;
}

/**
 * The next step, small and read-only: the slide mounted a second time (once per slide), given the
 * edits the deck has for it and shown at the step. Inert: it takes no key, click or focus.
 */
function nextPreview(
  element: HTMLElement,
  slides: readonly Slide[],
): { element: HTMLElement; show(hash: string): void } {
  const stage = document.createElement("div");
  stage.className = "presenter-next-slides";
  element.append(stage);
  const views = new Map<number, { section: HTMLElement; view: MountedSlide }>();
  const env: SlideEnv = {
    duration: () => 0,
    stateChanged: () => undefined,
    announce: () => undefined,
    linkTo: (title, step = 0, params = {}) => formatHash(slides.findIndex((s) => s.title === title) + 1, step, params),
    replay: () => undefined,
  };
  const mount = (n: number) => {
    const known = views.get(n);
    if (known !== undefined) return known;
    const slide = slides[n - 1]!;
    // A div, not a section: the preview is no slide of the deck's own.
    const { page: section, body } = slidePage(slide.title);
    stage.append(section);
    const mounted = { section, view: slide.mount(body, env) };
    views.set(n, mounted);
    return mounted;
  };
  new ResizeObserver(() => {
    stage.style.transform = `scale(${element.clientWidth / 1280})`;
  }).observe(element);
  let shown = "";
  return {
    element,
    show(hash) {
      if (hash === shown) return;
      const parsed = parseHash(
        hash,
        slides.map((s) => s.steps.length),
      );
      if (!parsed.ok) return;
      shown = hash;
      const { slide, step, params } = parsed.location;
      const { view } = mount(slide);
      for (const [n, other] of views) other.section.hidden = n !== slide;
      view.restore(params);
      view.show(step, false);
      element.dataset.slide = String(slide);
      element.dataset.step = String(step);
    },
  };
}

/** Elapsed time since the view opened, with pause and reset, and the clock. */
function startTimer(app: HTMLElement): void {
  const elapsed = app.querySelector<HTMLTimeElement>(".presenter-elapsed")!;
  const clock = app.querySelector<HTMLTimeElement>(".presenter-clock")!;
  const pause = app.querySelector<HTMLButtonElement>(".presenter-pause")!;
  const reset = app.querySelector<HTMLButtonElement>(".presenter-reset")!;
  let started = Date.now();
  let pausedAt: number | null = null;
  const tick = () => {
    const now = Date.now();
    const ms = (pausedAt ?? now) - started;
    elapsed.textContent = formatElapsed(ms);
    elapsed.dateTime = `PT${Math.floor(ms / 1000)}S`;
    const date = new Date(now);
    clock.textContent = date.toLocaleTimeString([], { hour: "2-digit", minute: "2-digit" });
    clock.dateTime = date.toISOString();
  };
  pause.addEventListener("click", () => {
    const now = Date.now();
    if (pausedAt === null) pausedAt = now;
    else {
      started += now - pausedAt;
      pausedAt = null;
    }
    pause.textContent = pausedAt === null ? "Pause" : "Resume";
    pause.setAttribute("aria-pressed", String(pausedAt !== null));
    elapsed.classList.toggle("paused", pausedAt !== null);
    tick();
  });
  reset.addEventListener("click", () => {
    started = Date.now();
    if (pausedAt !== null) pausedAt = started;
    tick();
  });
  tick();
  setInterval(tick, 250);
}
