/**
 * Slides whose code loads when it is first needed. The deck knows every slide's title, steps and
 * part from the start (a catalog the build writes: vite.config.ts), so the contents, the address
 * and the step controls work at once; a slide's figures and text come with its code, which the
 * deck asks for before it shows the slide (main.ts), in idle time after the first paint, or, at
 * the latest, when it is mounted: then it is built in place as soon as the code is there.
 */
import { pendingUntil } from "./pending.js";
import type { MountedSlide, Slide, SlideEnv } from "./slide.js";

/** What the deck knows of a slide before its code has loaded: all but its notes and its code. */
export type SlideInfo = Omit<Slide, "mount" | "notes">;

export interface LazySlide extends Slide {
  /** Loads the slide's code (once; a second call waits for the first). */
  load(): Promise<void>;
  /** The code has loaded: mount builds the slide at once. */
  readonly loaded: boolean;
}

/** A slide from the catalog, its code loaded by `load`. */
export function lazySlide(info: SlideInfo, load: () => Promise<Slide>): LazySlide {
  let real: Slide | null = null;
  let loading: Promise<Slide> | null = null;
  const get = () =>
    (loading ??= load().then(
      (slide) => {
        if (slide.title !== info.title || slide.steps.join("\n") !== info.steps.join("\n"))
          throw new Error(`The slide "${info.title}" is not the one the catalog names: build the deck again.`);
        real = slide;
        return slide;
      },
      (error: unknown) => {
        // Not loaded (the network): a later call tries again.
        loading = null;
        throw error;
      },
    ));
  return {
    ...info,
    // The notes come with the code (the presenter and the notes print load every slide first).
    get notes() {
      return real?.notes ?? "";
    },
    get loaded() {
      return real !== null;
    },
    load: () => get().then(() => undefined),
    mount(root, env) {
      if (real !== null) return real.mount(root, env);
      return mountLater(root, env, get());
    },
  };
}

/** A slide whose code comes with the page (the first slide; every slide on the dev server). */
export function loadedSlide(slide: Slide): LazySlide {
  return {
    ...slide,
    notes: slide.notes,
    mount: (root, env) => slide.mount(root, env),
    loaded: true,
    load: async () => {},
  };
}

/** Loads the code of every slide. */
export async function loadAll(slides: readonly LazySlide[]): Promise<void> {
  await Promise.all(slides.map((s) => s.load()));
}

/**
 * The slide, mounted before its code is there: what the deck asks of it (a step, a link's state)
 * is kept, and given to the slide once it is built.
 */
function mountLater(root: HTMLElement, env: SlideEnv, code: Promise<Slide>): MountedSlide {
  let view: MountedSlide | null = null;
  let step: number | null = null;
  let params = new URLSearchParams();
  const built = code.then(
    (slide) => {
      view = slide.mount(root, env);
      // A link's state the slide refuses leaves the lecture's example.
      if (view.restore(params).length > 0) view.reset();
      if (step !== null) view.show(step, false);
    },
    () => {
      const p = document.createElement("p");
      p.className = "slide-missing";
      p.textContent = "This slide could not be loaded: check the connection, then reload the page.";
      root.append(p);
    },
  );
  pendingUntil(root, built);
  return {
    show(k, animate) {
      step = k;
      view?.show(k, animate);
    },
    params: () => view?.params() ?? Object.fromEntries(params),
    restore(p) {
      if (view !== null) return view.restore(p);
      params = new URLSearchParams(p);
      return [];
    },
    reset() {
      if (view !== null) view.reset();
      else params = new URLSearchParams();
    },
    isDefault: () => view?.isDefault() ?? params.size === 0,
  };
}
