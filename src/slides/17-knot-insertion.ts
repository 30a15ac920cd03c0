import { defineSlide } from "../deck/slide.js";
import { formatFraction, fractionTex } from "../figures/fraction.js";
import { functionFigure } from "../figures/functionFigure.js";
import { insertField } from "../figures/insertField.js";
import { insertionAxis } from "../figures/insertionAxis.js";
import { insertionLayer } from "../figures/insertionLayer.js";
import { sub } from "../figures/knotAxis.js";
import { tex } from "../figures/math.js";
import { overGreville } from "../figures/xy.js";
import { checkInsertion, evaluateMany, insertKnot } from "../kernel/index.js";
import { O, O_VALUES, agreement, etaTex, functionSpline, parameterState, qTex } from "../lecture/index.js";
import { block, bullets, para } from "./layout.js";

const base = functionSpline(O, O_VALUES);
const [low, high] = [O.knots[0]!, O.knots[O.knots.length - 1]!];

export const knotInsertion = defineSlide({
  title: "The Knot Insertion",
  pages: "17",
  notes: `
    The basic process: from the polygon $P$ on $Gr(O)$, build the polygon $Q$ on $Gr(A)$ after inserting one
    knot. The lecture's knot is 2; click the axis or type another.

    Steps: "Compute Gr(A)": $\\eta$ marks below the axis, $Gr(A) = \\{0, 2/3, 4/3, 8/3, 10/3, 4\\}$, one more
    than $Gr(O)$. "Each η between two adjacent ξ" writes each new abscissa as a convex combination: $4/3 = 1/2
    \\cdot 2/3 + 1/2 \\cdot 2$. "The same weights on the points" draws the new points on the old edges with
    those weights. "The curve is unchanged": at 161 points the curves of $P$ and $Q$ agree, and $Q$ has 6 points
    where $P$ had 5.

    Ask the room: which old control point has disappeared? Answer: $p_3$. $Q$ keeps $p_1, p_2, p_4, p_5$ and
    replaces $p_3$ by two new points on its two edges.

    Misconception: insertion does not just add a point and keep the others. It cuts a corner of the polygon: the
    old corner point goes, the new ones lie on its edges, and the curve stays exactly where it was.
  `,
  steps: ["Compute Gr(A)", "Each η between two adjacent ξ", "The same weights on the points", "The curve is unchanged"],
  state: {
    t: parameterState(base, 2, { what: "the knot to insert", check: checkInsertion }),
  },
  layout: { columns: "even", dense: true },
  build({ text, figure, set }) {
    para(
      text,
      "The basic process is knot insertion. We are given a polygon $P = P(O)$ on $Gr(O)$, and $A$ is obtained " +
        "from $O$ by inserting a knot. We construct a polygon $Q = P(A)$ on $Gr(A)$ from $P(O)$:",
    );
    bullets(text, [
      [
        "Compute $Gr(A)$. This set has one more element than $Gr(O)$; each element of $Gr(A)$ lies between two " +
          "elements of $Gr(O)$ or is equal to one of them.",
        "Compute Gr(A)",
      ],
      [
        "For each $\\eta \\in Gr(A)$, express $\\eta$ as a convex combination of two adjacent elements $\\xi_i$ " +
          "and $\\xi_{i+1}$ of $Gr(O)$.",
        "Each η between two adjacent ξ",
      ],
      [
        "Use these coefficients to obtain $Q(\\eta)$ as a convex combination of $P(\\xi_i)$ and $P(\\xi_{i+1})$.",
        "The same weights on the points",
      ],
    ]);

    const fig = functionFigure(figure, {
      width: 640,
      height: 236,
      yDomain: [-0.5, 3.5],
      // The abscissae are the point here: no values up the side, no breakpoint names to crowd them.
      yTicks: [],
      breakLabels: false,
      readonly: true,
      layers: ["insertion"],
    });
    const f = fig.frame;
    const insertion = insertionLayer(f.layer("insertion"), {
      x: f.x,
      y: f.y,
      place: "outside",
      // The new points by name; their weights are in the formulas beside the figure.
      labelOf: (w) => (w.left === w.right ? "" : `q${sub(w.index + 1)}`),
    });
    const pick = (t: number) => {
      const problem = set({ t });
      message.textContent = problem ?? "";
      return problem;
    };
    const axis = insertionAxis(figure, {
      width: 640,
      x: [low, high],
      label: "The knot axis: click it to insert a knot elsewhere",
      onPick: (v) => pick(Math.round(v * 20) / 20),
    });
    const tools = block(figure, "div", { className: "figure-tools" });
    insertField(tools, (t) => {
      message.textContent = "";
      return set({ t });
    });
    const message = block(figure, "p", { className: "state-message knot-message", role: "status" });
    const formulas = block(figure, "div", { className: "formulas insertion-formulas" });
    const inserted = para(formulas, "");
    const etas = block(formulas, "div", { className: "insertion-grid", from: "Each η between two adjacent ξ" });
    const unchanged = para(figure, "", { from: "The curve is unchanged", className: "caption" });
    const samples = Array.from({ length: 161 }, (_, i) => low + ((high - low) * i) / 160);
    const before = evaluateMany(base, samples);

    return ({ t }, step, how) => {
      const ins = insertKnot(base, t);
      const done = step.from("The curve is unchanged");
      const weighing = step.is("The same weights on the points");
      // P with its points named until Q replaces it; Q's points named q₁, q₂, ...
      fig.draw(done ? ins.spline : base, {
        points: { textOf: (i) => `${done ? "q" : "p"}${sub(i + 1)}` },
      });
      insertion.draw(
        weighing ? { before: overGreville(base), after: overGreville(ins.spline), weights: ins.weights } : null,
        how.ms,
        { oldPolygon: false },
      );
      const computed = step.from("Compute Gr(A)");
      axis.draw({
        knots: computed ? ins.spline.knots : O.knots,
        degree: O.degree,
        before: ins.grevilleBefore,
        after: computed ? ins.grevilleAfter : null,
      });
      inserted.innerHTML =
        `Inserting ${formatFraction(t)} into ${tex("O")} gives ` +
        tex(`A = [${ins.spline.knots.map(fractionTex).join(",")}]`) +
        ".";
      const etaLines = etaTex(ins).map((e) => `<p>${tex(e)}</p>`);
      const qLines = step.from("The same weights on the points") ? qTex(ins).map((q) => `<p>${tex(q)}</p>`) : [];
      // The combinations of the abscissae, and beside them (or under them, where there is no room) the points'.
      etas.innerHTML = `<div>${etaLines.join("")}</div>` + (qLines.length > 0 ? `<div>${qLines.join("")}</div>` : "");
      // A knot that makes long fractions may leave no room for both on the stage: the points' weights stay.
      const [etaList] = etas.children;
      if (qLines.length > 0 && figure.scrollHeight > figure.clientHeight + 1) (etaList as HTMLElement).hidden = true;
      const after = evaluateMany(ins.spline, samples);
      let gap = 0;
      for (let i = 0; i < samples.length; i++) gap = Math.max(gap, Math.abs(after[i]! - before[i]!));
      const same = agreement(gap);
      unchanged.textContent =
        `The curve of Q is the curve of P: at ${samples.length} points they are ${same}, and Q has ` +
        `${ins.spline.points.length} control points where P had ${base.points.length}.`;
      f.describe(
        `Inserting ${formatFraction(t)} into O: Gr(A) = {${ins.grevilleAfter.map(formatFraction).join(", ")}}; ` +
          (done
            ? `the new polygon has ${ins.spline.points.length} points; the curve is unchanged (${same}).`
            : "the polygon P over Gr(O)."),
      );
    };
  },
});
