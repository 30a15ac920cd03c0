import { axes } from "../figures/axes.js";
import { basisGraph } from "../figures/basisGraph.js";
import { formatFraction } from "../figures/fraction.js";
import { frame } from "../figures/frame.js";
import { functionFigure } from "../figures/functionFigure.js";
import { sub } from "../figures/knotAxis.js";
import { knotEditor, type KnotVectorValue } from "../figures/knotEditor.js";
import { pieceColour } from "../figures/palette.js";
import type { SlideSpec } from "../deck/types.js";
import { basis, dimension, support, type Spline } from "../kernel/index.js";
import { EXAMPLES } from "./08-knot-vector.js";
import { columns, knotVectorLink, para, reveal } from "./layout.js";

const SMALL = [0, 0, 1, 2, 2];

export const basisFunctions: SlideSpec = {
  title: "Basis Functions",
  pages: "23",
  steps: ["f₀: the polygon [1, 0, 0, 0]", "f₁: [0, 1, 0, 0]", "f₂: [0, 0, 1, 0]", "f₃: [0, 0, 0, 1]"],
  build(root) {
    const { text, figure } = columns(root, "text");
    root.classList.add("dense");
    para(
      text,
      "What then are the basis functions? Let $\\beta$ be a knot vector, say $[0\\,0\\,1\\,2\\,2]$, which we have seen needs 4 control points. The basis functions $f_i(t)$ for $i = 0, \\ldots, 3$ correspond to the control polygons",
    );
    para(text, "$\\{[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]\\}$", 0, "div").classList.add(
      "display-math",
    );
    para(
      text,
      "Each is the function whose control polygon is 1 at one Greville abscissa and 0 at the others. Any member of $V$ is $\\sum_i p_i f_i$.",
    );
    const grid = document.createElement("div");
    grid.className = "basis-grid";
    figure.append(grid);
    const panels = [0, 1, 2, 3].map((i) => {
      const cell = document.createElement("div");
      cell.dataset.from = String(i + 1);
      grid.append(cell);
      const fig = functionFigure(cell, {
        width: 300,
        height: 190,
        yDomain: [-0.1, 1.1],
        readonly: true,
        onChange: () => {},
        yLabel: `f${sub(i)}`,
        margin: { top: 12, right: 10, bottom: 22, left: 30 },
      });
      return { i, fig };
    });
    return {
      show(k) {
        reveal(root, k);
        for (const { i, fig } of panels) {
          const unit: Spline = { degree: 2, knots: SMALL, points: [0, 1, 2, 3].map((j) => [j === i ? 1 : 0]) };
          fig.draw(unit);
          fig.frame.svg.selectAll<SVGPathElement, unknown>("path.piece").attr("stroke", pieceColour(i));
          fig.frame.describe(
            `The basis function f${i} of [0,0,1,2,2]: the function of the control polygon with 1 in place ${i + 1}; its peak is ${Math.max(...Array.from({ length: 21 }, (_, s) => basis(SMALL, 2, s / 10)[i]!)).toFixed(2)}.`,
          );
        }
      },
    };
  },
};

const DEFAULT: KnotVectorValue = { knots: [0, 0, 0, 1, 2, 2, 4, 4, 4], degree: 3 };

export const basisFunctionsAny: SlideSpec = {
  title: "Basis Functions: any knot vector",
  pages: "24",
  steps: ["All of them, and their sum"],
  build(root, ctx) {
    const { text, figure } = columns(root, "even");
    root.classList.add("dense");
    para(text, "The same for any knot vector: type one, and the kernel draws all its $m - D + 1$ basis functions.");
    para(
      text,
      "They are non-negative, and their sum (dashed) is 1 everywhere: a partition of unity. That is why $f(t)$ is a convex combination of the control points.",
      1,
    );
    para(
      text,
      "Point at a basis function to see its support: where it is not zero, the only place its control point acts.",
    ).classList.add("caption");
    const info = para(text, "");
    info.classList.add("caption");
    let value: KnotVectorValue = DEFAULT;
    let step = 0;
    const editor = knotEditor({
      initial: DEFAULT,
      examples: EXAMPLES.filter((e) => e.name !== "D (as printed)").concat([
        { name: "[0,0,1,2,2]", knots: SMALL, degree: 2 },
      ]),
      onChange(v) {
        value = v;
        draw();
        ctx.stateChanged();
      },
    });
    figure.append(editor.element);
    const f = frame(figure, {
      width: 620,
      height: 330,
      x: [0, 4],
      y: [-0.05, 1.1],
      label: "",
      layers: ["axes", "support", "basis"],
      margin: { top: 14, right: 16, bottom: 26, left: 36 },
    });
    const ax = axes(f.layer("axes"), { x: f.x, y: f.y, yTicks: [0, 0.5, 1], yLabel: "fᵢ" });
    const graph = basisGraph(f.layer("basis"), { x: f.x, y: f.y, sum: true, onFocus: (i) => focus(i) });

    function focus(i: number | null): void {
      graph.highlight(i);
      const band = i === null ? [] : [support(value.knots, value.degree, i)];
      f.layer("support")
        .selectAll("rect")
        .data(band)
        .join("rect")
        .attr("class", "support-band")
        .attr("x", (d) => f.x(d[0]))
        .attr("width", (d) => f.x(d[1]) - f.x(d[0]))
        .attr("y", f.y(1.1))
        .attr("height", f.y(-0.05) - f.y(1.1));
      info.textContent =
        i === null
          ? ""
          : `f${sub(i)} is positive on (${formatFraction(band[0]![0])}, ${formatFraction(band[0]![1])}) and zero elsewhere.`;
    }

    function draw(): void {
      const { knots, degree } = value;
      f.x.domain([knots[0]!, knots[knots.length - 1]!]);
      ax.draw();
      const { values } = graph.draw(knots, degree);
      f.layer("basis")
        .select(".basis-sum")
        .attr("visibility", step >= 1 ? "visible" : "hidden");
      const worst = Math.max(...values.map((v) => Math.abs(v.reduce((s, x) => s + x, 0) - 1)));
      f.describe(
        `The ${dimension(knots, degree)} basis functions of [${knots.join(", ")}], degree ${degree}; their sum differs from 1 by at most ${worst.toExponential(1)}.`,
      );
    }

    return {
      show(k) {
        step = k;
        reveal(root, k);
        draw();
      },
      ...knotVectorLink(editor, DEFAULT),
    };
  },
};
