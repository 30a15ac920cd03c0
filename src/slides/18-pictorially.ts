import { defineSlide } from "../deck/slide.js";
import { formatFraction } from "../figures/fraction.js";
import { insertionAxis } from "../figures/insertionAxis.js";
import { insertionLayer } from "../figures/insertionLayer.js";
import { sub } from "../figures/knotAxis.js";
import { tex } from "../figures/math.js";
import { planeFigure } from "../figures/planeFigure.js";
import { xys, type XY } from "../figures/xy.js";
import { insertKnot, type InsertionWeight, type Spline } from "../kernel/index.js";
import { O, etaTex, planePoints, qTex } from "../lecture/index.js";
import { block, para } from "./layout.js";

/** The control points of P in the plane, one per element of Gr(O). */
const POINTS: readonly XY[] = [
  [0.5, 0.6],
  [1.6, 3.3],
  [4.0, 3.6],
  [6.3, 1.0],
  [7.5, 2.9],
];
/** The lecture inserts 2 into O. */
const T = 2;

const STEPS = [
  "The new abscissae",
  "q₃ on the edge p₂p₃",
  "q₄ on the edge p₃p₄",
  "The new polygon, the same curve",
] as const;
/** The step at which each new point that is a true combination appears, in order: q₃, then q₄. */
const MIXED_STEPS = ["q₃ on the edge p₂p₃", "q₄ on the edge p₃p₄"] as const;

const spline = (p: readonly XY[]): Spline => ({ degree: O.degree, knots: O.knots, points: p });
const mixed = (w: InsertionWeight) => w.left !== w.right;

export const pictorially = defineSlide({
  title: "Pictorially",
  pages: "18",
  notes: `
    The lecture's picture of one insertion, in the plane: 2 inserted into O = [0,0,0,2,4,4,4], with the 5
    control points of $P$ free to drag.

    Steps: "The new abscissae": $4/3 = 1/2 \\cdot 2/3 + 1/2 \\cdot 2$ and $8/3 = 1/2 \\cdot 2 + 1/2 \\cdot
    10/3$. "q₃ on the edge p₂p₃": $q_3 = 1/2\\, p_2 + 1/2\\, p_3$, the midpoint. "q₄ on the edge p₃p₄": $q_4 =
    1/2\\, p_3 + 1/2\\, p_4$. "The new polygon, the same curve": the other points of $Q$ are those of $P$, the
    corner at $p_3$ is cut off, and the curve has not moved.

    Ask the room: why is $q_3$ exactly half way along its edge? Answer: because $4/3$ lies exactly half way
    between $\\xi_2 = 2/3$ and $\\xi_3 = 2$. The position of $\\eta$ among the old abscissae gives the weight.

    Misconception: the weights do not depend on the points. Drag the points of $P$: the new points move with
    them, but the formulas on the left stay the same. They come from the knots alone, which is why one insertion
    is a fixed linear map of the polygon.
  `,
  steps: STEPS,
  state: { p: planePoints(POINTS) },
  layout: { columns: "even", dense: true },
  build({ text, figure, set, state }) {
    para(text, "Inserting 2 into $O = [0,0,0,2,4,4,4]$, with the control points in the plane. We see that");
    // The weights depend on the knots only: the formulas are the same whatever the points.
    const lecture = insertKnot(spline(POINTS), T);
    const formulas = block(text, "div", { className: "formulas big" });
    for (const e of etaTex(lecture))
      para(formulas, "", "The new abscissae").innerHTML = tex(e.replace(/^\\eta_\d+ = /, ""));
    const [q3, q4] = qTex(lecture);
    para(formulas, "", "q₃ on the edge p₂p₃").innerHTML = `thus ${tex(q3!)}`;
    para(formulas, "", "q₄ on the edge p₃p₄").innerHTML = tex(q4!);
    para(
      text,
      "The other points of $Q$ are those of $P$; the curve is the same. Drag the points of $P$.",
      "The new polygon, the same curve",
    );

    const fig = planeFigure(figure, {
      width: 640,
      height: 456,
      // Room above the points for the labels of the new points.
      margin: { top: 34, right: 16, bottom: 14, left: 16 },
      layers: ["insertion"],
      points: { textOf: (i) => `p${sub(i + 1)}` },
      onMove(i, to) {
        message.textContent = set({ p: state().p.map((q, j) => (j === i ? to : q)) }) ?? "";
      },
    });
    const insertion = insertionLayer(fig.frame.layer("insertion"), {
      x: fig.frame.x,
      y: fig.frame.y,
      place: "outside",
      labelOf: (w) =>
        w.left === w.right
          ? ""
          : `q${sub(w.index + 1)} = ${formatFraction(1 - w.weight)}·p${sub(w.left + 1)} + ` +
            `${formatFraction(w.weight)}·p${sub(w.right + 1)}`,
    });
    const message = block(figure, "p", { className: "state-message", role: "status" });
    // The knots of O, and 2 inserted from the first step on: the old abscissae ξ and the new ones η.
    const axis = insertionAxis(figure, {
      width: 640,
      x: [O.knots[0]!, O.knots[O.knots.length - 1]!],
      left: 28,
      right: 28,
      label: `The knots of O and their Greville abscissae; inserting ${T} gives the new abscissae η.`,
    });
    const combinations = lecture.weights
      .filter(mixed)
      .map(
        (w) =>
          `q_${w.index + 1} = ${formatFraction(1 - w.weight)} p_${w.left + 1} + ` +
          `${formatFraction(w.weight)} p_${w.right + 1}`,
      );
    fig.frame.describe(
      `O with its ${POINTS.length} control points in the plane; inserting ${T} gives ${combinations.join(" and ")}.`,
    );

    return ({ p }, step, how) => {
      const ins = insertKnot(spline(p), T);
      fig.draw(spline(p));
      const abscissae = step.from("The new abscissae");
      axis.draw({
        knots: abscissae ? ins.spline.knots : O.knots,
        degree: O.degree,
        before: ins.grevilleBefore,
        after: abscissae ? ins.grevilleAfter : null,
      });
      // Each new point as its step reveals it: q₃, then q₄, then those that are old points.
      const mixedSteps = new Map(ins.weights.filter(mixed).map((w, k) => [w, MIXED_STEPS[k]!]));
      const shown = ins.weights.filter((w) => step.from(mixedSteps.get(w) ?? "The new polygon, the same curve"));
      const after = xys(ins.spline.points);
      insertion.draw(
        step.from("q₃ on the edge p₂p₃")
          ? { before: p, after: shown.map((w) => after[w.index]!), weights: shown, outline: after }
          : null,
        how.ms,
        { newPolygon: step.from("The new polygon, the same curve") },
      );
    };
  },
});
