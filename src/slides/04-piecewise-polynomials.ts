import { functionFigure } from "../figures/functionFigure.js";
import type { SlideSpec } from "../deck/types.js";
import { breakpoints, distinctKnots, type Spline } from "../kernel/index.js";
import { columns, para, reveal, toolbar, valuesLink } from "./layout.js";

/** Degree 3 on [0, 3]: breakpoints 0 < 1 < 2 < 3, defect 2 at 1 (C¹) and 1 at 2 (C²). */
export const PIECEWISE_KNOTS = [0, 0, 0, 1, 1, 2, 3, 3, 3];
export const PIECEWISE_VALUES = [0.6, 2.6, 1.2, 2.8, 0.4, 1.6, 2.4];

export const piecewisePolynomials: SlideSpec = {
  title: "Piece-wise Polynomials",
  pages: "4",
  steps: ["The breakpoints", "One polynomial on each interval"],
  build(root, ctx) {
    const { text, figure } = columns(root, "even");
    para(text, "Fix");
    const list = document.createElement("ul");
    text.append(list);
    para(list, "a degree $D$,", 0, "li");
    para(list, "a sequence $\\alpha_1 < \\alpha_2 < \\ldots < \\alpha_k$ of real numbers.", 1, "li");
    para(
      text,
      "A function $f : [\\alpha_1, \\alpha_k] \\to \\mathbb{R}$ is a piece-wise polynomial for the above data if there are polynomials $p_1(t), \\ldots, p_{k-1}(t)$ of degree at most $D$ such that $f(t) = p_i(t)$ whenever $t \\in [\\alpha_i, \\alpha_{i+1}]$.",
      2,
    );
    const caption = para(text, "", 2);
    caption.classList.add("caption");
    let values = [...PIECEWISE_VALUES];
    let step = 0;
    const spline = (): Spline => ({ degree: 3, knots: PIECEWISE_KNOTS, points: values.map((v) => [v]) });
    const fig = functionFigure(figure, {
      width: 620,
      height: 380,
      yDomain: [-0.5, 3.5],
      onChange(v) {
        values = v;
        draw();
      },
      onEnd: () => ctx.stateChanged(),
    });
    toolbar(figure, [
      ["Reset", () => ((values = [...PIECEWISE_VALUES]), draw(), ctx.stateChanged()), "Back to the first picture"],
    ]);

    function draw(): void {
      const s = spline();
      fig.draw(s);
      fig.frame.svg
        .classed("hide-breaks", step < 1)
        .classed("hide-graph", step < 2)
        .classed("hide-polygon", step < 2);
      const alphas = distinctKnots(s.knots, s.degree);
      caption.textContent = `Here D = 3 and k = ${alphas.length}: α = (${alphas.join(", ")}), so ${alphas.length - 1} cubics p₁, …, p${"₀₁₂₃₄₅₆₇₈₉"[alphas.length - 1]}, each in its own colour. Drag the control values to change f.`;
      fig.frame.describe(
        `The graph of a piece-wise cubic f on [${alphas[0]}, ${alphas[alphas.length - 1]}] with breakpoints ${alphas.join(", ")}: ${alphas.length - 1} pieces, each in its own colour${step < 2 ? " (shown from the next step)" : ""}; its ${values.length} control values can be dragged. ${breakpoints(
          s.knots,
          s.degree,
        )
          .map((b) => `At ${b.value} it is C${b.continuity}.`)
          .join(" ")}`,
      );
    }

    return {
      show(k) {
        step = k;
        reveal(root, k);
        draw();
      },
      ...valuesLink(
        () => values,
        (v) => (values = v),
        PIECEWISE_VALUES,
      ),
    };
  },
};
