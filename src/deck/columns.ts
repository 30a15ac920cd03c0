/** The ratios of a slide's two columns: the text wider, the figure wider, or even. */
export type ColumnRatio = "text" | "figure" | "even";

/** Two columns, text and figure, appended to root; on an upright stage they stack. */
export function columns(root: HTMLElement, ratio: ColumnRatio = "even"): { text: HTMLElement; figure: HTMLElement } {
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
