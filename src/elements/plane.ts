/**
 * The parts the curve elements share: the box a plane figure shows for given points (their extent
 * with a margin, widened to the figure's aspect, so the curve is not distorted), and the knot
 * strip under a curve. Pure but for the strip.
 */
import type { Box } from "../figures/constrain.js";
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
