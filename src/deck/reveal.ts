/**
 * reveal.js's postMessage format, so a host page written for reveal.js can drive the deck. The
 * host sends JSON strings, `'{"method":"slide","args":[2,0,1]}'`; the deck answers a getter with
 * `'{"namespace":"reveal","eventName":"callback","method":"getIndices","result":{...},"state":{...}}'`,
 * and, when asked for (`?postMessageEvents=true` in the deck's address, as reveal.js reads it, or
 * `{"method":"configure","args":[{"postMessageEvents":true}]}`), tells every change as reveal.js
 * does: `ready`, `slidechanged`, `fragmentshown`, `fragmenthidden`.
 *
 * The mapping: the deck's slides are reveal's horizontal slides (h = slide − 1), each with one
 * vertical slide (v = 0), and a slide's steps are its fragments (f = step − 1: −1 before the first
 * step, as reveal.js says when no fragment is shown; no f on a slide without steps). Reveal's
 * slide(h, v, f) clamps h and f into range, as reveal.js does. Pure except `revealMessages`.
 */
import type { Deck, DeckPosition } from "./deck.js";

/** reveal.js's indices of a position: getIndices(). */
export interface RevealIndices {
  h: number;
  v: number;
  f?: number;
}

/** reveal.js's state: getState(), and the `state` of every message. */
export interface RevealState {
  indexh: number;
  indexv: number;
  indexf?: number;
  paused: boolean;
  overview: boolean;
}

export function indicesOf(p: DeckPosition): RevealIndices {
  return p.stepCount > 0 ? { h: p.slide - 1, v: 0, f: p.step - 1 } : { h: p.slide - 1, v: 0 };
}

export function stateOf(p: DeckPosition): RevealState {
  const i = indicesOf(p);
  return {
    indexh: i.h,
    indexv: i.v,
    ...(i.f === undefined ? {} : { indexf: i.f }),
    paused: false,
    overview: false,
  };
}

/** The deck's slide (1-based) for reveal's h, clamped into range as reveal.js clamps it. */
export function slideOf(h: unknown, p: DeckPosition): number {
  const n = typeof h === "number" && Number.isFinite(h) ? Math.trunc(h) : p.slide - 1;
  return Math.min(p.slideCount, Math.max(1, n + 1));
}

/** The step for reveal's f: none (or −1) is step 0; the deck clamps it to the slide's last step. */
export function stepOf(f: unknown): number {
  if (typeof f !== "number" || !Number.isFinite(f)) return 0;
  return Math.max(0, Math.trunc(f) + 1);
}

/** The methods the deck takes in reveal's format (the rest of reveal's API is not offered). */
export const REVEAL_METHODS = [
  "slide",
  "next",
  "prev",
  "navigateNext",
  "navigatePrev",
  "left",
  "right",
  "navigateLeft",
  "navigateRight",
  "up",
  "down",
  "getIndices",
  "getTotalSlides",
  "getState",
  "setState",
  "isFirstSlide",
  "isLastSlide",
  "getProgress",
  "isReady",
  "configure",
] as const;
export type RevealMethod = (typeof REVEAL_METHODS)[number];

/** A message in reveal's format, read; null when it is not one (the deck's own format, or anything else). */
export function readRevealMessage(data: unknown): { method: string; args: unknown[] } | null {
  if (typeof data !== "string" || data.length > 10_000) return null;
  if (!data.startsWith("{") || !data.endsWith("}")) return null;
  let parsed: unknown;
  try {
    parsed = JSON.parse(data);
  } catch {
    return null;
  }
  if (parsed === null || typeof parsed !== "object") return null;
  const { method, args } = parsed as { method?: unknown; args?: unknown };
  if (typeof method !== "string") return null;
  return { method, args: Array.isArray(args) ? (args as unknown[]) : [] };
}

/** What a call does to the deck, and what it answers. */
export interface RevealCall {
  /** The value a getter returns (undefined for a command). */
  result: unknown;
  /** The call was a getter: its answer is posted even when events are off. */
  getter: boolean;
}

/**
 * Applies one reveal.js call to the deck; null when the method is not offered. `events` is the
 * switch that configure({ postMessageEvents }) turns.
 */
export function callReveal(
  deck: Deck,
  method: string,
  args: readonly unknown[],
  events: { on: boolean },
): RevealCall | null {
  if (!(REVEAL_METHODS as readonly string[]).includes(method)) return null;
  const p = deck.position();
  const command = (): RevealCall => ({ result: undefined, getter: false });
  const getter = (result: unknown): RevealCall => ({ result, getter: true });
  // slide(h) to the slide on screen, without f, keeps its step (reveal.js keeps its fragments).
  const goSlide = (slide: number, f: unknown) => {
    if (slide === p.slide && (f === undefined || f === null)) return;
    deck.goTo(slide, stepOf(f));
  };
  /** reveal.js's left/right pass the fragments first, unless asked { skipFragments: true }. */
  const skip = (args[0] as { skipFragments?: unknown } | undefined)?.skipFragments === true;
  switch (method as RevealMethod) {
    case "slide":
      goSlide(slideOf(args[0], p), args[2]);
      return command();
    case "next":
    case "navigateNext":
      deck.next();
      return command();
    case "prev":
    case "navigatePrev":
      deck.previous();
      return command();
    case "right":
    case "navigateRight":
      if (!skip) deck.next();
      else if (p.slide < p.slideCount) deck.goTo(p.slide + 1, 0);
      return command();
    case "left":
    case "navigateLeft":
      // To the previous slide as reveal.js shows it, its fragments shown: its last step.
      if (!skip) deck.previous();
      else if (p.slide > 1) deck.goTo(p.slide - 1, Number.MAX_SAFE_INTEGER);
      return command();
    case "up":
    case "down":
      // One vertical slide per slide: nothing above or below.
      return command();
    case "getIndices":
      return getter(indicesOf(p));
    case "getTotalSlides":
      return getter(p.slideCount);
    case "getState":
      return getter(stateOf(p));
    case "setState": {
      const s = (args[0] ?? {}) as { indexh?: unknown; indexf?: unknown };
      goSlide(slideOf(s.indexh, p), s.indexf);
      return command();
    }
    case "isFirstSlide":
      return getter(p.slide === 1);
    case "isLastSlide":
      return getter(p.slide === p.slideCount);
    case "getProgress": {
      // reveal.js: the share of the deck passed, slides and fragments counted; here slides and steps.
      const within = p.stepCount > 0 ? p.step / (p.stepCount + 1) : 0;
      return getter(p.slideCount <= 1 ? 1 : Math.min(1, (p.slide - 1 + within) / (p.slideCount - 1)));
    }
    case "isReady":
      return getter(true);
    case "configure": {
      const o = (args[0] ?? {}) as { postMessageEvents?: unknown };
      if (typeof o.postMessageEvents === "boolean") events.on = o.postMessageEvents;
      return command();
    }
  }
}

/** reveal.js's event for a move from `before` to `after`; null when nothing moved. */
export function revealEvent(before: DeckPosition, after: DeckPosition): string | null {
  if (after.slide !== before.slide) return "slidechanged";
  if (after.step > before.step) return "fragmentshown";
  if (after.step < before.step) return "fragmenthidden";
  return null;
}

/**
 * Listens for reveal.js messages from the host (`accept` says which origins may drive the deck) and
 * posts reveal.js's answers and events to `post`. Events are off unless the deck's address says
 * postMessageEvents=true, or the host configures them.
 */
export function revealMessages(
  deck: Deck,
  o: {
    accept: (e: MessageEvent) => boolean;
    post: (target: MessageEventSource | null, message: string, origin: string | null) => void;
    eventsAtStart: boolean;
  },
): void {
  const events = { on: o.eventsAtStart };
  const message = (eventName: string, extra: object = {}) =>
    JSON.stringify({ namespace: "reveal", eventName, state: stateOf(deck.position()), ...extra });
  let last = deck.position();
  deck.onChange((p) => {
    const name = revealEvent(last, p);
    last = p;
    if (name !== null && events.on) {
      const i = indicesOf(p);
      o.post(null, message(name, name === "slidechanged" ? { indexh: i.h, indexv: i.v } : {}), null);
    }
  });
  window.addEventListener("message", (e: MessageEvent) => {
    const call = readRevealMessage(e.data);
    if (call === null || !o.accept(e)) return;
    const done = callReveal(deck, call.method, call.args, events);
    if (done === null) return;
    if (done.getter || events.on) {
      o.post(e.source, message("callback", { method: call.method, result: done.result }), e.origin);
    }
  });
  if (events.on) o.post(null, message("ready", { indexh: indicesOf(last).h, indexv: 0 }), null);
}
