/**
 * The stylesheet of every figure element's shadow root: the deck's figure styles and its three
 * themes, with the deck's root rules turned into rules of the element (`:root` → `:host`,
 * `[data-theme="dark"]` → `theme="dark"` on the element, the system's preference where it has
 * none), and the element's own layout. One sheet shared by every element of a page (adopted where
 * the browser can, else a style element per element).
 *
 * Theming from the host page: set the deck's custom properties on the element, e.g.
 * `bspline-curve { --accent: #7a1fa2; --c-blue: #005a9c; --bg: transparent; }` (a rule of the
 * page wins over the element's own for the element itself), or theme="dark" | "light" | "contrast".
 */
import deckCss from "../styles/deck.css?inline";
import themesCss from "../styles/themes.css?inline";

/** The deck's CSS rewritten for a shadow root. Pure. */
export function forShadow(css: string): string {
  return css
    .replace(/:root:not\(\[data-theme\],\s*\.print-mode\)/g, ":host(:not([theme]))")
    .replace(/:root\[data-theme=["']?(\w+)["']?\]/g, ':host([theme="$1"])')
    .replace(/:root:root/g, ":host")
    .replace(/:root/g, ":host")
    .replace(/@font-face\s*\{[^}]*\}/g, "");
}

const OWN = `
:host {
  display: block;
  color: var(--fg);
  background: var(--bg);
  font-size: 16px;
  line-height: 1.4;
  --text-label: 16px;
  --u: 1;
  --zoom: 1;
  --stroke: var(--stroke-theme, 1);
  border-radius: 6px;
}
:host([hidden]) { display: none; }
.element { padding: 6px 8px; color: var(--fg); }
.element svg.figure { display: block; width: 100%; height: auto; overflow: visible; }
.element-caption { margin: 4px 0 0; font-size: 0.95em; }
.element-message { margin: 4px 0 0; color: var(--error); font-size: 0.95em; }
.element-steps { display: flex; gap: 8px; align-items: center; flex-wrap: wrap; margin-top: 6px; }
.element-steps button {
  font: inherit; min-height: 44px; min-width: 44px; padding: 4px 12px; cursor: pointer;
  border: 1px solid var(--line); border-radius: 6px; background: var(--field-bg); color: var(--field-fg);
}
.element-steps button:disabled { opacity: 0.5; cursor: default; }
[hidden] { display: none !important; }
.piece-box { fill: color-mix(in srgb, var(--accent) 12%, transparent); stroke: var(--accent); stroke-width: 1.5; }
.piece-count text { fill: var(--fg); font-size: 1em; }
.element-mark circle { fill: var(--bg); stroke: var(--c-vermillion); stroke-width: 3; }
.element-mark text { fill: var(--t-vermillion); font-size: 1em; }
`;

let shared: CSSStyleSheet | string | null = null;

/** The sheet (adoptable where the browser can, else its text). */
export function sheet(): CSSStyleSheet | string {
  if (shared !== null) return shared;
  const text = `${forShadow(themesCss)}\n${forShadow(deckCss)}\n${OWN}`;
  try {
    const s = new CSSStyleSheet();
    s.replaceSync(text);
    shared = s;
  } catch {
    shared = text;
  }
  return shared;
}
