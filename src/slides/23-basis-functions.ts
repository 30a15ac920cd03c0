import { defineSlide } from "../deck/slide.js";
import { basisFigure } from "../figures/basisFigure.js";
import { peaksOf } from "../figures/basisNames.js";
import { formatFraction } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
import { functionFigure, type FunctionFigure } from "../figures/functionFigure.js";
import { groups } from "../figures/groups.js";
import { sub } from "../figures/knotAxis.js";
import { knotField } from "../figures/knotField.js";
import { keepPlaced, placeLabel } from "../figures/labelSpot.js";
import { pieceColour } from "../figures/palette.js";
import type { XY } from "../figures/xy.js";
import { basis, dimension, distinctKnots, greville, support } from "../kernel/index.js";
import { B, SMALL, VALID_EXAMPLES, agreement, functionSpline, knotState } from "../lecture/index.js";
import { block, para, paras } from "./layout.js";

const UNIT_STEPS = ["f₀ of [1, 0, 0, 0]", "f₁ of [0, 1, 0, 0]", "f₂ of [0, 0, 1, 0]", "f₃ of [0, 0, 0, 1]"] as const;

/** The spline of [0,0,1,2,2] whose control polygon is 1 in place i + 1 and 0 elsewhere: f_i. */
const unit = (i: number) =>
  functionSpline(
    SMALL,
    UNIT_STEPS.map((_, j) => (j === i ? 1 : 0)),
  );

/** A panel's size in SVG units: about its size in CSS pixels on the 1280x720 stage (four side by side). */
const PANEL = { width: 280, height: 262 };
/**
 * Room round the plot, in SVG units: left for the y ticks, below for two rows of labels (the ticks,
 * then the ξᵢ). On a phone a panel is narrower (two side by side), so one unit is more than a pixel
 * there: the margins leave room for labels of up to 21 units (13 px at 1.6 units a pixel).
 */
const MARGIN = { top: 14, right: 20, bottom: 68, left: 50 };

export const basisFunctions = defineSlide({
  title: "Basis Functions",
  pages: "23",
  notes: `
    What the basis functions are: for [0,0,1,2,2], which needs 4 control points, $f_i$ is the spline whose
    control polygon is 1 in one place and 0 elsewhere. Four panels, one per polygon; the control values
    stand over the Greville abscissae $\\xi_0 = 0$, $\\xi_1 = 1/2$, $\\xi_2 = 3/2$, $\\xi_3 = 2$.

    Step 0 shows the four polygons only. Steps "f₀ of [1, 0, 0, 0]", "f₁ of [0, 1, 0, 0]", "f₂ of [0, 0, 1, 0]"
    and "f₃ of [0, 0, 0, 1]" draw the function of each polygon in its panel. $f_0$ and $f_3$ reach 1 at the ends;
    $f_1$ and $f_2$ stay below 1 and straddle the breakpoint 1.

    Ask the room, before each step: what will this function look like? It follows its polygon, smoothed, and is
    0 on a span where the $D + 1 = 3$ values acting there are 0 (locality). Why are 4 functions enough? Because
    $\\dim V = 4$, and any member is $\\sum_i p_i f_i$.

    Misconception: a basis function is not a piece. $f_1$ and $f_2$ live on both intervals. The lecture numbers
    them from 0 here, while "A Simple general Case" numbered the points from 1: say which you mean.
  `,
  steps: UNIT_STEPS,
  layout: { dense: true },
  build({ root }) {
    root.classList.add("basis-functions");
    para(
      root,
      "What then are the basis functions? Let $\\beta$ be a knot vector, say $[0\\,0\\,1\\,2\\,2]$, which we have " +
        "seen needs 4 control points. The basis functions $f_i(t)$ for $i = 0, \\ldots, 3$ correspond to the " +
        "control polygons",
    );
    // One formula per polygon, so that on a narrow screen the list breaks between them.
    para(root, "$\\{[1, 0, 0, 0],$ $[0, 1, 0, 0],$ $[0, 0, 1, 0],$ $[0, 0, 0, 1]\\}$", {
      tag: "div",
      className: "display-math",
    });
    para(
      root,
      "Each is the function whose control polygon is 1 at one Greville abscissa $\\xi_i$ and 0 at the others. " +
        "Any member of $V$ is $\\sum_i p_i f_i$.",
    );
    const grid = block(root, "div", { className: "basis-grid" });
    const xi = greville(SMALL.knots, SMALL.degree);
    // The x labels: every knot and every Greville abscissa, once each.
    const ticks = [...new Set([...distinctKnots(SMALL.knots, SMALL.degree), ...xi])].sort((a, b) => a - b);
    const panels = UNIT_STEPS.map((_, i) => {
      const cell = block(grid, "div", { className: "basis-cell" });
      para(cell, `$f_${i}$ of $[${UNIT_STEPS.map((__, j) => (j === i ? 1 : 0)).join(", ")}]$`, {
        className: "basis-name",
      });
      const fig = functionFigure(cell, {
        ...PANEL,
        yDomain: [-0.06, 1.08],
        readonly: true,
        yLabel: "",
        // The slide writes the tick labels itself, far enough below the axis to clear the points on it.
        xTicks: () => [],
        yTicks: [],
        breakLabels: false,
        margin: MARGIN,
        layers: ["labels"],
        pieces: { colourOf: () => pieceColour(i) },
      });
      const peak = Math.max(...Array.from({ length: 21 }, (_, s) => basis(SMALL.knots, SMALL.degree, s / 10)[i]!));
      return { i, fig, peak };
    });
    /** The tick labels and the ξᵢ under the axis, in em below it, clear of the points on it. */
    function label(fig: FunctionFigure): void {
      const f = fig.frame;
      const yZero = r2(f.y(0));
      const labels = f.layer("labels");
      labels
        .selectAll("text.x-tick")
        .data(ticks)
        .join("text")
        .attr("class", "tick-label x-tick")
        .attr("x", (v) => r2(f.x(v)))
        .attr("y", yZero)
        .attr("dy", "1.7em")
        .attr("text-anchor", "middle")
        .text((v) => formatFraction(v));
      labels
        .selectAll("text.xi-label")
        .data(xi)
        .join("text")
        .attr("class", "xi-label")
        .attr("x", (v) => r2(f.x(v)))
        .attr("y", yZero)
        .attr("dy", "3em")
        .attr("text-anchor", "middle")
        .text((_, j) => `ξ${sub(j)}`);
      labels
        .selectAll("text.y-tick")
        .data([0, 0.5, 1])
        .join("text")
        .attr("class", "tick-label y-tick")
        .attr("x", r2(f.x.range()[0]!))
        .attr("y", (v) => r2(f.y(v)))
        .attr("dx", "-0.8em")
        .attr("dy", "0.35em")
        .attr("text-anchor", "end")
        .text((v) => formatFraction(v));
    }
    return (_state, step) => {
      // Step 0 shows the four polygons; each step draws the function of one of them.
      for (const { i, fig, peak } of panels) {
        const drawn = step.from(UNIT_STEPS[i]!);
        fig.draw(unit(i), { visible: { graph: drawn } });
        label(fig);
        fig.frame.describe(
          drawn
            ? `The basis function f${i} of [0,0,1,2,2]: the function of the control polygon with 1 in place ` +
                `${i + 1}; its peak is ${peak.toFixed(2)}.`
            : `The control polygon of f${i}: 1 at ξ${sub(i)}, 0 at the other Greville abscissae of [0,0,1,2,2].`,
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
        "They are non-negative, and their sum (the line marked “sum”) is 1 everywhere: a partition of unity. " +
          "That is why $f(t)$ is a convex combination of the control points.",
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
    // About one SVG unit a pixel on the 1280x720 stage, and not much more upright: labels clear of the axis.
    const bf = basisFigure(figure, {
      width: 480,
      height: 340,
      y: [-0.05, 1.1],
      margin: { top: 14, right: 16, bottom: 26, left: 36 },
      yTicks: [0, 0.5, 1],
      yLabel: "fᵢ",
      under: ["support"],
      over: ["names"],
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

    /**
     * Each function's name by its highest point, and the sum's by its line: so that they differ by more than
     * colour and dash (the palette's patterns repeat after four). Each keeps clear of the names placed before it
     * and of the curves.
     */
    function name(ts: readonly number[], values: readonly (readonly number[])[], sum: boolean): void {
      const [a, b] = f.x.domain() as [number, number];
      const peaks = peaksOf(ts, values).map((p) => ({ ...p, text: `f${sub(p.i)}` }));
      const marks = sum ? [...peaks, { i: -1, x: (a + b) / 2, y: 1, text: "sum" }] : peaks;
      const texts = groups(f.layer("names"), "basis-name", marks, (g) => g.append("text").attr("class", "point-label"))
        .select<SVGTextElement>("text")
        .text((m) => m.text);
      // Where the curves are, in the figure's units: a name keeps off every one of them.
      const every = Math.max(1, Math.floor(ts.length / 100));
      const curves: [XY, number][] = [];
      for (let k = 0; k < ts.length; k += every) {
        for (const v of values[k]!) curves.push([[f.x(ts[k]!), f.y(v)], 1.5]);
        if (sum) curves.push([[f.x(ts[k]!), f.y(values[k]!.reduce((t, v) => t + v, 0))], 1.5]);
      }
      const placed = new Set<SVGTextElement>();
      keepPlaced(f.svg.node(), "basis-names", () => {
        placed.clear();
        texts.each(function (m) {
          // At an end of the domain the function falls away inwards: its name goes beside it, inwards and
          // down (off the axis, its name, and the sum's line).
          const end = Math.abs(m.x - a) < 1e-9 ? 1 : Math.abs(m.x - b) < 1e-9 ? -1 : 0;
          placeLabel(this, [f.x(m.x), f.y(m.y)], {
            prefer: end === 0 ? [0, -1] : [end, 0.6],
            clear: 6,
            points: curves,
            // Names not placed yet are not in the way: where they were last time does not matter.
            skip: (t) => t.closest(".basis-name") !== null && !placed.has(t),
          });
          placed.add(this);
        });
      });
    }

    return (state, step, how) => {
      const { knots, degree } = state.knots;
      field.show(state.knots, how.cause === "load");
      const { values, ts } = bf.draw(knots, degree, { showSum: step.from(ALL) });
      name(ts, values, step.from(ALL));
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
