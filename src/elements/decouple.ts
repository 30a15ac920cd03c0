/**
 * `<bspline-decouple>`: a B-spline as Bézier pieces: insert each interior knot until its multiplicity
 * is D (the kernel's decouple trace, one step per insertion), then read off each piece's D + 1
 * Bézier points, every piece in its own colour and dash (a polygon is never solid: the curve is).
 */
import { decouple, type Decoupling, type Spline } from "../kernel/index.js";
import { formatFraction } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
import { insertionLayer } from "../figures/insertionLayer.js";
import { pieceColour, polygonDash } from "../figures/palette.js";
import { SplineElement, type ElementState, type Figure } from "./base.js";
import { curveFigure, insertionStep, knotStrip } from "./plane.js";

export class BsplineDecouple extends SplineElement {
  protected stepNames(spline: Spline): readonly string[] {
    const d = decouple(spline);
    return [...d.steps.map((s) => `Insert ${formatFraction(s.t)}`), "The Bézier pieces"];
  }
  protected build(host: HTMLElement, state: ElementState): Figure {
    const fig = curveFigure(host, state.spline, ["insertion", "pieces"], (i, to) => this.movePoint(i, to));
    const layer = insertionLayer(fig.frame.layer("insertion"), { x: fig.frame.x, y: fig.frame.y, labels: false });
    const pieces = fig.frame.layer("pieces");
    const strip = knotStrip(host, state.spline, { greville: false });
    return {
      draw: (s, moved) => {
        const d: Decoupling = decouple(s.spline);
        fig.redraw(s.spline, moved);
        const k = Math.min(s.step, d.steps.length);
        const last = s.step > d.steps.length;
        layer.draw(last ? null : insertionStep(d.steps, k, s.spline), 0);
        strip.draw(k === 0 ? s.spline.knots : d.steps[k - 1]!.spline.knots, s.spline.degree);
        const px = (p: readonly number[]) => `${r2(fig.frame.x(p[0]!))},${r2(fig.frame.y(p[1]!))}`;
        pieces
          .selectAll("polyline")
          .data(last ? d.segments : [])
          .join("polyline")
          .attr("class", (_seg, i) => `bezier-piece ${polygonDash(i)}`)
          .attr("fill", "none")
          .attr("stroke", (_seg, i) => pieceColour(i))
          .attr("stroke-width", 3)
          .attr("points", (seg) => seg.points.map(px).join(" "));
        // Each piece's Bézier points: its ends are shared with its neighbours, on the curve.
        pieces
          .selectAll("circle")
          .data(last ? d.segments.flatMap((seg, i) => seg.points.map((p) => ({ p, i }))) : [])
          .join("circle")
          .attr("class", "bezier-point")
          .attr("r", 4.5)
          .attr("fill", (e) => pieceColour(e.i))
          .attr("cx", (e) => r2(fig.frame.x(e.p[0]!)))
          .attr("cy", (e) => r2(fig.frame.y(e.p[1]!)));
        fig.frame.describe(this.describe(s));
      },
    };
  }
  protected describe(s: ElementState): string {
    const d = decouple(s.spline);
    if (s.step === 0) {
      const n = d.steps.length;
      return `Decoupling: insert each knot inside until it occurs ${s.spline.degree} times (${n} insertions).`;
    }
    if (s.step <= d.steps.length)
      return `Insertion ${s.step} of ${d.steps.length}: ${formatFraction(d.steps[s.step - 1]!.t)}.`;
    const D = s.spline.degree;
    const n = d.segments.length;
    return `${n} Bézier pieces of degree ${D}, each with its own ${D + 1} control points (its colour and dash).`;
  }
}
