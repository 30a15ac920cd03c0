import { prose } from "../figures/math.js";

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
