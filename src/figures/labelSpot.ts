import { r2 } from "./frame.js";
import type { XY } from "./xy.js";

/** A box in the figure's units. */
interface Box {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/** What a label keeps off: the curves (sampled), other texts, and, if it can, the lines. */
interface Obstacles {
  curve: XY[];
  /** Other texts' boxes, and round each the gap a label keeps if it can (so that two never read as one). */
  texts: { box: Box; near: Box }[];
  lines: [XY, XY][];
  /** The points drawn (circles), with their radii. */
  points: [XY, number][];
}

/**
 * Points along a path written as the figures write them (absolute M, L, C and Q, as d3-path
 * makes them), every few units; null for anything else (then the browser measures the path).
 * Reading the numbers is far cheaper than asking the browser for points along the path, which a
 * label placed on every move of a drag would do hundreds of times.
 */
export function samplePath(d: string, every = 3): XY[] | null {
  if (d === "") return [];
  if (/[^MLCQZ\d\s,.eE+-]/.test(d)) return null;
  const out: XY[] = [];
  let at: XY | null = null;
  let start: XY | null = null;
  const line = (a: XY, b: XY) => {
    const n = Math.max(1, Math.ceil(Math.hypot(b[0] - a[0], b[1] - a[1]) / every));
    for (let i = 1; i <= n; i++) out.push([a[0] + ((b[0] - a[0]) * i) / n, a[1] + ((b[1] - a[1]) * i) / n]);
  };
  for (const m of d.matchAll(/([MLCQZ])([^MLCQZ]*)/g)) {
    const v =
      m[2]!.trim() === ""
        ? []
        : m[2]!
            .trim()
            .split(/[\s,]+/)
            .map(Number);
    if (v.some((x) => !Number.isFinite(x))) return null;
    const op = m[1]!;
    const size = { M: 2, L: 2, C: 6, Q: 4, Z: 0 }[op]!;
    if (op === "Z") {
      if (at !== null && start !== null) line(at, start);
      at = start;
      continue;
    }
    if (v.length === 0 || v.length % size !== 0) return null;
    for (let i = 0; i < v.length; i += size) {
      if (op === "M" && i === 0) {
        at = start = [v[0]!, v[1]!];
        out.push(at);
        continue;
      }
      if (at === null) return null;
      const a: XY = at;
      if (op === "M" || op === "L") line(a, [v[i]!, v[i + 1]!]);
      else {
        // A Bézier segment: its control polygon's length bounds its own, so that many samples.
        const ps: XY[] = [a];
        for (let j = 0; j < size; j += 2) ps.push([v[i + j]!, v[i + j + 1]!]);
        let hull = 0;
        for (let j = 1; j < ps.length; j++) hull += Math.hypot(ps[j]![0] - ps[j - 1]![0], ps[j]![1] - ps[j - 1]![1]);
        const n = Math.max(1, Math.ceil(hull / every));
        for (let k = 1; k <= n; k++) {
          // de Casteljau at k / n.
          const s = k / n;
          const q = ps.map((p): XY => [p[0], p[1]]);
          for (let r = 1; r < q.length; r++)
            for (let j = 0; j < q.length - r; j++)
              q[j] = [(1 - s) * q[j]![0] + s * q[j + 1]![0], (1 - s) * q[j]![1] + s * q[j + 1]![1]];
          out.push(q[0]!);
        }
      }
      at = [v[i + size - 2]!, v[i + size - 1]!];
    }
  }
  return out;
}

/**
 * What placing labels reads of styles and paths, kept until the script that places them ends:
 * placing a label changes its place and anchor, none of these. And what it measures of the layout,
 * kept longer, so that a drag that moves labels at every pointer move never makes the browser lay
 * the page out in the middle of the move: a figure's width (until a ResizeObserver says it changed,
 * before its labels are placed again: keepPlaced), a text's length (until its words, its font or a
 * loaded font change it).
 */
let measured: {
  figures: Map<SVGSVGElement, { px: number; zoom: number; inherited: number }>;
  fonts: Map<SVGTextElement, { size: number; font: string }>;
  hidden: Map<Element, boolean>;
  paths: Map<string, XY[] | null>;
} | null = null;

function measures(): NonNullable<typeof measured> {
  if (measured === null) {
    measured = { figures: new Map(), fonts: new Map(), hidden: new Map(), paths: new Map() };
    queueMicrotask(() => (measured = null));
  }
  return measured;
}

const widths = new WeakMap<Element, number>();
const lengths = new WeakMap<SVGTextElement, { key: string; length: number }>();
/** Fonts loaded so far (a text measured before its font came is measured again). */
let fontsLoaded: number | null = null;

/** A figure's width in CSS pixels (its clientWidth), measured once and then told by the ResizeObserver. */
function widthOf(svg: SVGSVGElement): number {
  let width = widths.get(svg);
  if (width === undefined) {
    width = svg.clientWidth;
    widths.set(svg, width);
    if (typeof ResizeObserver !== "undefined") observer().observe(svg);
  }
  return width;
}

/** The element is visibility: hidden (placing labels changes no visibility). */
function invisible(el: Element): boolean {
  const hidden = measures().hidden;
  let is = hidden.get(el);
  if (is === undefined) {
    is = getComputedStyle(el).visibility === "hidden";
    hidden.set(el, is);
  }
  return is;
}

/** A text's font: its size in px, and all that sets its length (placing labels changes none of it). */
function fontOf(t: SVGTextElement): { size: number; font: string } {
  const fonts = measures().fonts;
  let font = fonts.get(t);
  if (font === undefined) {
    const style = getComputedStyle(t);
    const size = parseFloat(style.fontSize);
    font = { size, font: [size, style.fontFamily, style.fontWeight, style.fontStyle, style.letterSpacing].join(" ") };
    fonts.set(t, font);
  }
  return font;
}

const fontSize = (t: SVGTextElement): number => fontOf(t).size;

/** A text's length (getComputedTextLength) in its font now. */
function textLength(t: SVGTextElement): number {
  if (fontsLoaded === null) {
    fontsLoaded = 0;
    document.fonts?.addEventListener("loadingdone", () => fontsLoaded!++);
  }
  const key = `${fontsLoaded} ${fontOf(t).font} ${t.textContent ?? ""}`;
  const known = lengths.get(t);
  if (known !== undefined && known.key === key) return known.length;
  const length = t.getComputedTextLength();
  lengths.set(t, { key, length });
  return length;
}

/** The figure's label size in its own units, now: label px times units per px (as `--u` will be) times zoom. */
function emOf(svg: SVGSVGElement, text: SVGTextElement): number {
  const figures = measures().figures;
  let figure = figures.get(svg);
  if (figure === undefined) {
    const style = getComputedStyle(svg);
    figure = {
      px: parseFloat(style.getPropertyValue("--text-label")) || 16.9,
      zoom: parseFloat(style.getPropertyValue("--zoom")) || 1,
      inherited: parseFloat(style.fontSize),
    };
    figures.set(svg, figure);
  }
  const { px, zoom, inherited } = figure;
  const width = widthOf(svg);
  const units = width > 0 ? svg.viewBox.baseVal.width / width : Number(svg.style.getPropertyValue("--u")) || 1;
  const own = fontSize(text);
  // The text's own size relative to the figure's (1em in every label class).
  const ratio = own > 0 && inherited > 0 ? own / inherited : 1;
  return px * units * zoom * ratio;
}

/** A text's length at the label size em: its rendered length scaled from its own font size to em. */
function lengthAt(t: SVGTextElement, em: number): number {
  return textLength(t) * (em / (fontSize(t) || em));
}

/**
 * The width of a text of a figure in the figure's units at the label size it has now (see emOf),
 * and that size (1em); null without layout (nothing to measure).
 */
export function textWidth(t: SVGTextElement): { width: number; em: number } | null {
  const svg = t.ownerSVGElement;
  if (svg === null || typeof t.getComputedTextLength !== "function") return null;
  const em = emOf(svg, t);
  const width = lengthAt(t, em);
  return width > 0 ? { width, em } : null;
}

/** A text's box in the figure's units, at the label size em (its rendered size may lag behind). */
function textBox(t: SVGTextElement): Box | null {
  if (t.textContent === null || t.textContent.trim() === "" || t.ownerSVGElement === null) return null;
  const em = emOf(t.ownerSVGElement, t);
  const width = lengthAt(t, em);
  // An offset in em (as labels placed next to something are) or in units.
  const offset = (name: "dx" | "dy") => {
    const v = t.getAttribute(name) ?? "0";
    return parseFloat(v) * (v.endsWith("em") ? em : 1) || 0;
  };
  const x = Number(t.getAttribute("x") ?? 0) + offset("dx");
  const y = Number(t.getAttribute("y") ?? 0) + offset("dy");
  const anchor = t.getAttribute("text-anchor") ?? getComputedStyle(t).textAnchor;
  const x0 = anchor === "middle" ? x - width / 2 : anchor === "end" ? x - width : x;
  const central = (t.getAttribute("dominant-baseline") ?? "") === "central";
  const y0 = central ? y - 0.6 * em : y - 0.85 * em;
  return { x0, y0, x1: x0 + width, y1: y0 + 1.2 * em };
}

function obstacles(
  svg: SVGSVGElement,
  label: SVGTextElement,
  em: number,
  skip: (t: SVGTextElement) => boolean,
  skipCircle: (c: SVGCircleElement) => boolean,
): Obstacles {
  const curve: XY[] = [];
  for (const path of svg.querySelectorAll<SVGPathElement>("path.curve, path.piece")) {
    if (path.closest(".layer-hidden") !== null) continue;
    const d = path.getAttribute("d") ?? "";
    const paths = measures().paths;
    const sampled = paths.has(d) ? paths.get(d)! : samplePath(d);
    paths.set(d, sampled);
    if (sampled !== null) {
      curve.push(...sampled);
      continue;
    }
    const length = path.getTotalLength();
    for (let s = 0; s <= length; s += 3) {
      const p = path.getPointAtLength(s);
      curve.push([p.x, p.y]);
    }
  }
  const texts: Obstacles["texts"] = [];
  for (const t of svg.querySelectorAll<SVGTextElement>("text")) {
    if (t === label || skip(t) || t.closest(".layer-hidden") !== null) continue;
    const b = textBox(t);
    // With a gap round it, so that two labels never read as one.
    if (b !== null && !t.closest("g[transform]"))
      texts.push({
        box: b,
        near: { x0: b.x0 - 1.6 * em, y0: b.y0 - 0.3 * em, x1: b.x1 + 1.6 * em, y1: b.y1 + 0.3 * em },
      });
  }
  const lines: [XY, XY][] = [];
  for (const l of svg.querySelectorAll<SVGPolylineElement>("polyline")) {
    if (l.closest(".layer-hidden") !== null || invisible(l)) continue;
    const pts = (l.getAttribute("points") ?? "")
      .trim()
      .split(/\s+/)
      .filter((s) => s !== "")
      .map((s): XY => [Number(s.split(",")[0]), Number(s.split(",")[1])]);
    for (let i = 1; i < pts.length; i++) lines.push([pts[i - 1]!, pts[i]!]);
  }
  const points: [XY, number][] = [];
  for (const c of svg.querySelectorAll<SVGCircleElement>("circle")) {
    if (c.closest(".layer-hidden") !== null || c.closest("g[transform]") !== null) continue;
    if (/hit/.test(c.getAttribute("class") ?? "") || skipCircle(c)) continue;
    const r = Number(c.getAttribute("r") ?? 0);
    if (r > 0) points.push([[Number(c.getAttribute("cx") ?? 0), Number(c.getAttribute("cy") ?? 0)], r]);
  }
  return { curve, texts, lines, points };
}

const inside = (b: Box, p: XY) => p[0] >= b.x0 && p[0] <= b.x1 && p[1] >= b.y0 && p[1] <= b.y1;
const meets = (a: Box, b: Box) => a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;

/** Whether the segment pq crosses the box (sampled: fine for the short edges of a polygon). */
function crosses(b: Box, p: XY, q: XY): boolean {
  // A segment whose own box misses the box has no sample in it.
  if (Math.max(p[0], q[0]) < b.x0 || Math.min(p[0], q[0]) > b.x1) return false;
  if (Math.max(p[1], q[1]) < b.y0 || Math.min(p[1], q[1]) > b.y1) return false;
  const n = Math.max(2, Math.ceil(Math.hypot(q[0] - p[0], q[1] - p[1]) / 3));
  for (let i = 0; i <= n; i++)
    if (inside(b, [p[0] + ((q[0] - p[0]) * i) / n, p[1] + ((q[1] - p[1]) * i) / n])) return true;
  return false;
}

export interface LabelSpotOptions {
  /** The direction (figure units, y down) the label would best go. */
  prefer: XY;
  /** How far the label's box stays from the point. */
  clear: number;
  /** Texts not in the way (labels still to be placed, so that the spot does not depend on where they were). */
  skip?: (t: SVGTextElement) => boolean;
  /** Points in the way besides the figure's circles (where moving circles will end), with their radii. */
  points?: readonly [XY, number][];
  /** Circles not in the way (moving ones, given in `points` where they end). */
  skipCircle?: (c: SVGCircleElement) => boolean;
  /**
   * Among points close together (a table's columns round a curve): a spot nearer another point than the
   * label's own is nearly as bad as one on the curve, since the name would seem to be that point's.
   */
  ownNearest?: boolean;
}

/** How far the point p is from the box (0 inside it). */
function distanceTo(b: Box, p: XY): number {
  return Math.hypot(Math.max(b.x0 - p[0], 0, p[0] - b.x1), Math.max(b.y0 - p[1], 0, p[1] - b.y1));
}

/**
 * Puts a label next to the point `at` (figure units), `clear` units off it: of the spots round the
 * point, the one nearest the direction `prefer` where it meets no curve and no other text of the
 * figure, and if it can no line either. Measured at the label size the figure has now (not the one it had at the
 * last resize), so the spot is right from the first frame and on every screen. Without layout (no
 * text measuring) the label goes in the preferred direction.
 */
export function placeLabel(label: SVGTextElement, at: XY, o: LabelSpotOptions): void {
  const { prefer, clear, skip = () => false, points = [] } = o;
  const svg = label.ownerSVGElement;
  // Only what changes is written: a style attribute written, even unchanged, makes the next
  // measurement work out the styles again.
  const attr = (name: string, value: string) => {
    if (label.getAttribute(name) !== value) label.setAttribute(name, value);
  };
  attr("text-anchor", "middle");
  attr("dominant-baseline", "central");
  label.removeAttribute("dx");
  label.removeAttribute("dy");
  const set = (c: XY) => {
    attr("x", String(r2(c[0])));
    attr("y", String(r2(c[1])));
  };
  const angle0 = Math.atan2(prefer[1], prefer[0]);
  const fallback: XY = [at[0] + prefer[0] * (clear + 12), at[1] + prefer[1] * (clear + 12)];
  if (svg === null || typeof label.getComputedTextLength !== "function" || label.textContent === "") {
    set(fallback);
    return;
  }
  const em = emOf(svg, label);
  const w = lengthAt(label, em);
  const h = 1.2 * em;
  if (!(w > 0)) {
    set(fallback);
    return;
  }
  const ob = obstacles(svg, label, em, skip, o.skipCircle ?? (() => false));
  ob.points.push(...points);
  // Spots where the box just clears the point: above and below it (slid sideways), beside it, at its
  // corners; and further out in 16 directions, for a point that lines pass through (a new point on an
  // old edge).
  const spots: XY[] = [];
  for (const f of [0, -0.25, 0.25, -0.45, 0.45])
    spots.push([at[0] + f * w, at[1] - clear - h / 2], [at[0] + f * w, at[1] + clear + h / 2]);
  for (const g of [0, -0.5, 0.5])
    spots.push([at[0] - clear - w / 2, at[1] + g * h], [at[0] + clear + w / 2, at[1] + g * h]);
  const c45 = clear * Math.SQRT1_2;
  for (const sx of [-1, 1])
    for (const sy of [-1, 1]) spots.push([at[0] + sx * (c45 + w / 2), at[1] + sy * (c45 + h / 2)]);
  for (let k = 0; k < 16; k++) {
    const d: XY = [Math.cos((k * Math.PI) / 8), Math.sin((k * Math.PI) / 8)];
    const r = 2 * clear + 0.5 * (Math.abs(d[0]) * w + Math.abs(d[1]) * h);
    spots.push([at[0] + d[0] * r, at[1] + d[1] * r]);
  }
  const angle = (c: XY) => {
    const a = Math.atan2(c[1] - at[1], c[0] - at[0]) - angle0;
    return Math.abs(Math.atan2(Math.sin(a), Math.cos(a)));
  };
  let best: { score: number; c: XY } | null = null;
  for (const c of spots) {
    const box = { x0: c[0] - w / 2, y0: c[1] - h / 2, x1: c[0] + w / 2, y1: c[1] + h / 2 };
    const onCurve = ob.curve.some((p) => inside(box, p));
    const onText = ob.texts.some((b) => meets(box, b.box));
    const nearText = ob.texts.some((b) => meets(box, b.near));
    const onPoint = ob.points.some(([p, r]) => meets(box, { x0: p[0] - r, y0: p[1] - r, x1: p[0] + r, y1: p[1] + r }));
    const onLines = ob.lines.filter(([p, q]) => crosses(box, p, q)).length;
    const own = distanceTo(box, at);
    const another =
      o.ownNearest === true &&
      ob.points.some(([p]) => Math.hypot(p[0] - at[0], p[1] - at[1]) > 1 && distanceTo(box, p) < own);
    // Hitting text or a point is worst, then the curve, then (if asked) nearer another point, then coming close
    // to text, then each line;
    // then turning from the preferred side, and the distance (in em).
    const far = Math.hypot(c[0] - at[0], c[1] - at[1]) / em;
    const score =
      (onText || onPoint ? 1000 : 0) +
      (onCurve ? 500 : 0) +
      (another ? 400 : 0) +
      (nearText ? 60 : 0) +
      onLines * 6 +
      angle(c) * 2 +
      1.5 * far;
    if (best === null || score < best.score) best = { score, c };
  }
  set(best!.c);
}

/** Per figure, the label placements of its last draw, by who made them, to run again when its size changes. */
const jobs = new WeakMap<SVGSVGElement, Map<string, () => void>>();
let resized: ResizeObserver | undefined;
const widthSeen = new WeakMap<Element, number>();

/** The one ResizeObserver of figures: it keeps their widths (widthOf), then places their labels again. */
function observer(): ResizeObserver {
  resized ??= new ResizeObserver((entries) => {
    for (const e of entries) {
      widths.set(e.target, e.target.clientWidth);
      const w = e.contentRect.width;
      if (w === 0 || widthSeen.get(e.target) === w) continue;
      widthSeen.set(e.target, w);
      for (const job of jobs.get(e.target as SVGSVGElement)?.values() ?? []) job();
    }
  });
  return resized;
}

/**
 * Runs `place` (which places some labels of the figure) now, and again whenever the figure's width
 * changes: a label's size in the figure's units changes with it (a phone turned, a window resized,
 * the first layout of a figure drawn before it was shown). `key` names the placements, so that the
 * next draw replaces them.
 */
export function keepPlaced(svg: SVGSVGElement | null, key: string, place: () => void): void {
  place();
  if (svg === null || typeof ResizeObserver === "undefined") return;
  let mine = jobs.get(svg);
  if (mine === undefined) {
    mine = new Map();
    jobs.set(svg, mine);
    observer().observe(svg);
  }
  mine.set(key, place);
}
