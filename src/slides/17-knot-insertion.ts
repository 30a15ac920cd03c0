import { number } from "../deck/codecs.js";
import { defineSlide } from "../deck/slide.js";
import { fixed, formatFraction, fractionTex } from "../figures/fraction.js";
import { frame, r2 } from "../figures/frame.js";
import { functionFigure } from "../figures/functionFigure.js";
import { insertField } from "../figures/insertField.js";
import { insertionLayer } from "../figures/insertionLayer.js";
import { knotAxis, sub } from "../figures/knotAxis.js";
import { tex } from "../figures/math.js";
import { overGreville } from "../figures/xy.js";
import { checkInsertion, evaluateMany, insertKnot, type Spline } from "../kernel/index.js";
import { O, O_VALUES, etaTex, qTex } from "../lecture/index.js";
import { columns, para, toolbar } from "./layout.js";

const base: Spline = { degree: O.degree, knots: O.knots, points: O_VALUES.map((v) => [v]) };
const [low, high] = [O.knots[0]!, O.knots[O.knots.length - 1]!];

export const knotInsertion = defineSlide({
  title: "The Knot Insertion",
  pages: "17",
  steps: ["Compute Gr(A)", "Each η between two adjacent ξ", "The same weights on the points", "The curve is unchanged"],
  state: {
    t: number({
      what: "the knot to insert",
      initial: 2,
      min: low,
      max: high,
      refine: (t) => checkInsertion(base, t)[0]?.message ?? null,
    }),
  },
  build({ root, set }) {
    const { text, figure } = columns(root, "even");
    root.classList.add("dense");
    para(
      text,
      "The basic process is knot insertion. We are given a polygon $P = P(O)$ on $Gr(O)$, and $A$ is obtained " +
        "from $O$ by inserting a knot. We construct a polygon $Q = P(A)$ on $Gr(A)$ from $P(O)$:",
    );
    const list = document.createElement("ul");
    text.append(list);
    para(
      list,
      "Compute $Gr(A)$. This set has one more element than $Gr(O)$; each element of $Gr(A)$ lies between two " +
        "elements of $Gr(O)$ or is equal to one of them.",
      "Compute Gr(A)",
      "li",
    );
    para(
      list,
      "For each $\\eta \\in Gr(A)$, express $\\eta$ as a convex combination of two adjacent elements $\\xi_i$ " +
        "and $\\xi_{i+1}$ of $Gr(O)$.",
      "Each η between two adjacent ξ",
      "li",
    );
    para(
      list,
      "Use these coefficients to obtain $Q(\\eta)$ as a convex combination of $P(\\xi_i)$ and $P(\\xi_{i+1})$.",
      "The same weights on the points",
      "li",
    );
    const etas = document.createElement("div");
    etas.className = "formulas two-columns";
    etas.dataset.from = "Each η between two adjacent ξ";
    const unchanged = para(text, "", "The curve is unchanged");
    unchanged.classList.add("caption");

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
    const message = para(figure, "");
    message.classList.add("knot-message");
    message.setAttribute("role", "status");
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
    figure.append(etas);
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
