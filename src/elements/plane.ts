/**
 * The parts the curve elements share: the box a plane figure shows for given points (their extent
 * with a margin, widened to the figure's aspect, so the curve is not distorted), and the knot
 * strip under a curve. Pure but for the strip.
 */
import type { Box } from "../figures/constrain.js";
import { r2 } from "../figures/frame.js";
import type { InsertionFrame } from "../figures/insertionLayer.js";
import { planeFigure, type PlaneFigure } from "../figures/planeFigure.js";
import { xys } from "../figures/xy.js";
import type { Insertion } from "../kernel/index.js";
import { formatFraction } from "../figures/fraction.js";
import { knotAxis } from "../figures/knotAxis.js";
import { knotFrame } from "../figures/knotFrame.js";
import type { Spline } from "../kernel/index.js";
import type { Frame } from "../figures/frame.js";

export const WIDTH = 620;
export const HEIGHT = 300;

/** The box of `points` for a figure of width × height: their extent, 12% more each side, at the figure's aspect. */
export function planeBox(points: readonly (readonly number[])[], width = WIDTH, height = HEIGHT): Box {
  const xs = points.map((p) => p[0]!);
  const ys = points.map((p) => p[1]!);
  let [x0, x1] = [Math.min(...xs), Math.max(...xs)];
  let [y0, y1] = [Math.min(...ys), Math.max(...ys)];
  const pad = 0.12 * Math.max(x1 - x0, y1 - y0, 1e-6);
  [x0, x1, y0, y1] = [x0 - pad, x1 + pad, y0 - pad, y1 + pad];
  const aspect = width / height;
  const w = x1 - x0;
  const h = y1 - y0;
  if (w / h < aspect) {
    const grow = (h * aspect - w) / 2;
    [x0, x1] = [x0 - grow, x1 + grow];
  } else {
    const grow = (w / aspect - h) / 2;
    [y0, y1] = [y0 - grow, y1 + grow];
  }
  return { x: [x0, x1], y: [y0, y1] };
}

/**
 * The plane figure of a curve element: the box of its points, the points named p₁, p₂, ... and
 * dragged (or moved with the keys), and `layers` over the polygon for the element's own marks.
 */
export function curveFigure(
  host: HTMLElement,
  spline: Spline,
  layers: readonly string[],
  onMove: (i: number, to: readonly number[]) => void,
): PlaneFigure & { redraw(spline: Spline, moved?: number): void } {
  const fig = planeFigure(host, {
    width: WIDTH,
    height: HEIGHT,
    box: planeBox(spline.points),
    over: layers,
    name: (i) => `p${SUB(i + 1)}`,
    points: { textOf: (i) => `p${SUB(i + 1)}` },
    onMove,
  });
  return {
    ...fig,
    // After a drag only the moved point and the spans it acts on are drawn again.
    redraw(s, moved) {
      if (moved === undefined) fig.draw(s);
      else {
        fig.curve.update(s, moved);
        fig.polygon.update(xys(s.points), moved);
      }
    },
  };
}

/** A point on the curve with its label (f(t)), in layer `layer` of the figure; `at(null)` hides it. */
export function curveMark(
  f: Frame,
  layer: string,
  radius: number,
): { at(p: readonly number[] | null, label: string): void } {
  const mark = f.layer(layer).append("g").attr("class", "element-mark");
  mark.append("circle").attr("r", radius).attr("class", "curve-point");
  mark.append("text").attr("dy", "-1em").attr("text-anchor", "middle");
  return {
    at(p, label) {
      mark.attr("visibility", p === null ? "hidden" : "visible");
      if (p === null) return;
      mark.attr("transform", `translate(${r2(f.x(p[0]!))},${r2(f.y(p[1]!))})`);
      mark.select("text").text(label);
    },
  };
}

/**
 * Step k (from 1) of a run of insertions from `start`: the polygons before and after it, with its
 * weights; null at step 0.
 */
export function insertionStep(steps: readonly Insertion[], k: number, start: Spline): InsertionFrame | null {
  if (k <= 0 || steps.length === 0) return null;
  const ins = steps[Math.min(k, steps.length) - 1]!;
  const before = k > 1 ? steps[Math.min(k, steps.length) - 2]!.spline : start;
  return { before: xys(before.points), after: xys(ins.spline.points), weights: ins.weights };
}

/** A knot axis under a curve: the knots as stacks of dots, optionally the Greville abscissae. */
export function knotStrip(
  host: HTMLElement,
  spline: Spline,
  o: { greville: boolean },
): { frame: Frame; draw(knots: readonly number[], degree: number): void } {
  const most = Math.max(...runLengths(spline.knots));
  const f = knotFrame(host, { height: 56 + most * 12 + (o.greville ? 44 : 0), layers: ["axis"] });
  f.x.domain([spline.knots[0]!, spline.knots[spline.knots.length - 1]!]);
  const axis = knotAxis(f.layer("axis"), { x: f.x, baseline: 16 + most * 12, greville: o.greville });
  return {
    frame: f,
    draw(knots, degree) {
      axis.draw(knots, degree);
      const list = knots.map((k) => formatFraction(k)).join(", ");
      f.describe(`The knot vector [${list}] on an axis${o.greville ? ", with its Greville abscissae" : ""}.`);
    },
  };
}

function runLengths(knots: readonly number[]): number[] {
  const out: number[] = [];
  knots.forEach((k, i) => {
    if (i > 0 && k === knots[i - 1]) out[out.length - 1]!++;
    else out.push(1);
  });
  return out;
}

export const SUB = (n: number): string =>
  String(n)
    .split("")
    .map((d) => "₀₁₂₃₄₅₆₇₈₉"[Number(d)] ?? d)
    .join("");
