/** `<bspline-basis>`: the basis functions of a knot vector over its domain, their sum dashed at 1. */
import { basisFigure } from "../figures/basisFigure.js";
import { formatFraction } from "../figures/fraction.js";
import { dimension } from "../kernel/index.js";
import { SplineElement, type ElementState, type Figure } from "./base.js";

export class BsplineBasis extends SplineElement {
  protected override usesPoints(): boolean {
    return false;
  }
  protected stepNames(): readonly string[] {
    return [];
  }
  protected override shapeOf(): string {
    return "basis";
  }
  protected build(host: HTMLElement): Figure {
    const fig = basisFigure(host, {
      width: 620,
      height: 300,
      y: [-0.04, 1.12],
      margin: { top: 12, right: 16, bottom: 30, left: 40 },
      yTicks: [0, 0.5, 1],
      yLabel: "",
      sum: true,
      xTicks: (knots) => [...new Set(knots)],
    });
    return {
      draw: (s) => {
        fig.draw(s.spline.knots, s.spline.degree);
        fig.frame.describe(this.describe(s));
      },
    };
  }
  protected describe(s: ElementState): string {
    const { knots, degree } = s.spline;
    return (
      `The ${dimension(knots, degree)} basis functions of degree ${degree} on the knot vector ` +
      `[${knots.map(formatFraction).join(", ")}]; they sum to 1 everywhere (dashed).`
    );
  }
}
