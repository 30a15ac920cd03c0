import { number } from "../deck/codecs.js";
import { defineSlide } from "../deck/slide.js";
import { basisFigure } from "../figures/basisFigure.js";
import { basisNames } from "../figures/basisNames.js";
import { formatFraction } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
import { functionFigure } from "../figures/functionFigure.js";
import { groups } from "../figures/groups.js";
import { prose } from "../figures/math.js";
import { sub, sup } from "../figures/knotAxis.js";
import { rangeInput } from "../figures/rangeInput.js";
import { xiMarks } from "../figures/xiMarks.js";
import { basis, greville } from "../kernel/index.js";
import { bezierKnots, bezierValues, functionSpline } from "../lecture/index.js";
import { bullets, para } from "./layout.js";

export const grevilleAbscissa = defineSlide({
  title: "Greville Abscissa",
  pages: "12",
  notes: `
    The bridge from Bézier to B-splines: in the Bézier case every control point has a special point $\\xi_i =
    i/n$. The figure shows a Bézier function $f = \\sum_i p_i B_i^n$ above, the Bernstein basis below, on the
    same axis, with a slider for the degree $n$ (1 to 6, starting at 3); the ticks are at $i/n$.

    Steps: at first only the function and its knot vector [0,0,0,1,1,1]. "Special points ξᵢ = i/n" marks them:
    for $n = 3$, 0, 1/3, 2/3, 1. "A basis element per ξᵢ" draws $B_0^n, \\ldots, B_n^n$: each peaks at its own
    $\\xi_i$. "A control point per ξᵢ" draws the control values $p_0, \\ldots, p_n$ over the $\\xi_i$ and their
    polygon: the curve follows the polygon. Close with the lecture's line: a similar process happens for
    general knot vectors.

    Ask the room: where does $B_1^3$ have its maximum? Answer: at $1/3 = \\xi_1$. Move the slider and ask again
    for another $n$: always at $i/n$.

    Misconception: the $\\xi_i$ are not the knots. The Bézier knot vector [0,0,0,1,1,1] has only the values 0
    and 1; the $\\xi_i$ are new points, averages of knots, as the next pages show.
  `,
  steps: ["Special points ξᵢ = i/n", "A basis element per ξᵢ", "A control point per ξᵢ"],
  state: {
    n: number({ what: "the degree n", initial: 3, min: 1, max: 6, whole: true }),
  },
  layout: { columns: "even", dense: true },
  build({ text, figure, set }) {
    para(text, "Question: but what about a basis for $V(A)$? Recall the Bézier case. We had:");
    bullets(text, [
      [
        "Special points $\\xi_i = \\frac{i}{n}$ and $Gr_n = \\{\\xi_0, \\xi_1, \\ldots, \\xi_n\\}$.",
        "Special points ξᵢ = i/n",
      ],
      ["A basis element $B_i^n(t)$ associated with each point $\\xi_i$.", "A basis element per ξᵢ"],
      [
        "A control polygon $P = [p_0, \\ldots, p_n]$ with $p_i$ associated with each $\\xi_i$.",
        "A control point per ξᵢ",
      ],
      ["An evaluation procedure based on interpolation within this polygon.", "A control point per ξᵢ"],
    ]);
    para(text, "A similar process happens for general knot vectors.", "A control point per ξᵢ");

    const slider = rangeInput(figure, {
      label: "degree n",
      min: 1,
      max: 6,
      step: 1,
      value: 3,
      onInput: (n) => set({ n }),
    });
    /** Both plots share the axis [0, 1], its ticks at the points i/n. */
    const ticks = (knots: readonly number[], degree: number) => greville(knots, degree);
    const fn = functionFigure(figure, {
      readonly: true,
      width: 620,
      height: 210,
      yDomain: [0, 1.25],
      yTicks: [],
      breakLabels: false,
      xTicks: (s) => ticks(s.knots, s.degree),
      margin: { top: 16, right: 44, bottom: 34, left: 40 },
      layers: ["marks"],
      points: {
        textOf: (i) => `p${sub(i)}`,
        labelOf: (i, p) => `p${i} = ${p[1].toFixed(2)} over ξ${i} = ${formatFraction(p[0])}`,
      },
    });
    const bf = basisFigure(figure, {
      width: 620,
      height: 250,
      y: [0, 1.3],
      margin: { top: 14, right: 44, bottom: 62, left: 40 },
      yTicks: [0, 1],
      xTicks: ticks,
      yLabel: "",
      under: ["guides"],
      over: ["marks", "names"],
    });
    const caption = para(figure, "", { className: "caption" });
    const f = bf.frame;

    return ({ n }, step) => {
      slider.set(n);
      const knots = bezierKnots(n);
      const xi = greville(knots, n);
      const marks = step.from("Special points ξᵢ = i/n");
      const basisShown = step.from("A basis element per ξᵢ");
      const polygon = step.from("A control point per ξᵢ");
      const values = bezierValues(n);
      fn.draw(functionSpline({ knots, degree: n }, values), { visible: { polygon, breaks: false } });
      xiMarks(fn.frame.layer("marks"), fn.frame.x, fn.frame.y(0), marks ? xi : [], { first: 0, text: "none" });
      // Before the ξᵢ the basis plot would be empty axes: it keeps its place, unseen.
      f.svg.node()!.style.visibility = marks ? "" : "hidden";
      f.show("basis", basisShown);
      f.show("guides", basisShown);
      f.show("names", basisShown);
      bf.draw(knots, n);
      xiMarks(f.layer("marks"), f.x, f.y(0), marks ? xi : [], { first: 0, text: "name" });
      // Each basis function's peak, over its own ξᵢ: a guide up from the axis and the function's name.
      const peaks = xi.map((x, i) => ({ i, x, y: basis(knots, n, x)[i]! }));
      groups(f.layer("guides"), "xi-guide", peaks, (g) => g.append("line").attr("class", "breakpoint-line"))
        .select("line")
        .attr("x1", (d) => r2(f.x(d.x)))
        .attr("x2", (d) => r2(f.x(d.x)))
        .attr("y1", r2(f.y(0)))
        .attr("y2", (d) => r2(f.y(d.y)));
      basisNames(f.layer("names"), f, peaks, (i) => `B${sub(i)}${sup(n)}`);
      const grs = xi.map(formatFraction).join(", ");
      const words = polygon
        ? `Each control value $p_0, \\ldots, p_${n}$ stands over its own $\\xi_i$; the curve follows their polygon.`
        : basisShown
          ? `Each Bernstein polynomial $B_0^${n}, \\ldots, B_${n}^${n}$ peaks at its own $\\xi_i$.`
          : marks
            ? `The special points of degree ${n}: $\\xi_i = i/${n}$, that is ${grs}.` +
              (n > 1 ? " They are not the knots: the knots are only 0 and 1." : "")
            : `A Bézier function $f$ of degree ${n} on [0, 1]; its knot vector is [${knots.join(",")}].`;
      caption.replaceChildren(prose(words, "span"));
      fn.frame.describe(
        `A Bézier function of degree ${n} on [0, 1]` +
          (polygon ? `, with its control values ${values.map((v) => v.toFixed(2)).join(", ")} over ${grs}.` : "."),
      );
      f.describe(
        `The ${n + 1} Bernstein polynomials of degree ${n}${basisShown ? "" : " (from the next steps)"}` +
          (marks ? `, with the points ξᵢ = i/n = ${grs}.` : "."),
      );
    };
  },
});
