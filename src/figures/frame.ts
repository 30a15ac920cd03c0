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
  /** Keep one unit in x as long as one in y. */
  equalAspect?: boolean;
}

export function frame(parent: HTMLElement, o: FrameOptions): Frame {
  const m = o.margin ?? { top: 16, right: 16, bottom: 28, left: 36 };
  const svg = select(parent)
    .append("svg")
    .attr("class", "figure")
    .attr("viewBox", `0 0 ${o.width} ${o.height}`)
    .attr("role", "img")
    .attr("aria-label", o.label);
  const x = scaleLinear()
    .domain(o.x)
    .range([m.left, o.width - m.right]);
  const y = scaleLinear()
    .domain(o.y)
    .range([o.height - m.bottom, m.top]);
  if (o.equalAspect === true) fitEqual(x, y);
  const layers = new Map<string, G>();
  for (const name of o.layers) layers.set(name, svg.append("g").attr("class", `layer layer-${name}`));
  return {
    svg,
    x,
    y,
    width: o.width,
    height: o.height,
    layer(name) {
      const g = layers.get(name);
      if (g === undefined) throw new Error(`no layer ${name}`);
      return g;
    },
    describe(text) {
      svg.attr("aria-label", text);
    },
  };
}

/** Widens one domain so that a unit has the same length in pixels along both axes. */
export function fitEqual(x: ScaleLinear<number, number>, y: ScaleLinear<number, number>): void {
  const [x0, x1] = x.domain() as [number, number];
  const [y0, y1] = y.domain() as [number, number];
  const [r0, r1] = x.range() as [number, number];
  const [s0, s1] = y.range() as [number, number];
  const px = Math.abs(r1 - r0) / (x1 - x0);
  const py = Math.abs(s1 - s0) / (y1 - y0);
  if (px > py) {
    const half = (Math.abs(r1 - r0) / py - (x1 - x0)) / 2;
    x.domain([x0 - half, x1 + half]);
  } else {
    const half = (Math.abs(s1 - s0) / px - (y1 - y0)) / 2;
    y.domain([y0 - half, y1 + half]);
  }
}

/** Pixel coordinates rounded to 0.01, so that rendered SVG is stable and small. */
export const r2 = (v: number): number => Math.round(v * 100) / 100;
