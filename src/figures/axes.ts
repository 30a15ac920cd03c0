import type { ScaleLinear } from "d3-scale";
import { formatFraction } from "./fraction.js";
import { r2, type G } from "./frame.js";

export interface AxesOptions {
  x: ScaleLinear<number, number>;
  y: ScaleLinear<number, number>;
  /** Where to put the x ticks (math units), or how to find them at each draw; default: the scale's own ticks. */
  xTicks?: readonly number[] | (() => readonly number[]);
  yTicks?: readonly number[] | number;
  xLabel?: string;
  yLabel?: string;
}

/**
 * A horizontal axis at y = 0 (or the bottom) and a vertical one at the left, with ticks. The labels
 * stand off the axes by fractions of an em, so they keep clear of them at any label size.
 */
export function axes(g: G, o: AxesOptions): { draw(): void } {
  const group = g.append("g").attr("class", "axes");
  /** What the axes were last drawn from: a figure redrawn at each pointer move mostly keeps its axes. */
  let drawn = "";
  return {
    draw() {
      const [x0, x1] = o.x.range() as [number, number];
      const [ya, yb] = o.y.domain() as [number, number];
      const yZero = r2(o.y(Math.min(Math.max(0, Math.min(ya, yb)), Math.max(ya, yb))));
      const [yBottom, yTop] = o.y.range() as [number, number];
      const xTicks = (typeof o.xTicks === "function" ? o.xTicks() : o.xTicks) ?? o.x.ticks(6);
      const yTicks = typeof o.yTicks === "number" || o.yTicks === undefined ? o.y.ticks(o.yTicks ?? 4) : o.yTicks;
      const inputs = JSON.stringify([o.x.domain(), o.x.range(), o.y.domain(), o.y.range(), xTicks, yTicks]);
      if (inputs === drawn) return;
      drawn = inputs;
      group
        .selectAll("line.axis-x")
        .data([0])
        .join("line")
        .attr("class", "axis-x")
        .attr("x1", x0)
        .attr("x2", x1)
        .attr("y1", yZero)
        .attr("y2", yZero);
      group
        .selectAll("line.axis-y")
        .data([0])
        .join("line")
        .attr("class", "axis-y")
        .attr("x1", x0)
        .attr("x2", x0)
        .attr("y1", yBottom)
        .attr("y2", yTop);
      group
        .selectAll<SVGTextElement, number>("text.tick-x")
        .data(xTicks)
        .join("text")
        .attr("class", "tick-x")
        .attr("x", (v) => r2(o.x(v)))
        .attr("y", yZero)
        .attr("dy", "1.1em")
        .attr("text-anchor", "middle")
        .text((v) => formatFraction(v));
      group
        .selectAll<SVGTextElement, number>("text.tick-y")
        .data(yTicks)
        .join("text")
        .attr("class", "tick-y")
        .attr("x", x0)
        .attr("dx", "-0.4em")
        .attr("y", (v) => r2(o.y(v)))
        .attr("dy", "0.35em")
        .attr("text-anchor", "end")
        .text((v) => formatFraction(v));
      group
        .selectAll("text.axis-label-y")
        .data(o.yLabel === undefined ? [] : [o.yLabel])
        .join("text")
        .attr("class", "axis-label-y")
        .attr("x", x0)
        .attr("dx", "0.4em")
        .attr("y", yTop)
        .attr("dy", "1em")
        .text((d) => d);
      group
        .selectAll("text.axis-label-x")
        .data(o.xLabel === undefined ? [] : [o.xLabel])
        .join("text")
        .attr("class", "axis-label-x")
        .attr("x", x1)
        .attr("y", yZero)
        .attr("dy", "-0.4em")
        .attr("text-anchor", "end")
        .text((d) => d);
    },
  };
}
