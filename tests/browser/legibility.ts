/**
 * The legibility probe: what a reader at the back of a lecture hall (or on a phone) sees of the
 * visible slide and the deck's bar, as rendered on screen: the size of every text run in screen
 * pixels (font size times every scale above it), the size of every control, text boxes that
 * overlap, figure labels that sit on a curve, what sticks out of the stage, and the contrast of
 * every mark and text run against its background (WCAG relative luminance).
 *
 * `probe` runs inside the page: `page.evaluate(probe)` or `page.evaluate(probe, { parts: [...] })`.
 * It is one self-contained function (no imports, nothing from this module's scope inside it);
 * only the types below live outside it.
 */

/** What a text run is to a reader, by where it sits. */
export type Role = "title" | "body" | "secondary" | "label" | "control" | "script";

export interface TextRun {
  role: Role;
  /** Rendered font size, screen px. */
  px: number;
  /** The text (its first 30 characters); runs of one element (or one formula) with one size are merged. */
  text: string;
  /** The formula's TeX (first 30 characters), when the run is inside one. */
  formula?: string;
  /** A CSS-ish path of its element. */
  path: string;
  /** Contrast of its colour against its background, or null when the colour cannot be read. */
  contrast: number | null;
  /** Where it is: the slide or the deck's bar. */
  where: "slide" | "bar";
  /** Inside a disabled control (WCAG does not ask contrast of inactive controls). */
  disabled?: true;
}

export interface ControlBox {
  /** Its name (aria-label, title or text), first 30 characters. */
  name: string;
  path: string;
  /** The size of what a finger can hit, screen px. */
  width: number;
  height: number;
  where: "slide" | "bar";
}

export interface Overlap {
  a: string;
  b: string;
  pathA: string;
  pathB: string;
  /** The intersection, screen px. */
  width: number;
  height: number;
}

export interface OnCurve {
  text: string;
  path: string;
  /** The classes of the curve it sits on. */
  curve: string;
  /** A sample of the curve inside the label's box, screen px. */
  at: [number, number];
}

export interface Clipped {
  what: string;
  path: string;
  /** How far it sticks out of the stage, screen px. */
  by: number;
}

export interface Mark {
  path: string;
  /** Decorative marks (grid lines, guides) may be weak; they are reported apart. */
  decorative: boolean;
  /** The colour it is measured by (stroke or fill, the better of the two), as computed. */
  colour: string;
  background: string;
  contrast: number;
}

export interface Word {
  text: string;
  /** What is wrong with it: "NaN", "exponent", ... */
  problem: string;
  path: string;
}

export interface Report {
  slide: number;
  step: number;
  theme: string;
  /** The stage's CSS scale. */
  stageScale: number;
  runs: TextRun[];
  controls: ControlBox[];
  overlaps: Overlap[];
  onCurve: OnCurve[];
  clipped: Clipped[];
  marks: Mark[];
  words: Word[];
  /** How long the probe took, ms. */
  ms: number;
}

export type Part = "sizes" | "controls" | "overlaps" | "curves" | "clipping" | "contrast" | "words";

export interface ProbeOptions {
  /** What to measure (default: everything). Sizes and text contrast share one walk of the text. */
  parts?: readonly Part[];
}

/** Measures the visible slide and the bar. Runs in the page. */
export function probe(options: ProbeOptions = {}): Report {
  const started = performance.now();
  const want = (p: Part) => options.parts === undefined || options.parts.includes(p);
  const slide = document.querySelector<HTMLElement>("section.slide:not([hidden])");
  const stage = document.querySelector<HTMLElement>(".stage");
  const bar = [...document.querySelectorAll<HTMLElement>(".bar")].find((b) => !(b instanceof SVGElement)) ?? null;
  const deck = document.querySelector(".deck");
  const report: Report = {
    slide: Number(deck?.getAttribute("data-slide")),
    step: Number(deck?.getAttribute("data-step")),
    theme: document.documentElement.dataset.theme ?? "",
    stageScale: 1,
    runs: [],
    controls: [],
    overlaps: [],
    onCurve: [],
    clipped: [],
    marks: [],
    words: [],
    ms: 0,
  };
  if (slide === null || stage === null) return report;
  const stageTransform = getComputedStyle(stage).transform;
  const stageMatrix = stageTransform === "none" ? new DOMMatrix() : new DOMMatrix(stageTransform);
  const stageScale = Math.hypot(stageMatrix.a, stageMatrix.b);
  report.stageScale = round(stageScale, 4);
  const roots: { el: HTMLElement; where: "slide" | "bar" }[] = [{ el: slide, where: "slide" }];
  if (bar !== null) roots.push({ el: bar, where: "bar" });

  function round(v: number, digits = 2): number {
    const f = 10 ** digits;
    return Math.round(v * f) / f;
  }
  function cut(s: string, n = 30): string {
    const t = s.replace(/\s+/g, " ").trim();
    return t.length > n ? `${t.slice(0, n - 1)}…` : t;
  }

  // ---- Styles, cached: the probe reads each element's computed style once.
  const styles = new Map<Element, CSSStyleDeclaration>();
  const style = (el: Element): CSSStyleDeclaration => {
    let s = styles.get(el);
    if (s === undefined) {
      s = getComputedStyle(el);
      styles.set(el, s);
    }
    return s;
  };

  /** A CSS-ish path: up to four elements above it (tag, id, two classes), up to the slide. */
  const pathOf = (el: Element): string => {
    const parts: string[] = [];
    for (let e: Element | null = el; e !== null && parts.length < 5; e = e.parentElement) {
      const classes = [...e.classList].filter((c) => c !== "current").slice(0, 2);
      parts.unshift(
        `${e.tagName.toLowerCase()}${e.id !== "" ? `#${e.id}` : ""}${classes.map((c) => `.${c}`).join("")}`,
      );
      if (e === slide || e === bar) break;
    }
    return parts.join(" > ");
  };

  /** Rendered (display, visibility, opacity 0, hidden layers, visually-hidden, MathML copies of formulas). */
  const shown = (el: Element): boolean => {
    if (el.closest(".visually-hidden, .katex-mathml, .layer-hidden, title, desc, script, style, option") !== null)
      return false;
    if ("checkVisibility" in el) {
      const options = { checkOpacity: true, checkVisibilityCSS: true, opacityProperty: true, visibilityProperty: true };
      if (!el.checkVisibility(options)) return false;
    } else {
      const s = style(el);
      if (s.visibility !== "visible" || s.display === "none") return false;
    }
    return opacityOf(el) > 0.01;
  };

  // ---- Colours: computed colours are rgb(), rgba() or color(srgb ...); anything else goes through a canvas.
  type RGBA = [number, number, number, number];
  const colours = new Map<string, RGBA | null>();
  let canvas: CanvasRenderingContext2D | null = null;
  const parse = (s: string): RGBA | null => {
    const known = colours.get(s);
    if (known !== undefined || colours.has(s)) return known ?? null;
    let out: RGBA | null = null;
    const t = s.trim();
    const rgb = /^rgba?\(([^)]*)\)$/.exec(t);
    const srgb = /^color\(srgb\s+([^)]*)\)$/.exec(t);
    const nums = (body: string) =>
      body
        .split(/[\s,/]+/)
        .filter((x) => x !== "")
        .map((x) => (x.endsWith("%") ? parseFloat(x) / 100 : parseFloat(x)));
    if (t === "none" || t === "" || t === "transparent" || t.startsWith("url(")) out = null;
    else if (rgb !== null) {
      const [r = 0, g = 0, b = 0, a = 1] = nums(rgb[1]!);
      out = [r / 255, g / 255, b / 255, a];
    } else if (srgb !== null) {
      const [r = 0, g = 0, b = 0, a = 1] = nums(srgb[1]!);
      out = [r, g, b, a];
    } else {
      canvas ??= document.createElement("canvas").getContext("2d", { willReadFrequently: true });
      if (canvas !== null) {
        canvas.clearRect(0, 0, 1, 1);
        canvas.fillStyle = "#000";
        canvas.fillStyle = t;
        canvas.fillRect(0, 0, 1, 1);
        const d = canvas.getImageData(0, 0, 1, 1).data;
        out = [d[0]! / 255, d[1]! / 255, d[2]! / 255, d[3]! / 255];
      }
    }
    colours.set(s, out);
    return out;
  };
  /** `top` (with its alpha times `opacity`) painted over the opaque `under`. */
  const over = (top: RGBA, under: RGBA, opacity = 1): RGBA => {
    const a = top[3] * opacity;
    return [top[0] * a + under[0] * (1 - a), top[1] * a + under[1] * (1 - a), top[2] * a + under[2] * (1 - a), 1];
  };
  const luminance = (c: RGBA): number => {
    const lin = (v: number) => (v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4);
    return 0.2126 * lin(c[0]) + 0.7152 * lin(c[1]) + 0.0722 * lin(c[2]);
  };
  const contrast = (a: RGBA, b: RGBA): number => {
    const la = luminance(a);
    const lb = luminance(b);
    return (Math.max(la, lb) + 0.05) / (Math.min(la, lb) + 0.05);
  };
  const css = (c: RGBA) =>
    `rgb(${c
      .slice(0, 3)
      .map((v) => Math.round(v * 255))
      .join(" ")})`;

  /** The opaque colour behind an element: its own and its ancestors' backgrounds, composited (the canvas is white). */
  const backgrounds = new Map<Element, RGBA>();
  const backgroundOf = (el: Element | null): RGBA => {
    if (el === null) return [1, 1, 1, 1];
    const known = backgrounds.get(el);
    if (known !== undefined) return known;
    const own = parse(style(el).backgroundColor);
    const under = own !== null && own[3] >= 1 ? null : backgroundOf(el.parentElement);
    const out = own === null ? under! : under === null ? own : over(own, under);
    backgrounds.set(el, out);
    return out;
  };
  /** The product of the opacities of the element and all above it. */
  const opacities = new Map<Element, number>();
  const opacityOf = (el: Element | null): number => {
    if (el === null) return 1;
    const known = opacities.get(el);
    if (known !== undefined) return known;
    const out = (parseFloat(style(el).opacity) || 0) * opacityOf(el.parentElement);
    opacities.set(el, out);
    return out;
  };

  // ---- Scales from CSS px to screen px.
  const svgScale = (el: SVGGraphicsElement): number => {
    const m = el.getScreenCTM();
    return m === null ? 0 : Math.sqrt(Math.abs(m.a * m.d - m.b * m.c));
  };
  const htmlScale = (el: Element): number => (stage.contains(el) ? stageScale : 1);
  const pxOf = (el: Element): number => {
    const size = parseFloat(style(el).fontSize);
    return el instanceof SVGGraphicsElement ? size * svgScale(el) : size * htmlScale(el);
  };

  // ---- Roles.
  const CONTROL = "button, select, input, textarea, label, .step-controls, .figure-tools, .knot-editor, .slide-reset";
  const SECONDARY = "figcaption, .caption, td, th, .details, details, .correction, small, .step-name";
  const roleOf = (el: Element): Role => {
    if (el.closest(".slide-title") !== null) return "title";
    if (el.closest(".step-name") !== null) return "secondary";
    if (el.closest(CONTROL) !== null || (bar !== null && bar.contains(el))) return "control";
    if (el.closest("svg") !== null) return "label";
    const katex = el.closest(".katex");
    if (katex !== null) {
      const small = parseFloat(style(el).fontSize) < parseFloat(style(katex).fontSize) * 0.97;
      if (small || el.closest(".msupsub") !== null) return "script";
    }
    if (el.closest(SECONDARY) !== null) return "secondary";
    return "body";
  };

  // ---- The visible text nodes, once.
  interface Leaf {
    node: Text;
    el: Element;
    where: "slide" | "bar";
  }
  const leaves: Leaf[] = [];
  for (const root of roots) {
    const walker = document.createTreeWalker(root.el, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n !== null; n = walker.nextNode()) {
      const node = n as Text;
      const el = node.parentElement;
      if (el === null || /^[\s\u200b-\u200d\u2060\ufeff]*$/.test(node.data) || !shown(el)) continue;
      leaves.push({ node, el, where: root.where });
    }
  }
  const formulaOf = (el: Element): Element | null => el.closest(".katex");
  const texOf = (katex: Element): string => katex.querySelector("annotation")?.textContent ?? "";

  /** The colour a text is painted in (fill for SVG text), composited, against what is behind it. */
  const textContrast = (el: Element): number | null => {
    const s = style(el);
    const svg = el instanceof SVGElement;
    const ink = parse(svg ? (s.fill !== "none" ? s.fill : s.stroke) : s.color);
    if (ink === null) return null;
    const behind = backgroundOf(svg ? (el.closest("svg")?.parentElement ?? null) : el);
    const opacity = opacityOf(el) * (svg ? parseFloat(s.fillOpacity) || 1 : 1);
    return round(contrast(over(ink, behind, opacity), behind), 2);
  };

  if (want("sizes") || want("contrast")) {
    // Runs of one element (or one formula) with one role, size and contrast are merged into one.
    const merged = new Map<string, TextRun>();
    const keys = new Map<Element, number>();
    const keyOf = (e: Element) => {
      let k = keys.get(e);
      if (k === undefined) keys.set(e, (k = keys.size));
      return k;
    };
    const add = (el: Element, text: string, where: "slide" | "bar", forced?: Role) => {
      const role = forced ?? roleOf(el);
      const px = round(pxOf(el), 2);
      const c = textContrast(el);
      const katex = formulaOf(el);
      const unit = katex ?? el;
      const key = `${keyOf(unit)}|${keyOf(el.closest(":disabled, [aria-disabled=true]") ?? unit)}|${role}|${px}|${c}`;
      const run = merged.get(key);
      if (run !== undefined) {
        if (run.text.length < 30) run.text = cut(run.text + (katex !== null ? "" : " ") + text);
        return;
      }
      const next: TextRun = { role, px, text: cut(text), path: pathOf(el), contrast: c, where };
      if (katex !== null) next.formula = cut(texOf(katex));
      if (el.closest(":disabled, [aria-disabled=true]") !== null) next.disabled = true;
      merged.set(key, next);
    };
    for (const { node, el, where } of leaves) add(el, node.data, where);
    // What a select and a text field show is not a text node.
    for (const root of roots) {
      root.el.querySelectorAll<HTMLSelectElement>("select").forEach((s) => {
        if (shown(s)) add(s, s.selectedOptions[0]?.text ?? "", root.where, "control");
      });
      root.el
        .querySelectorAll<HTMLInputElement>("input:not([type]), input[type=text], input[type=number], textarea")
        .forEach((i) => {
          if (shown(i) && i.value.trim() !== "") add(i, i.value, root.where, "control");
        });
    }
    report.runs = [...merged.values()];
  }

  // ---- Controls: what a finger can hit.
  if (want("controls")) {
    const SELECTOR =
      "button, input:not([type=hidden]), select, textarea, a[href], [role=slider], [role=button], [data-drag]";
    const seen = new Set<Element>();
    for (const root of roots) {
      root.el.querySelectorAll(SELECTOR).forEach((el) => {
        if (seen.has(el) || !shown(el)) return;
        seen.add(el);
        let box = el.getBoundingClientRect();
        if (box.width === 0 && box.height === 0) return;
        const bigger = (b: DOMRect) => {
          if (b.width * b.height > box.width * box.height) box = b;
        };
        // A box or a radio in its label: the label is the target.
        if (el instanceof HTMLInputElement && (el.type === "checkbox" || el.type === "radio")) {
          const label = el.closest("label") ?? el.labels?.[0] ?? null;
          if (label !== null) bigger(label.getBoundingClientRect());
        }
        // A dragged point: the larger of its box and a (transparent) hit shape at its centre.
        if (el instanceof SVGElement) {
          const cx = box.x + box.width / 2;
          const cy = box.y + box.height / 2;
          // Its own, its siblings', or those of its layer (a group of hit circles over the points).
          const layer = el.closest("g.layer");
          const candidates = [
            ...el.querySelectorAll("[class*=hit]"),
            ...(el.parentElement?.children ?? []),
            ...(layer === null ? [] : layer.querySelectorAll("[class*=hit]")),
          ];
          for (const h of candidates) {
            if (h === el || !(h instanceof SVGGraphicsElement) || !/hit/.test(h.getAttribute("class") ?? "")) continue;
            const b = h.getBoundingClientRect();
            if (Math.abs(b.x + b.width / 2 - cx) < 1.5 && Math.abs(b.y + b.height / 2 - cy) < 1.5) bigger(b);
          }
        }
        const name =
          el.getAttribute("aria-label") ?? el.getAttribute("title") ?? (el.textContent ?? "").trim() ?? el.tagName;
        report.controls.push({
          name: cut(name === "" ? el.tagName.toLowerCase() : name),
          path: pathOf(el),
          width: round(box.width, 1),
          height: round(box.height, 1),
          where: root.where,
        });
      });
    }
  }

  // ---- Text boxes: each SVG text, each formula, each line of every other text node.
  interface Unit {
    node: Node;
    el: Element;
    text: string;
    boxes: DOMRect[];
    where: "slide" | "bar";
  }
  const units: Unit[] = [];
  if (want("overlaps") || want("clipping") || want("curves")) {
    const done = new Set<Element>();
    for (const { node, el, where } of leaves) {
      const text = el.closest("svg text");
      const katex = formulaOf(el);
      if (text !== null) {
        if (done.has(text)) continue;
        done.add(text);
        const b = text.getBoundingClientRect();
        if (b.width > 0 && b.height > 0)
          units.push({ node: text, el: text, text: cut(text.textContent ?? ""), boxes: [b], where });
      } else if (katex !== null) {
        if (done.has(katex)) continue;
        done.add(katex);
        // One box per unbreakable piece (the children of .katex-html: bases with their struts, and tags).
        const bases = [...(katex.querySelector(".katex-html")?.children ?? [])];
        const boxes = (bases.length > 0 ? bases : [katex])
          .map((e) => e.getBoundingClientRect())
          .filter((b) => b.width > 0.5 && b.height > 0.5);
        if (boxes.length > 0) units.push({ node: katex, el: katex, text: cut(texOf(katex)), boxes, where });
      } else {
        const range = document.createRange();
        range.selectNodeContents(node);
        const boxes = [...range.getClientRects()].filter((b) => b.width > 0.5 && b.height > 0.5);
        if (boxes.length > 0) units.push({ node, el, text: cut(node.data), boxes, where });
      }
    }
  }

  if (want("overlaps")) {
    const MIN = 2;
    // Upright, the slide scrolls under step controls that stay in view: what they cover now is
    // read by scrolling, not hidden by the layout.
    const scrolls = document.querySelector(".deck")?.classList.contains("portrait") === true;
    const sticky = (u: (typeof units)[number]) => u.el.closest(".step-controls") !== null;
    for (let i = 0; i < units.length; i++) {
      const u = units[i]!;
      for (let j = i + 1; j < units.length; j++) {
        const v = units[j]!;
        if (u.node.contains(v.node) || v.node.contains(u.node)) continue;
        if (scrolls && sticky(u) !== sticky(v)) continue;
        let hit: { w: number; h: number } | null = null;
        for (const a of u.boxes) {
          for (const b of v.boxes) {
            const w = Math.min(a.right, b.right) - Math.max(a.left, b.left);
            const h = Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top);
            if (w > MIN && h > MIN && (hit === null || w * h > hit.w * hit.h)) hit = { w, h };
          }
        }
        if (hit !== null)
          report.overlaps.push({
            a: u.text,
            b: v.text,
            pathA: pathOf(u.el),
            pathB: pathOf(v.el),
            width: round(hit.w, 1),
            height: round(hit.h, 1),
          });
      }
    }
  }

  // ---- Labels on a curve: samples of every curve, piece and basis function inside a label's box.
  if (want("curves")) {
    const labels = units.filter((u) => u.el instanceof SVGTextElement && u.el.closest("svg.figure") !== null);
    const curves = [...slide.querySelectorAll<SVGPathElement>("svg.figure path.curve, path.piece, path.basis")].filter(
      (p) => shown(p) && (p.getAttribute("d") ?? "") !== "",
    );
    const meets = (a: DOMRect, b: DOMRect) =>
      a.left < b.right - 2 && b.left + 2 < a.right && a.top < b.bottom - 2 && b.top + 2 < a.bottom;
    for (const path of curves) {
      // Sampling is what costs: only curves whose box meets a label's box of their figure are sampled.
      const svg = path.ownerSVGElement;
      const box = path.getBoundingClientRect();
      const near = labels.filter((l) => (svg === null || svg.contains(l.el)) && meets(box, l.boxes[0]!));
      if (near.length === 0) continue;
      const length = path.getTotalLength();
      const m = path.getScreenCTM();
      if (!(length > 0) || m === null) continue;
      const scale = Math.sqrt(Math.abs(m.a * m.d - m.b * m.c));
      const n = Math.min(600, Math.max(200, Math.ceil((length * scale) / 4)));
      const samples: [number, number][] = [];
      for (let i = 0; i < n; i++) {
        const p = path.getPointAtLength((length * i) / (n - 1));
        const q = new DOMPoint(p.x, p.y).matrixTransform(m);
        samples.push([q.x, q.y]);
      }
      for (const label of near) {
        const b = label.boxes[0]!;
        const inside = samples.find(([x, y]) => x > b.left + 2 && x < b.right - 2 && y > b.top + 2 && y < b.bottom - 2);
        if (inside !== undefined)
          report.onCurve.push({
            text: label.text,
            path: pathOf(label.el),
            curve: path.getAttribute("class") ?? "",
            at: [round(inside[0], 1), round(inside[1], 1)],
          });
      }
    }
  }

  // ---- What sticks out of the stage: text boxes and figures.
  if (want("clipping")) {
    const s = stage.getBoundingClientRect();
    // Inside a box that scrolls up and down (the slide on a phone), what is below it is within reach;
    // sideways scrolling is not reading (WCAG's reflow), so what sticks out left or right counts.
    const scrollsDown = (el: Element): boolean => {
      for (let e = el.parentElement; e !== null && e !== stage; e = e.parentElement)
        if (/auto|scroll/.test(style(e).overflowY) && e.scrollHeight > e.clientHeight) return true;
      return false;
    };
    const out = (b: DOMRect, el: Element) =>
      Math.max(s.left - b.left, b.right - s.right, scrollsDown(el) ? 0 : Math.max(s.top - b.top, b.bottom - s.bottom));
    for (const u of units) {
      if (u.where !== "slide") continue;
      const by = Math.max(...u.boxes.map((b) => out(b, u.el)));
      if (by > 2) report.clipped.push({ what: u.text, path: pathOf(u.el), by: round(by, 1) });
    }
    slide.querySelectorAll("svg.figure").forEach((f) => {
      if (!shown(f)) return;
      const by = out(f.getBoundingClientRect(), f);
      if (by > 2)
        report.clipped.push({
          what: f.getAttribute("aria-label")?.slice(0, 30) ?? "figure",
          path: pathOf(f),
          by: round(by, 1),
        });
    });
  }

  // ---- Marks of the figures: stroke (or fill, the better of both) against the page behind the figure.
  if (want("contrast")) {
    const MARKS = "path, line, circle, rect, polygon, polyline, ellipse";
    slide.querySelectorAll<SVGGraphicsElement>("svg.figure").forEach((figure) => {
      if (!shown(figure)) return;
      const behind = backgroundOf(figure.parentElement);
      figure.querySelectorAll<SVGGraphicsElement>(MARKS).forEach((el) => {
        if (!shown(el)) return;
        const s = style(el);
        const opacity = opacityOf(el);
        const paints: { colour: string; c: number }[] = [];
        const stroke = parse(s.stroke);
        const fill = parse(s.fill);
        const strokeAlpha = (stroke?.[3] ?? 0) * (parseFloat(s.strokeOpacity) || 0) * opacity;
        const fillAlpha = (fill?.[3] ?? 0) * (parseFloat(s.fillOpacity) || 0) * opacity;
        if (stroke !== null && strokeAlpha > 0.1 && parseFloat(s.strokeWidth) > 0)
          paints.push({ colour: s.stroke, c: contrast(over(stroke, behind, strokeAlpha / stroke[3]), behind) });
        if (fill !== null && fillAlpha > 0.1 && el.tagName !== "line" && el.tagName !== "polyline")
          paints.push({ colour: s.fill, c: contrast(over(fill, behind, fillAlpha / fill[3]), behind) });
        if (paints.length === 0) return;
        // Nothing drawn: an empty path or a zero-size shape.
        const b = el.getBoundingClientRect();
        if (b.width < 0.5 && b.height < 0.5) return;
        const best = paints.reduce((a, p) => (p.c > a.c ? p : a));
        let decorative = false;
        for (let e: Element | null = el; e !== null && e !== figure; e = e.parentElement)
          if (/grid|guide/.test(e.getAttribute("class") ?? "")) decorative = true;
        report.marks.push({
          path: pathOf(el),
          decorative,
          colour: best.colour,
          background: css(behind),
          contrast: round(best.c, 2),
        });
      });
    });
  }

  // ---- Words for students: no NaN, no exponents, no "the kernel".
  if (want("words")) {
    const PROBLEMS: [string, RegExp][] = [
      ["NaN", /\bNaN\b/],
      ["Infinity", /\bInfinity\b/],
      ["exponent", /(?<![A-Za-z])\d+(?:\.\d+)?e[-+−]?\d+\b/],
      ["the kernel", /\bthe kernel/i],
      ["differ by at most 0", /differ by at most 0(?![.,]\d)/i],
    ];
    const check = (text: string, el: Element) => {
      for (const [problem, re] of PROBLEMS)
        if (re.test(text)) report.words.push({ text: cut(text, 60), problem, path: pathOf(el) });
    };
    // Text runs of one element together (a number may be split over nodes), and each formula's TeX.
    const byElement = new Map<Element, string>();
    const formulas = new Set<Element>();
    for (const { node, el } of leaves) {
      const katex = formulaOf(el);
      if (katex !== null) formulas.add(katex);
      else byElement.set(el, (byElement.get(el) ?? "") + node.data);
    }
    byElement.forEach((text, el) => check(text, el));
    formulas.forEach((k) => check(texOf(k), k));
  }

  report.ms = round(performance.now() - started, 1);
  return report;
}

/**
 * Runs the probe in the page. The TypeScript runners (tsx, Vitest) may wrap the probe's inner
 * functions in a `__name` helper that the page lacks; the page gets a harmless one first.
 */
export async function measure(page: import("playwright-core").Page, options: ProbeOptions = {}): Promise<Report> {
  await page.evaluate(() => {
    const g = globalThis as { __name?: unknown };
    g.__name ??= (f: unknown) => f;
  });
  return page.evaluate(probe, options);
}
