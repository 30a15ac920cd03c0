import { prose } from "../figures/math.js";

export { columns } from "../deck/columns.js";

/** How a paragraph is shown: from which step (none: always), as which element (default p), with which class. */
export interface ParaOptions {
  from?: string;
  tag?: keyof HTMLElementTagNameMap;
  className?: string;
}

/**
 * A paragraph (prose with $TeX$) appended to parent, that appears from the step named `from` on
 * ("" or none: always): `para(text, "...", "Step name")`, or with options
 * `para(text, "", { from: "Step name", className: "caption" })`.
 */
export function para(parent: HTMLElement, text: string, o: string | ParaOptions = ""): HTMLElement {
  const { from = "", tag = "p", className } = typeof o === "string" ? { from: o } : o;
  const el = prose(text, tag);
  if (from !== "") el.dataset.from = from;
  if (className !== undefined) el.classList.add(className);
  parent.append(el);
  return el;
}

/** Paragraphs of prose, one after the other, each shown from its step (none: always). Returns them. */
export function paras(parent: HTMLElement, items: readonly Bullet[]): HTMLElement[] {
  return items.map((item) => (typeof item === "string" ? para(parent, item) : para(parent, item[0], item[1])));
}

/**
 * An empty element appended to parent, for the slide to fill (a table, a list, a message): its
 * class, the step it appears from, its role (a message the page changes is "status").
 */
export function block<K extends keyof HTMLElementTagNameMap>(
  parent: HTMLElement,
  tag: K,
  o: { className?: string; from?: string; role?: string } = {},
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  if (o.className !== undefined) el.className = o.className;
  if (o.from !== undefined) el.dataset.from = o.from;
  if (o.role !== undefined) el.setAttribute("role", o.role);
  parent.append(el);
  return el;
}

/** One paragraph or item of a list: its prose (with $TeX$), and the step it appears from (none: always). */
export type Bullet = string | readonly [text: string, from: string];

/**
 * A list appended to parent (ul, or ol; with a class), one li of prose per item, each shown from
 * its step: `bullets(text, [["Compute $Gr(A)$.", "Compute Gr(A)"], ...])`. Returns the items.
 */
export function bullets(
  parent: HTMLElement,
  items: readonly Bullet[],
  o: { ordered?: boolean; className?: string } = {},
): HTMLElement[] {
  const list = document.createElement(o.ordered === true ? "ol" : "ul");
  if (o.className !== undefined) list.className = o.className;
  parent.append(list);
  return items.map((item) =>
    typeof item === "string" ? para(list, item, { tag: "li" }) : para(list, item[0], { from: item[1], tag: "li" }),
  );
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
