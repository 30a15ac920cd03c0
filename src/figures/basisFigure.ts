import { axes } from "./axes.js";
import { basisGraph, type BasisGraph, type BasisGraphDraw } from "./basisGraph.js";
import { frame, type Frame } from "./frame.js";

export interface BasisFigureOptions {
  width: number;
  height: number;
  /** The y range: a little more than [0, 1], where the basis functions lie. */
  y: [number, number];
  margin: { top: number; right: number; bottom: number; left: number };
  /** The text alternative until the slide describes the figure (default: none). */
  label?: string;
  yTicks: readonly number[];
  /** Where to put the x ticks, from the knot vector drawn (default: the scale's own ticks). */
  xTicks?: (knots: readonly number[], degree: number) => readonly number[];
  yLabel: string;
  /** Layers of the slide's own, under the basis functions (over the axes) and over them. */
  under?: readonly string[];
  over?: readonly string[];
  /** Draw their sum too (a dashed line at 1). */
  sum?: boolean;
  /** A basis function was pointed at or focused (i), or left (null). */
  onFocus?(i: number | null): void;
}

/** The basis functions of a knot vector over its domain, with axes: the figure of a basis. */
export interface BasisFigure {
  frame: Frame;
  graph: BasisGraph;
  /** Draws the axes and every basis function of the knot vector (the x range is its domain). */
  draw(knots: readonly number[], degree: number, style?: BasisGraphDraw): ReturnType<BasisGraph["draw"]>;
}

export function basisFigure(parent: HTMLElement, o: BasisFigureOptions): BasisFigure {
  /** The knot vector of the last draw, for the ticks. */
  let drawn: { knots: readonly number[]; degree: number } = { knots: [0, 1], degree: 1 };
  const f = frame(parent, {
    width: o.width,
    height: o.height,
    x: [0, 1],
    y: o.y,
    label: o.label ?? "",
    layers: ["axes", ...(o.under ?? []), "basis", ...(o.over ?? [])],
    margin: o.margin,
  });
  const ax = axes(f.layer("axes"), {
    x: f.x,
    y: f.y,
    yTicks: o.yTicks,
    yLabel: o.yLabel,
    ...(o.xTicks === undefined ? {} : { xTicks: () => o.xTicks!(drawn.knots, drawn.degree) }),
  });
  const graph = basisGraph(f.layer("basis"), {
    x: f.x,
    y: f.y,
    ...(o.sum === undefined ? {} : { sum: o.sum }),
    ...(o.onFocus === undefined ? {} : { onFocus: (i: number | null) => o.onFocus!(i) }),
  });
  return {
    frame: f,
    graph,
    draw(knots, degree, style) {
      f.x.domain([knots[0]!, knots[knots.length - 1]!]);
      drawn = { knots, degree };
      ax.draw();
      return graph.draw(knots, degree, style);
    },
  };
}
