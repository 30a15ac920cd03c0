import { planeFigure } from "../figures/planeFigure.js";
import type { XY } from "../figures/controlPolygon.js";
import { insertionLayer } from "../figures/insertionLayer.js";
import { tex } from "../figures/math.js";
import type { SlideSpec } from "../deck/types.js";
import { insertKnot, type Spline } from "../kernel/index.js";
import { O as LECTURE_O, etaTex, qTex } from "../lecture/index.js";

const O = LECTURE_O.knots;
import { columns, para, pointsLink, reveal } from "./layout.js";

const POINTS: XY[] = [
  [0.5, 0.6],
  [1.6, 3.3],
  [4.0, 3.6],
  [6.3, 1.0],
  [7.5, 2.9],
];

export const pictorially: SlideSpec = {
  title: "Pictorially",
  pages: "18",
  steps: ["The new abscissae", "q₃ on the edge p₂p₃", "q₄ on the edge p₃p₄", "The new polygon, the same curve"],
  build(root, ctx) {
    const { text, figure } = columns(root, "even");
    root.classList.add("dense");
    para(text, "Inserting 2 into $O = [0,0,0,2,4,4,4]$, with the control points in the plane. We see that");
    const formulas = document.createElement("div");
    formulas.className = "formulas big";
    text.append(formulas);
    para(text, "The other points of $Q$ are those of $P$; the curve is the same. Drag the points of $P$.", 4);

    let points = POINTS.map((p) => [...p] as XY);
    let step = 0;
    const spline = (): Spline => ({ degree: 3, knots: O, points });
    const {
      frame: f,
      curve,
      polygon,
    } = planeFigure(figure, {
      width: 640,
      layers: ["insertion"],
      onMove(i, to) {
        points = points.map((p, j) => (j === i ? to : p));
        draw(0);
      },
      onEnd: () => ctx.stateChanged(),
    });
    const insertion = insertionLayer(f.layer("insertion"), { x: f.x, y: f.y });

    function draw(ms: number): void {
      const ins = insertKnot(spline(), 2);
      curve.draw(spline());
      polygon.draw(points);
      // Only the points revealed so far: q3 at step 2, q4 at step 3, all at step 4.
      const shownUpTo = step >= 4 ? Infinity : step >= 3 ? 3 : step >= 2 ? 2 : -1;
      const after = ins.spline.points.map((q) => [q[0]!, q[1]!] as XY);
      const weights = ins.weights.filter((w) => (w.left === w.right ? step >= 4 : w.index <= shownUpTo));
      insertion.draw(step >= 2 ? { before: points, after: weights.map((w) => after[w.index]!), weights } : null, ms);
      f.layer("insertion")
        .select(".new-polygon")
        .attr("visibility", step >= 4 ? "visible" : "hidden");
      const etas = etaTex(ins);
      const qs = qTex(ins);
      formulas.innerHTML = [
        ...etas.map(
          (e) => `<p data-from="1" class="${step >= 1 ? "" : "later"}">${tex(e.replace(/\\eta_\d+ = /, ""))}</p>`,
        ),
        `<p class="${step >= 2 ? "" : "later"}">thus ${tex(qs[0]!)}</p>`,
        `<p class="${step >= 3 ? "" : "later"}">${tex(qs[1]!)}</p>`,
      ].join("");
      f.describe(
        `O with its 5 control points in the plane; inserting 2 gives ${qs.map((q) => q.replace(/\\,|\\tfrac\{(\d+)\}\{(\d+)\}/g, (_m, a, b) => (a === undefined ? "" : `${a}/${b}`))).join(" and ")}.`,
      );
    }

    return {
      show(k, animate) {
        step = k;
        reveal(root, k);
        draw(animate ? ctx.duration() : 0);
      },
      ...pointsLink(
        () => points,
        (p) => (points = p),
        POINTS,
      ),
    };
  },
};
