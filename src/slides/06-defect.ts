import { choice, numbers } from "../deck/codecs.js";
import { defineSlide } from "../deck/slide.js";
import { axes } from "../figures/axes.js";
import { vertically, type Constraint } from "../figures/constrain.js";
import { fixed, formatFraction } from "../figures/fraction.js";
import { frame, r2 } from "../figures/frame.js";
import { pieceColour } from "../figures/palette.js";
import { polylinePath } from "../figures/paths.js";
import { pieceSamples, piecewiseGraph } from "../figures/piecewiseGraph.js";
import { draggablePoints } from "../figures/points.js";
import { overGreville } from "../figures/xy.js";
import { polynomialPieces } from "../kernel/index.js";
import { DEFECT_AT, DEFECT_DEGREE, DEFECT_OFFSETS, defectSpline } from "../lecture/index.js";
import { block, para, paras } from "./layout.js";

const D = DEFECT_DEGREE;
const X: [number, number] = [0, 2];
const Y: [number, number] = [-1.5, 3.5];
/** A free coefficient may stand this far from where p_1 would put it (a drag stays well inside). */
const MOST = 5;

/** p_1's coefficients stay where they are; p_2's free ones move up and down in the figure. */
const freeOnly =
  (free: () => boolean): Constraint =>
  (i, proposed, current) =>
    free() && i > D ? vertically({ y: Y })(i, proposed, current) : (current[i] ?? proposed);

let groups = 0;
/** The step that defines the defect: the radio buttons, the table and the correction appear with it. */
const DEFINED = "Defect d: derivatives 0 to D − d agree";

export const defect = defineSlide({
  title: "Defect",
  pages: "6",
  notes: `
    How smooth can two cubics be at $\\alpha_2 = 1$? The figure shows $p_1$ on $[0, 1]$ and $p_2$ on $[1, 2]$,
    each continued dashed over the other interval.

    Steps: "The question" (shown with a $C^1$ join). "The answer: D, and p₁ = p₂": with all $D + 1$ derivatives
    equal the dashed and solid lines coincide: one cubic. "Defect d: derivatives 0 to D − d agree" gives the
    definition, the radio buttons for $d$ and the table of derivatives at $\\alpha_2$, forced equal or free.
    "Drag p₂'s free coefficients": the highlighted control values move; the $d$ free ones are exactly what $p_1$
    does not decide.

    Ask the room: with $d = 3$ and $D = 3$, what is forced? Answer: only the values, $i = 0$: a $C^0$ join,
    three free coefficients.

    Misconception: a bigger defect means less continuity, not more; and "at most $d$": a defect-1 join may
    happen to be smoother. Errata on the slide: the lecture writes the defect "at $\\alpha_1$" and the last
    relation as $P_1^D(\\alpha_1) = p_2^D(\\alpha_2)$; both are at $\\alpha_2$.
  `,
  steps: ["The question", "The answer: D, and p₁ = p₂", DEFINED, "Drag p₂'s free coefficients"],
  state: {
    d: choice({ what: "the defect", initial: 1, options: [0, 1, 2, 3] }),
    free: numbers({ what: "the free coefficients", initial: DEFECT_OFFSETS, length: 3, min: -MOST, max: MOST }),
  },
  layout: { columns: "even", dense: true },
  build({ text, figure, set, state }) {
    // Before the question, what the figure shows; the question takes its place.
    const setting = para(text, "Two pieces $p_1$ and $p_2$ of a piece-wise polynomial meet at $\\alpha_2$.");
    paras(text, [
      [
        "Question: what is the maximum $k$ so that $p_1$ and $p_2$ are $C^k$-continuous at $\\alpha_2$?",
        "The question",
      ],
      [
        "Answer: obviously the degree $D$, in which case $p_1$ and $p_2$ are identical. Indeed the $D+1$ relations " +
          "$p_1(\\alpha_2) = p_2(\\alpha_2)$, $p_1'(\\alpha_2) = p_2'(\\alpha_2)$, …, " +
          "$p_1^{(D)}(\\alpha_2) = p_2^{(D)}(\\alpha_2)$ force $p_1 = p_2$.",
        "The answer: D, and p₁ = p₂",
      ],
      [
        "We say that $f = (p_1, \\ldots, p_{k-1})$ has a defect of (at most) $d$ at $\\alpha_2$ if " +
          "$p_1^{(i)}(\\alpha_2) = p_2^{(i)}(\\alpha_2)$ for $i = 0, 1, \\ldots, D - d$.",
        DEFINED,
      ],
    ]);
    para(
      text,
      "Corrected: the lecture writes the defect “at $\\alpha_1$” and the last relation as " +
        "$P_1^D(\\alpha_1) = p_2^D(\\alpha_2)$; both are at $\\alpha_2$.",
      { from: DEFINED, className: "correction" },
    );

    const f = frame(figure, {
      width: 620,
      height: 290,
      x: X,
      y: Y,
      label: "",
      layers: ["axes", "extension", "graph", "names", "polygon"],
      margin: { top: 34, right: 20, bottom: 30, left: 44 },
      clip: true,
    });
    const legend = para(figure, "", { className: "caption" });
    const group = ++groups;
    const controls = block(figure, "div", { className: "defect-controls", from: DEFINED, role: "radiogroup" });
    controls.setAttribute("aria-labelledby", `defect-label-${group}`);
    const caption = document.createElement("span");
    caption.id = `defect-label-${group}`;
    caption.textContent = "defect d at α₂ =";
    controls.append(caption);
    const radios = ([0, 1, 2, 3] as const).map((d) => {
      const label = document.createElement("label");
      const radio = document.createElement("input");
      radio.type = "radio";
      radio.name = `defect-${group}`;
      radio.value = String(d);
      radio.addEventListener("change", () => {
        message.textContent = set({ d }) ?? "";
      });
      label.append(radio, ` ${d}`);
      controls.append(" ", label);
      return { d, radio };
    });
    const message = block(figure, "div", { className: "state-message", from: DEFINED, role: "status" });
    const table = block(figure, "table", { className: "limits", from: DEFINED });
    axes(f.layer("axes"), { x: f.x, y: f.y, xTicks: [0, 0.5, 1, 1.5, 2], yLabel: "f" }).draw();
    const graph = piecewiseGraph(f.layer("graph"), { x: f.x, y: f.y, order: 0, samples: 60 });
    /** Set by render: the step where p_2's free coefficients can be dragged has been reached. */
    let dragging = false;
    /** Set by render: the defect the figure shows. */
    let shown = 1;
    // The coefficients as dots, without a polygon (the lecture comes to control polygons later), shown when
    // they can be dragged.
    const polygon = draggablePoints(f.layer("polygon"), {
      x: f.x,
      y: f.y,
      edges: false,
      constrain: freeOnly(() => dragging),
      labelOf: (i, p) =>
        i > D
          ? `free coefficient of p₂ (control value ${i + 1}): ${p[1].toFixed(2)}`
          : `control value ${i + 1} (fixed here: it belongs to p₁): ${p[1].toFixed(2)}`,
      classOf: (i) => (dragging && i > D ? "free" : "fixed"),
      onMove(i, to) {
        if (!dragging || i <= D) return;
        const where = defectSpline(shown, [0, 0, 0]).points[i]![0]!;
        const free = [...state().free];
        free[i - D - 1] = to[1] - where;
        message.textContent = set({ free }) ?? "";
      },
    });
    const a2 = formatFraction(DEFECT_AT);
    const ts = Array.from({ length: 121 }, (_, i) => X[0] + ((X[1] - X[0]) * i) / 120);
    /**
     * The path of t ↦ value(t) over ts, cut where it leaves the plot's y range (each cut at the edge, where the
     * line between two samples crosses it), so that a piece continued far off ends at the plot, not at the figure.
     */
    const withinPlot = (at: readonly number[], value: (t: number) => number): string => {
      const runs: [number, number][][] = [];
      let run: [number, number][] = [];
      const end = () => {
        if (run.length > 1) runs.push(run);
        run = [];
      };
      const inside = (v: number) => v >= Y[0] && v <= Y[1];
      /** Where the segment from (t0, v0) to (t1, v1) crosses the edge nearest to v1's side. */
      const cross = (t0: number, v0: number, t1: number, v1: number): [number, number] => {
        const edge = v1 > Y[1] || v0 > Y[1] ? Y[1] : Y[0];
        return [t0 + ((t1 - t0) * (edge - v0)) / (v1 - v0), edge];
      };
      at.forEach((t, k) => {
        const v = value(t);
        const prev = k === 0 ? null : { t: at[k - 1]!, v: value(at[k - 1]!) };
        if (inside(v)) {
          if (prev !== null && !inside(prev.v)) run.push(cross(t, v, prev.t, prev.v));
          run.push([t, v]);
        } else if (prev !== null && inside(prev.v)) {
          run.push(cross(prev.t, prev.v, t, v));
          end();
        }
      });
      end();
      return runs
        .map((r) =>
          polylinePath(
            r.length,
            (k) => f.x(r[k]![0]),
            (k) => f.y(r[k]![1]),
          ),
        )
        .join("");
    };

    return ({ d: chosen, free }, step) => {
      setting.hidden = step.from("The question");
      dragging = step.from("Drag p₂'s free coefficients");
      f.show("polygon", dragging);
      legend.textContent =
        "Each cubic goes on past its own interval as a thin dashed line." +
        (dragging ? " Drag p₂'s free coefficients, the filled dots; p₁'s hollow ones stay." : "");
      // The defect shown: 2 before the answer (a C¹ join), 0 for the answer, then the reader's.
      const answer = "The answer: D, and p₁ = p₂";
      const d = step.before(answer) ? 2 : step.is(answer) ? 0 : chosen;
      shown = d;
      for (const r of radios) r.radio.checked = r.d === chosen;
      const spline = defectSpline(d, free);
      // Each piece on its own interval, solid, and continued over the other one, dashed.
      const pieces = polynomialPieces(spline);
      const poly = (c: readonly number[][], t: number) => c.reduceRight((acc, cj) => acc * t + cj[0]!, 0);
      const lines = (d === 0 ? [pieces[0]!] : pieces).map((p, i) => ({
        i,
        d: withinPlot(ts, (t) => poly(p.coefficients, t)),
      }));
      f.layer("extension")
        .selectAll<SVGPathElement, (typeof lines)[number]>("path.extension")
        .data(lines)
        .join("path")
        .attr("class", "extension")
        .attr("stroke", (l) => pieceColour(l.i))
        .attr("d", (l) => l.d);
      graph.draw(spline);
      polygon.draw(overGreville(spline));
      // The names of the pieces over their intervals, and α₂ between them, above the plot.
      const top = f.y.range()[1]!;
      const names = [
        { x: (X[0] + DEFECT_AT) / 2, text: "p₁", className: "piece-tag" },
        { x: DEFECT_AT, text: "α₂", className: "break-label" },
        { x: (DEFECT_AT + X[1]) / 2, text: "p₂", className: "piece-tag" },
      ];
      f.layer("names")
        .selectAll<SVGTextElement, (typeof names)[number]>("text")
        .data(names)
        .join("text")
        .attr("class", (n) => n.className)
        .attr("text-anchor", "middle")
        .attr("x", (n) => r2(f.x(n.x)))
        .attr("y", top)
        .attr("dy", "-0.4em")
        .text((n) => n.text);
      // Derivatives 0..D at alpha_2 from both sides, from the kernel.
      const rows = [0, 1, 2, 3].map((order) => {
        const s = pieceSamples(spline, order, 2);
        if (d === 0) return { order, left: s[0]!.values[1]!, right: s[0]!.values[1]! };
        return { order, left: s[0]!.values[2]!, right: s[1]!.values[0]! };
      });
      const body = rows.map(({ order, left, right }) => {
        const forced = order <= D - d;
        return (
          `<tr data-order="${order}" class="${forced ? "forced" : "free"}"><th scope="row">` +
          `${["p", "p′", "p″", "p‴"][order]}</th><td>${fixed(left)}</td><td>${fixed(right)}</td>` +
          `<td>${forced ? "forced equal" : "free"}</td></tr>`
        );
      });
      table.innerHTML =
        `<thead><tr><th scope="col">at α₂ = ${a2}</th><th scope="col">p₁</th><th scope="col">p₂</th>` +
        `<th scope="col"></th></tr></thead><tbody>${body.join("")}</tbody>`;
      f.describe(
        d === 0
          ? `Defect 0 at α₂ = ${a2}: p₁ and p₂ are one cubic on [${X.join(", ")}].`
          : `Two cubics meeting at α₂ = ${a2} with defect ${d}: their derivatives 0 to ${D - d} agree there, ` +
              `so ${d} coefficient${d === 1 ? "" : "s"} of p₂ ${d === 1 ? "is" : "are"} free` +
              `${dragging ? " (the filled dots, which can be dragged)" : ""}. ` +
              "Each is drawn dashed beyond its own interval.",
      );
    };
  },
});
