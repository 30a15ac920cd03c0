import { axes } from "../figures/axes.js";
import { basisGraph } from "../figures/basisGraph.js";
import { formatFraction } from "../figures/fraction.js";
import { frame } from "../figures/frame.js";
import { sub } from "../figures/knotAxis.js";
import { xiMarks } from "../figures/xiMarks.js";
import type { SlideSpec } from "../deck/types.js";
import { greville } from "../kernel/index.js";
import { columns, numberLink, para, reveal } from "./layout.js";

/** The Bezier knot vector of degree n in the lecture's convention: [0 (n times), 1 (n times)]. */
export const bezierKnots = (n: number): number[] => [...Array<number>(n).fill(0), ...Array<number>(n).fill(1)];

export const grevilleAbscissa: SlideSpec = {
  title: "Greville Abscissa",
  pages: "12",
  steps: ["Special points ξᵢ = i/n", "A basis element per ξᵢ", "A control point per ξᵢ"],
  build(root, ctx) {
    const { text, figure } = columns(root, "even");
    root.classList.add("dense");
    para(text, "Question: but what about a basis for $V(A)$? Recall the Bézier case. We had:");
    const list = document.createElement("ul");
    text.append(list);
    para(list, "Special points $\\xi_i = \\frac{i}{n}$ and $Gr_n = \\{\\xi_0, \\xi_1, \\ldots, \\xi_n\\}$.", 1, "li");
    para(list, "A basis element $B_i^n(t)$ associated with each point $\\xi_i$.", 2, "li");
    para(list, "A control polygon $P = [p_0, \\ldots, p_n]$ with $p_i$ associated with each $\\xi_i$.", 3, "li");
    para(list, "An evaluation procedure based on interpolation within this polygon.", 3, "li");
    para(text, "A similar process happens for general knot vectors.", 3);
    const choose = document.createElement("label");
    choose.className = "t-slider";
    choose.innerHTML = `degree n <input type="range" min="1" max="6" step="1" value="3"> <output>3</output>`;
    figure.append(choose);
    const input = choose.querySelector("input")!;
    const caption = para(figure, "");
    caption.classList.add("caption");
    let n = 3;
    let step = 0;
    const f = frame(figure, {
      width: 620,
      height: 360,
      x: [0, 1],
      y: [-0.08, 1.08],
      label: "",
      layers: ["axes", "basis", "marks"],
      margin: { top: 16, right: 20, bottom: 40, left: 40 },
    });
    const ax = axes(f.layer("axes"), { x: f.x, y: f.y, yTicks: [0, 0.5, 1], yLabel: "Bᵢⁿ" });
    const graph = basisGraph(f.layer("basis"), { x: f.x, y: f.y });
    input.addEventListener("input", () => {
      n = Number(input.value);
      draw();
      ctx.stateChanged();
    });

    function draw(): void {
      input.value = String(n);
      choose.querySelector("output")!.textContent = String(n);
      ax.draw();
      const knots = bezierKnots(n);
      const xi = greville(knots, n);
      f.layer("basis").classed("later", step < 2);
      graph.draw(knots, n);
      xiMarks(f.layer("marks"), f.x, f.y(0) + 2, step >= 1 ? xi : [], 0);
      caption.textContent = `The Greville abscissae of the Bézier knot vector [${knots.join(",")}] are {${xi.map(formatFraction).join(", ")}}: exactly i/n. Each Bernstein polynomial B${sub(0)}…B${sub(n)} peaks at its own ξᵢ.`;
      f.describe(
        `The ${n + 1} Bernstein polynomials of degree ${n}${step >= 2 ? "" : " (from the next steps)"}, with the points ξᵢ = i/n = ${xi.map(formatFraction).join(", ")}.`,
      );
    }

    return {
      show(k) {
        step = k;
        reveal(root, k);
        draw();
      },
      ...numberLink(
        "n",
        () => n,
        (v) => (n = v),
        { initial: 3, min: 1, max: 6, whole: true, what: "degree n" },
      ),
    };
  },
};
