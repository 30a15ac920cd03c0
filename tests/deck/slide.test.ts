import { describe, expect, it } from "vitest";
import { knotVector, number, points } from "../../src/deck/codecs.js";
import { defineSlide, type SlideEnv } from "../../src/deck/slide.js";

/** A slide body with nothing to reveal: the state machine needs no DOM. */
const root = { querySelectorAll: () => [] } as unknown as HTMLElement;
const env = (log: string[]): SlideEnv => ({
  duration: () => 600,
  stateChanged: () => log.push("link"),
  announce: () => undefined,
  linkTo: () => "#",
  replay: () => undefined,
});

function demo() {
  const renders: { t: number; step: number; cause: string; changed: string[]; ms: number }[] = [];
  let set: ((patch: { t?: number }) => string | null) | null = null;
  const slide = defineSlide({
    title: "Demo",
    pages: "0",
    steps: ["One", "Two"],
    state: {
      t: number({ what: "t", initial: 1, min: 0, max: 4 }),
      p: points({ what: "the points", initial: [[1, 1]], box: { x: [0, 2], y: [0, 2] } }),
    },
    build(scene) {
      set = scene.set;
      return (state, step, how) =>
        renders.push({
          t: state.t,
          step: step.index,
          cause: how.cause,
          changed: [...how.changed] as string[],
          ms: how.ms,
        });
    },
  });
  const log: string[] = [];
  const view = slide.mount(root, env(log));
  return { slide, view, renders, log, set: (p: { t?: number }) => set!(p) };
}

describe("a declared slide", () => {
  it("is editable when it has state, and renders from (state, step) with the cause of each render", () => {
    const { slide, view, renders } = demo();
    expect(slide.editable).toBe(true);
    view.show(0, false);
    view.show(1, true);
    expect(renders).toEqual([
      { t: 1, step: 0, cause: "load", changed: ["t", "p"], ms: 0 },
      { t: 1, step: 1, cause: "step", changed: [], ms: 600 },
    ]);
  });
  it("checks a change from the page with its codec, renders it and asks for the link to be written", () => {
    const { view, renders, log, set } = demo();
    view.show(2, false);
    expect(set({ t: 3 })).toBeNull();
    expect(renders.at(-1)).toEqual({ t: 3, step: 2, cause: "edit", changed: ["t"], ms: 0 });
    expect(view.params()).toEqual({ t: "3" });
    expect(log).toEqual(["link"]);
    expect(set({ t: 9 })).toBe("must be a number from 0 to 4.");
    expect(renders.at(-1)!.t).toBe(3);
  });
  it("restores a link (what it leaves out is the default) and keeps what it refuses as it was", () => {
    const { view, renders } = demo();
    expect(view.restore(new URLSearchParams("t=1/2&p=1.5,0.5"))).toBeNull();
    view.show(0, false);
    expect(renders.at(-1)).toMatchObject({ t: 0.5, cause: "load" });
    expect(view.params()).toEqual({ t: "1/2", p: "1.5,0.5" });
    expect(view.restore(new URLSearchParams("t=oops"))).toBe(
      'T in this link ("oops") is not a number. The slide keeps what it showed.',
    );
    expect(view.params()).toEqual({ t: "1/2" });
    expect(view.isDefault()).toBe(false);
    view.reset();
    expect([view.isDefault(), view.params()]).toEqual([true, {}]);
  });
  it("refuses a schema that uses one link key twice (a knot vector named knots also writes degree)", () => {
    expect(() =>
      defineSlide({
        title: "Twice",
        pages: "0",
        steps: [],
        state: {
          knots: knotVector({ initial: { knots: [0, 1], degree: 1 } }),
          degree: number({ what: "the degree", initial: 1, min: 1, max: 3 }),
        },
        build: () => () => undefined,
      }),
    ).toThrow('The slide "Twice" uses the link key "degree" twice.');
  });
});
