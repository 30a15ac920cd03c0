import { fixed } from "../figures/fraction.js";
import { defineSlide } from "../deck/slide.js";
import { vertically } from "../figures/constrain.js";
import { r2 } from "../figures/frame.js";
import { functionFigure, type FunctionFigure } from "../figures/functionFigure.js";
import { sub } from "../figures/knotAxis.js";
import { overGreville } from "../figures/xy.js";
import { setMarkup, tex } from "../figures/math.js";
import {
  countDimension,
  evaluateMany,
  polynomialPieces,
  type PolynomialPiece,
  type Relation,
  type Spline,
} from "../kernel/index.js";
import { SMALL, SMALL_VALUES, controlValues, functionSpline } from "../lecture/index.js";
import { block, para, paras } from "./layout.js";

/** How far the control values go, up and down: the figure's y range. */
const RANGE: [number, number] = [-0.5, 3];

/** A relation as TeX: sum_j c_j a_j = sum_j c_j b_j, the way the lecture writes it. */
function relationTex(r: Relation): string {
  const side = (name: string) =>
    r.coefficients
      .map((c, j) => (c === 0 ? null : `${c === 1 ? "" : c}${name}_${j}`))
      .filter((t): t is string => t !== null)
      .join(" + ");
  return `${side("a")} = ${side("b")}`;
}

/**
 * Writes p₁, p₂ (as the text names the pieces) beside the middle of each piece's graph, on the side away from
 * the control polygon there, so that a name sits on neither; near the top or bottom of the plot it takes the
 * other side.
 */
function nameThePieces(fig: FunctionFigure, s: Spline, pieces: readonly PolynomialPiece[]): void {
  const { x, y } = fig.frame;
  const [bottom, top] = y.range() as [number, number];
  const polygon = overGreville(s);
  const polygonAt = (t: number) => {
    const i = Math.max(0, polygon.findIndex(([xi], j) => j > 0 && xi >= t) - 1);
    const [[x0, y0], [x1, y1]] = [polygon[i]!, polygon[i + 1]!];
    return x1 === x0 ? y0 : y0 + ((y1 - y0) * (t - x0)) / (x1 - x0);
  };
  const spots = pieces.map((piece, k) => {
    const [a, b] = piece.interval;
    const m = (a + b) / 2;
    // The graph's highest and lowest points under the name's width.
    const values = evaluateMany(s, [m - (b - a) / 8, m, m + (b - a) / 8]);
    const high = y(Math.max(...values));
    const low = y(Math.min(...values));
    const room = 36;
    const polygonAbove = polygonAt(m) > values[1]!;
    const below = polygonAbove ? low + room < bottom : high - room < top;
    return { name: `p${sub(k + 1)}`, x: r2(x(m)), y: r2(below ? low : high), below };
  });
  fig.frame
    .layer("names")
    .selectAll<SVGTextElement, (typeof spots)[number]>("text.piece-name")
    .data(spots)
    .join("text")
    .attr("class", "piece-name")
    .attr("text-anchor", "middle")
    .attr("x", (d) => d.x)
    .attr("y", (d) => d.y)
    .attr("dy", (d) => (d.below ? "1.4em" : "-0.6em"))
    .text((d) => d.name);
}

export const smallExample = defineSlide({
  title: "Interpretation: A Small Example",
  pages: "9",
  notes: `
    The smallest real case: $V([0,0,1,2,2])$, quadratics on $[0, 2]$ with defect 1 at 1. The figure is one
    member of $V$; drag its 4 control values.

    Steps: "Six unknowns": $p_1 = a_0 + a_1 t + a_2 t^2$ and $p_2 = b_0 + b_1 t + b_2 t^2$. "Relation (i): the
    slopes agree at 1": $a_1 + 2a_2 = b_1 + 2b_2$. "Relation (ii): the values agree at 1": $a_0 + a_1 + a_2 =
    b_0 + b_1 + b_2$. "dim V = 6 − 2 = 4". The live line under the text plugs the current coefficients into both
    relations while you drag.

    Ask the room: why do two equations remove exactly two dimensions? Answer: they are independent (one involves
    $a_0$, the other does not), so each cuts one dimension off the 6. Then ask what defect 2 at 1,
    [0,0,1,1,2,2], would give: only the values agree, $6 - 1 = 5$.

    Misconception: the 4 is not the number of pieces (2) nor the length of the knot vector (5). It is the number of
    free parameters, and it matches $m - D + 1 = 5 - 2 + 1$, one per control value in the figure.
  `,
  steps: [
    "Six unknowns",
    "Relation (i): the slopes agree at 1",
    "Relation (ii): the values agree at 1",
    "dim V = 6 − 2 = 4",
  ],
  state: {
    v: controlValues(SMALL_VALUES, RANGE),
  },
  layout: { columns: "even", dense: true },
  build({ text, figure, set }) {
    const count = countDimension(SMALL.knots, SMALL.degree);
    const junction = count.junctions[0]!;
    const [value, slope] = [junction.relations[0]!, junction.relations[1]!];
    paras(text, [
      "Let's look at $[0\\,0\\,1\\,2\\,2]$. $V([0\\,0\\,1\\,2\\,2])$ will denote the space of all piece-wise " +
        "polynomial functions of degree 2 on $[0, 2]$ with defect 1 at 1.",
      [
        "Thus $V$ consists of two degree-2 polynomials $p_1 = a_0 + a_1 t + a_2 t^2$ and " +
          `$p_2 = b_0 + b_1 t + b_2 t^2$: ${count.unknowns} variables.`,
        "Six unknowns",
      ],
    ]);
    const rel = block(text, "ol", { className: "relations" });
    rel.setAttribute("type", "i");
    block(rel, "li", { from: "Relation (i): the slopes agree at 1" }).innerHTML =
      `${tex("p_1'(1) = p_2'(1)")}, that is ${tex(relationTex(slope))}`;
    block(rel, "li", { from: "Relation (ii): the values agree at 1" }).innerHTML =
      `${tex("p_1(1) = p_2(1)")}, that is ${tex(relationTex(value))}`;
    para(
      text,
      `So there are ${count.unknowns} variables and ${count.relations} relations between them: the dimension ` +
        `of $V$ is ${count.unknowns} − ${count.relations} = ${count.dimension}.`,
      { from: "dim V = 6 − 2 = 4", className: "count-sum" },
    );

    const fig = functionFigure(figure, {
      width: 620,
      height: 400,
      // Room over the top tick for the breakpoints' names; the control values stay within RANGE.
      yDomain: [RANGE[0], RANGE[1] + 0.3],
      constrain: vertically({ y: RANGE }),
      margin: { top: 30, right: 16, bottom: 26, left: 40 },
      layers: ["names"],
      onChange(v) {
        message.textContent = set({ v }) ?? "";
      },
    });
    // What the figure is; the number of free parameters is the last step's result, so it waits for it.
    const caption = para(figure, "", { className: "caption" });
    // The coefficients of the two pieces, and each relation read with them once the text has stated it.
    const live = block(figure, "p", { from: "Six unknowns", className: "caption live" });
    const message = block(figure, "p", { className: "knot-message", role: "status" });

    return ({ v }, step) => {
      const s = functionSpline(SMALL, v);
      fig.draw(s);
      const pieces = polynomialPieces(s);
      const [p1, p2] = pieces;
      nameThePieces(fig, s, pieces);
      const a = p1!.coefficients.map((c) => c[0]!);
      const b = p2!.coefficients.map((c) => c[0]!);
      const lhs = (r: Relation, x: number[]) => r.coefficients.reduce((acc, c, j) => acc + c * x[j]!, 0);
      // Three decimals, after snapping float noise: the two sides of a relation print alike, and never "-0.000".
      const n = (x: number) => fixed(x, 3);
      // In parts: a drag sets again only those whose numbers changed (setMarkup).
      const reads = (r: Relation) => [tex(relationTex(r)), ` reads ${n(lhs(r, a))} = ${n(lhs(r, b))}`];
      const coefficients = ["Now ", tex(`a = (${a.map(n).join(", ")})`), " and ", tex(`b = (${b.map(n).join(", ")})`)];
      setMarkup(
        live,
        ...(step.from("Relation (ii): the values agree at 1")
          ? [...coefficients, ": ", ...reads(slope), ", and ", ...reads(value), "."]
          : step.from("Relation (i): the slopes agree at 1")
            ? [...coefficients, ": ", ...reads(slope), "."]
            : [...coefficients, "."]),
      );
      caption.textContent = step.from("dim V = 6 − 2 = 4")
        ? `A member of V: drag its ${count.dimension} free parameters (the control values). The two quadratics ` +
          "stay joined, with equal slope, at 1."
        : "A member of V: drag its control values up and down.";
      fig.frame.describe(
        `A function in V([0,0,1,2,2]): p1 = ${a.map(n).join(" + ")} t-powers on [0, 1], p2 = ` +
          `${b.map(n).join(" + ")} on [1, 2]; values and slopes agree at 1. ` +
          `Its ${count.dimension} control values can be dragged.`,
      );
    };
  },
});
