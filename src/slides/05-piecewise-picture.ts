import { functionFigure } from "../figures/functionFigure.js";
import { fixed } from "../figures/fraction.js";
import { sup } from "../figures/knotAxis.js";
import { pieceSamples } from "../figures/piecewiseGraph.js";
import type { SlideSpec } from "../deck/types.js";
import { breakpoints, type Spline } from "../kernel/index.js";
import { PIECEWISE_KNOTS, PIECEWISE_VALUES } from "./04-piecewise-polynomials.js";
import { columns, para, reveal, toolbar, valuesLink } from "./layout.js";

const ORDERS = ["f", "f′", "f″"] as const;

/** Left and right limits at the second breakpoint of f, f' and f'', from the kernel's pieces. */
export function limitsAt(spline: Spline, piece: number): { order: number; left: number; right: number }[] {
  return [0, 1, 2].map((order) => {
    const samples = pieceSamples(spline, order, 2);
    const left = samples[piece - 1]!.values;
    return { order, left: left[left.length - 1]!, right: samples[piece]!.values[0]! };
  });
}

export const piecewisePicture: SlideSpec = {
  title: "Piece-wise Polynomials: the picture",
  pages: "5",
  steps: ["f", "Its derivative f′", "Its second derivative f″", "At α₂: C⁰ and C¹"],
  build(root, ctx) {
    const { text, figure } = columns(root, "figure");
    root.classList.add("dense");
    para(text, "Notice that $f$ appears to be $C^0$-continuous at $\\alpha_2$ and $C^1$-continuous at $\\alpha_2$.");
    para(text, "The same $f$ as on the previous page, with its derivatives below it. Each piece keeps its colour.", 1);
    const table = document.createElement("table");
    table.className = "limits";
    table.dataset.from = "4";
    text.append(table);
    const verdict = para(text, "", 4);
    verdict.classList.add("caption");
    para(
      text,
      "Drag the control values of $f$: the values and slopes still meet at $\\alpha_2$, the second derivative does not.",
      4,
    );

    let values = [...PIECEWISE_VALUES];
    const spline = (): Spline => ({ degree: 3, knots: PIECEWISE_KNOTS, points: values.map((v) => [v]) });
    const margin = { top: 12, right: 16, bottom: 22, left: 40 };
    const panels = [
      functionFigure(figure, {
        width: 700,
        height: 200,
        yDomain: [-0.5, 3.5],
        margin,
        onChange: (v) => ((values = v), draw()),
        onEnd: () => ctx.stateChanged(),
      }),
      functionFigure(figure, {
        width: 700,
        height: 150,
        yDomain: [-12, 12],
        margin,
        polygon: false,
        order: 1,
        yLabel: "f′",
        onChange: () => {},
      }),
      functionFigure(figure, {
        width: 700,
        height: 150,
        yDomain: [-60, 60],
        margin,
        polygon: false,
        order: 2,
        yLabel: "f″",
        onChange: () => {},
      }),
    ];
    panels.forEach((p, i) => {
      if (i > 0) p.frame.svg.attr("data-from", String(i + 1));
    });
    toolbar(figure, [
      ["Reset", () => ((values = [...PIECEWISE_VALUES]), draw(), ctx.stateChanged()), "Back to the first picture"],
    ]);

    function draw(): void {
      const s = spline();
      // The derivative panels are scaled to what they show.
      for (const order of [1, 2]) {
        const values = pieceSamples(s, order, 24).flatMap((p) => p.values);
        const lo = Math.min(0, ...values);
        const hi = Math.max(0, ...values);
        const pad = 0.1 * Math.max(1e-9, hi - lo);
        panels[order]!.frame.y.domain([lo - pad, hi + pad]).nice();
      }
      panels.forEach((p) => p.draw(s));
      const at = breakpoints(s.knots, s.degree)[0]!;
      const limits = limitsAt(s, 1);
      table.innerHTML = `<thead><tr><th scope="col">α₂ = ${at.value}</th><th scope="col">left, p₁</th><th scope="col">right, p₂</th><th scope="col"></th></tr></thead><tbody>${limits
        .map(({ order, left, right }) => {
          const same = Math.abs(left - right) <= 1e-9 * Math.max(1, Math.abs(left));
          return `<tr data-order="${order}"><th scope="row">${ORDERS[order]}</th><td>${fixed(left)}</td><td>${fixed(right)}</td><td>${same ? "equal" : `jumps by ${fixed(right - left)}`}</td></tr>`;
        })
        .join("")}</tbody>`;
      const highest =
        limits.filter((l) => Math.abs(l.left - l.right) <= 1e-9 * Math.max(1, Math.abs(l.left))).length - 1;
      verdict.textContent = `So f is C${["⁰", "¹", "²"][highest]} at α₂ and no more: its knot appears ${at.multiplicity} times (defect ${at.defect}), leaving C${sup(at.continuity)}.`;
      panels[0]!.frame.describe(
        `The graph of f, a piece-wise cubic on [0, 3] with breakpoints 1 and 2; ${values.length} control values can be dragged.`,
      );
      panels[1]!.frame.describe(
        `The graph of f′: at α₂ = 1 it ${Math.abs(limits[1]!.left - limits[1]!.right) < 1e-9 ? "has no jump" : "jumps"}.`,
      );
      panels[2]!.frame.describe(
        `The graph of f″: at α₂ = 1 it jumps from ${limits[2]!.left.toFixed(2)} to ${limits[2]!.right.toFixed(2)}.`,
      );
    }

    return {
      show(k) {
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
