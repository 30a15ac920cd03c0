import { defineSlide } from "../deck/slide.js";
import { basisFigure } from "../figures/basisFigure.js";
import { basisNames, peaksOf } from "../figures/basisNames.js";
import { sub } from "../figures/knotAxis.js";
import { planeFigure } from "../figures/planeFigure.js";
import type { XY } from "../figures/xy.js";
import { greville } from "../kernel/index.js";
import { RECAP_POINTS, bezierKnots, bezierSpline, planePoints } from "../lecture/index.js";
import { block, paras } from "./layout.js";

export const reCap = defineSlide({
  title: "Re-Cap",
  pages: "13",
  notes: `
    One picture of the Bézier case, to have it in mind: a cubic Bézier curve with its polygon $p_0, \\ldots,
    p_3$, and the Bernstein basis $B_0^3, \\ldots, B_3^3$ beside it. No steps.

    Point at a basis function: its control point is highlighted in the curve. Drag the points and remind the
    room that $f(t) = \\sum_i p_i B_i^3(t)$: the basis functions are the weights, the points are the data.

    Ask the room: at $t = 0$, which basis function is 1 and what does that say about the curve? Answer:
    $B_0^3(0) = 1$ and the others are 0, so the curve starts exactly at $p_0$; the same holds at the other end
    with $p_3$.

    Misconception: the curve does not pass through $p_1$ and $p_2$. They pull the curve towards them, each most
    strongly near its own $\\xi_i$, but in general they are not on it. This is the picture the B-spline pages
    will generalise: one basis function and one control point per Greville abscissa.
  `,
  steps: [],
  state: {
    p: planePoints(RECAP_POINTS, { what: "the control points" }),
  },
  layout: { columns: "even", dense: true },
  build({ text, figure, set, state }) {
    paras(text, [
      "The Bézier case in one picture: a cubic Bézier curve, its control polygon $P = [p_0, p_1, p_2, p_3]$, " +
        "and the Bernstein basis $B_0^3, \\ldots, B_3^3$.",
      "The curve is $f(t) = \\sum_i p_i B_i^3(t)$: each control point is weighted by its basis function. " +
        "Point at a basis function to find its control point; drag the points.",
    ]);
    const knots = bezierKnots(3);
    /** The basis function pointed at (a hover, which the link does not keep), and its control point. */
    let focused: number | null = null;
    const basis = basisFigure(block(text, "div"), {
      width: 520,
      height: 230,
      y: [0, 1.25],
      margin: { top: 8, right: 20, bottom: 30, left: 36 },
      label: "The Bernstein basis of degree 3",
      yTicks: [0, 1],
      // The ticks at the Bézier points i/3, where each function peaks.
      xTicks: (k, degree) => greville(k, degree),
      yLabel: "",
      over: ["names"],
      onFocus(i) {
        focused = i;
        paint(state().p);
      },
    });
    const fig = planeFigure(figure, {
      height: 540,
      samplesPerSpan: 80,
      margin: { top: 30, right: 30, bottom: 30, left: 30 },
      name: (i) => `p${i}`,
      points: { textOf: (i) => `p${sub(i)}` },
      onMove(i, to) {
        const p = state().p.map((q, j): XY => (j === i ? to : q));
        message.textContent = set({ p }) ?? "";
      },
    });
    const message = block(figure, "p", { className: "knot-message", role: "status" });
    const paint = (p: readonly XY[]) => {
      basis.graph.highlight(focused);
      fig.draw(bezierSpline(p), { points: { highlight: focused === null ? [] : [focused] } });
    };

    return ({ p }) => {
      const { ts, values } = basis.draw(knots, 3);
      basisNames(basis.frame.layer("names"), basis.frame, peaksOf(ts, values), (i) => `B${sub(i)}³`);
      paint(p);
      const at = p.map((q) => `(${q[0].toFixed(1)}, ${q[1].toFixed(1)})`).join(", ");
      fig.frame.describe(`A cubic Bézier curve with control points ${at}, which can be dragged.`);
    };
  },
});
