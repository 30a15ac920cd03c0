/**
 * WCAG contrast of what a reader sees, computed in the page from computed colours: every visible
 * text against what is behind it, and every visible mark of a figure (curve, piece, polygon,
 * control point, basis function, parameter marker, knot) against the figure's background.
 *
 * The probe is passed to page.evaluate, so it is one self-contained function (no imports, no
 * helpers outside it).
 */
import type { Page } from "playwright-core";

export interface Seen {
  kind: "mark" | "text";
  /** What it is: the element and its classes (a mark), or the words and their element (a text). */
  what: string;
  /** Contrast ratio, 1 to 21, rounded to 0.01. */
  ratio: number;
  colour: string;
  background: string;
}

/**
 * Fills and areas that are backgrounds or highlights behind the marks, not marks themselves: a chart's
 * background, the band of a support, the boxes behind labels, a faint ghost of an earlier curve,
 * the translucent band over the part of a curve that moved. A hull's area is one too (its outline
 * is the mark).
 */
export const DECOR = [
  "chart-bg",
  "support-band",
  "knot-box",
  "piece-box",
  "ghost-graph",
  "moved-part",
  "knot-axis-hit",
] as const;

/** Runs in the page: what is visible inside `scopes` (CSS selectors), with its contrast. */
export function contrastProbe(args: { scopes: string[]; decor: readonly string[] }): Seen[] {
  type RGBA = [number, number, number, number];
  const canvas = document.createElement("canvas");
  canvas.width = canvas.height = 1;
  const ctx = canvas.getContext("2d", { willReadFrequently: true })!;
  const parsed = new Map<string, RGBA>();
  /** Any CSS colour (system colours, color-mix, color()) as sRGB 0..1 and alpha, through a canvas pixel. */
  const parse = (css: string): RGBA => {
    const known = parsed.get(css);
    if (known !== undefined) return known;
    ctx.clearRect(0, 0, 1, 1);
    ctx.fillStyle = "rgb(0 0 0 / 0)";
    ctx.fillStyle = css;
    ctx.fillRect(0, 0, 1, 1);
    const [r, g, b, a] = ctx.getImageData(0, 0, 1, 1).data;
    const c: RGBA = [r! / 255, g! / 255, b! / 255, a! / 255];
    parsed.set(css, c);
    return c;
  };
  const over = (top: RGBA, alpha: number, bottom: RGBA): RGBA => {
    const a = top[3] * alpha;
    return [0, 1, 2].map((i) => top[i]! * a + bottom[i]! * (1 - a)).concat(1) as RGBA;
  };
  const lum = (c: RGBA) => {
    const lin = (v: number) => (v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4);
    return 0.2126 * lin(c[0]) + 0.7152 * lin(c[1]) + 0.0722 * lin(c[2]);
  };
  const ratio = (a: RGBA, b: RGBA) => {
    const [x, y] = [lum(a), lum(b)].sort((p, q) => q - p);
    return Math.round(((x! + 0.05) / (y! + 0.05)) * 100) / 100;
  };
  const hex = (c: RGBA) =>
    "#" +
    [0, 1, 2]
      .map((i) =>
        Math.round(c[i]! * 255)
          .toString(16)
          .padStart(2, "0"),
      )
      .join("");
  const decor = new Set(args.decor);
  const isDecor = (el: Element) => {
    for (let e: Element | null = el; e !== null && !(e instanceof SVGSVGElement); e = e.parentElement)
      for (const c of e.classList) if (decor.has(c)) return true;
    return false;
  };
  /** The product of the opacities of an element and its ancestors. */
  const opacityOf = (el: Element) => {
    let o = 1;
    for (let e: Element | null = el; e !== null; e = e.parentElement) o *= Number(getComputedStyle(e).opacity);
    return o;
  };
  const visible = (el: Element) => {
    if (!el.checkVisibility({ visibilityProperty: true, opacityProperty: true })) return false;
    const r = el.getBoundingClientRect();
    return r.width >= 2 || r.height >= 2;
  };
  /** The page's colour behind an HTML element: its ancestors' backgrounds, the outermost first. */
  const htmlBehind = (el: Element): RGBA => {
    const chain: Element[] = [];
    for (let e: Element | null = el; e !== null; e = e.parentElement) chain.unshift(e);
    let bg: RGBA = [1, 1, 1, 1];
    for (const e of chain) {
      const s = getComputedStyle(e);
      bg = over(parse(s.backgroundColor), 1, bg);
    }
    return bg;
  };
  /** Behind an element of a figure: the page, then the filled rectangles painted before it under its centre. */
  const behind = (el: Element): RGBA => {
    const svg = el instanceof SVGElement ? el.ownerSVGElement : null;
    if (svg === null) return htmlBehind(el);
    let bg = htmlBehind(svg);
    const box = el.getBoundingClientRect();
    const [cx, cy] = [box.x + box.width / 2, box.y + box.height / 2];
    for (const rect of svg.querySelectorAll("rect")) {
      if (rect === el || !(rect.compareDocumentPosition(el) & Node.DOCUMENT_POSITION_FOLLOWING)) continue;
      if (!visible(rect)) continue;
      const r = rect.getBoundingClientRect();
      if (cx < r.left || cx > r.right || cy < r.top || cy > r.bottom) continue;
      const s = getComputedStyle(rect);
      if (s.fill === "none") continue;
      bg = over(parse(s.fill), Number(s.fillOpacity) * opacityOf(rect), bg);
    }
    return bg;
  };
  const disabled = (el: Element) => el.closest(":disabled, [aria-disabled=true]") !== null;
  const seen: Seen[] = [];
  const roots = args.scopes.flatMap((s) => [...document.querySelectorAll(s)]);
  for (const root of roots) {
    // Marks: the shapes of the figures.
    for (const el of root.querySelectorAll("svg.figure :is(path, line, polyline, polygon, circle, ellipse, rect)")) {
      if (!visible(el) || isDecor(el)) continue;
      const s = getComputedStyle(el);
      const o = opacityOf(el);
      const bg = behind(el);
      // A line has no inside to fill.
      const fill = s.fill === "none" || el.tagName === "line" ? null : parse(s.fill);
      const fillAlpha = fill === null ? 0 : fill[3] * Number(s.fillOpacity) * o;
      const stroke = s.stroke === "none" || parseFloat(s.strokeWidth) === 0 ? null : parse(s.stroke);
      const strokeAlpha = stroke === null ? 0 : stroke[3] * Number(s.strokeOpacity) * o;
      // The colour that makes the mark: its fill when the fill is solid, else its outline.
      // A hollow mark (filled with the background, as an open circle) is its outline.
      let colour: RGBA | null = null;
      if (fill !== null && fillAlpha >= 0.5) colour = over(fill, Number(s.fillOpacity) * o, bg);
      if (colour !== null && ratio(colour, bg) < 1.1) colour = null;
      if (colour === null && stroke !== null && strokeAlpha > 0) colour = over(stroke, Number(s.strokeOpacity) * o, bg);
      if (colour === null) continue;
      const classes = [...el.classList].join(".");
      const group = el.parentElement?.closest("g[class]")?.getAttribute("class")?.split(/\s+/).pop() ?? "";
      seen.push({
        kind: "mark",
        what: `${group} ${el.tagName.toLowerCase()}${classes === "" ? "" : "." + classes}`.trim(),
        ratio: ratio(colour, bg),
        colour: hex(colour),
        background: hex(bg),
      });
    }
    // Texts: every visible run of words, in HTML or in a figure; and the words in form fields.
    const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
    const done = new Set<Element>();
    for (let n = walker.nextNode(); n !== null; n = walker.nextNode()) {
      const el = n.parentElement;
      if (el === null || done.has(el) || (n.textContent ?? "").trim() === "") continue;
      done.add(el);
      if (el.closest(".katex-mathml, .visually-hidden, option, script, style") !== null) continue;
      if (!visible(el) || disabled(el)) continue;
      const s = getComputedStyle(el);
      const isSvg = el instanceof SVGElement;
      const raw = parse(isSvg ? s.fill : s.color);
      if (isSvg && s.fill === "none") continue;
      const bg = behind(el);
      const colour = over(raw, (isSvg ? Number(s.fillOpacity) : 1) * opacityOf(el), bg);
      const words = (n.textContent ?? "").trim().replace(/\s+/g, " ").slice(0, 24);
      const cls = el.getAttribute("class")?.split(/\s+/)[0];
      seen.push({
        kind: "text",
        what: `"${words}" (${el.tagName.toLowerCase()}${cls === undefined || cls === "" ? "" : "." + cls})`,
        ratio: ratio(colour, bg),
        colour: hex(colour),
        background: hex(bg),
      });
    }
    for (const el of root.querySelectorAll("input:not([type=range]):not([type=radio]):not([type=checkbox]), select")) {
      if (!visible(el) || disabled(el)) continue;
      const s = getComputedStyle(el);
      const bg = htmlBehind(el);
      const colour = over(parse(s.color), opacityOf(el), bg);
      seen.push({
        kind: "text",
        what: `field (${el.tagName.toLowerCase()}${el.id === "" ? "" : "#" + el.id})`,
        ratio: ratio(colour, bg),
        colour: hex(colour),
        background: hex(bg),
      });
    }
  }
  return seen;
}

/** Contrast of each colour variable of :root against --bg (names without the leading --). */
export function variableProbe(names: string[]): { name: string; value: string; ratio: number }[] {
  const canvas = document.createElement("canvas");
  canvas.width = canvas.height = 1;
  const ctx = canvas.getContext("2d", { willReadFrequently: true })!;
  const parse = (css: string): number[] => {
    ctx.clearRect(0, 0, 1, 1);
    ctx.fillStyle = css;
    ctx.fillRect(0, 0, 1, 1);
    return [...ctx.getImageData(0, 0, 1, 1).data].map((v) => v / 255);
  };
  const lum = (c: number[]) => {
    const lin = (v: number) => (v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4);
    return 0.2126 * lin(c[0]!) + 0.7152 * lin(c[1]!) + 0.0722 * lin(c[2]!);
  };
  const style = getComputedStyle(document.documentElement);
  const bg = lum(parse(style.getPropertyValue("--bg").trim()));
  return names.map((name) => {
    const value = style.getPropertyValue(`--${name}`).trim();
    const l = lum(parse(value));
    const [x, y] = [l, bg].sort((p, q) => q - p);
    return { name, value, ratio: Math.round(((x! + 0.05) / (y! + 0.05)) * 100) / 100 };
  });
}

/** The contrast of what is visible in the slide on screen and the bar (and whatever else `scopes` names). */
export const seenOnScreen = (page: Page, scopes = ["section.slide:not([hidden])", ".bar"]): Promise<Seen[]> =>
  page.evaluate(contrastProbe, { scopes, decor: DECOR });

/** The lowest contrast of each kind, and the elements below a threshold. */
export function summary(seen: readonly Seen[]): { marks: number; text: number } {
  const min = (k: Seen["kind"]) => Math.min(...seen.filter((s) => s.kind === k).map((s) => s.ratio));
  return { marks: min("mark"), text: min("text") };
}
