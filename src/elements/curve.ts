/**
 * `<bspline-curve>`: a B-spline curve whose control points are dragged, over its knot axis with the
 * Greville abscissae; with t, the point f(t) marked on the curve.
 */
import { evaluate } from "../kernel/index.js";
import { formatFraction } from "../figures/fraction.js";
import { SplineElement, type ElementState, type Figure } from "./base.js";
import { curveFigure, curveMark, knotStrip } from "./plane.js";

export class BsplineCurve extends SplineElement {
  protected stepNames(): readonly string[] {
    return [];
  }

  protected build(host: HTMLElement, state: ElementState): Figure {
    const fig = curveFigure(host, state.spline, ["marker"], (i, to) => this.movePoint(i, to));
    const mark = curveMark(fig.frame, "marker", 6);
    const strip = knotStrip(host, state.spline, { greville: true });
    return {
      draw: (s, moved) => {
        fig.redraw(s.spline, moved);
        if (moved === undefined) strip.draw(s.spline.knots, s.spline.degree);
        mark.at(this.hasAttribute("t") ? evaluate(s.spline, s.t) : null, `f(${formatFraction(s.t)})`);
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
