/**
 * A slide as a declaration: its title, the lecture's page, named steps, a state schema of typed
 * codecs, and a build function that lays the slide out once and returns its render function of
 * (state, step). The engine owns the state: it restores it from links, writes it back, resets
 * it, refuses bad values with the codec's message, and calls render after every change.
 */
import type { Codec } from "./codecs.js";
import { columns, type ColumnRatio } from "./columns.js";

export type Schema = Record<string, Codec<unknown>>;
export type Values<S extends Schema> = { readonly [K in keyof S]: S[K] extends Codec<infer T> ? T : never };

/** Where a slide is in its steps, asked by name: `step.from("Tangents")`. */
export interface Step<N extends string> {
  /** 0 before the first step, k after the k-th. */
  readonly index: number;
  /** The name of the step shown last, null before the first. */
  readonly name: N | null;
  /** The step named `name` has been reached (it is shown now, or was before this one). */
  from(name: N): boolean;
  /** The step named `name` has not been reached yet. */
  before(name: N): boolean;
  /** The step shown now is the one named `name`. */
  is(name: N): boolean;
}

/** Why render is called, and whether to tween. */
export interface How<S extends Schema> {
  /** Tween from what is shown to the new state (false: jump; prefers-reduced-motion, print, links). */
  animate: boolean;
  /** Milliseconds for a tween: 0 when not animating. */
  ms: number;
  /** "step": only the step changed; "edit": the reader changed the state on this slide;
   * "load": the slide is shown for the first time, or a link or Reset set its state. */
  cause: "step" | "edit" | "load";
  /** The state keys that changed since the last render (all of them on "load"). */
  changed: ReadonlySet<keyof S>;
}

export type Render<S extends Schema, N extends string> = (state: Values<S>, step: Step<N>, how: How<S>) => void;

/** What a slide may ask of the deck while it is built and shown. */
export interface Scene<S extends Schema, N extends string> {
  /** The slide's body, below its title. */
  readonly root: HTMLElement;
  /** The text column of a slide declared with `layout.columns` (asked of any other slide, it throws). */
  readonly text: HTMLElement;
  /** The figure column of a slide declared with `layout.columns` (asked of any other slide, it throws). */
  readonly figure: HTMLElement;
  /** The step names, in order. */
  readonly steps: readonly N[];
  /** The state now. */
  state: () => Values<S>;
  /**
   * Changes the state from the page (a drag, a field, a button): every value is checked by its
   * codec first. Returns null when applied (the slide is rendered and the link updated), else
   * the message of the first refusal, and nothing changes.
   */
  set: (patch: Partial<Values<S>>) => string | null;
  /**
   * set, and when the change is taken, replay: for a change the steps show again from the first
   * (a new knot vector to count, a new t to construct).
   */
  setAndReplay: (patch: Partial<Values<S>>) => string | null;
  /** Say something to screen readers, once. */
  announce: (message: string) => void;
  /** A link to another slide of the deck by its title, at a step, with state parameters. */
  linkTo: (title: string, step?: number, params?: Record<string, string>) => string;
  /** The reader changed the state while the steps play: play them again from the first. */
  replay: () => void;
}

export interface SlideDefinition<S extends Schema, N extends string> {
  title: string;
  /** The lecture's page (or pages) the slide reconstructs; "" for a slide beyond the lecture. */
  pages: string;
  /**
   * The part of the deck this slide opens, if it opens one (the contents head it with this name):
   * the lecture is the first part; "Beyond the lecture" and the exercises come after.
   */
  part?: string;
  /**
   * The ids of the exercises the slide asks, when it is an exercise slide: its section is marked
   * data-exercise, the contents show which are solved, and ?print=solutions prints it.
   */
  exercise?: readonly string[];
  /** Named steps, in order; step 0 is the state before the first of them. */
  steps: readonly N[];
  /** The slide's editable state; every key is kept in the slide's link. */
  state?: S;
  /** How the body is laid out before build. */
  layout?: Layout;
  /**
   * Speaker notes, for whoever teaches this lecture: what the slide shows, what to say while
   * stepping, the question to ask the room and the misconception it answers. Paragraphs are
   * separated by blank lines; $...$ is TeX.
   */
  notes: string;
  build(scene: Scene<S, N>): Render<S, N>;
}

/** A slide's layout, declared: the engine makes it before the slide's build is called. */
export interface Layout {
  /** Two columns, text and figure (scene.text, scene.figure), with these widths. */
  columns?: ColumnRatio;
  /** Smaller type and tighter spacing, for a slide with much to say (the class dense on the body). */
  dense?: boolean;
}

/** The engine's side of a slide: what the deck and the print call. */
export interface Slide {
  readonly title: string;
  readonly pages: string;
  /** The part of the deck this slide opens (see SlideDefinition.part). */
  readonly part: string | undefined;
  /** The exercises it asks, when it is an exercise slide (see SlideDefinition.exercise). */
  readonly exercise: readonly string[] | undefined;
  readonly steps: readonly string[];
  /** The slide has state a reader can edit (it gets a Reset). */
  readonly editable: boolean;
  /** Speaker notes (see SlideDefinition.notes). */
  readonly notes: string;
  mount(root: HTMLElement, env: SlideEnv): MountedSlide;
}

/** What the deck gives a slide it mounts. */
export interface SlideEnv {
  /** Milliseconds a tween takes now (0 with prefers-reduced-motion). */
  duration(): number;
  /** The slide's state changed from the page: the deck updates the link. */
  stateChanged(): void;
  announce(message: string): void;
  linkTo(title: string, step?: number, params?: Record<string, string>): string;
  replay(): void;
}

export interface MountedSlide {
  /** Shows step k; animate: tween from what is on screen. */
  show(step: number, animate: boolean): void;
  /** The state as link parameters; {} when it is the lecture's. */
  params(): Record<string, string>;
  /**
   * Takes the state from a link (what it leaves out is the default). If the link has a value that
   * is refused, nothing changes, and the refusals are returned, each naming the value.
   */
  restore(params: URLSearchParams): string[];
  /** Back to the lecture's state. */
  reset(): void;
  /** The state is the lecture's. */
  isDefault(): boolean;
}

/** The steps as a Step object: names are checked, so a typo fails at once. */
export function stepAt<N extends string>(slide: string, steps: readonly N[], index: number): Step<N> {
  const position = (name: N): number => {
    const i = steps.indexOf(name);
    if (i < 0) throw new Error(`The slide "${slide}" has no step named "${name}".`);
    return i + 1;
  };
  return {
    index,
    name: index === 0 ? null : (steps[index - 1] ?? null),
    from: (name) => index >= position(name),
    before: (name) => index < position(name),
    is: (name) => index === position(name),
  };
}

/**
 * Shows the elements marked with data-from="step name" from that step on (marked `later`
 * before it, `current` at it). A name that is not a step throws.
 */
export function reveal(root: HTMLElement, step: Step<string>): void {
  root.querySelectorAll<HTMLElement>("[data-from]").forEach((el) => {
    const name = el.dataset.from!;
    const later = step.before(name);
    el.classList.toggle("later", later);
    el.setAttribute("aria-hidden", String(later));
    el.classList.toggle("current", step.is(name));
  });
}

export function defineSlide<S extends Schema = Record<never, never>, const N extends string = never>(
  def: SlideDefinition<S, N>,
): Slide {
  const schema = (def.state ?? {}) as S;
  const keys = Object.keys(schema) as (keyof S & string)[];
  const initial = () => Object.fromEntries(keys.map((k) => [k, schema[k]!.initial])) as Values<S>;
  const seen = new Set<string>();
  for (const k of keys) {
    for (const linkKey of schema[k]!.keys(k)) {
      if (seen.has(linkKey)) throw new Error(`The slide "${def.title}" uses the link key "${linkKey}" twice.`);
      seen.add(linkKey);
    }
  }
  return {
    title: def.title,
    pages: def.pages,
    part: def.part,
    exercise: def.exercise,
    steps: def.steps,
    notes: def.notes.trim(),
    editable: keys.length > 0,
    mount(root, env) {
      let state = initial();
      let step = 0;
      let pending = new Set<keyof S>(keys);
      /** A link or Reset replaced the state: the next show is a fresh start, not a step. */
      let reload = true;
      let render: Render<S, N> | null = null;
      const draw = (cause: How<S>["cause"], animate: boolean) => {
        const ms = animate ? env.duration() : 0;
        const at = stepAt(def.title, def.steps, step);
        const fresh = cause === "load" || reload;
        const changed = fresh ? new Set<keyof S>(keys) : pending;
        pending = new Set();
        reload = false;
        render!(state, at, { animate: ms > 0, ms, cause: fresh ? "load" : cause, changed });
        reveal(root, at);
      };
      const apply = (next: Values<S>) => {
        for (const k of keys) if (!schema[k]!.equal(next[k], state[k])) pending.add(k);
        state = next;
      };
      if (def.layout?.dense === true) root.classList.add("dense");
      const ratio = def.layout?.columns;
      const laid = ratio === undefined ? null : columns(root, ratio);
      const column = (which: "text" | "figure") => {
        if (laid === null) throw new Error(`The slide "${def.title}" declares no columns: it has no ${which} column.`);
        return laid[which];
      };
      const scene: Scene<S, N> = {
        root,
        get text() {
          return column("text");
        },
        get figure() {
          return column("figure");
        },
        steps: def.steps,
        state: () => state,
        set(patch) {
          const next: Record<string, unknown> = { ...state };
          for (const [k, v] of Object.entries(patch)) {
            const codec = schema[k];
            if (codec === undefined) throw new Error(`The slide "${def.title}" has no state "${k}".`);
            const checked = codec.check(v);
            if (!checked.ok) return checked.message;
            next[k] = checked.value;
          }
          apply(next as Values<S>);
          if (pending.size === 0 || render === null) return null;
          draw("edit", false);
          env.stateChanged();
          return null;
        },
        setAndReplay(patch) {
          const problem = scene.set(patch);
          if (problem === null) env.replay();
          return problem;
        },
        announce: (m) => env.announce(m),
        linkTo: (title, s, params) => env.linkTo(title, s, params),
        replay: () => env.replay(),
      };
      render = def.build(scene);
      return {
        show(k, animate) {
          step = k;
          draw("step", animate);
        },
        params() {
          const out: Record<string, string> = {};
          for (const k of keys) {
            if (!schema[k]!.equal(state[k], schema[k]!.initial)) Object.assign(out, schema[k]!.encode(state[k], k));
          }
          return out;
        },
        restore(params) {
          const next: Record<string, unknown> = { ...state };
          const problems: string[] = [];
          for (const k of keys) {
            const decoded = schema[k]!.decode(params, k);
            if (decoded === undefined) next[k] = schema[k]!.initial;
            else if (decoded.ok) next[k] = decoded.value;
            else problems.push(decoded.message);
          }
          // All or nothing: a link with any value refused leaves the state as it was.
          if (problems.length > 0) return problems;
          apply(next as Values<S>);
          reload = true;
          return [];
        },
        reset() {
          apply(initial());
          draw("load", false);
          env.stateChanged();
        },
        isDefault: () => keys.every((k) => schema[k]!.equal(state[k], schema[k]!.initial)),
      };
    },
  };
}
