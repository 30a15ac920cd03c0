import { prose } from "../figures/math.js";

/** Two columns, text and figure; on an upright stage they stack. */
export function columns(
  root: HTMLElement,
  ratio: "text" | "figure" | "even" = "even",
): { text: HTMLElement; figure: HTMLElement } {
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

/** A paragraph (prose with $TeX$) that appears from the step named `from` on; "" or none: always. */
export function para(
  parent: HTMLElement,
  text: string,
  from = "",
  tag: keyof HTMLElementTagNameMap = "p",
): HTMLElement {
  const el = prose(text, tag);
  if (from !== "") el.dataset.from = from;
  parent.append(el);
  return el;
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
