/**
 * `<bspline-insert>`: inserting the knot t, stepped: the knots and the Greville abscissae ξ, then the
 * new abscissae η, then the new control points, each a combination of two old ones with the
 * kernel's weights (insertKnot's trace).
 */
import { checkInsertion, insertKnot, type Insertion, type InsertionWeight, type Spline } from "../kernel/index.js";
import { formatFraction } from "../figures/fraction.js";
import { insertionAxis } from "../figures/insertionAxis.js";
import { insertionLayer } from "../figures/insertionLayer.js";
import { xys } from "../figures/xy.js";
import { SplineElement, type ElementState, type Figure } from "./base.js";
import { curveFigure, SUB, WIDTH } from "./plane.js";

const STEPS = ["The new Greville abscissae η", "The new control points"] as const;

const mixed = (w: InsertionWeight) => w.left !== w.right;
export const combination = (w: InsertionWeight): string =>
  `q${SUB(w.index + 1)} = ${formatFraction(1 - w.weight)}·p${SUB(w.left + 1)} + ` +
  `${formatFraction(w.weight)}·p${SUB(w.right + 1)}`;

export class BsplineInsert extends SplineElement {
  protected override defaultT(): number {
    return 2;
  }
  protected override refine(spline: Spline, t: number): string | null {
    const problems = checkInsertion(spline, t);
    return problems.length > 0 ? problems[0]!.message : null;
  }
  protected stepNames(): readonly string[] {
    return STEPS;
  }
  protected build(host: HTMLElement, state: ElementState): Figure {
    const fig = curveFigure(host, state.spline, ["insertion"], (i, to) => this.movePoint(i, to));
    const layer = insertionLayer(fig.frame.layer("insertion"), {
      x: fig.frame.x,
      y: fig.frame.y,
      place: "outside",
      labelOf: (w) => (mixed(w) ? combination(w) : ""),
    });
    const { knots } = state.spline;
    const axis = insertionAxis(host, {
      width: WIDTH,
      x: [knots[0]!, knots[knots.length - 1]!],
      left: 28,
      right: 28,
      label: "The knots and their Greville abscissae, before and after the insertion.",
    });
    return {
      draw: (s, moved) => {
        const ins: Insertion = insertKnot(s.spline, s.t);
        fig.redraw(s.spline, moved);
        axis.draw({
          knots: s.step >= 1 ? ins.spline.knots : s.spline.knots,
          degree: s.spline.degree,
          before: ins.grevilleBefore,
          after: s.step >= 1 ? ins.grevilleAfter : null,
        });
        const after = xys(ins.spline.points);
        const made = ins.weights.filter(mixed);
        layer.draw(
          s.step >= 2
            ? { before: xys(s.spline.points), after: made.map((w) => after[w.index]!), weights: made, outline: after }
            : null,
          0,
        );
        fig.frame.describe(this.describe(s));
      },
    };
  }
  protected describe(s: ElementState): string {
    const t = formatFraction(s.t);
    if (s.step === 0) return `Insert t = ${t}: the knots and the Greville abscissae ξ of the curve's polygon.`;
    const ins = insertKnot(s.spline, s.t);
    if (s.step === 1) {
      return `With ${t} inserted, the new abscissae η: each lies between two adjacent ξ.`;
    }
    const made = ins.weights.filter(mixed).map(combination);
    return `The new points, with the same weights as the η between the ξ: ${made.join(", ")}.`;
  }
}
