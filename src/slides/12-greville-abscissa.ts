import { number } from "../deck/codecs.js";
import { defineSlide } from "../deck/slide.js";
import { basisFigure } from "../figures/basisFigure.js";
import { formatFraction } from "../figures/fraction.js";
import { sub } from "../figures/knotAxis.js";
import { rangeInput } from "../figures/rangeInput.js";
import { xiMarks } from "../figures/xiMarks.js";
import { greville } from "../kernel/index.js";
import { bezierKnots } from "../lecture/index.js";
import { bullets, para } from "./layout.js";

export const grevilleAbscissa = defineSlide({
  title: "Greville Abscissa",
  pages: "12",
  notes: `
    The bridge from Bézier to B-splines: in the Bézier case every control point has a special point $\\xi_i =
    i/n$. The figure shows the Bernstein basis with a slider for the degree $n$ (1 to 6, starting at 3).

    Steps: "Special points ξᵢ = i/n" marks them: for $n = 3$, 0, 1/3, 2/3, 1. "A basis element per ξᵢ" draws
    $B_0^n, \\ldots, B_n^n$: each peaks at its own $\\xi_i$. "A control point per ξᵢ" completes the list: the
    control polygon sits over these points and the evaluation interpolates within it. Close with the lecture's
    line: a similar process happens for general knot vectors.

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
    const caption = para(figure, "", { className: "caption" });
    const bf = basisFigure(figure, {
      width: 620,
      height: 360,
      y: [-0.08, 1.08],
      margin: { top: 16, right: 20, bottom: 40, left: 40 },
      yTicks: [0, 0.5, 1],
      yLabel: "Bᵢⁿ",
      over: ["marks"],
    });
    const f = bf.frame;

    return ({ n }, step) => {
      slider.set(n);
      const knots = bezierKnots(n);
      const xi = greville(knots, n);
      const basis = step.from("A basis element per ξᵢ");
      f.show("basis", basis);
      bf.draw(knots, n);
      xiMarks(f.layer("marks"), f.x, f.y(0) + 2, step.from("Special points ξᵢ = i/n") ? xi : [], 0);
      const grs = xi.map(formatFraction).join(", ");
      caption.textContent =
        `The Greville abscissae of the Bézier knot vector [${knots.join(",")}] are {${grs}}: exactly i/n. ` +
        `Each Bernstein polynomial B${sub(0)}…B${sub(n)} peaks at its own ξᵢ.`;
      f.describe(
        `The ${n + 1} Bernstein polynomials of degree ${n}${basis ? "" : " (from the next steps)"}, ` +
          `with the points ξᵢ = i/n = ${grs}.`,
      );
    };
  },
});
