import { scaleLinear, type ScaleLinear } from "d3-scale";
import { select, type Selection } from "d3-selection";

export type G = Selection<SVGGElement, unknown, null, undefined>;

/** A figure's drawing surface: one SVG, one pair of scales from math to pixels, named layers. */
export interface Frame {
  svg: Selection<SVGSVGElement, unknown, null, undefined>;
  x: ScaleLinear<number, number>;
  y: ScaleLinear<number, number>;
  width: number;
  height: number;
  layer(name: string): G;
  /** Shows or hides a layer (the class layer-hidden on its group: it stays in place, unseen and unfocusable). */
  show(name: string, visible: boolean): void;
  /** Sets the figure's text alternative: what it shows now. */
  describe(text: string): void;
}

export interface FrameOptions {
  width: number;
  height: number;
  margin?: { top: number; right: number; bottom: number; left: number };
  x: [number, number];
  y: [number, number];
  label: string;
  /** Layers, back to front. */
  layers: readonly string[];
  /** Nothing is drawn outside the figure's box (the class clip; default: drawings may overflow it). */
  clip?: boolean;
}

export function frame(parent: HTMLElement, o: FrameOptions): Frame {
  const m = o.margin ?? { top: 16, right: 16, bottom: 28, left: 36 };
  const svg = select(parent)
    .append("svg")
    .attr("class", "figure")
    .attr("viewBox", `0 0 ${o.width} ${o.height}`)
    .attr("role", "img")
    .attr("aria-label", o.label)
    .classed("clip", o.clip === true);
  keepUnits(svg.node()!, o.width);
  const x = scaleLinear()
    .domain(o.x)
    .range([m.left, o.width - m.right]);
  const y = scaleLinear()
    .domain(o.y)
    .range([o.height - m.bottom, m.top]);
  const layers = new Map<string, G>();
  for (const name of o.layers) layers.set(name, svg.append("g").attr("class", `layer layer-${name}`));
  const layer = (name: string): G => {
    const g = layers.get(name);
    if (g === undefined) throw new Error(`no layer ${name}`);
    return g;
  };
  return {
    svg,
    x,
    y,
    width: o.width,
    height: o.height,
    layer,
    show(name, visible) {
      layer(name).classed("layer-hidden", !visible);
    },
    describe(text) {
      svg.attr("aria-label", text);
    },
  };
}

/**
 * Each figure's `--u`: its SVG units per CSS pixel of the stage, so that CSS can size labels and
 * strokes in pixels whatever the viewBox (`font-size: calc(var(--label) * var(--u))`). One
 * observer for all figures; a figure out of view (no width) keeps its last value.
 */
const widths = new WeakMap<Element, number>();
let sizes: ResizeObserver | undefined;
function keepUnits(svg: SVGSVGElement, viewBoxWidth: number): void {
  if (typeof ResizeObserver === "undefined") return;
  widths.set(svg, viewBoxWidth);
  sizes ??= new ResizeObserver((entries) => {
    for (const e of entries) {
      const w = e.contentBoxSize?.[0]?.inlineSize ?? e.contentRect.width;
      const vb = widths.get(e.target);
      if (w > 0 && vb !== undefined) (e.target as SVGSVGElement).style.setProperty("--u", (vb / w).toFixed(3));
    }
  });
  sizes.observe(svg);
}

/** Pixel coordinates rounded to 0.01, so that rendered SVG is stable and small. */
export const r2 = (v: number): number => Math.round(v * 100) / 100;
