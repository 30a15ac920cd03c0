import { afterEach, describe, expect, it, vi } from "vitest";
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
    notes: "A demonstration.",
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
  it("restores a link (what it leaves out is the default); a link with a refused value changes nothing", () => {
    const { view, renders } = demo();
    expect(view.restore(new URLSearchParams("t=1/2&p=1.5,0.5"))).toEqual([]);
    view.show(0, false);
    expect(renders.at(-1)).toMatchObject({ t: 0.5, cause: "load" });
    expect(view.params()).toEqual({ t: "1/2", p: "1.5,0.5" });
    expect(view.restore(new URLSearchParams("t=oops&p=1,1"))).toEqual(['T in this link ("oops") is not a number.']);
    expect(view.params()).toEqual({ t: "1/2", p: "1.5,0.5" });
    expect(view.isDefault()).toBe(false);
    view.reset();
    expect([view.isDefault(), view.params()]).toEqual([true, {}]);
  });
  it("refuses a schema that uses one link key twice (a knot vector named knots also writes degree)", () => {
    expect(() =>
      defineSlide({
        title: "Twice",
        pages: "0",
        notes: "A slide that cannot be.",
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

/** Just enough of the DOM for a slide's layout: elements with a class and children. */
class FakeElement {
  className = "";
  readonly children: FakeElement[] = [];
  readonly classList = { add: (c: string) => (this.className = this.className === "" ? c : `${this.className} ${c}`) };
  constructor(readonly tagName: string) {}
  append(...elements: FakeElement[]): void {
    this.children.push(...elements);
  }
  querySelectorAll(): FakeElement[] {
    return [];
  }
}

describe("a declared slide's layout", () => {
  afterEach(() => vi.unstubAllGlobals());
  const mount = (def: Parameters<typeof defineSlide>[0], log: string[] = []) => {
    vi.stubGlobal("document", { createElement: (tag: string) => new FakeElement(tag) });
    const body = new FakeElement("div");
    const view = defineSlide(def).mount(body as unknown as HTMLElement, {
      ...env(log),
      replay: () => log.push("replay"),
    });
    return { body, view };
  };

  it("is made before build: the columns it declares, as scene.text and scene.figure, and dense", () => {
    let seen: { text: unknown; figure: unknown } | null = null;
    const { body } = mount({
      title: "Laid out",
      pages: "0",
      notes: "Notes.",
      steps: [],
      layout: { columns: "figure", dense: true },
      build({ text, figure }) {
        seen = { text, figure };
        return () => undefined;
      },
    });
    expect(body.className).toBe("dense");
    expect(body.children.map((c) => c.className)).toEqual(["columns columns-figure"]);
    const [text, figure] = body.children[0]!.children;
    expect([text!.className, figure!.className]).toEqual(["column-text", "column-figure"]);
    expect(seen).toEqual({ text, figure });
  });
  it("has no columns it does not declare: asking for one throws, and the body is left as it is", () => {
    let body: FakeElement | null = null;
    expect(() => {
      body = mount({
        title: "Plain",
        pages: "0",
        notes: "Notes.",
        steps: [],
        build:
          ({ figure }) =>
          () =>
            figure.append(),
      }).body;
    }).toThrow('The slide "Plain" declares no columns: it has no figure column.');
    expect(body).toBeNull();
    const plain = mount({ title: "Plain", pages: "0", notes: "Notes.", steps: [], build: () => () => undefined }).body;
    expect([plain.className, plain.children]).toEqual(["", []]);
  });
  it("setAndReplay replays the steps after a change that is taken, and not after a refusal", () => {
    const log: string[] = [];
    let scene: { setAndReplay: (patch: { t?: number }) => string | null } | null = null;
    const { view } = mount(
      {
        title: "Replayed",
        pages: "0",
        notes: "Notes.",
        steps: ["One"],
        state: { t: number({ what: "t", initial: 1, min: 0, max: 4 }) },
        build(s) {
          scene = s;
          return () => undefined;
        },
      },
      log,
    );
    view.show(1, false);
    expect(scene!.setAndReplay({ t: 3 })).toBeNull();
    expect(log).toEqual(["link", "replay"]);
    expect(scene!.setAndReplay({ t: 9 })).toBe("must be a number from 0 to 4.");
    expect(log).toEqual(["link", "replay"]);
    expect(view.params()).toEqual({ t: "3" });
  });
});
