import type KatexType from "katex";

/**
 * TeX as KaTeX HTML (with MathML for screen readers). A TeX error shows in red in the deck, but
 * throws in the test build (tests/browser/setup.ts defines VITE_TEX_STRICT), so a typo fails a test.
 *
 * KaTeX (its script and stylesheet) loads when the first formula is asked for, or in idle time after
 * the first paint (`loadTex`). Before it has loaded, `tex` returns a placeholder that carries the TeX
 * (hidden, class `tex-pending`), typeset in place as soon as KaTeX is there; after, it typesets at
 * once. A formula is typeset once per TeX: the last few hundred are kept.
 */
type Katex = typeof KatexType;

const STRICT = import.meta.env.VITE_TEX_STRICT === "1";
const KEEP = 500;

let katex: Katex | null = null;
let loading: Promise<void> | null = null;
const typeset = new Map<string, string>();

/** Loads KaTeX once (a second call waits for the first), then typesets every placeholder in the document. */
export function loadTex(): Promise<void> {
  loading ??= import("./katexModule.js").then((m) => {
    katex = m.katex;
    typesetIn(document);
  });
  return loading;
}

/** KaTeX has loaded: `tex` typesets at once. */
export const texLoaded = (): boolean => katex !== null;

/**
 * The formulas in `root` still waiting for KaTeX: null if none, else a promise that they are
 * typeset (it loads KaTeX if no one has asked yet).
 */
export function texPending(root: ParentNode): Promise<void> | null {
  if (root.querySelector(".tex-pending") === null) return null;
  return loadTex().then(() => typesetIn(root));
}

const escape = (s: string) =>
  s.replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;").replace(/"/g, "&quot;");

function render(k: Katex, source: string, display: boolean, throwOnError: boolean): string {
  return k.renderToString(source, { displayMode: display, throwOnError, output: "htmlAndMathml" });
}

export function tex(source: string, display = false): string {
  if (katex === null) {
    void loadTex();
    const mode = display ? ` data-display=""` : "";
    return `<span class="tex-pending" data-tex="${escape(source)}"${mode}>${escape(source)}</span>`;
  }
  const key = `${display ? "D" : "I"}${source}`;
  let html = typeset.get(key);
  if (html === undefined) {
    html = render(katex, source, display, STRICT);
    if (typeset.size >= KEEP) typeset.delete(typeset.keys().next().value!);
    typeset.set(key, html);
  }
  return html;
}

/**
 * Typesets the placeholders in `root` (KaTeX has loaded). A TeX error in the test build is
 * reported as an uncaught error and shown in red, and the other formulas are still typeset.
 */
function typesetIn(root: ParentNode): void {
  for (const el of root.querySelectorAll<HTMLElement>(".tex-pending")) {
    const source = el.dataset.tex ?? "";
    const display = el.hasAttribute("data-display");
    let html: string;
    try {
      html = tex(source, display);
    } catch (error) {
      reportError(error);
      html = render(katex!, source, display, false);
    }
    const holder = document.createElement("template");
    holder.innerHTML = html;
    el.replaceWith(holder.content);
  }
}

const parts = new WeakMap<Element, readonly string[]>();

/**
 * Fills `el` with markup (text and `tex` formulas) given in parts, each part a span of its own
 * whose markup is set only when it changed since the last call: a caption redrawn at every
 * pointer move rebuilds only the formulas whose TeX changed (one part: `el` itself, no span).
 */
export function setMarkup(el: HTMLElement, ...markup: string[]): void {
  const last = parts.get(el);
  parts.set(el, markup);
  if (markup.length === 1) {
    if (last?.length !== 1 || last[0] !== markup[0]) el.innerHTML = markup[0]!;
    return;
  }
  const spans = [...el.children];
  if (last === undefined || last.length !== markup.length || spans.length !== markup.length) {
    el.replaceChildren(
      ...markup.map((m) => {
        const span = document.createElement("span");
        span.innerHTML = m;
        return span;
      }),
    );
    return;
  }
  markup.forEach((m, i) => {
    if (m !== last[i]) spans[i]!.innerHTML = m;
  });
}

/**
 * Prose with inline math between $...$, rendered into an element. The prose is text (never HTML);
 * only the math is KaTeX's markup.
 */
export function prose(text: string, tag: keyof HTMLElementTagNameMap = "p"): HTMLElement {
  const el = document.createElement(tag);
  const parts = text.split(/(\$[^$]+\$)/);
  for (const part of parts) {
    if (part.startsWith("$") && part.endsWith("$") && part.length > 2) {
      const span = document.createElement("span");
      span.innerHTML = tex(part.slice(1, -1));
      el.append(span);
    } else if (part !== "") {
      el.append(document.createTextNode(part));
    }
  }
  return el;
}
