import { planeFigure } from "../figures/planeFigure.js";
import { axes } from "../figures/axes.js";
import { basisGraph } from "../figures/basisGraph.js";
import type { XY } from "../figures/controlPolygon.js";
import { frame } from "../figures/frame.js";
import type { SlideSpec } from "../deck/types.js";
import { bezierKnots } from "./12-greville-abscissa.js";
import { columns, para, pointsLink } from "./layout.js";

const POINTS: XY[] = [
  [0.5, 0.5],
  [1.5, 3.5],
  [5.5, 3.6],
  [7.5, 0.7],
];

export const reCap: SlideSpec = {
  title: "Re-Cap",
  pages: "13",
  steps: [],
  build(root, ctx) {
    const { text, figure } = columns(root, "even");
    root.classList.add("dense");
    para(
      text,
      "The Bézier case in one picture: a cubic Bézier curve, its control polygon $P = [p_0, p_1, p_2, p_3]$, and the Bernstein basis $B_0^3, \\ldots, B_3^3$.",
    );
    para(
      text,
      "The curve is $f(t) = \\sum_i p_i B_i^3(t)$: each control point is weighted by its basis function. Point at a basis function to find its control point; drag the points.",
    );
    const basisHolder = document.createElement("div");
    text.append(basisHolder);
    let points = POINTS.map((p) => [...p] as XY);
    const knots = bezierKnots(3);
    const {
      frame: f,
      curve,
      polygon,
    } = planeFigure(figure, {
      height: 440,
      samplesPerSpan: 80,
      name: (i) => `p${i}`,
      onMove(i, to) {
        points = points.map((p, j) => (j === i ? to : p));
        draw();
      },
      onEnd: () => ctx.stateChanged(),
    });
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
    const graph = basisGraph(bf.layer("basis"), {
      x: bf.x,
      y: bf.y,
      onFocus(i) {
        graph.highlight(i);
        f.layer("polygon")
          .selectAll<SVGCircleElement, XY>("circle.handle")
          .classed("focus", (_p, j) => j === i);
      },
    });

    function draw(): void {
      curve.draw({ degree: 3, knots, points });
      polygon.draw(points);
      ax.draw();
      graph.draw(knots, 3);
      f.describe(
        `A cubic Bézier curve with control points ${points.map((p) => `(${p[0].toFixed(1)}, ${p[1].toFixed(1)})`).join(", ")}, which can be dragged.`,
      );
    }
    draw();
    return {
      show: () => draw(),
      ...pointsLink(
        () => points,
        (p) => (points = p),
        POINTS,
      ),
    };
  },
};
