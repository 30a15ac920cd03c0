import { defineSlide } from "../deck/slide.js";
import { axes } from "../figures/axes.js";
import { fixed, fractionTex } from "../figures/fraction.js";
import { frame, r2 } from "../figures/frame.js";
import { tex } from "../figures/math.js";
import { pieceColour, pieceDash } from "../figures/palette.js";
import { knotAxis, sub } from "../figures/knotAxis.js";
import { knotFrame } from "../figures/knotFrame.js";
import { basis, evaluateByInsertion, greville, support, type Insertion, type Spline } from "../kernel/index.js";
import { SMALL, agreement } from "../lecture/index.js";
import { para } from "./layout.js";

/** The unit polygons on [0,0,1,2,2]: evaluating them gives every control point's coefficient at once. */
const UNIT: Spline = {
  degree: SMALL.degree,
  knots: SMALL.knots,
  points: [0, 1, 2, 3].map((i) => [0, 1, 2, 3].map((j) => (i === j ? 1 : 0))),
};

/** a t + b as TeX, from two samples of a weight that is affine in t. */
function affineTex(at1: number, at2: number, t1: number, t2: number): string {
  const a = (at2 - at1) / (t2 - t1);
  const b = at1 - a * t1;
  const term =
    Math.abs(a) < 1e-12 ? "" : Math.abs(a - 1) < 1e-12 ? "t" : Math.abs(a + 1) < 1e-12 ? "-t" : `${fractionTex(a)}t`;
  if (Math.abs(b) < 1e-12) return term === "" ? "0" : term;
  if (term === "") return fractionTex(b);
  return `${term} ${b < 0 ? "-" : "+"} ${fractionTex(Math.abs(b))}`;
}

/** The weights of the changed points of each insertion of t, as affine functions of t on (1, 2). */
function weightForms(): { left: number; right: number; index: number; w: string }[][] {
  const [t1, t2] = [1.25, 1.75];
  const runs = [t1, t2].map((t) => evaluateByInsertion(UNIT, t).steps);
  return runs[0]!.map((ins: Insertion, k) =>
    ins.weights
      .filter((w) => w.left !== w.right)
      .map((w, j) => {
        const other = runs[1]![k]!.weights.filter((v) => v.left !== v.right)[j]!;
        return { left: w.left, right: w.right, index: w.index, w: affineTex(w.weight, other.weight, t1, t2) };
      }),
  );
}

/** The coefficient of p₂ as the lecture prints it: it lacks a factor 2 on its second term. */
const printedP2 = (t: number) => ((2 - t) * t) / 2 + ((2 - t) * (t - 1)) / 2;

export const simpleGeneralCase = defineSlide({
  title: "A Simple general Case",
  pages: "21",
  notes: `
    Inserting $t \\in [1, 2]$ twice into [0,0,1,2,2] and following the weights gives $f(t)$ as a combination of
    $p_1, p_2, p_3$ with quadratic coefficients (here $p_1, p_2, p_3$ are the 2nd to 4th of the four points). No
    state: the figure is drawn once.

    Steps: "The first insertion of t" writes the two new points with weights linear in $t$. "The second
    insertion of t" combines them into $f(t)$. "f(t) in p₁, p₂, p₃" multiplies out, and the dots show each
    coefficient. "The coefficients are the basis functions" draws the basis functions as lines through the dots.

    Ask the room: what must three coefficients of a convex combination add up to? Answer: 1, for every $t$.
    Check the printed formula at $t = 3/2$: its coefficients sum to 0.875.

    Erratum on the slide: the lecture prints $p_2$'s coefficient as $\\frac{(2-t)t}{2} + \\frac{(2-t)(t-1)}{2}$; the
    right one has no $\\frac{1}{2}$ on its second term: $\\frac{(2-t)t}{2} + (2-t)(t-1)$. The dashed line is the
    printed one, and it misses the dots.

    Misconception: the coefficients are not arbitrary polynomials; they are the basis functions, plotted on
    the page "Basis Functions".
  `,
  steps: [
    "The first insertion of t",
    "The second insertion of t",
    "f(t) in p₁, p₂, p₃",
    "The coefficients are the basis functions",
  ],
  layout: { columns: "even" },
  build({ text, figure }) {
    para(
      text,
      "On $[0,0,1,2,2]$, take $t \\in [1, 2]$; the three control points that play a role there are called " +
        "$p_1, p_2, p_3$ (the 2nd to 4th of four). Insert $t$ twice and follow the weights:",
    );
    const [first, second] = weightForms();
    const name = (i: number) => `p_${i}`;
    const d1 = para(text, "", { from: "The first insertion of t", tag: "div", className: "formulas" });
    d1.innerHTML = first!
      .map((w) => tex(`q_${w.index} = \\left(1 - (${w.w})\\right) ${name(w.left)} + (${w.w})\\, ${name(w.right)}`))
      .join("<br>");
    const d2 = para(text, "", { from: "The second insertion of t", tag: "div", className: "formulas" });
    d2.innerHTML = second!
      .map((w) => tex(`f(t) = \\left(1 - (${w.w})\\right) q_${w.left} + (${w.w})\\, q_${w.right}`))
      .join("<br>");
    const d3 = para(text, "", { from: "f(t) in p₁, p₂, p₃", tag: "div", className: "formulas" });
    // One term per line: a term never breaks.
    d3.innerHTML = tex(
      "\\begin{aligned} f(t) &= p_1 \\frac{(2-t)^2}{2} + p_3 (t-1)^2 \\\\ " +
        "&+ p_2 \\left[\\frac{(2-t)t}{2} + (2-t)(t-1)\\right] \\end{aligned}",
      true,
    );

    // Before any insertion: the knots, t's span [1, 2], and the four points over their Greville abscissae,
    // the three that play a role there marked (their supports meet the span).
    const k = knotFrame(figure, { height: 120, layers: ["span", "axis", "points"] });
    k.x.domain([SMALL.knots[0]!, SMALL.knots[SMALL.knots.length - 1]!]);
    const axis = knotAxis(k.layer("axis"), { x: k.x, baseline: 58 });
    axis.draw(SMALL.knots, SMALL.degree);
    k.layer("span")
      .append("rect")
      .attr("class", "active-span")
      .attr("x", r2(k.x(1)))
      .attr("width", r2(k.x(2) - k.x(1)))
      .attr("y", 14)
      .attr("height", 48);
    k.layer("span")
      .append("text")
      .attr("class", "t-label")
      .attr("x", r2(k.x(1.5)))
      .attr("y", 12)
      .attr("text-anchor", "middle")
      .text("t ∈ [1, 2]");
    const xi = greville(SMALL.knots, SMALL.degree);
    const plays = xi.map((_, i) => {
      const [lo, hi] = support(SMALL.knots, SMALL.degree, i);
      return lo < 2 && hi > 1;
    });
    const marks = k
      .layer("points")
      .selectAll("g")
      .data(xi)
      .join("g")
      .attr("transform", (v) => `translate(${r2(k.x(v))},96)`);
    marks
      .append("circle")
      .attr("r", 7)
      .attr("class", (_v, i) => (plays[i] ? "handle readonly active-point" : "handle readonly idle-point"));
    marks
      .append("text")
      .attr("class", "point-label")
      .attr("y", "1.5em")
      .attr("text-anchor", "middle")
      .text((_v, i) => `p${sub(i)}`);
    k.describe(
      "The knots of [0,0,1,2,2], the span [1, 2] of t, and the four control points over their Greville " +
        `abscissae; ${xi.flatMap((_v, i) => (plays[i] ? [`p${i}`] : [])).join(", ")} play a role on [1, 2].`,
    );

    const f = frame(figure, {
      width: 620,
      height: 270,
      x: [1, 2],
      y: [-0.05, 1.05],
      label: "",
      layers: ["axes", "basis", "coef", "printed", "names"],
      margin: { top: 16, right: 20, bottom: 30, left: 40 },
    });
    axes(f.layer("axes"), {
      x: f.x,
      y: f.y,
      yTicks: [0, 0.5, 1],
      xTicks: [1, 1.25, 1.5, 1.75, 2],
      yLabel: "coefficient",
    }).draw();
    // Each step's caption says what its marks are, no more: the lines and the printed curve come at the last step.
    const legend = para(figure, "", { className: "caption", from: "f(t) in p₁, p₂, p₃" });
    para(
      figure,
      "Corrected: the lecture halves the last term of $p_2$'s coefficient, ${(2-t)(t-1)/2}$; then the " +
        "coefficients would not sum to 1.",
      { from: "f(t) in p₁, p₂, p₃", className: "correction" },
    );
    const check = para(text, "", { from: "The coefficients are the basis functions", className: "caption" });

    // Nothing here changes with the state: the figure is drawn once, and the steps show its layers.
    const ts = Array.from({ length: 41 }, (_, i) => 1 + i / 40);
    const fromInsertion = ts.map((t) => evaluateByInsertion(UNIT, t).value);
    const fromBasis = ts.map((t) => basis(UNIT.knots, UNIT.degree, t));
    const path = (v: (t: number, k: number) => number) =>
      ts.map((t, k) => `${k === 0 ? "M" : "L"}${r2(f.x(t))},${r2(f.y(v(t, k)))}`).join("");
    const roles = [1, 2, 3];
    f.layer("basis")
      .selectAll("path")
      .data(roles)
      .join("path")
      .attr("class", (i) => `basis ${pieceDash(i - 1)}`)
      .attr("stroke", (i) => pieceColour(i - 1))
      .attr("d", (i) => path((_t, k) => fromBasis[k]![i]!));
    // Each series named where the three are apart (colour is not the only cue): the dots by their control
    // point, then the lines by their basis function.
    const at = [1.1, 1.5, 1.9];
    const seriesNames = f
      .layer("names")
      .selectAll("text")
      .data(roles)
      .join("text")
      .attr("class", "curve-name")
      .attr("text-anchor", "middle")
      .attr("x", (i) => r2(f.x(at[i - 1]!)))
      .attr("y", (i) => r2(f.y(basis(UNIT.knots, UNIT.degree, at[i - 1]!)[i]!)))
      // f₁'s under its line: above it, the printed coefficient runs close by.
      .attr("dy", (i) => (i === 1 ? "1.3em" : "-0.6em"));
    const dots = roles.flatMap((i) => ts.flatMap((t, k) => (k % 2 === 0 ? [{ i, t, v: fromInsertion[k]![i]! }] : [])));
    f.layer("coef")
      .selectAll("circle")
      .data(dots)
      .join("circle")
      .attr("r", 3.5)
      .attr("fill", (d) => pieceColour(d.i - 1))
      .attr("cx", (d) => r2(f.x(d.t)))
      .attr("cy", (d) => r2(f.y(d.v)));
    f.layer("printed")
      .selectAll("path")
      .data([0])
      .join("path")
      .attr("class", "printed-coefficient")
      .attr("d", () => path(printedP2));
    // The printed curve named under it, left of the middle, where the lines under it leave room.
    const gapAt = 1.3;
    f.layer("printed")
      .append("text")
      .attr("class", "curve-name printed-name")
      .attr("text-anchor", "middle")
      .attr("x", r2(f.x(gapAt)))
      .attr("y", r2(f.y(printedP2(gapAt))))
      .attr("dy", "1.3em")
      .text("as printed");
    let gap = 0;
    fromInsertion.forEach((v, k) => v.forEach((x, i) => (gap = Math.max(gap, Math.abs(x - fromBasis[k]![i]!)))));
    const sumPrinted = (t: number) => (2 - t) ** 2 / 2 + printedP2(t) + (t - 1) ** 2;
    check.textContent =
      `At ${ts.length} values of t (the dots are every second one) the insertions and the basis functions are ` +
      `${agreement(gap)}; ` +
      `the printed coefficients sum to ${fixed(sumPrinted(1.5))} at t = 3/2.`;

    return (_state, step) => {
      const dotted = step.from("f(t) in p₁, p₂, p₃");
      const lined = step.from("The coefficients are the basis functions");
      // Before the coefficients the plot would be empty axes: it keeps its place, unseen.
      f.svg.node()!.style.visibility = dotted ? "" : "hidden";
      f.show("coef", dotted);
      f.show("basis", lined);
      f.show("printed", lined);
      seriesNames.text((i) => (lined ? `f${sub(i)}` : `of p${sub(i)}`));
      legend.textContent = lined
        ? "Dots: the coefficients. Lines: the basis functions f₁, f₂, f₃ of p₁, p₂, p₃. " +
          "Dash-dotted: p₂'s coefficient as the lecture prints it."
        : `Dots: the coefficients of p₁, p₂, p₃ in f(t), from the insertions, at ${dots.length / roles.length} ` +
          "values of t.";
      f.describe(
        "The coefficients of p1, p2, p3 in f(t) for t in [1, 2]" +
          (dotted ? ", from the insertions (dots)" : "") +
          (lined
            ? ", the basis functions (lines), which coincide with them, and the printed coefficient of p2 " +
              "(dash-dotted), which does not"
            : "") +
          ".",
      );
    };
  },
});
