import { frame } from "../figures/frame.js";
import { formatFraction } from "../figures/fraction.js";
import { knotAxis } from "../figures/knotAxis.js";
import { knotEditor, type KnotExample, type KnotVectorValue } from "../figures/knotEditor.js";
import { tex } from "../figures/math.js";
import type { SlideSpec } from "../deck/types.js";
import { breakpoints, checkKnots, dimension, knotRuns } from "../kernel/index.js";
import { columns, knotVectorLink, para, reveal, toolbar } from "./layout.js";

/** The lecture's examples, as printed ("D" breaks the lecture's own rules). */
export const EXAMPLES: readonly KnotExample[] = [
  { name: "S", knots: [0, 0, 0, 1, 1, 1], degree: 3 },
  { name: "O", knots: [0, 0, 0, 2, 4, 4, 4], degree: 3 },
  { name: "A", knots: [0, 0, 0, 2, 2, 4, 4, 4], degree: 3 },
  { name: "B", knots: [0, 0, 0, 1, 2, 2, 4, 4, 4], degree: 3 },
  { name: "D (as printed)", knots: [0, 0, 0, 1, 2, 2, 3, 4, 4], degree: 3 },
];
const DEFAULT: KnotVectorValue = { knots: [0, 0, 0, 2, 4, 4, 4], degree: 3 };

export const knotVector: SlideSpec = {
  title: "Knot Vector",
  pages: "8",
  steps: [
    "No entry more than D times",
    "The ends: D times each",
    "Breakpoints and their defects",
    "The lecture's examples",
  ],
  build(root, ctx) {
    const { text, figure } = columns(root, "even");
    root.classList.add("dense");
    para(
      text,
      "The data $D$, $(\\alpha_1, \\ldots, \\alpha_k)$ and the prescribed maximum defects $d_2, \\ldots, d_{k-1}$ are succinctly expressed as a knot vector $\\bar\\beta = [\\beta_1 \\le \\beta_2 \\le \\ldots \\le \\beta_m]$ such that:",
    );
    const rules = document.createElement("ul");
    rules.className = "rules";
    text.append(rules);
    para(rules, "No entry occurs more than $D$ times.", 1, "li");
    para(rules, "$\\beta_1 = \\beta_2 = \\ldots = \\beta_D$ and $\\beta_{m-D+1} = \\ldots = \\beta_m$.", 2, "li");
    para(
      text,
      "$D$ is called the degree of the knot vector, $m$ its length. The multiplicity of a knot is the number of times it occurs. An interior knot of multiplicity $d$ is a breakpoint with defect $d$: there the pieces meet $C^{D-d}$.",
      3,
    );
    const table = document.createElement("table");
    table.className = "examples-table";
    table.dataset.from = "4";
    para(
      text,
      "Correction: the lecture prints D = [0,0,0,1,2,2,3,4,4] as “degree 3 and length 10”. It has 9 entries, and its last knot occurs only twice, so it breaks the second rule; the checker refuses it.",
      4,
    ).classList.add("correction");
    const correction = text.lastElementChild!;

    let value: KnotVectorValue = { knots: [...DEFAULT.knots], degree: DEFAULT.degree };
    let step = 0;
    const editor = knotEditor({
      initial: DEFAULT,
      examples: EXAMPLES,
      onChange(v) {
        value = v;
        draw();
        ctx.stateChanged();
      },
    });
    figure.prepend(editor.element);
    const tools = toolbar(editor.element.querySelector<HTMLElement>(".knot-examples")!, [
      ["Reset", () => editor.set(DEFAULT.knots, DEFAULT.degree), "Back to the lecture's O"],
    ]);
    tools.classList.add("inline-tools");
    const axisHolder = document.createElement("div");
    editor.element.after(axisHolder);
    const f = frame(axisHolder, {
      width: 620,
      height: 150,
      x: [0, 4],
      y: [0, 1],
      label: "",
      layers: ["rule", "axis"],
      margin: { top: 10, right: 30, bottom: 10, left: 30 },
    });
    const BASE = 92;
    const axis = knotAxis(f.layer("axis"), { x: f.x, baseline: BASE, defects: true });
    const ruleLine = f.layer("rule").append("line").attr("class", "rule-line");
    const ruleLabel = f.layer("rule").append("text").attr("class", "rule-label");
    const meaning = document.createElement("dl");
    meaning.className = "meaning";
    axisHolder.after(meaning);
    correction.before(table);

    function draw(): void {
      const { knots, degree } = value;
      const runs = knotRuns(knots);
      f.x.domain([runs[0]!.value, runs[runs.length - 1]!.value]);
      axis.draw(knots, degree);
      // Rule 1: a line at height D over the stacks.
      const yD = BASE - 9 - (degree - 1) * 12 - 7;
      ruleLine
        .attr("x1", 20)
        .attr("x2", 600)
        .attr("y1", yD)
        .attr("y2", yD)
        .classed("later", step < 1);
      ruleLabel
        .attr("x", 598)
        .attr("y", yD - 5)
        .attr("text-anchor", "end")
        .text(`at most D = ${degree}`)
        .classed("later", step < 1);
      f.layer("axis")
        .selectAll<SVGGElement, { index: number; multiplicity: number }>("g.knot")
        .classed("end-knot", (_r, i) => step >= 2 && (i === 0 || i === runs.length - 1));
      f.layer("axis").classed("show-defects", step >= 3);
      const bps = breakpoints(knots, degree);
      f.describe(
        `Knot vector [${knots.join(", ")}], degree ${degree}, length ${knots.length}: ${runs.map((r) => `${formatFraction(r.value)} ${r.multiplicity} times`).join(", ")}; ${dimension(knots, degree)} control points.`,
      );
      meaning.innerHTML = [
        ["degree", `D = ${degree}`],
        ["length", `m = ${knots.length}`],
        ["domain", `[${formatFraction(runs[0]!.value)}, ${formatFraction(runs[runs.length - 1]!.value)}]`],
        [
          "breakpoints",
          bps.length === 0
            ? "none inside: one polynomial piece"
            : bps
                .map((b) => `${formatFraction(b.value)}: defect ${b.defect}, so ${tex(`C^{${b.continuity}}`)}`)
                .join("; "),
        ],
        ["control points", `m − D + 1 = ${knots.length} − ${degree} + 1 = ${dimension(knots, degree)}`],
      ]
        .map(([k, v]) => `<div><dt>${k}</dt><dd>${v}</dd></div>`)
        .join("");
    }

    function drawTable(): void {
      const rows = EXAMPLES.map((ex) => {
        const problems = checkKnots(ex.knots, ex.degree);
        const verdict =
          problems.length > 0
            ? `<td colspan="2" class="refused">${problems.map((p) => p.message).join(" ")}</td>`
            : `<td>${
                breakpoints(ex.knots, ex.degree)
                  .map((b) => `${formatFraction(b.value)} (d=${b.defect})`)
                  .join(", ") || "none"
              }</td><td>${dimension(ex.knots, ex.degree)}</td>`;
        return `<tr><th scope="row">${ex.name.replace(" (as printed)", "")}</th><td class="knots">[${ex.knots.join(",")}]</td><td>${ex.knots.length}</td>${verdict}</tr>`;
      });
      table.innerHTML = `<thead><tr><th scope="col"></th><th scope="col">knot vector</th><th scope="col">m</th><th scope="col">breakpoints</th><th scope="col">dim</th></tr></thead><tbody>${rows.join("")}</tbody>`;
    }
    drawTable();

    return {
      show(k) {
        step = k;
        reveal(root, k);
        draw();
      },
      ...knotVectorLink(editor, DEFAULT),
    };
  },
};
