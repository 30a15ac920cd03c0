import katex from "katex";

/**
 * TeX as KaTeX HTML (with MathML for screen readers). A TeX error shows in red in the deck, but
 * throws in the test build (tests/browser/setup.ts defines VITE_TEX_STRICT), so a typo fails a test.
 */
export function tex(source: string, display = false): string {
  return katex.renderToString(source, {
    displayMode: display,
    throwOnError: import.meta.env.VITE_TEX_STRICT === "1",
    output: "htmlAndMathml",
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
