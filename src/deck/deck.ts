/**
 * The deck: slides on a stage, moved through by keys, touch, the bar and links. It composes its
 * parts: the navigator (pure positions), the location controller (the only writer of the
 * address), the chrome (bar, dialogs, messages), the input (keys, swipes) and the stage.
 */
import { createChrome } from "./chrome.js";
import { locationController } from "./history.js";
import { createInk } from "./ink.js";
import { bindKeys, bindSwipe } from "./input.js";
import type { DeckAction } from "./keys.js";
import { formatHash, parseHash } from "./location.js";
import { ends, moveTo, next as nextMove, previous as previousMove, type Move, type Position } from "./navigator.js";
import type { MountedSlide, Slide, SlideEnv } from "./slide.js";
import { slidePage } from "./slidePage.js";
import { fitStage } from "./stage.js";
import { stepControls, type StepControls } from "./stepControls.js";
import { createView, formatZoom, themeName } from "./view.js";
import { afterPaint, whenIdle } from "./idle.js";
import { whenComplete } from "./pending.js";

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
  /** The address of the position now (slide, step, edits), or of `slide` at `step` with that slide's edits. */
  address(slide?: number, step?: number): string;
  /** Goes where an address from the other window says, as a link would (a step of this slide tweens). */
  apply(hash: string): void;
  /** Told the address each time the deck writes it: a step, a slide, an edit. */
  onAddress(listener: (hash: string) => void): void;
  /** What S, B . and W do (the two-screen set-up, twoScreens.ts); without a handler, nothing. */
  onScreenKey(action: ScreenKey, handler: () => void): void;
}

/** The keys of the two-screen set-up: the presenter view, a black or a white screen. */
export type ScreenKey = "presenter" | "black" | "white";

interface Mounted {
  section: HTMLElement;
  view: MountedSlide;
  controls: StepControls | null;
  reset: HTMLButtonElement | null;
}

const TWEEN_MS = 600;

export function createDeck(host: HTMLElement, slides: readonly Slide[], options: DeckOptions): Deck {
  const reduced = window.matchMedia("(prefers-reduced-motion: reduce)");
  const shape = { steps: slides.map((s) => s.steps.length), only: options.only };
  const mounted: (Mounted | null)[] = slides.map(() => null);
  const visited: number[] = [];
  const listeners: ((p: DeckPosition) => void)[] = [];
  let at: Position = { slide: options.only ?? 1, step: 0 };
  let shown = false;
  let started = false;

  host.classList.add("deck");
  host.classList.toggle("embed", options.embed);
  // The theme and the back-row zoom, the same in the deck's other windows (not in an embedded deck or one slide).
  const view = createView(document.documentElement, {
    search: location.search,
    mirror: !options.embed && options.only === null,
  });
  const chrome = createChrome(host, slides, {
    goTo: (slide) => go(moveTo(at, shape, slide, 0)),
    next: () => go(nextMove(at, shape)),
    previous: () => go(previousMove(at, shape)),
    back: () => goBack(),
    fullscreen: () => toggleFullscreen(),
    params: (slide) => mounted[slide - 1]?.view.params() ?? {},
    view,
  });
  const addressListeners: ((hash: string) => void)[] = [];
  const screenKeys = new Map<ScreenKey, () => void>();
  const written = locationController(visit);
  const location_: typeof written = {
    ...written,
    write(hash, mode) {
      written.write(hash, mode);
      for (const l of addressListeners) l(hash);
    },
  };
  fitStage(host, chrome.viewport, chrome.stage);
  // The pen and the laser, mirrored to the deck's other windows (not from an embedded deck or one slide alone).
  const mirror = !options.embed && options.only === null;
  const ink = createInk(chrome.stage, chrome.viewport, { mirror, announce: (t) => chrome.announce(t) });
  bindKeys({ blocked: () => chrome.dialogOpen(), act });
  bindSwipe(chrome.viewport, { next: () => go(nextMove(at, shape)), previous: () => go(previousMove(at, shape)) });

  const hashOf = (p: Position) => formatHash(p.slide, p.step, mount(p.slide - 1).view.params());

  function env(index: number): SlideEnv {
    const isCurrent = () => at.slide === index + 1;
    return {
      duration: () => (reduced.matches ? 0 : TWEEN_MS),
      stateChanged: () => {
        const m = mounted[index];
        if (m?.reset) m.reset.disabled = m.view.isDefault();
        // A valid state follows: a refusal shown before (a link's knot vector, say) is old news.
        chrome.clearMessage();
        if (isCurrent()) location_.write(hashOf(at), "replace");
      },
      announce: (text) => chrome.announce(text),
      linkTo: (title, step = 0, params = {}) => {
        const i = slides.findIndex((s) => s.title === title);
        if (i < 0) throw new Error(`No slide is titled "${title}".`);
        const hash = formatHash(i + 1, step, params);
        // A page that shows one slide alone links to the whole deck (opened beside it), not to a slide it refuses.
        return options.only !== null && i + 1 !== options.only ? `${location.pathname}${hash}` : hash;
      },
      replay: () => {
        if (isCurrent() && mounted[index]?.controls?.playing() === true) go(moveTo(at, shape, at.slide, 1), true);
      },
    };
  }

  /** Builds slide `index` the first time it is needed. */
  function mount(index: number): Mounted {
    const existing = mounted[index];
    if (existing !== null && existing !== undefined) return existing;
    const slide = slides[index]!;
    const { page: section, body } = slidePage(slide.title, { tag: "section" });
    section.id = `slide-${index + 1}`;
    section.setAttribute("aria-labelledby", `slide-${index + 1}-title`);
    section.setAttribute("aria-roledescription", "slide");
    section.hidden = true;
    // An exercise slide is marked with the exercises it asks (a course site may style or find them).
    if (slide.exercise !== undefined) section.dataset.exercise = slide.exercise.join(" ");
    const h = section.querySelector("h2")!;
    h.id = `slide-${index + 1}-title`;
    h.tabIndex = -1;
    // When the browser painted the title (PerformanceElementTiming; bench/deck.bench.ts reads it).
    h.setAttribute("elementtiming", `slide-${index + 1}`);
    let reset: HTMLButtonElement | null = null;
    if (slide.editable) {
      reset = document.createElement("button");
      reset.type = "button";
      reset.className = "slide-reset";
      reset.textContent = "Reset";
      reset.title = slide.exercise === undefined ? "Back to the lecture's example" : "Back to the first problem";
      section.append(reset);
    }
    chrome.stage.append(section);
    const controls =
      slide.steps.length > 0
        ? stepControls(slide.steps, { go: (k) => go(moveTo(at, shape, index + 1, k), true) })
        : null;
    if (controls !== null) section.append(controls.element);
    const m: Mounted = { section, view: slide.mount(body, env(index)), controls, reset };
    mounted[index] = m;
    if (reset !== null) {
      reset.disabled = m.view.isDefault();
      reset.addEventListener("click", () => m.view.reset());
    }
    return m;
  }

  /** Puts position `p` on screen. */
  function show(p: Position, animate: boolean): void {
    const m = mount(p.slide - 1);
    mounted.forEach((other, i) => {
      if (other !== null && i !== p.slide - 1) {
        other.section.hidden = true;
        other.controls?.pause();
      }
    });
    m.section.hidden = false;
    m.view.show(p.step, animate);
    m.controls?.update(p.step);
    if (m.reset) m.reset.disabled = m.view.isDefault();
    chrome.update(p.slide, visited.length > 0);
    host.dataset.slide = String(p.slide);
    host.dataset.step = String(p.step);
    ink.at(`${p.slide}/${p.step}`);
    shown = true;
    if (started) ready(m.section);
    if (started) buildNeighbours(p.slide);
    const position_ = position();
    for (const l of listeners) l(position_);
  }

  /**
   * The slides after and before `slide` are built in idle time, and drawn once at the step a key
   * would show (the first, or the last of the one before), laid out unseen: going to one of them
   * for the first time is then as quick as going back to it.
   */
  function buildNeighbours(slide: number): void {
    if (options.only !== null) return;
    for (const n of [slide + 1, slide - 1]) {
      if (n < 1 || n > slides.length || mounted[n - 1] !== null) continue;
      const near = () => Math.abs(at.slide - n) === 1;
      whenIdle(() => {
        if (!near() || mounted[n - 1] !== null) return;
        const m = mount(n - 1);
        const draw = () => {
          if (!near() || !m.section.hidden) return;
          // A slide whose code is still loading is drawn once it has come.
          const loading = whenComplete(m.section);
          if (loading !== null) return void loading.then(() => whenIdle(draw));
          // Still hidden, but laid out unseen until a frame has been painted (deck.css): its figures
          // learn their size then, as a slide shown does.
          m.section.dataset.prerender = "";
          try {
            m.view.show(n < at.slide ? slides[n - 1]!.steps.length : 0, false);
          } finally {
            afterPaint(() => delete m.section.dataset.prerender);
          }
        };
        whenIdle(draw);
      });
    }
  }

  /**
   * The deck says it is ready (data-ready, tests wait for it) when what is on screen is complete:
   * while the slide's code or KaTeX for a formula on it is loading, it says it is not.
   */
  function ready(section: HTMLElement): void {
    const pending = whenComplete(section);
    host.dataset.ready = String(pending === null);
    void pending?.then(() => {
      if (mounted[at.slide - 1]?.section === section) ready(section);
    });
  }

  /** Makes a move: a step of this slide tweens (if asked), another slide appears at once. */
  function go(move: Move | null, animate = true, remember = true): void {
    if (move === null) return;
    const changed = move.to.slide !== at.slide;
    // The deck moves (a key, the other window, an embedding page): the contents and dialogs close.
    if (changed || move.to.step !== at.step) chrome.closeDialogs();
    if (changed) chrome.clearMessage();
    if (changed && remember) visited.push(at.slide);
    at = move.to;
    show(at, animate && !changed);
    location_.write(hashOf(at), move.history);
    if (changed) arrived();
  }

  /** A new slide is on screen: say so, and move the focus to its title once it is painted. */
  function arrived(): void {
    const slide = at.slide;
    const heading = mounted[slide - 1]!.section.querySelector<HTMLElement>(".slide-title")!;
    // Off the path from the key to the painted frame (and only if the reader is still there).
    afterPaint(() => {
      if (at.slide !== slide) return;
      chrome.announce(`Slide ${slide} of ${slides.length}: ${slides[slide - 1]!.title}`);
      heading.focus({ preventScroll: true });
    });
  }

  function goBack(): void {
    const last = visited.pop();
    if (last !== undefined) go(moveTo(at, shape, last, 0), false, false);
  }

  /** An address the page did not write: a link, Back or Forward, a typed hash. */
  function visit(hash: string): void {
    // The address changed: whatever it says, the contents and dialogs close on what it shows.
    chrome.closeDialogs();
    const parsed = parseHash(hash, shape.steps);
    const refuse = (text: string) => {
      chrome.message(text);
      if (!shown) show(at, false);
      location_.write(hashOf(at), "replace");
    };
    if (!parsed.ok) return refuse(`${parsed.message} Showing slide ${at.slide} instead.`);
    const { slide, step, params } = parsed.location;
    if (moveTo(at, shape, slide, step) === null) return refuse(`This page shows slide ${options.only} only.`);
    const changed = slide !== at.slide;
    // The link is the state: what it leaves out is the slide's default. A link whose state is
    // refused leaves what is on screen; only a first visit has nothing to leave, and shows the slide.
    const problems = mount(slide - 1)
      .view.restore(params)
      .join(" ");
    if (problems !== "" && shown && changed) return refuse(`${problems} Showing slide ${at.slide} instead.`);
    if (problems === "") chrome.clearMessage();
    else if (shown) chrome.message(`${problems} The slide keeps what it showed.`);
    else chrome.message(`${problems} The slide shows the lecture's example instead.`);
    if (changed && shown) visited.push(at.slide);
    at = { slide, step };
    show(at, false);
    location_.write(hashOf(at), "replace");
    if (changed) arrived();
  }

  function position(): DeckPosition {
    const slide = slides[at.slide - 1]!;
    return {
      slide: at.slide,
      step: at.step,
      slideCount: slides.length,
      stepCount: slide.steps.length,
      title: slide.title,
    };
  }

  function toggleFullscreen(): void {
    if (document.fullscreenElement !== null) {
      void document.exitFullscreen();
      return;
    }
    if (!document.fullscreenEnabled) {
      chrome.message(
        "Full screen is not allowed here: the page that embeds this deck must give its iframe allowfullscreen.",
      );
      return;
    }
    host.requestFullscreen().catch(() => chrome.message("The browser refused full screen."));
  }

  function act(action: DeckAction): void {
    const { first, last } = ends(shape);
    switch (action) {
      case "next":
        return go(nextMove(at, shape));
      case "previous":
        return go(previousMove(at, shape));
      case "first":
        return go(moveTo(at, shape, first, 0));
      case "last":
        return go(moveTo(at, shape, last, 0));
      case "fullscreen":
        return toggleFullscreen();
      case "contents":
      case "close":
        if (action === "close" && ink.active()) return ink.off();
        if (options.only === null) chrome.openContents();
        return;
      case "goto":
        if (options.only === null) chrome.openGoto();
        return;
      case "help":
        return chrome.openHelp();
      case "laser":
        return ink.toggleLaser();
      case "pen":
        return ink.togglePen();
      case "clear":
        return ink.clear();
      case "theme":
        return chrome.announce(`Theme: ${themeName(view.cycleTheme())}.`);
      case "larger":
      case "smaller": {
        const before = view.settings().zoom;
        const zoom = view.zoomBy(action === "larger" ? 1 : -1);
        return chrome.announce(
          zoom === before
            ? `Figure labels are at their ${action === "larger" ? "largest" : "smallest"}, ${formatZoom(zoom)}.`
            : `Figure labels ${formatZoom(zoom)}.`,
        );
      }
      case "presenter":
      case "black":
      case "white":
        return screenKeys.get(action)?.();
    }
  }

  visit(location.hash);
  if (!shown) show(at, false);
  if (view.problem !== null) chrome.message(view.problem);
  // The deck is on screen (tests wait for this), once its formulas are typeset.
  started = true;
  ready(mounted[at.slide - 1]!.section);
  afterPaint(() => buildNeighbours(at.slide));

  return {
    goTo: (slide, step = 0) => go(moveTo(at, shape, slide, step), false),
    step: (k) => go(moveTo(at, shape, at.slide, k)),
    next: () => go(nextMove(at, shape)),
    previous: () => go(previousMove(at, shape)),
    position,
    onChange: (l) => listeners.push(l),
    message: (text) => chrome.message(text),
    address: (slide = at.slide, step = at.step) =>
      formatHash(slide, step, (slide === at.slide ? mount(slide - 1) : mounted[slide - 1])?.view.params() ?? {}),
    apply(hash) {
      // Only the step differs: step there, with its tween, as the other window did.
      const parsed = parseHash(hash, shape.steps);
      const step = parsed.ok && parsed.location.slide === at.slide ? parsed.location.step : null;
      if (step !== null && hashOf({ slide: at.slide, step }) === hash) go(moveTo(at, shape, at.slide, step));
      else visit(hash);
    },
    onAddress: (l) => addressListeners.push(l),
    onScreenKey: (action, handler) => screenKeys.set(action, handler),
  };
}
