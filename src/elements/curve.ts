/**
 * `<bspline-curve>`: a B-spline curve whose control points are dragged, over its knot axis with the
 * Greville abscissae; with t, the point f(t) marked on the curve.
 */
import { evaluate, type Spline } from "../kernel/index.js";
import { formatFraction } from "../figures/fraction.js";
import { planeFigure } from "../figures/planeFigure.js";
import { r2 } from "../figures/frame.js";
import type { XY } from "../figures/xy.js";
import { SplineElement, type ElementState, type Figure } from "./base.js";
import { HEIGHT, knotStrip, planeBox, SUB, WIDTH } from "./plane.js";

export class BsplineCurve extends SplineElement {
  protected stepNames(): readonly string[] {
    return [];
  }

  protected build(host: HTMLElement, state: ElementState): Figure {
    let shown: Spline = state.spline;
    const fig = planeFigure(host, {
      width: WIDTH,
      height: HEIGHT,
      box: planeBox(state.spline.points),
      over: ["marker"],
      name: (i) => `p${SUB(i + 1)}`,
      points: { textOf: (i) => `p${SUB(i + 1)}` },
      onMove: (i, to: XY) => {
        const points = shown.points.map((p, k) => (k === i ? [...to] : [...p]));
        this.moved(points);
      },
    });
    const marker = fig.frame.layer("marker").append("g").attr("class", "element-marker");
    marker.append("circle").attr("r", 6).attr("class", "curve-point");
    marker.append("text").attr("dy", "-0.8em").attr("text-anchor", "middle");
    const strip = knotStrip(host, state.spline, { greville: true });
    return {
      draw: (s) => {
        shown = s.spline;
        fig.draw(s.spline);
        strip.draw(s.spline.knots, s.spline.degree);
        const hasT = this.hasAttribute("t");
        marker.attr("visibility", hasT ? "visible" : "hidden");
        if (hasT) {
          const [x, y] = evaluate(s.spline, s.t) as [number, number];
          marker.attr("transform", `translate(${r2(fig.frame.x(x))},${r2(fig.frame.y(y))})`);
          marker.select("text").text(`f(${formatFraction(s.t)})`);
        }
        fig.frame.describe(this.describe(s));
      },
    };
  }

  protected describe(s: ElementState): string {
    const { knots, degree, points } = s.spline;
    return (
      `A B-spline curve of degree ${degree} with ${points.length} control points, knot vector ` +
      `[${knots.map(formatFraction).join(", ")}]; drag a point (or focus it and use the arrow keys).`
    );
  }
}
