/**
 * What every figure element shares: a shadow root (the host page's CSS cannot reach in; the deck's
 * figure styles and themes are adopted into it, themed through CSS custom properties), the
 * attributes read at the boundary (parse.ts) into the last valid state, a message line for a value
 * refused (the figure keeps the last valid state), optional step controls, and the events `change`
 * (the state, after a drag) and `stepchange` (the step, after a step).
 *
 * A subclass declares its defaults, its step names for a state, and a figure: built into an empty
 * host for a state, then drawn at a step (build again when the state's shape changes).
 */
import type { Spline } from "../kernel/index.js";
import { greville } from "../kernel/index.js";
import { MAX_POINTS, readDegree, readKnots, readPoints, readSpline, readStep, readT, writePoints } from "./parse.js";
import { sheet } from "./styles.js";

/** The state an element shows: its spline (points may be the element's own), t, and the step. */
export interface ElementState {
  spline: Spline;
  /** The points were given by the page (else the element made its own over the Greville abscissae). */
  given: boolean;
  t: number;
  step: number;
}

export interface Figure {
  /**
   * Draws the figure at `step` (the state's own step), without building it again; `moved` is the
   * control point a drag just moved (the rest is as drawn last), for a figure that redraws only what it moves.
   */
  draw(state: ElementState, moved?: number): void;
}

export const ATTRIBUTES = ["knots", "degree", "points", "t", "step", "steps", "theme"] as const;

/** The themes an element takes (without the attribute: the reader's system, light or dark). */
const THEMES: readonly string[] = ["light", "dark", "contrast"];

/** The lecture's knot vector O = [0,0,0,2,4,4,4], degree 3: what an element without attributes shows. */
const DEFAULT = { knots: [0, 0, 0, 2, 4, 4, 4], degree: 3 };

/** Control points of the element's own, one over each Greville abscissa, up and down in turn. */
export function ownPoints(knots: readonly number[], degree: number): number[][] {
  const xi = greville(knots, degree);
  const a = knots[0]!;
  const b = knots[knots.length - 1]!;
  const span = b - a;
  const heights = [0.2, 0.75, 0.95, 0.4, 0.85, 0.3, 0.65];
  return xi.map((x, i) => [((x - a) / span) * 8, 0.5 + 3 * heights[i % heights.length]!]);
}

export abstract class SplineElement extends HTMLElement {
  static get observedAttributes(): readonly string[] {
    return ATTRIBUTES;
  }

  protected readonly shadow: ShadowRoot;
  private readonly figureHost: HTMLDivElement;
  private readonly message: HTMLParagraphElement;
  private readonly caption: HTMLParagraphElement;
  private readonly controls: HTMLDivElement;
  private readonly stepLabel: HTMLSpanElement;
  private readonly back: HTMLButtonElement;
  private readonly forward: HTMLButtonElement;
  private state: ElementState | null = null;
  private figure: Figure | null = null;
  /** The shape the figure was built for (its knots and degree, or what else asks a rebuild). */
  private builtFor = "";
  private queued = false;
  /** The element itself wrote the points attribute (after a drag): nothing to read again. */
  private writing = false;
  /** The points attribute as the element last wrote it (after a drag); null when the page wrote it. */
  private written: string | null = null;

  constructor() {
    super();
    this.shadow = this.attachShadow({ mode: "open" });
    const css = sheet();
    if (typeof css === "string") {
      const style = document.createElement("style");
      style.textContent = css;
      this.shadow.append(style);
    } else this.shadow.adoptedStyleSheets = [css];
    const frame = document.createElement("div");
    frame.className = "element";
    frame.setAttribute("part", "frame");
    this.figureHost = document.createElement("div");
    this.figureHost.className = "element-figure";
    this.caption = document.createElement("p");
    this.caption.className = "element-caption";
    this.caption.setAttribute("part", "caption");
    this.caption.setAttribute("aria-live", "polite");
    this.message = document.createElement("p");
    this.message.className = "element-message";
    this.message.setAttribute("role", "status");
    this.message.hidden = true;
    this.controls = document.createElement("div");
    this.controls.className = "element-steps";
    this.controls.setAttribute("part", "steps");
    this.back = button("◀ Back", () => this.go(-1));
    this.forward = button("Next ▶", () => this.go(1));
    this.stepLabel = document.createElement("span");
    this.stepLabel.className = "element-step";
    this.controls.append(this.back, this.stepLabel, this.forward);
    this.controls.hidden = true;
    frame.append(this.figureHost, this.caption, this.controls, this.message);
    this.shadow.append(frame);
  }

  /** The knot vector and degree without attributes. */
  protected defaults(): { knots: readonly number[]; degree: number } {
    return DEFAULT;
  }
  /** The default t (the middle of the domain, or where the element likes it). */
  protected defaultT(spline: Spline): number {
    const a = spline.knots[0]!;
    const b = spline.knots[spline.knots.length - 1]!;
    return a + (b - a) * 0.4;
  }
  /** The names of the steps for a spline (none: the element has no steps). */
  protected abstract stepNames(spline: Spline, t: number): readonly string[];
  /** Builds the figure into an empty host. */
  protected abstract build(host: HTMLElement, state: ElementState): Figure;
  /** A key for what the figure was built for: a new key builds it again. Default: the spline's knots, degree, box. */
  protected shapeOf(state: ElementState): string {
    return JSON.stringify([state.spline.knots, state.spline.degree, state.given ? state.spline.points : null]);
  }
  /** The caption under the figure for a state (what it shows in words). */
  protected abstract describe(state: ElementState): string;
  /** A further rule on the spline and t (an insertion needs t inside, of multiplicity below D): a message, or null. */
  protected refine(_spline: Spline, _t: number): string | null {
    return null;
  }
  /** Does the element draw control points (then points may be given, and are dragged)? */
  protected usesPoints(): boolean {
    return true;
  }

  connectedCallback(): void {
    this.read();
  }

  attributeChangedCallback(): void {
    if (this.writing || !this.isConnected) return;
    if (this.queued) return;
    this.queued = true;
    queueMicrotask(() => {
      this.queued = false;
      this.read();
    });
  }

  /** The state shown: the spline, t and the step (null before the first valid one). */
  get value(): { knots: number[]; degree: number; points: number[][]; t: number; step: number } | null {
    const s = this.state;
    if (s === null) return null;
    return {
      knots: [...s.spline.knots],
      degree: s.spline.degree,
      points: s.spline.points.map((p) => [...p]),
      t: s.t,
      step: s.step,
    };
  }

  /** The number of steps after step 0. */
  get steps(): number {
    return this.state === null ? 0 : this.stepNames(this.state.spline, this.state.t).length;
  }

  /** Reads every attribute; takes the state only when all are valid, else says why and keeps the last. */
  private read(): void {
    const refuse = (message: string) => {
      // Nothing valid yet: the lecture's example, so that there is a figure to keep.
      if (this.state === null) this.show(this.fallback());
      this.message.textContent = `${message} The figure shows the last valid values.`;
      this.message.hidden = false;
    };
    const theme = this.getAttribute("theme");
    if (theme !== null && !THEMES.includes(theme)) {
      return refuse(`The theme "${theme.slice(0, 20)}" is not one of the figures': light, dark or contrast.`);
    }
    const d = this.defaults();
    const degree = readDegree(this.getAttribute("degree"), d.degree);
    if (!degree.ok) return refuse(degree.message);
    const knots = readKnots(this.getAttribute("knots"), degree.value, d.knots);
    if (!knots.ok) return refuse(knots.message);
    const count = knots.value.length - degree.value + 1;
    if (count > MAX_POINTS)
      return refuse(`That knot vector needs ${count} points; an element draws at most ${MAX_POINTS}.`);
    let points: number[][];
    let given = false;
    if (this.usesPoints()) {
      const text = this.getAttribute("points");
      if (text !== null && text !== this.written) this.written = null;
      let read = readPoints(text, count);
      // Points the element wrote after a drag, for the knots of then: a new knot vector that needs
      // another number of points takes points of its own, and the attribute goes.
      if (!read.ok && text !== null && text === this.written) {
        this.writing = true;
        this.removeAttribute("points");
        this.writing = false;
        this.written = null;
        read = readPoints(null, count);
      }
      if (!read.ok) return refuse(read.message);
      if (read.value !== null && read.value.some((p) => p.length !== 2)) {
        return refuse('Give each control point as two numbers x,y, for example points="0,1 2,3 4,1".');
      }
      given = read.value !== null;
      points = read.value ?? ownPoints(knots.value, degree.value);
    } else points = ownPoints(knots.value, degree.value);
    const spline = readSpline(degree.value, knots.value, points);
    if (!spline.ok) return refuse(spline.message);
    const t = readT(this.getAttribute("t"), spline.value, this.defaultT(spline.value));
    if (!t.ok) return refuse(t.message);
    const rule = this.refine(spline.value, t.value);
    if (rule !== null) return refuse(rule);
    const names = this.stepNames(spline.value, t.value);
    const step = readStep(this.getAttribute("step"), names.length);
    if (!step.ok) return refuse(step.message);
    this.message.hidden = true;
    this.message.textContent = "";
    this.show({ spline: spline.value, given, t: t.value, step: step.value });
  }

  /** The state without attributes: the element's defaults. */
  private fallback(): ElementState {
    const { knots, degree } = this.defaults();
    const spline = { degree, knots, points: ownPoints(knots, degree) };
    return { spline, given: false, t: this.defaultT(spline), step: 0 };
  }

  private show(next: ElementState): void {
    const before = this.state;
    this.state = next;
    const shape = this.shapeOf(next);
    if (this.figure === null || shape !== this.builtFor) {
      this.figureHost.replaceChildren();
      this.figure = this.build(this.figureHost, next);
      this.builtFor = shape;
    }
    this.figure.draw(next);
    this.caption.textContent = this.describe(next);
    const names = this.stepNames(next.spline, next.t);
    this.controls.hidden = !this.hasAttribute("steps") || names.length === 0;
    this.back.disabled = next.step === 0;
    this.forward.disabled = next.step >= names.length;
    this.stepLabel.textContent =
      names.length === 0
        ? ""
        : `Step ${next.step} of ${names.length}${next.step > 0 ? `: ${names[next.step - 1]}` : ""}`;
    if (before !== null && before.step !== next.step) this.emit("stepchange");
  }

  /**
   * Control point i was dragged to `to`: the state changes (the same knots array, so the curve
   * redraws only the spans the point acts on), the attribute follows (without being read again),
   * `change` is sent.
   */
  protected movePoint(i: number, to: readonly number[]): void {
    if (this.state === null) return;
    const points = this.state.spline.points.map((p, k) => (k === i ? [...to] : p));
    const spline = { ...this.state.spline, points };
    this.state = { ...this.state, spline, given: true };
    this.builtFor = this.shapeOf(this.state);
    this.figure?.draw(this.state, i);
    this.caption.textContent = this.describe(this.state);
    this.writing = true;
    this.written = writePoints(spline.points);
    this.setAttribute("points", this.written);
    this.writing = false;
    this.emit("change");
  }

  private go(delta: number): void {
    if (this.state === null) return;
    const last = this.stepNames(this.state.spline, this.state.t).length;
    const step = Math.max(0, Math.min(last, this.state.step + delta));
    if (step === this.state.step) return;
    this.writing = true;
    this.setAttribute("step", String(step));
    this.writing = false;
    this.show({ ...this.state, step });
  }

  private emit(type: "change" | "stepchange"): void {
    this.dispatchEvent(new CustomEvent(type, { detail: { ...this.value, steps: this.steps }, bubbles: true }));
  }
}

function button(label: string, onClick: () => void): HTMLButtonElement {
  const b = document.createElement("button");
  b.type = "button";
  b.textContent = label;
  b.addEventListener("click", onClick);
  return b;
}
