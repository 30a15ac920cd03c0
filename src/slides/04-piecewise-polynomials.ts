import { defineSlide } from "../deck/slide.js";
import { formatFraction } from "../figures/fraction.js";
import { functionFigure } from "../figures/functionFigure.js";
import { sub } from "../figures/knotAxis.js";
import { breakpoints, distinctKnots } from "../kernel/index.js";
import { PIECEWISE, PIECEWISE_VALUES, controlValues, functionSpline } from "../lecture/index.js";
import { block, bullets, para } from "./layout.js";

const Y: [number, number] = [-0.5, 3.5];

export const piecewisePolynomials = defineSlide({
  title: "Piece-wise Polynomials",
  pages: "4",
  notes: `
    The definition: fix a degree $D$ and breakpoints $\\alpha_1 < \\ldots < \\alpha_k$; $f$ is a piece-wise
    polynomial if it equals a polynomial $p_i$ of degree at most $D$ on each $[\\alpha_i, \\alpha_{i+1}]$. The
    figure is one such $f$ with $D = 3$ and $k = 4$: $\\alpha = (0, 1, 2, 3)$, so 3 cubics, each in its own
    colour.

    Steps: "The breakpoints" marks the $\\alpha_i$ on the axis. "One polynomial on each interval" draws $f$ and
    its control values; the room can drag them and the pieces stay pieces.

    Ask the room: with $k$ breakpoints, how many polynomials are there, and can $f$ jump at $\\alpha_2$? Answer:
    $k - 1$ polynomials. And no jump: the intervals are closed, so $p_1(\\alpha_2) = f(\\alpha_2) =
    p_2(\\alpha_2)$; the definition already forces continuity.

    Misconception: "degree at most $D$" is per piece; $f$ itself is not a polynomial of degree $D$. Also, the
    breakpoints are chosen first and the polynomials second: the data of the space are $D$ and the $\\alpha_i$.
  `,
  steps: ["The breakpoints", "One polynomial on each interval"],
  state: {
    v: controlValues(PIECEWISE_VALUES, Y),
  },
  layout: { columns: "even" },
  build({ text, figure, set }) {
    para(text, "Fix");
    bullets(text, [
      "a degree $D$,",
      ["a sequence $\\alpha_1 < \\alpha_2 < \\ldots < \\alpha_k$ of real numbers.", "The breakpoints"],
    ]);
    para(
      text,
      "A function $f : [\\alpha_1, \\alpha_k] \\to \\mathbb{R}$ is a piece-wise polynomial for the above data " +
        "if there are polynomials $p_1(t), \\ldots, p_{k-1}(t)$ of degree at most $D$ such that " +
        "$f(t) = p_i(t)$ whenever $t \\in [\\alpha_i, \\alpha_{i+1}]$.",
      "One polynomial on each interval",
    );
    const caption = para(text, "", { from: "One polynomial on each interval", className: "caption" });
    const fig = functionFigure(figure, {
      width: 620,
      height: 380,
      yDomain: Y,
      onChange: (v) => {
        message.textContent = set({ v }) ?? "";
      },
    });
    const message = block(figure, "div", { className: "state-message", role: "status" });

    return ({ v }, step) => {
      const s = functionSpline(PIECEWISE, v);
      const pieces = step.from("One polynomial on each interval");
      fig.draw(s, { visible: { breaks: step.from("The breakpoints"), graph: pieces, polygon: pieces } });
      const alphas = distinctKnots(s.knots, s.degree);
      const k = alphas.length;
      const list = alphas.map(formatFraction).join(", ");
      caption.textContent =
        `Here D = 3 and k = ${k}: α = (${list}), so ${k - 1} cubics p₁, …, p${sub(k - 1)}, ` +
        "each in its own colour. Drag the control values to change f.";
      const joins = breakpoints(s.knots, s.degree)
        .map((b) => `At ${formatFraction(b.value)} it is C${b.continuity}.`)
        .join(" ");
      fig.frame.describe(
        `The graph of a piece-wise cubic f on [${formatFraction(alphas[0]!)}, ${formatFraction(alphas[k - 1]!)}] ` +
          `with breakpoints ${list}: ${k - 1} pieces, each in its own colour` +
          `${pieces ? "" : " (shown from the next step)"}; its ${v.length} control values can be dragged. ${joins}`,
      );
    };
  },
});
