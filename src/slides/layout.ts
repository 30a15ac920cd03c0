import type { KnotEditor, KnotVectorValue } from "../figures/knotEditor.js";
import { parseKnotText } from "../figures/parseKnots.js";
import { prose } from "../figures/math.js";
import type { SlideView } from "../deck/types.js";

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

/**
 * A paragraph (prose with $TeX$) that appears from the step named `from` on; none: always.
 * (A number is the old form, for slides not yet declared with defineSlide.)
 */
export function para(
  parent: HTMLElement,
  text: string,
  from: string | number = 0,
  tag: keyof HTMLElementTagNameMap = "p",
): HTMLElement {
  const el = prose(text, tag);
  if (from !== 0 && from !== "") el.dataset.from = String(from);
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
  const points = text.split(";").map((p) => p.split(",").map(linkNumber));
  if (points.length === 0 || points.some((p) => p.length !== dim || p.some((v) => v === null))) return null;
  return points as number[][];
}

/** Numbers as link text: "1.2,3,-0.5" with 3 decimals. */
export function encodeValues(values: readonly number[]): string {
  return values.map((v) => String(Math.round(v * 1000) / 1000)).join(",");
}

/** A number written in a link: finite, and not an empty entry (which Number() would read as 0). */
export function linkNumber(text: string): number | null {
  if (text.trim() === "") return null;
  const v = Number(text);
  return Number.isFinite(v) ? v : null;
}

/** undefined when absent, null when not `count` finite numbers. */
export function decodeValues(text: string | null, count: number): number[] | null | undefined {
  if (text === null) return undefined;
  const values = text.split(",").map(linkNumber);
  return values.length === count && values.every((v) => v !== null) ? values : null;
}

/** A slide's knot vector in its link: ?knots=0,0,0,2,4,4,4&degree=3, left out when it is the default. */
export function knotVectorLink(
  editor: KnotEditor,
  defaults: KnotVectorValue,
): Required<Pick<SlideView, "state" | "restore">> {
  return {
    state() {
      const v = editor.value();
      return v.knots.join(",") === defaults.knots.join(",") && v.degree === defaults.degree
        ? {}
        : { knots: v.knots.join(","), degree: String(v.degree) };
    },
    restore(params) {
      const knots = params.get("knots");
      if (knots === null) {
        const v = editor.value();
        if (v.knots.join(",") !== defaults.knots.join(",") || v.degree !== defaults.degree)
          editor.set(defaults.knots, defaults.degree);
        return null;
      }
      const parsed = parseKnotText(knots);
      const degree = linkNumber(params.get("degree") ?? String(defaults.degree));
      if (!parsed.ok) return `The knot vector in this link was refused: ${parsed.message}`;
      if (degree === null) return "The degree in this link is not a number; the slide keeps its knot vector.";
      // The editor keeps what it shows now if the link's vector is refused.
      const problems = editor.set(parsed.knots, degree);
      return problems.length > 0 ? `The knot vector in this link was refused: ${problems.join(" ")}` : null;
    },
  };
}

/** A slide's list of numbers (control values) in its link as ?v=..., left out when it is the default. */
export function valuesLink(
  get: () => readonly number[],
  set: (v: number[]) => void,
  defaults: readonly number[],
): Required<Pick<SlideView, "state" | "restore">> {
  return {
    state: () => (encodeValues(get()) === encodeValues(defaults) ? {} : { v: encodeValues(get()) }),
    restore(params) {
      const v = decodeValues(params.get("v"), defaults.length);
      if (v === undefined) {
        set([...defaults]);
        return null;
      }
      if (v === null)
        return `The control values in this link could not be read (${defaults.length} numbers); the slide shows its own.`;
      set(v);
      return null;
    },
  };
}

/** A slide's plane control points in its link as ?p=x,y;x,y..., left out when they are the default. */
export function pointsLink(
  get: () => readonly (readonly number[])[],
  set: (p: [number, number][]) => void,
  defaults: readonly (readonly number[])[],
): Required<Pick<SlideView, "state" | "restore">> {
  return {
    state: () => (encodePoints(get()) === encodePoints(defaults) ? {} : { p: encodePoints(get()) }),
    restore(params) {
      const p = params.get("p");
      if (p === null) {
        set(defaults.map((q) => [q[0]!, q[1]!]));
        return null;
      }
      const decoded = decodePoints(p, 2);
      if (decoded === null || decoded.length !== defaults.length)
        return `The points in this link could not be read (${defaults.length} pairs x,y); the slide keeps what it shows.`;
      set(decoded as [number, number][]);
      return null;
    },
  };
}

type Link = Required<Pick<SlideView, "state" | "restore">>;

/** One number in a slide's link, within [min, max] (whole numbers only if `whole`). */
export function numberLink(
  name: string,
  get: () => number,
  set: (v: number) => void,
  o: { initial: number; min: number; max: number; whole?: boolean; what: string },
): Link {
  return {
    state: () => (get() === o.initial ? {} : { [name]: String(get()) }),
    restore(params) {
      const text = params.get(name);
      if (text === null) {
        set(o.initial);
        return null;
      }
      const v = linkNumber(text);
      if (v === null || v < o.min || v > o.max || (o.whole === true && !Number.isInteger(v))) {
        return `The ${o.what} in this link ("${text}") must be ${o.whole === true ? "a whole number" : "a number"} from ${o.min} to ${o.max}; the slide keeps ${o.what} = ${get()}.`;
      }
      set(v);
      return null;
    },
  };
}

/** Several links of one slide as one: their parameters together; the first problem is reported. */
export function links(...parts: Link[]): Link {
  return {
    state: () => Object.assign({}, ...parts.map((p) => p.state())) as Record<string, string>,
    restore(params) {
      const problems = parts.map((p) => p.restore(params)).filter((m): m is string => m !== null);
      return problems.length === 0 ? null : problems.join(" ");
    },
  };
}
