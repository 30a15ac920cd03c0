import { describe, expect, it } from "vitest";
import type { Deck, DeckPosition } from "../../src/deck/deck.js";
import {
  callReveal,
  indicesOf,
  readRevealMessage,
  revealEvent,
  slideOf,
  stateOf,
  stepOf,
} from "../../src/deck/reveal.js";

const at = (slide: number, step: number, stepCount: number, slideCount = 40): DeckPosition => ({
  slide,
  step,
  stepCount,
  slideCount,
  title: "",
});

/** A deck that records what it is asked, with `steps` steps on every slide (clamped as the deck clamps). */
function fakeDeck(start: DeckPosition, steps = 4): Deck & { calls: string[] } {
  let p = start;
  const calls: string[] = [];
  const deck = {
    calls,
    goTo(slide: number, step = 0) {
      calls.push(`goTo ${slide} ${step}`);
      p = at(slide, Math.min(step, steps), steps, p.slideCount);
    },
    step(k: number) {
      calls.push(`step ${k}`);
    },
    next: () => calls.push("next"),
    previous: () => calls.push("previous"),
    position: () => p,
  };
  return deck as unknown as Deck & { calls: string[] };
}

describe("reveal.js's indices of a position", () => {
  it("are h = slide − 1, v = 0, and f = step − 1 on a slide with steps (−1 before the first step)", () => {
    expect(indicesOf(at(3, 0, 4))).toEqual({ h: 2, v: 0, f: -1 });
    expect(indicesOf(at(3, 2, 4))).toEqual({ h: 2, v: 0, f: 1 });
  });
  it("have no f on a slide without steps, as reveal.js has none on a slide without fragments", () => {
    expect(indicesOf(at(1, 0, 0))).toEqual({ h: 0, v: 0 });
    expect(stateOf(at(1, 0, 0))).toEqual({ indexh: 0, indexv: 0, paused: false, overview: false });
    expect(stateOf(at(5, 1, 2))).toEqual({ indexh: 4, indexv: 0, indexf: 0, paused: false, overview: false });
  });
  it("clamp h into the deck, and read a missing or negative f as step 0", () => {
    expect(slideOf(-3, at(2, 0, 0))).toBe(1);
    expect(slideOf(99, at(2, 0, 0))).toBe(40);
    expect(slideOf("x", at(7, 0, 0))).toBe(7);
    expect([stepOf(undefined), stepOf(-1), stepOf(0), stepOf(2.7), stepOf(Number.NaN)]).toEqual([0, 0, 1, 3, 0]);
  });
});

describe("reading a message in reveal.js's format", () => {
  it("takes a JSON string with a method, and args when it has them", () => {
    expect(readRevealMessage('{"method":"slide","args":[2,0,1]}')).toEqual({ method: "slide", args: [2, 0, 1] });
    expect(readRevealMessage('{"method":"next"}')).toEqual({ method: "next", args: [] });
  });
  it("leaves anything else alone: objects (the deck's own format), broken JSON, no method", () => {
    expect(readRevealMessage({ method: "next" })).toBeNull();
    expect(readRevealMessage("{nope}")).toBeNull();
    expect(readRevealMessage('{"args":[1]}')).toBeNull();
    expect(readRevealMessage("next")).toBeNull();
    expect(readRevealMessage(`{"method":"next","pad":"${"x".repeat(20_000)}"}`)).toBeNull();
  });
});

describe("a reveal.js call", () => {
  it("slide(h, v, f) goes to slide h + 1 at step f + 1; next and prev step as the deck's keys do", () => {
    const deck = fakeDeck(at(1, 0, 0));
    const events = { on: false };
    callReveal(deck, "slide", [2, 0, 1], events);
    callReveal(deck, "slide", [5], events);
    callReveal(deck, "next", [], events);
    callReveal(deck, "prev", [], events);
    expect(deck.calls).toEqual(["goTo 3 2", "goTo 6 0", "next", "previous"]);
  });
  it("left and right pass the steps first, as reveal.js passes fragments; with skipFragments they change slide", () => {
    const deck = fakeDeck(at(3, 1, 4));
    const events = { on: false };
    callReveal(deck, "right", [], events);
    callReveal(deck, "left", [], events);
    callReveal(deck, "navigateRight", [{ skipFragments: true }], events);
    callReveal(deck, "left", [{ skipFragments: true }], events);
    expect(deck.calls).toEqual(["next", "previous", "goTo 4 0", `goTo 3 ${Number.MAX_SAFE_INTEGER}`]);
  });
  it("slide(h) to the slide on screen without f keeps the step", () => {
    const deck = fakeDeck(at(3, 2, 4));
    callReveal(deck, "slide", [2], { on: false });
    callReveal(deck, "slide", [2, 0, 0], { on: false });
    expect(deck.calls).toEqual(["goTo 3 1"]);
  });
  it("answers the getters, and only those, with a result", () => {
    const deck = fakeDeck(at(4, 2, 3, 46));
    const events = { on: false };
    expect(callReveal(deck, "getIndices", [], events)).toEqual({ result: { h: 3, v: 0, f: 1 }, getter: true });
    expect(callReveal(deck, "getTotalSlides", [], events)).toEqual({ result: 46, getter: true });
    expect(callReveal(deck, "isFirstSlide", [], events)?.result).toBe(false);
    expect(callReveal(deck, "next", [], events)).toEqual({ result: undefined, getter: false });
  });
  it("offers no method beyond its list (reveal's addKeyBinding, or anything else, does nothing)", () => {
    const deck = fakeDeck(at(1, 0, 0));
    expect(callReveal(deck, "addKeyBinding", [{ keyCode: 1 }], { on: false })).toBeNull();
    expect(callReveal(deck, "constructor", [], { on: false })).toBeNull();
    expect(deck.calls).toEqual([]);
  });
  it("configure({ postMessageEvents }) turns the events on and off", () => {
    const events = { on: false };
    callReveal(fakeDeck(at(1, 0, 0)), "configure", [{ postMessageEvents: true }], events);
    expect(events.on).toBe(true);
    callReveal(fakeDeck(at(1, 0, 0)), "configure", [{ postMessageEvents: false }], events);
    expect(events.on).toBe(false);
  });
});

describe("reveal.js's event for a move", () => {
  it("is slidechanged for a new slide, fragmentshown for a step on, fragmenthidden for a step back", () => {
    expect(revealEvent(at(2, 3, 4), at(3, 0, 1))).toBe("slidechanged");
    expect(revealEvent(at(2, 1, 4), at(2, 2, 4))).toBe("fragmentshown");
    expect(revealEvent(at(2, 2, 4), at(2, 1, 4))).toBe("fragmenthidden");
    expect(revealEvent(at(2, 2, 4), at(2, 2, 4))).toBeNull();
  });
});
