import type { KnotEditor, KnotVectorValue } from "../figures/knotEditor.js";
import { prose } from "../figures/math.js";
import type { SlideView } from "../deck/types.js";

/** Two columns, text and figure; on an upright stage they stack. */
export function columns(root: HTMLElement, ratio: "text" | "figure" | "even" = "even"): { text: HTMLElement; figure: HTMLElement } {
  const wrap = document.createElement("div");
  wrap.className = `columns columns-${ratio}`;
  const text = document.createElement("div");
  text.className = "column-text";
  const figure = document.createElement("div");
  figure.className = "column-figure";
  wrap.append(text, figure);
  root.append(wrap);
  return { text, figure };
}

/** A paragraph that appears from step `from` on (0: always). */
export function para(parent: HTMLElement, text: string, from = 0, tag: keyof HTMLElementTagNameMap = "p"): HTMLElement {
  const el = prose(text, tag);
  if (from > 0) el.dataset.from = String(from);
  parent.append(el);
  return el;
}

/** Shows the elements whose data-from is at most step, and marks the newest. */
export function reveal(root: HTMLElement, step: number): void {
  root.querySelectorAll<HTMLElement>("[data-from]").forEach((el) => {
    const from = Number(el.dataset.from);
    el.classList.toggle("later", from > step);
    el.setAttribute("aria-hidden", String(from > step));
    el.classList.toggle("current", from === step);
  });
}

/** A button row under a figure. */
export function toolbar(parent: HTMLElement, buttons: [string, () => void, string?][]): HTMLElement {
  const bar = document.createElement("div");
  bar.className = "figure-tools";
  for (const [label, onClick, title] of buttons) {
    const b = document.createElement("button");
    b.type = "button";
    b.textContent = label;
    if (title !== undefined) b.title = title;
    b.addEventListener("click", onClick);
    bar.append(b);
  }
  parent.append(bar);
  return bar;
}

/** Points as link text: "x,y;x,y" with 3 decimals. */
export function encodePoints(points: readonly (readonly number[])[]): string {
  return points.map((p) => p.map((v) => String(Math.round(v * 1000) / 1000)).join(",")).join(";");
}

/** Reads encodePoints' text; null when it is not a list of points of the given dimension. */
export function decodePoints(text: string, dim: number): number[][] | null {
  const points = text.split(";").map((p) => p.split(",").map(Number));
  if (points.length === 0 || points.some((p) => p.length !== dim || p.some((v) => !Number.isFinite(v)))) return null;
  return points;
}

/** Numbers as link text: "1.2,3,-0.5" with 3 decimals. */
export function encodeValues(values: readonly number[]): string {
  return values.map((v) => String(Math.round(v * 1000) / 1000)).join(",");
}

/** undefined when absent, null when not `count` finite numbers. */
export function decodeValues(text: string | null, count: number): number[] | null | undefined {
  if (text === null) return undefined;
  const values = text.split(",").map(Number);
  return values.length === count && values.every(Number.isFinite) ? values : null;
}

/** A slide's knot vector in its link: ?knots=0,0,0,2,4,4,4&degree=3, left out when it is the default. */
export function knotVectorLink(editor: KnotEditor, defaults: KnotVectorValue): Required<Pick<SlideView, "state" | "restore">> {
  return {
    state() {
      const v = editor.value();
      return v.knots.join(",") === defaults.knots.join(",") && v.degree === defaults.degree ? {} : { knots: v.knots.join(","), degree: String(v.degree) };
    },
    restore(params) {
      const knots = params.get("knots");
      if (knots === null) return null;
      const problems = editor.set(knots.split(",").map(Number), Number(params.get("degree") ?? String(defaults.degree)));
      return problems.length > 0 ? `The knot vector in this link was refused: ${problems.join(" ")}` : null;
    },
  };
}

/** A slide's list of numbers (control values) in its link as ?v=..., left out when it is the default. */
export function valuesLink(get: () => readonly number[], set: (v: number[]) => void, defaults: readonly number[]): Required<Pick<SlideView, "state" | "restore">> {
  return {
    state: () => (encodeValues(get()) === encodeValues(defaults) ? {} : { v: encodeValues(get()) }),
    restore(params) {
      const v = decodeValues(params.get("v"), defaults.length);
      if (v === undefined) return null;
      if (v === null) return `The control values in this link could not be read (${defaults.length} numbers); the slide shows its own.`;
      set(v);
      return null;
    },
  };
}

/** A slide's plane control points in its link as ?p=x,y;x,y..., left out when they are the default. */
export function pointsLink(get: () => readonly (readonly number[])[], set: (p: [number, number][]) => void, defaults: readonly (readonly number[])[]): Required<Pick<SlideView, "state" | "restore">> {
  return {
    state: () => (encodePoints(get()) === encodePoints(defaults) ? {} : { p: encodePoints(get()) }),
    restore(params) {
      const p = params.get("p");
      if (p === null) return null;
      const decoded = decodePoints(p, 2);
      if (decoded === null || decoded.length !== defaults.length) return `The points in this link could not be read (${defaults.length} pairs x,y); the slide shows its own.`;
      set(decoded as [number, number][]);
      return null;
    },
  };
}
