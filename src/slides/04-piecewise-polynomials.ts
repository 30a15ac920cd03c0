import { defineSlide } from "../deck/slide.js";
import { formatFraction } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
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

    The data come first: the breakpoints $\\alpha_i$ on the axis. "One polynomial on each interval" draws $f$,
    each piece named over its interval. "Drag the graph" puts dots on it: the room pulls $f$ and the pieces
    stay cubics that meet.

    Ask the room: with $k$ breakpoints, how many polynomials are there, and can $f$ jump at $\\alpha_2$? Answer:
    $k - 1$ polynomials. And no jump: the intervals are closed, so $p_1(\\alpha_2) = f(\\alpha_2) =
    p_2(\\alpha_2)$; the definition already forces continuity.

    Misconception: "degree at most $D$" is per piece; $f$ itself is not a polynomial of degree $D$. Also, the
    breakpoints are chosen first and the polynomials second: the data of the space are $D$ and the $\\alpha_i$.
  `,
  steps: ["One polynomial on each interval", "Drag the graph"],
  state: {
    v: controlValues(PIECEWISE_VALUES, Y),
  },
  layout: { columns: "even" },
  build({ text, figure, set }) {
    para(text, "Fix");
    bullets(text, ["a degree $D$,", "a sequence $\\alpha_1 < \\alpha_2 < \\ldots < \\alpha_k$ of real numbers."]);
    const data = para(text, "", { className: "caption" });
    para(
      text,
      "A function $f : [\\alpha_1, \\alpha_k] \\to \\mathbb{R}$ is a piece-wise polynomial for the above data " +
        "if there are polynomials $p_1(t), \\ldots, p_{k-1}(t)$ of degree at most $D$ such that " +
        "$f(t) = p_i(t)$ whenever $t \\in [\\alpha_i, \\alpha_{i+1}]$.",
      "One polynomial on each interval",
    );
    const pieceCount = para(text, "", { from: "One polynomial on each interval", className: "caption" });
    para(
      text,
      "Drag a dot on the graph: $f$ changes, each piece stays a cubic, and the pieces still meet at " +
        "$\\alpha_2$ and $\\alpha_3$.",
      { from: "Drag the graph", className: "caption" },
    );
    const fig = functionFigure(figure, {
      width: 620,
      height: 480,
      yDomain: Y,
      margin: { top: 40, right: 20, bottom: 34, left: 44 },
      handles: "graph",
      layers: ["names"],
      onChange: (v) => {
        message.textContent = set({ v }) ?? "";
      },
    });
    const message = block(figure, "div", { className: "state-message", role: "status" });
    const f = fig.frame;

    return ({ v }, step) => {
      const s = functionSpline(PIECEWISE, v);
      const pieces = step.from("One polynomial on each interval");
      const dragging = step.from("Drag the graph");
      fig.draw(s, { visible: { breaks: true, graph: pieces, polygon: dragging } });
      const alphas = distinctKnots(s.knots, s.degree);
      const k = alphas.length;
      const list = alphas.map(formatFraction).join(", ");
      data.textContent = `Here D = ${s.degree} and k = ${k}: α = (${list}).`;
      pieceCount.textContent = `So ${k - 1} cubics p₁, …, p${sub(k - 1)}, each in its own colour.`;
      // Each piece's name over the middle of its interval, in the row of the α labels.
      const names = pieces ? alphas.slice(1).map((b, i) => ({ i, x: (alphas[i]! + b) / 2 })) : [];
      f.layer("names")
        .selectAll<SVGTextElement, (typeof names)[number]>("text.piece-tag")
        .data(names)
        .join("text")
        .attr("class", "piece-tag")
        .attr("text-anchor", "middle")
        .attr("x", (n) => r2(f.x(n.x)))
        .attr("y", f.y.range()[1]!)
        .attr("dy", "-0.35em")
        .text((n) => `p${sub(n.i + 1)}`);
      const joins = breakpoints(s.knots, s.degree)
        .map((b) => `At ${formatFraction(b.value)} it is C${b.continuity}.`)
        .join(" ");
      f.describe(
        pieces
          ? `The graph of a piece-wise cubic f on [${formatFraction(alphas[0]!)}, ${formatFraction(alphas[k - 1]!)}] ` +
              `with breakpoints ${list}: ${k - 1} pieces p₁ to p${sub(k - 1)}, each in its own colour. ${joins}` +
              `${dragging ? ` Its graph can be dragged at ${v.length} points.` : ""}`
          : `The interval [${formatFraction(alphas[0]!)}, ${formatFraction(alphas[k - 1]!)}] with the breakpoints ` +
              `α₁ to α${sub(k)} at ${list}.`,
      );
    };
  },
});
