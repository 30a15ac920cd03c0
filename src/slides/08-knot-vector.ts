import { defineSlide } from "../deck/slide.js";
import { formatFraction } from "../figures/fraction.js";
import { knotFrame } from "../figures/knotFrame.js";
import { knotAxis } from "../figures/knotAxis.js";
import { knotField } from "../figures/knotField.js";
import { tex } from "../figures/math.js";
import { breakpoints, checkKnots, dimension, knotRuns } from "../kernel/index.js";
import { D_AS_PRINTED, EXAMPLES, O, knotState } from "../lecture/index.js";
import { block, bullets, para } from "./layout.js";

/** The pixel height of the knot axis line; the stacks of dots rise above it, 12 pixels a dot. */
const BASE = 92;
/** The knot figure's height: the axis, its knot values and the defects under it. */
const HEIGHT = 140;

export const knotVector = defineSlide({
  title: "Knot Vector",
  pages: "8",
  notes: `
    One list encodes $D$, the $\\alpha_i$ and the defects: the knot vector. The figure stacks one dot per
    occurrence of a knot; the panel under it reads the vector (degree, length, breakpoints, control points). It
    starts at O = [0,0,0,2,4,4,4].

    Steps: "No entry more than D times" draws the line at $D$ dots. "The ends: D times each" marks the first and
    last $D$ entries. "Breakpoints and their defects": an interior knot of multiplicity $d$ is a breakpoint of
    defect $d$, joined $C^{D-d}$. "The lecture's examples" gives the table S, O, A, B, D with the checker's
    verdict.

    Ask the room: what does the checker say about D as printed? Answer: it has 9 entries, not 10, and its last
    knot 4 occurs only twice, so it breaks the second rule. That is the erratum the slide corrects.

    Misconception: a knot of multiplicity $D$ is not "a knot that appears $D$ times somewhere": multiplicity is
    how often one value is repeated, side by side in the sorted list. And the ends repeat $D$ times here, not $D
    + 1$ as in SciPy and most books.
  `,
  steps: [
    "No entry more than D times",
    "The ends: D times each",
    "Breakpoints and their defects",
    "The lecture's examples",
  ],
  state: { knots: knotState(O) },
  layout: { columns: "even", dense: true },
  build({ text, figure, set }) {
    para(
      text,
      "The data $D$, $(\\alpha_1, \\ldots, \\alpha_k)$ and the prescribed maximum defects $d_2, \\ldots, d_{k-1}$ " +
        "are succinctly expressed as a knot vector $\\bar\\beta = [\\beta_1 \\le \\beta_2 \\le \\ldots \\le " +
        "\\beta_m]$ such that:",
    );
    bullets(
      text,
      [
        ["No entry occurs more than $D$ times.", "No entry more than D times"],
        [
          "$\\beta_1 = \\beta_2 = \\ldots = \\beta_D$ and $\\beta_{m-D+1} = \\ldots = \\beta_m$.",
          "The ends: D times each",
        ],
      ],
      { className: "rules" },
    );
    para(
      text,
      "$D$ is called the degree of the knot vector, $m$ its length. The multiplicity of a knot is the number of " +
        "times it occurs. An interior knot of multiplicity $d$ is a breakpoint with defect $d$: there the pieces " +
        "meet $C^{D-d}$.",
      "Breakpoints and their defects",
    );

    const field = knotField(figure, { examples: EXAMPLES, input: (knots) => set({ knots }) });
    const f = knotFrame(block(figure, "div"), { height: HEIGHT, layers: ["rule", "axis"] });
    const axis = knotAxis(f.layer("axis"), { x: f.x, baseline: BASE, defects: true });
    const ruleLine = f.layer("rule").append("line").attr("class", "rule-line");
    const ruleLabel = f.layer("rule").append("text").attr("class", "rule-label");
    // What the knot vector on the axis means; at the last step the table of the lecture's examples takes its place.
    const meaning = block(figure, "dl", { className: "meaning details" });
    const table = block(figure, "table", { className: "examples-table", from: "The lecture's examples" });
    // The checker's verdict on D as printed, in the lecture's terms.
    const why = checkKnots(D_AS_PRINTED.knots, D_AS_PRINTED.degree)
      .map((p) => p.message)
      .join(" ");
    const correction = para(
      figure,
      `Correction: the lecture prints D as “degree 3 and length 10”. It has ${D_AS_PRINTED.knots.length} ` +
        `entries, and ${why.charAt(0).toLowerCase()}${why.slice(1)} It breaks the second rule.`,
      { from: "The lecture's examples", className: "correction" },
    );

    // The lecture's examples and the checker's verdict on each: the same at every step and state.
    const rows = EXAMPLES.map((ex) => {
      const problems = checkKnots(ex.knots, ex.degree);
      const found = () => breakpoints(ex.knots, ex.degree).map((b) => `${formatFraction(b.value)} (d=${b.defect})`);
      const verdict =
        problems.length > 0
          ? `<td colspan="2" class="refused">not a knot vector</td>`
          : `<td class="bps">${found().join(", ") || "none"}</td><td>${dimension(ex.knots, ex.degree)}</td>`;
      return (
        `<tr><th scope="row">${ex.name.replace(" (as printed)", "")}</th>` +
        `<td class="knots">[${ex.knots.join(",")}]</td><td>${ex.knots.length}</td>${verdict}</tr>`
      );
    });
    table.innerHTML =
      `<thead><tr><th scope="col"></th><th scope="col">knot vector</th><th scope="col">m</th>` +
      `<th scope="col">breakpoints</th><th scope="col">dim</th></tr></thead><tbody>${rows.join("")}</tbody>`;
    const rowOf = [...table.querySelectorAll("tbody tr")];

    return ({ knots: value }, step, how) => {
      field.show(value, how.cause === "load");
      const { knots, degree } = value;
      const examples = step.from("The lecture's examples");
      meaning.hidden = examples;
      table.hidden = correction.hidden = !examples;
      // The example on the axis is marked in the table.
      EXAMPLES.forEach((ex, i) => {
        const same =
          ex.degree === degree && ex.knots.length === knots.length && ex.knots.every((k, j) => k === knots[j]);
        rowOf[i]!.classList.toggle("shown", same);
      });
      const runs = knotRuns(knots);
      const [low, high] = [runs[0]!.value, runs[runs.length - 1]!.value];
      f.x.domain([low, high]);
      axis.draw(knots, degree, {
        ends: step.from("The ends: D times each"),
        defects: step.from("Breakpoints and their defects"),
      });
      // Rule 1: a line at the height of D dots over the stacks.
      const yD = BASE - 9 - (degree - 1) * 12 - 7;
      f.show("rule", step.from("No entry more than D times"));
      ruleLine.attr("x1", 20).attr("x2", 600).attr("y1", yD).attr("y2", yD);
      ruleLabel
        .attr("x", 598)
        .attr("y", yD - 5)
        .attr("text-anchor", "end")
        .text(`at most D = ${degree}`);
      const n = dimension(knots, degree);
      f.describe(
        `Knot vector [${knots.map(formatFraction).join(", ")}], degree ${degree}, length ${knots.length}: ` +
          `${runs.map((r) => `${formatFraction(r.value)} ${r.multiplicity} times`).join(", ")}; ${n} control points.`,
      );
      const bps = breakpoints(knots, degree);
      // A breakpoint's defect and continuity are what "Breakpoints and their defects" tells: until then, its value.
      const defects = step.from("Breakpoints and their defects");
      meaning.innerHTML = [
        ["degree", `D = ${degree}`],
        ["length", `m = ${knots.length}`],
        ["domain", `[${formatFraction(low)}, ${formatFraction(high)}]`],
        [
          "breakpoints",
          bps.length === 0
            ? "none inside: one polynomial piece"
            : bps
                .map((b) =>
                  defects
                    ? `${formatFraction(b.value)}: defect ${b.defect}, so ${tex(`C^{${b.continuity}}`)}`
                    : formatFraction(b.value),
                )
                .join(defects ? "; " : ", "),
        ],
        ["control points", `m − D + 1 = ${knots.length} − ${degree} + 1 = ${n}`],
      ]
        .map(([k, v]) => `<div><dt>${k}</dt><dd>${v}</dd></div>`)
        .join("");
    };
  },
});
