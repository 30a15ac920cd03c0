import { defineSlide } from "../deck/slide.js";
import { fixed, formatFraction, fractionTex } from "../figures/fraction.js";
import { frame, r2 } from "../figures/frame.js";
import { functionFigure } from "../figures/functionFigure.js";
import { insertField } from "../figures/insertField.js";
import { insertionLayer } from "../figures/insertionLayer.js";
import { knotAxis, sub } from "../figures/knotAxis.js";
import { tex } from "../figures/math.js";
import { overGreville } from "../figures/xy.js";
import { checkInsertion, evaluateMany, insertKnot } from "../kernel/index.js";
import { O, O_VALUES, etaTex, functionSpline, parameterState, qTex } from "../lecture/index.js";
import { block, bullets, para, toolbar } from "./layout.js";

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
    const unchanged = para(text, "", { from: "The curve is unchanged", className: "caption" });

    const fig = functionFigure(figure, {
      width: 640,
      height: 280,
      yDomain: [-0.5, 3.5],
      readonly: true,
      layers: ["insertion", "marks"],
    });
    const f = fig.frame;
    const insertion = insertionLayer(f.layer("insertion"), { x: f.x, y: f.y });
    const axisFrame = frame(figure, {
      width: 640,
      height: 110,
      x: [low, high],
      y: [0, 1],
      label: "The knot axis: click it to insert a knot elsewhere",
      layers: ["axis", "gr"],
      margin: { top: 8, right: 16, bottom: 8, left: 40 },
    });
    const message = block(figure, "p", { className: "knot-message", role: "status" });
    const pick = (t: number) => {
      const problem = set({ t });
      message.textContent = problem ?? "";
      return problem;
    };
    const axis = knotAxis(axisFrame.layer("axis"), {
      x: axisFrame.x,
      baseline: 40,
      onPick: (v) => pick(Math.round(v * 20) / 20),
    });
    const tools = toolbar(figure, [["Insert 2 again (the lecture's)", () => pick(2)]]);
    insertField(tools, (t) => {
      message.textContent = "";
      return set({ t });
    });
    const etas = block(figure, "div", { className: "formulas two-columns", from: "Each η between two adjacent ξ" });
    const samples = Array.from({ length: 161 }, (_, i) => low + ((high - low) * i) / 160);
    const before = evaluateMany(base, samples);

    return ({ t }, step, how) => {
      const ins = insertKnot(base, t);
      const done = step.from("The same weights on the points");
      const weighing = step.is("The same weights on the points");
      fig.draw(done ? ins.spline : base, { visible: { polygon: !weighing } });
      insertion.draw(
        weighing ? { before: overGreville(base), after: overGreville(ins.spline), weights: ins.weights } : null,
        how.ms,
      );
      axis.draw(step.from("Compute Gr(A)") ? ins.spline.knots : O.knots, O.degree);
      // Gr(O) above the axis line, Gr(A) below it.
      const gr = axisFrame.layer("gr");
      const xiMarks = ins.grevilleBefore.map((x, i) => ({ x, label: `ξ${sub(i + 1)}` }));
      const etaMarks = step.from("Compute Gr(A)")
        ? ins.weights.map((w) => ({ x: w.eta, label: `η${sub(w.index + 1)}` }))
        : [];
      for (const [cls, marks, y] of [
        ["xi", xiMarks, 78],
        ["eta", etaMarks, 100],
      ] as const) {
        gr.selectAll<SVGTextElement, (typeof marks)[number]>(`text.${cls}`)
          .data(marks)
          .join("text")
          .attr("class", cls)
          .attr("text-anchor", "middle")
          .attr("x", (d) => r2(axisFrame.x(d.x)))
          .attr("y", y)
          .text((d) => `${d.label}=${formatFraction(d.x)}`);
      }
      const grs =
        `Inserting ${formatFraction(t)}: ` +
        `${tex(`Gr(O) = \\{${ins.grevilleBefore.map(fractionTex).join(", ")}\\}`)}, ` +
        `${tex(`Gr(A) = \\{${ins.grevilleAfter.map(fractionTex).join(", ")}\\}`)}.`;
      const qs = done ? qTex(ins).map((q) => `<p>${tex(q)}</p>`) : [];
      etas.innerHTML = [`<p>${grs}</p>`, ...etaTex(ins).map((e) => `<p>${tex(e)}</p>`), ...qs].join("");
      const after = evaluateMany(ins.spline, samples);
      let gap = 0;
      for (let i = 0; i < samples.length; i++) gap = Math.max(gap, Math.abs(after[i]! - before[i]!));
      const same = gap === 0 ? "exactly the same" : `the same to ${Math.floor(-Math.log10(gap))} digits`;
      unchanged.textContent =
        `The curve of Q is the curve of P: at ${samples.length} points they are ${same}, and Q has ` +
        `${ins.spline.points.length} control points where P had ${base.points.length}.`;
      f.describe(
        `Inserting ${formatFraction(t)} into O: Gr(A) = {${ins.grevilleAfter.map(formatFraction).join(", ")}}; ` +
          (done
            ? `the new polygon has ${ins.spline.points.length} points; the curve is unchanged (${fixed(gap, 12)}).`
            : "the polygon P over Gr(O)."),
      );
    };
  },
});
