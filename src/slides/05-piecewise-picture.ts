import { defineSlide } from "../deck/slide.js";
import { fixed, formatFraction } from "../figures/fraction.js";
import { functionFigure } from "../figures/functionFigure.js";
import { sup } from "../figures/knotAxis.js";
import { pieceSamples } from "../figures/piecewiseGraph.js";
import { breakpoints, distinctKnots, type Spline } from "../kernel/index.js";
import { PIECEWISE, PIECEWISE_VALUES, controlValues, functionSpline } from "../lecture/index.js";
import { block, para, paras } from "./layout.js";

const ORDERS = ["f", "f′", "f″"] as const;
const Y: [number, number] = [-0.5, 3.5];
/** The derivative panels under f: which derivative, how far its first y range goes, the step it appears at. */
const PANELS = [
  { order: 1, most: 12, from: "Its derivative f′" },
  { order: 2, most: 60, from: "Its second derivative f″" },
] as const;

/** Left and right limits of f, f' and f'' at the breakpoint after `piece`, from the kernel's pieces. */
function limitsAt(spline: Spline, piece: number): { order: number; left: number; right: number }[] {
  return [0, 1, 2].map((order) => {
    const samples = pieceSamples(spline, order, 2);
    const left = samples[piece - 1]!.values;
    return { order, left: left[left.length - 1]!, right: samples[piece]!.values[0]! };
  });
}

/** The two sides agree (to rounding: they are computed on two different pieces). */
const agree = (l: { left: number; right: number }) =>
  Math.abs(l.left - l.right) <= 1e-9 * Math.max(1, Math.abs(l.left));

export const piecewisePicture = defineSlide({
  title: "Piece-wise Polynomials: the picture",
  pages: "5",
  notes: `
    The lecture's picture: the same $f$ as on the previous page, with $f'$ and $f''$ in panels below it, each
    piece in its colour.

    Steps: "f" shows the graph, "Its derivative f′" and "Its second derivative f″" add the panels one at a time.
    Point at $\\alpha_2 = 1$ in each. "At α₂: C⁰ and C¹" adds the table of left and right limits at $\\alpha_2$:
    $f$ and $f'$ are equal from both sides, $f''$ jumps. The caption: its knot appears 2 times (defect 2),
    leaving $C^1$.

    Ask the room: the graph looks perfectly smooth at $\\alpha_2$; is it $C^2$ there? Answer: no, the $f''$
    panel has a jump at 1. At the other breakpoint, 2, it is $C^2$: there $f''$ has no jump, only $f'''$ may
    jump.

    Misconception: the eye sees only $C^1$; smooth-looking is not smooth to every order. Drag the dots on
    the graph: the values and slopes keep meeting at $\\alpha_2$ whatever you do, the second derivative never does,
    because the knot vector, not the picture, decides the continuity.
  `,
  steps: ["f", "Its derivative f′", "Its second derivative f″", "At α₂: C⁰ and C¹"],
  state: {
    v: controlValues(PIECEWISE_VALUES, Y),
  },
  layout: { columns: "even", dense: true },
  build({ text, figure, set }) {
    paras(text, [
      "Notice that $f$ appears to be $C^0$-continuous at $\\alpha_2$ and $C^1$-continuous at $\\alpha_2$.",
      ["The same $f$ as on the previous page, with its derivatives below it. Each piece keeps its colour.", "f"],
    ]);
    const table = block(text, "table", { className: "limits", from: "At α₂: C⁰ and C¹" });
    const verdict = para(text, "", { from: "At α₂: C⁰ and C¹", className: "caption" });

    // The same margins in every panel, so that the breakpoint lines run on from one to the next.
    const margin = { top: 30, right: 20, bottom: 30, left: 48 };
    const top = functionFigure(figure, {
      width: 700,
      height: 250,
      yDomain: Y,
      margin,
      handles: "graph",
      onChange: (v) => {
        message.textContent = set({ v }) ?? "";
      },
    });
    // Each derivative panel in a box of its own, shown from its step (render scales it to what it shows).
    // The α's and the t axis are named once, on f's panel.
    const derivatives = PANELS.map(({ order, most, from }) =>
      functionFigure(block(figure, "div", { from }), {
        width: 700,
        height: 170,
        yDomain: [-most, most],
        margin: { ...margin, top: 28, bottom: 12 },
        polygon: false,
        order,
        // The panel's name stands over the top of its axis, right of it: off the curves and off the tick labels,
        // which are left of the axis.
        yLabel: "",
        yTicks: 3,
        xTicks: () => [],
        breakLabels: false,
        readonly: true,
        layers: ["name"],
      }),
    );
    derivatives.forEach((panel, i) => {
      const f = panel.frame;
      f.layer("name")
        .append("text")
        .attr("class", "axis-name")
        .attr("text-anchor", "start")
        .attr("x", f.x.range()[0]!)
        .attr("dx", "0.3em")
        .attr("y", f.y.range()[1]!)
        .attr("dy", "-0.45em")
        .text(ORDERS[PANELS[i]!.order]);
    });
    const message = block(figure, "div", { className: "state-message", role: "status" });
    para(
      figure,
      "Drag the dots on the graph of $f$: the values and slopes still meet at $\\alpha_2$, " +
        "the second derivative does not.",
      { from: "At α₂: C⁰ and C¹", className: "caption" },
    );

    return ({ v }) => {
      const s = functionSpline(PIECEWISE, v);
      // The derivative panels are scaled to what they show.
      derivatives.forEach((panel, i) => {
        const values = pieceSamples(s, i + 1, 24).flatMap((p) => p.values);
        const lo = Math.min(0, ...values);
        const hi = Math.max(0, ...values);
        const pad = 0.1 * Math.max(1e-9, hi - lo);
        panel.frame.y.domain([lo - pad, hi + pad]).nice();
      });
      for (const panel of [top, ...derivatives]) panel.draw(s);
      const at = breakpoints(s.knots, s.degree)[0]!;
      const alpha2 = formatFraction(at.value);
      const limits = limitsAt(s, 1);
      const rows = limits.map(
        (l) =>
          `<tr data-order="${l.order}"><th scope="row">${ORDERS[l.order]}</th><td>${fixed(l.left)}</td>` +
          `<td>${fixed(l.right)}</td><td>${agree(l) ? "equal" : `jumps by ${fixed(l.right - l.left)}`}</td></tr>`,
      );
      table.innerHTML =
        `<thead><tr><th scope="col">at α₂ = ${alpha2}</th><th scope="col">p₁</th>` +
        `<th scope="col">p₂</th><th scope="col"></th></tr></thead><tbody>${rows.join("")}</tbody>`;
      const highest = limits.filter(agree).length - 1;
      verdict.textContent =
        `So f is C${sup(highest)} at α₂ and no more: its knot appears ${at.multiplicity} times ` +
        `(defect ${at.defect}), leaving C${sup(at.continuity)}.`;
      const alphas = distinctKnots(s.knots, s.degree);
      const inner = alphas.slice(1, -1).map(formatFraction).join(" and ");
      top.frame.describe(
        `The graph of f, a piece-wise cubic on [${formatFraction(alphas[0]!)}, ` +
          `${formatFraction(alphas[alphas.length - 1]!)}] with breakpoints ${inner}; ` +
          `its graph can be dragged at ${v.length} points.`,
      );
      derivatives[0]!.frame.describe(
        `The graph of f′: at α₂ = ${alpha2} it ${agree(limits[1]!) ? "has no jump" : "jumps"}.`,
      );
      derivatives[1]!.frame.describe(
        `The graph of f″: at α₂ = ${alpha2} it jumps from ${limits[2]!.left.toFixed(2)} ` +
          `to ${limits[2]!.right.toFixed(2)}.`,
      );
    };
  },
});
