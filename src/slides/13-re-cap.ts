import { points } from "../deck/codecs.js";
import { defineSlide } from "../deck/slide.js";
import { axes } from "../figures/axes.js";
import { basisGraph } from "../figures/basisGraph.js";
import { frame } from "../figures/frame.js";
import { PLANE_BOX, planeFigure } from "../figures/planeFigure.js";
import type { XY } from "../figures/xy.js";
import { RECAP_POINTS, bezierKnots, bezierSpline } from "../lecture/index.js";
import { columns, para } from "./layout.js";

export const reCap = defineSlide({
  title: "Re-Cap",
  pages: "13",
  steps: [],
  state: {
    p: points({ what: "the control points", initial: RECAP_POINTS, box: PLANE_BOX }),
  },
  build({ root, set, state }) {
    const { text, figure } = columns(root, "even");
    root.classList.add("dense");
    para(
      text,
      "The Bézier case in one picture: a cubic Bézier curve, its control polygon $P = [p_0, p_1, p_2, p_3]$, " +
        "and the Bernstein basis $B_0^3, \\ldots, B_3^3$.",
    );
    para(
      text,
      "The curve is $f(t) = \\sum_i p_i B_i^3(t)$: each control point is weighted by its basis function. " +
        "Point at a basis function to find its control point; drag the points.",
    );
    const basisHolder = document.createElement("div");
    text.append(basisHolder);
    const knots = bezierKnots(3);
    /** The basis function pointed at (a hover, which the link does not keep), and its control point. */
    let focused: number | null = null;
    const fig = planeFigure(figure, {
      height: 440,
      samplesPerSpan: 80,
      name: (i) => `p${i}`,
      onMove(i, to) {
        const p = state().p.map((q, j): XY => (j === i ? to : q));
        message.textContent = set({ p }) ?? "";
      },
    });
    const message = para(figure, "");
    message.classList.add("knot-message");
    message.setAttribute("role", "status");
    const bf = frame(basisHolder, {
      width: 520,
      height: 230,
      x: [0, 1],
      y: [-0.05, 1.05],
      label: "The Bernstein basis of degree 3",
      layers: ["axes", "basis"],
      margin: { top: 12, right: 16, bottom: 24, left: 36 },
    });
    const ax = axes(bf.layer("axes"), { x: bf.x, y: bf.y, yTicks: [0, 1], yLabel: "Bᵢ³" });
    const paint = (p: readonly XY[]) => {
      graph.highlight(focused);
      fig.draw(bezierSpline(p), { points: { highlight: focused === null ? [] : [focused] } });
    };
    const graph = basisGraph(bf.layer("basis"), {
      x: bf.x,
      y: bf.y,
      onFocus(i) {
        focused = i;
        paint(state().p);
      },
    });

    return ({ p }) => {
      ax.draw();
      graph.draw(knots, 3);
      paint(p);
      const at = p.map((q) => `(${q[0].toFixed(1)}, ${q[1].toFixed(1)})`).join(", ");
      fig.frame.describe(`A cubic Bézier curve with control points ${at}, which can be dragged.`);
    };
  },
});
