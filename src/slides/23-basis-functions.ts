import { defineSlide } from "../deck/slide.js";
import { basisFigure } from "../figures/basisFigure.js";
import { formatFraction } from "../figures/fraction.js";
import { functionFigure } from "../figures/functionFigure.js";
import { sub } from "../figures/knotAxis.js";
import { knotField } from "../figures/knotField.js";
import { pieceColour } from "../figures/palette.js";
import { basis, dimension, support } from "../kernel/index.js";
import { B, SMALL, VALID_EXAMPLES, agreement, functionSpline, knotState } from "../lecture/index.js";
import { block, para, paras } from "./layout.js";

const UNIT_STEPS = [
  "f₀: the polygon [1, 0, 0, 0]",
  "f₁: [0, 1, 0, 0]",
  "f₂: [0, 0, 1, 0]",
  "f₃: [0, 0, 0, 1]",
] as const;

/** The spline of [0,0,1,2,2] whose control polygon is 1 in place i + 1 and 0 elsewhere: f_i. */
const unit = (i: number) =>
  functionSpline(
    SMALL,
    UNIT_STEPS.map((_, j) => (j === i ? 1 : 0)),
  );

export const basisFunctions = defineSlide({
  title: "Basis Functions",
  pages: "23",
  notes: `
    What the basis functions are: for [0,0,1,2,2], which needs 4 control points, $f_i$ is the spline whose
    control polygon is 1 in one place and 0 elsewhere. Four panels, one per polygon.

    Steps: "f₀: the polygon [1, 0, 0, 0]", "f₁: [0, 1, 0, 0]", "f₂: [0, 0, 1, 0]", "f₃: [0, 0, 0, 1]" bring in
    one panel each. Point out that $f_0$ and $f_3$ reach 1 at the ends, while $f_1$ and $f_2$ stay below 1 and
    straddle the breakpoint.

    Ask the room: why are 4 functions enough for every member of $V([0,0,1,2,2])$? Answer: $\\dim V = 4$ (the
    small example), and any member is $\\sum_i p_i f_i$: its control values are its coordinates in this basis.

    Misconception: a basis function is not a piece. The space has 2 pieces and 4 basis functions; $f_1$ and
    $f_2$ each live on both intervals and are themselves $C^1$ quadratic splines of $V$. The lecture numbers
    them from 0 here, while "A Simple general Case" numbered the points from 1: say which you mean.
  `,
  steps: UNIT_STEPS,
  layout: { columns: "text", dense: true },
  build({ text, figure }) {
    para(
      text,
      "What then are the basis functions? Let $\\beta$ be a knot vector, say $[0\\,0\\,1\\,2\\,2]$, which we have " +
        "seen needs 4 control points. The basis functions $f_i(t)$ for $i = 0, \\ldots, 3$ correspond to the " +
        "control polygons",
    );
    para(text, "$\\{[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]\\}$", {
      tag: "div",
      className: "display-math",
    });
    para(
      text,
      "Each is the function whose control polygon is 1 at one Greville abscissa and 0 at the others. " +
        "Any member of $V$ is $\\sum_i p_i f_i$.",
    );
    const grid = block(figure, "div", { className: "basis-grid" });
    const panels = UNIT_STEPS.map((name, i) => {
      const fig = functionFigure(block(grid, "div", { from: name }), {
        width: 300,
        height: 190,
        yDomain: [-0.1, 1.1],
        readonly: true,
        yLabel: `f${sub(i)}`,
        margin: { top: 12, right: 10, bottom: 22, left: 30 },
        pieces: { colourOf: () => pieceColour(i) },
      });
      const peak = Math.max(...Array.from({ length: 21 }, (_, s) => basis(SMALL.knots, SMALL.degree, s / 10)[i]!));
      return { i, fig, peak };
    });
    return () => {
      // Nothing here depends on the state or the step: the cells appear by their data-from.
      for (const { i, fig, peak } of panels) {
        fig.draw(unit(i));
        fig.frame.describe(
          `The basis function f${i} of [0,0,1,2,2]: the function of the control polygon with 1 in place ${i + 1}; ` +
            `its peak is ${peak.toFixed(2)}.`,
        );
      }
    };
  },
});

const ALL = "All of them, and their sum";

export const basisFunctionsAny = defineSlide({
  title: "Basis Functions: any knot vector",
  pages: "24",
  notes: `
    The same construction for any knot vector: all its $m - D + 1$ basis functions in one figure, starting with
    B = [0,0,0,1,2,2,4,4,4], 7 functions.

    Step: "All of them, and their sum" adds the dashed sum, which is 1 everywhere, and the text names it: a
    partition of unity. Point at a function to shade its support. Type other knot vectors, or pick the examples,
    including [0,0,1,2,2] from the last page.

    Ask the room: at one value of $t$, how many cubic basis functions can be non-zero? Answer: at most $D + 1 =
    4$; that is locality from the other side. Check with the support bands.

    Misconception: partition of unity is not a coincidence of this example. It holds for every knot vector, and
    with non-negativity it is exactly the convex-combination property of the page "Properties". Type a vector
    with a knot of multiplicity $D$ inside, say [0,0,0,2,2,2,4,4,4]: the sum is still 1, and on each side of 2
    the basis functions are the Bernstein polynomials of that interval, one of them shared at 2: a preview of
    decoupling.
  `,
  steps: [ALL],
  state: { knots: knotState(B) },
  layout: { columns: "even", dense: true },
  build({ text, figure, set, state: now }) {
    paras(text, [
      "The same for any knot vector: type one to see all its $m - D + 1$ basis functions.",
      [
        "They are non-negative, and their sum (dashed) is 1 everywhere: a partition of unity. That is why $f(t)$ " +
          "is a convex combination of the control points.",
        ALL,
      ],
    ]);
    para(
      text,
      "Point at a basis function to see its support: where it is not zero, the only place its control point acts.",
      { className: "caption" },
    );
    const info = para(text, "", { className: "caption" });
    const field = knotField(figure, { examples: [...VALID_EXAMPLES, SMALL], input: (knots) => set({ knots }) });
    /** The basis function pointed at or focused (transient: a link does not keep it). */
    let focused: number | null = null;
    let count = 0;
    const bf = basisFigure(figure, {
      width: 620,
      height: 330,
      y: [-0.05, 1.1],
      margin: { top: 14, right: 16, bottom: 26, left: 36 },
      yTicks: [0, 0.5, 1],
      yLabel: "fᵢ",
      under: ["support"],
      sum: true,
      onFocus: (i) => focus(i),
    });
    const f = bf.frame;

    function focus(i: number | null): void {
      focused = i !== null && i < count ? i : null;
      bf.graph.highlight(focused);
      const { knots, degree } = now().knots;
      const band = focused === null ? [] : [support(knots, degree, focused)];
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
        band[0] === undefined
          ? ""
          : `f${sub(focused!)} is positive on (${formatFraction(band[0][0])}, ${formatFraction(band[0][1])}) ` +
            "and zero elsewhere.";
    }

    return (state, step, how) => {
      const { knots, degree } = state.knots;
      field.show(state.knots, how.cause === "load");
      const { values } = bf.draw(knots, degree, { showSum: step.from(ALL) });
      count = dimension(knots, degree);
      focus(focused);
      const gap = Math.max(...values.map((v) => Math.abs(v.reduce((s, x) => s + x, 0) - 1)));
      f.describe(
        `The ${count} basis functions of [${knots.map(formatFraction).join(", ")}], degree ${degree}; ` +
          `at the ${values.length} points drawn, their sum and 1 are ${agreement(gap)}.`,
      );
    };
  },
});
