import { fixed, formatFraction, fractionTex } from "../figures/fraction.js";
import { frame, r2 } from "../figures/frame.js";
import { functionFigure } from "../figures/functionFigure.js";
import { insertField } from "../figures/insertField.js";
import { insertionLayer } from "../figures/insertionLayer.js";
import { knotAxis, sub } from "../figures/knotAxis.js";
import { tex } from "../figures/math.js";
import type { SlideSpec } from "../deck/types.js";
import { SplineError, evaluateMany, insertKnot, type Insertion, type Spline } from "../kernel/index.js";
import { overGreville } from "./19-evaluation.js";
import { columns, linkNumber, para, reveal, toolbar } from "./layout.js";

export const O = [0, 0, 0, 2, 4, 4, 4];
export const O_VALUES = [0.5, 2.6, 0.8, 2.9, 1.3];

/** "4/3 = 1/2 · 2/3 + 1/2 · 2" for each new abscissa that lies strictly between two old ones. */
export function etaTex(ins: Insertion): string[] {
  return ins.weights
    .filter((w) => w.left !== w.right)
    .map(
      (w) =>
        `\\eta_${w.index + 1} = ${fractionTex(w.eta)} = ${fractionTex(1 - w.weight)} \\cdot ${fractionTex(ins.grevilleBefore[w.left]!)} + ${fractionTex(w.weight)} \\cdot ${fractionTex(ins.grevilleBefore[w.right]!)}`,
    );
}

/** "q_3 = 1/2 p_2 + 1/2 p_3" for each new point that is a true combination. */
export function qTex(ins: Insertion): string[] {
  return ins.weights
    .filter((w) => w.left !== w.right)
    .map(
      (w) =>
        `q_${w.index + 1} = ${fractionTex(1 - w.weight)}\\, p_${w.left + 1} + ${fractionTex(w.weight)}\\, p_${w.right + 1}`,
    );
}

export const knotInsertion: SlideSpec = {
  title: "The Knot Insertion",
  pages: "17",
  steps: ["Compute Gr(A)", "Each η between two adjacent ξ", "The same weights on the points", "The curve is unchanged"],
  build(root, ctx) {
    const { text, figure } = columns(root, "even");
    root.classList.add("dense");
    para(
      text,
      "The basic process is knot insertion. We are given a polygon $P = P(O)$ on $Gr(O)$, and $A$ is obtained from $O$ by inserting a knot. We construct a polygon $Q = P(A)$ on $Gr(A)$ from $P(O)$:",
    );
    const list = document.createElement("ul");
    text.append(list);
    para(
      list,
      "Compute $Gr(A)$. This set has one more element than $Gr(O)$; each element of $Gr(A)$ lies between two elements of $Gr(O)$ or is equal to one of them.",
      1,
      "li",
    );
    para(
      list,
      "For each $\\eta \\in Gr(A)$, express $\\eta$ as a convex combination of two adjacent elements $\\xi_i$ and $\\xi_{i+1}$ of $Gr(O)$.",
      2,
      "li",
    );
    para(
      list,
      "Use these coefficients to obtain $Q(\\eta)$ as a convex combination of $P(\\xi_i)$ and $P(\\xi_{i+1})$.",
      3,
      "li",
    );
    const etas = document.createElement("div");
    etas.className = "formulas two-columns";
    etas.dataset.from = "2";
    const unchanged = para(text, "", 4);
    unchanged.classList.add("caption");
    const message = para(text, "");
    message.classList.add("knot-message");
    message.setAttribute("role", "status");

    let t = 2;
    let step = 0;
    const base: Spline = { degree: 3, knots: O, points: O_VALUES.map((v) => [v]) };
    const fig = functionFigure(figure, {
      width: 640,
      height: 280,
      yDomain: [-0.5, 3.5],
      readonly: true,
      onChange: () => {},
      layers: ["insertion", "marks"],
    });
    const f = fig.frame;
    const insertion = insertionLayer(f.layer("insertion"), { x: f.x, y: f.y });
    const axisFrame = frame(figure, {
      width: 640,
      height: 110,
      x: [0, 4],
      y: [0, 1],
      label: "The knot axis: click it to insert a knot elsewhere",
      layers: ["axis", "gr"],
      margin: { top: 8, right: 16, bottom: 8, left: 40 },
    });
    const axis = knotAxis(axisFrame.layer("axis"), {
      x: axisFrame.x,
      baseline: 40,
      onPick: (v) => pick(Math.round(v * 20) / 20),
    });
    const tools = toolbar(figure, [["Insert 2 again (the lecture's)", () => pick(2)]]);
    insertField(tools, (v) => pick(v));
    figure.append(etas);

    function pick(v: number): void {
      try {
        insertKnot(base, v);
      } catch (e) {
        message.textContent = e instanceof SplineError ? e.message : String(e);
        return;
      }
      message.textContent = "";
      t = v;
      draw(0);
      ctx.stateChanged();
    }

    function draw(ms: number): void {
      const ins = insertKnot(base, t);
      fig.draw(step >= 3 ? ins.spline : base);
      fig.frame.svg.classed("hide-polygon", step === 3);
      insertion.draw(
        step === 3 ? { before: overGreville(base), after: overGreville(ins.spline), weights: ins.weights } : null,
        ms,
      );
      axis.draw(step >= 1 ? ins.spline.knots : O, 3);
      // Gr(O) above the axis line, Gr(A) below it; each eta joined to its two neighbours.
      const gr = axisFrame.layer("gr");
      const xiMarks = ins.grevilleBefore.map((x, i) => ({ x, label: `ξ${sub(i + 1)}` }));
      const etaMarks = step >= 1 ? ins.weights.map((w) => ({ x: w.eta, label: `η${sub(w.index + 1)}`, w })) : [];
      gr.selectAll<SVGTextElement, (typeof xiMarks)[number]>("text.xi")
        .data(xiMarks)
        .join("text")
        .attr("class", "xi")
        .attr("text-anchor", "middle")
        .attr("x", (d) => r2(axisFrame.x(d.x)))
        .attr("y", 78)
        .text((d) => `${d.label}=${formatFraction(d.x)}`);
      gr.selectAll<SVGTextElement, (typeof etaMarks)[number]>("text.eta")
        .data(etaMarks)
        .join("text")
        .attr("class", "eta")
        .attr("text-anchor", "middle")
        .attr("x", (d) => r2(axisFrame.x(d.x)))
        .attr("y", 100)
        .text((d) => `${d.label}=${formatFraction(d.x)}`);
      etas.innerHTML = `<p>Inserting ${formatFraction(t)}: ${tex(`Gr(O) = \\{${ins.grevilleBefore.map(fractionTex).join(", ")}\\}`)}, ${tex(`Gr(A) = \\{${ins.grevilleAfter.map(fractionTex).join(", ")}\\}`)}.</p>${etaTex(
        ins,
      )
        .map((e) => `<p>${tex(e)}</p>`)
        .join("")}${
        step >= 3
          ? qTex(ins)
              .map((q) => `<p>${tex(q)}</p>`)
              .join("")
          : ""
      }`;
      const ts = Array.from({ length: 161 }, (_, i) => (4 * i) / 160);
      const a = evaluateMany(base, ts);
      const b = evaluateMany(ins.spline, ts);
      let gap = 0;
      for (let i = 0; i < ts.length; i++) gap = Math.max(gap, Math.abs(a[i]! - b[i]!));
      unchanged.textContent = `The curve of Q is the curve of P: at 161 points they differ by at most ${gap === 0 ? "0" : gap.toExponential(1)}, and Q has ${ins.spline.points.length} control points where P had ${base.points.length}.`;
      f.describe(
        `Inserting ${formatFraction(t)} into O: Gr(A) = {${ins.grevilleAfter.map(formatFraction).join(", ")}}; ${step >= 3 ? `the new polygon has ${ins.spline.points.length} points; the curve is unchanged (difference ${fixed(gap, 12)}).` : "the polygon P over Gr(O)."}`,
      );
    }

    return {
      show(k, animate) {
        step = k;
        reveal(root, k);
        draw(animate ? ctx.duration() : 0);
      },
      state: () => (t === 2 ? {} : { t: String(t) }),
      restore(params) {
        const v = params.get("t");
        if (v === null) {
          t = 2;
          return null;
        }
        const x = linkNumber(v);
        try {
          insertKnot(base, x ?? Number.NaN);
        } catch (e) {
          return `The knot in this link cannot be inserted into O: ${e instanceof SplineError ? e.message : String(e)}`;
        }
        t = x!;
        return null;
      },
    };
  },
};
