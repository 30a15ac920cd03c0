import { axes } from "../figures/axes.js";
import { controlPolygon, type XY } from "../figures/controlPolygon.js";
import { fixed } from "../figures/fraction.js";
import { frame, r2 } from "../figures/frame.js";
import { pieceColour } from "../figures/palette.js";
import { pieceSamples } from "../figures/piecewiseGraph.js";
import type { SlideSpec } from "../deck/types.js";
import { evaluateMany, greville, insertKnot, polynomialPieces, type Spline } from "../kernel/index.js";
import { columns, linkNumber, para, reveal, toolbar } from "./layout.js";

const D = 3;
/** p_1 (and, at defect 0, p_2 too): the cubic on [0, 2] with these Bezier control values. */
const BASE = [0.6, 2.9, 0.4, 2.2];
/** How far p_2's free control values stand from where p_1 would put them, by default. */
const OFFSETS = [-1.6, 1.2, -1.0];

/**
 * The spline with defect d at 1: the cubic of BASE with 1 inserted d times (the same curve), then
 * its last d control values moved by `offsets`: those are p_2's free coefficients.
 */
export function defectSpline(d: number, offsets: readonly number[]): Spline {
  let spline: Spline = { degree: D, knots: [0, 0, 0, 2, 2, 2], points: BASE.map((v) => [v]) };
  for (let i = 0; i < d; i++) spline = insertKnot(spline, 1).spline;
  return { ...spline, points: spline.points.map((p, i) => (i > D ? [p[0]! + (offsets[i - D - 1] ?? 0)] : [...p])) };
}

let groups = 0;

export const defect: SlideSpec = {
  title: "Defect",
  pages: "6",
  steps: [
    "The question",
    "The answer: D, and p₁ = p₂",
    "Defect d: derivatives 0 to D − d agree",
    "Drag p₂'s free coefficients",
  ],
  build(root, ctx) {
    const { text, figure } = columns(root, "even");
    root.classList.add("dense");
    para(text, "Question: what is the maximum $k$ so that $p_1$ and $p_2$ are $C^k$-continuous at $\\alpha_2$?", 1);
    para(
      text,
      "Answer: obviously the degree $D$, in which case $p_1$ and $p_2$ are identical. Indeed the $D+1$ relations $p_1(\\alpha_2) = p_2(\\alpha_2)$, $p_1'(\\alpha_2) = p_2'(\\alpha_2)$, …, $p_1^{(D)}(\\alpha_2) = p_2^{(D)}(\\alpha_2)$ force $p_1 = p_2$.",
      2,
    );
    para(
      text,
      "We say that $f = (p_1, \\ldots, p_{k-1})$ has a defect of (at most) $d$ at $\\alpha_2$ if $p_1^{(i)}(\\alpha_2) = p_2^{(i)}(\\alpha_2)$ for $i = 0, 1, \\ldots, D - d$.",
      3,
    );
    const group = ++groups;
    const controls = document.createElement("div");
    controls.className = "defect-controls";
    controls.dataset.from = "3";
    controls.innerHTML = `<span id="defect-label-${group}">defect d at α₂ =</span> ${[0, 1, 2, 3].map((d) => `<label><input type="radio" name="defect-${group}" value="${d}"> ${d}</label>`).join(" ")}`;
    controls.setAttribute("role", "radiogroup");
    controls.setAttribute("aria-labelledby", `defect-label-${group}`);
    text.append(controls);
    const table = document.createElement("table");
    table.className = "limits";
    table.dataset.from = "3";
    text.append(table);
    para(
      text,
      "Corrected: the lecture writes the defect “at $\\alpha_1$” and the last relation as $P_1^D(\\alpha_1) = p_2^D(\\alpha_2)$; both are at $\\alpha_2$: $p_1^{(D)}(\\alpha_2) = p_2^{(D)}(\\alpha_2)$.",
      3,
    ).classList.add("correction");

    let chosen = 1;
    let offsets = [...OFFSETS];
    let step = 0;
    /** The defect shown: 2 before the answer (a C¹ join), 0 for the answer, then the reader's. */
    const shownDefect = () => (step < 2 ? 2 : step === 2 ? 0 : chosen);
    controls.querySelectorAll<HTMLInputElement>("input").forEach((r) =>
      r.addEventListener("change", () => {
        chosen = Number(r.value);
        draw();
        ctx.stateChanged();
      }),
    );

    const f = frame(figure, {
      width: 620,
      height: 400,
      x: [0, 2],
      y: [-1.5, 3.5],
      label: "",
      layers: ["axes", "extension", "graph", "polygon"],
      margin: { top: 16, right: 16, bottom: 26, left: 40 },
    });
    f.svg.classed("clip", true);
    const ax = axes(f.layer("axes"), { x: f.x, y: f.y, xTicks: [0, 0.5, 1, 1.5, 2], yLabel: "f" });
    const polygon = controlPolygon(f.layer("polygon"), {
      x: f.x,
      y: f.y,
      vertical: true,
      clamp: { x: [0, 2], y: [-1.5, 3.5] },
      label: (i, p) =>
        i > D
          ? `free coefficient of p₂ (control value ${i + 1}): ${p[1].toFixed(2)}`
          : `control value ${i + 1} (fixed here: it belongs to p₁): ${p[1].toFixed(2)}`,
      onMove(i, to) {
        if (i <= D || step < 4) return;
        const d = shownDefect();
        const base = defectSpline(d, new Array<number>(d).fill(0));
        offsets = offsets.map((o, j) => (j === i - D - 1 ? to[1] - base.points[i]![0]! : o));
        draw();
      },
      onEnd: () => ctx.stateChanged(),
    });
    toolbar(figure, [
      [
        "Reset",
        () => ((offsets = [...OFFSETS]), (chosen = 1), draw(), ctx.stateChanged()),
        "Back to the first picture",
      ],
    ]);

    function draw(): void {
      const d = shownDefect();
      controls.querySelectorAll<HTMLInputElement>("input").forEach((r) => (r.checked = Number(r.value) === chosen));
      const spline = defectSpline(d, offsets);
      ax.draw();
      const pieces = polynomialPieces(spline);
      // Each piece on its own interval, solid, and continued over the other one, dashed.
      const ts = Array.from({ length: 121 }, (_, i) => (2 * i) / 120);
      const poly = (c: number[][], t: number) => c.reduceRight((acc, cj) => acc * t + cj[0]!, 0);
      const lines = (d === 0 ? [pieces[0]!] : pieces).map((p, i) => ({
        i,
        d: ts.map((t, k) => `${k === 0 ? "M" : "L"}${r2(f.x(t))},${r2(f.y(poly(p.coefficients, t)))}`).join(""),
      }));
      f.layer("extension")
        .selectAll<SVGPathElement, (typeof lines)[number]>("path.extension")
        .data(lines)
        .join("path")
        .attr("class", "extension")
        .attr("stroke", (l) => pieceColour(l.i))
        .attr("d", (l) => l.d);
      const values = d === 0 ? evaluateMany(spline, ts) : null;
      const solid =
        d === 0
          ? [{ i: 0, d: ts.map((t, k) => `${k === 0 ? "M" : "L"}${r2(f.x(t))},${r2(f.y(values![k]!))}`).join("") }]
          : pieceSamples(spline, 0, 60).map((p, i) => ({
              i,
              d: p.ts.map((t, k) => `${k === 0 ? "M" : "L"}${r2(f.x(t))},${r2(f.y(p.values[k]!))}`).join(""),
            }));
      f.layer("graph")
        .selectAll<SVGPathElement, (typeof solid)[number]>("path.piece")
        .data(solid)
        .join("path")
        .attr("class", "piece")
        .attr("stroke", (l) => pieceColour(l.i))
        .attr("d", (l) => l.d);
      const xi = greville(spline.knots, D);
      polygon.draw(spline.points.map((p, i): XY => [xi[i]!, p[0]!]));
      f.layer("polygon")
        .selectAll<SVGCircleElement, XY>("circle.handle")
        .classed("free", (_p, i) => i > D && step >= 4)
        .classed("fixed", (_p, i) => i <= D || step < 4);
      // Derivatives 0..D at alpha_2 from both sides, from the kernel.
      const rows = [0, 1, 2, 3].map((order) => {
        if (d === 0) {
          const v = pieceSamples(spline, order, 2)[0]!.values[1]!;
          return { order, left: v, right: v };
        }
        const s = pieceSamples(spline, order, 2);
        return { order, left: s[0]!.values[2]!, right: s[1]!.values[0]! };
      });
      table.innerHTML = `<thead><tr><th scope="col">at α₂ = 1</th><th scope="col">p₁</th><th scope="col">p₂</th><th scope="col"></th></tr></thead><tbody>${rows
        .map(
          ({ order, left, right }) =>
            `<tr data-order="${order}" class="${order <= D - d ? "forced" : "free"}"><th scope="row">${["p", "p′", "p″", "p‴"][order]}</th><td>${fixed(left)}</td><td>${fixed(right)}</td><td>${order <= D - d ? "forced equal" : "free"}</td></tr>`,
        )
        .join("")}</tbody>`;
      f.describe(
        d === 0
          ? "Defect 0 at α₂ = 1: p₁ and p₂ are one cubic on [0, 2]."
          : `Two cubics meeting at α₂ = 1 with defect ${d}: their derivatives 0 to ${D - d} agree there, so ${d} coefficient${d === 1 ? "" : "s"} of p₂ ${d === 1 ? "is" : "are"} free${step >= 4 ? " (the highlighted control values, which can be dragged)" : ""}. Each is drawn dashed beyond its own interval.`,
      );
    }

    return {
      show(k) {
        step = k;
        reveal(root, k);
        draw();
      },
      state: () => {
        const s: Record<string, string> = {};
        if (chosen !== 1) s.d = String(chosen);
        if (offsets.join(",") !== OFFSETS.join(","))
          s.free = offsets.map((o) => String(Math.round(o * 1000) / 1000)).join(",");
        return s;
      },
      restore(params) {
        const d = params.get("d");
        const free = params.get("free");
        if (d !== null && !/^[0-3]$/.test(d))
          return `The defect in this link ("${d}") must be 0, 1, 2 or 3; the slide keeps d = ${chosen}.`;
        const values = free === null ? [...OFFSETS] : free.split(",").map(linkNumber);
        if (values.length !== 3 || values.some((v) => v === null))
          return "The free coefficients in this link could not be read (three numbers); the slide keeps its own.";
        chosen = d === null ? 1 : Number(d);
        offsets = values as number[];
        return null;
      },
    };
  },
};
