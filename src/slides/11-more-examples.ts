import { defineSlide } from "../deck/slide.js";
import { formatFraction } from "../figures/fraction.js";
import { frame } from "../figures/frame.js";
import { knotAxis } from "../figures/knotAxis.js";
import { knotField } from "../figures/knotField.js";
import { dimension } from "../kernel/index.js";
import { A, B, O, S, addedKnots, describeSpace, knotState, type NamedKnots } from "../lecture/index.js";
import { block, para } from "./layout.js";

/** The height of one row of the chain figure: a knot axis, its stacks above, its values below. */
const ROW = 66;
const STEPS = ["V(S)", "V(O)", "V(A)", "V(B)", "V(O) ⊂ V(A) ⊂ V(B)"] as const;
/** The lecture's four spaces, each shown at its own step. */
const SPACES: readonly (readonly [NamedKnots, (typeof STEPS)[number]])[] = [
  [S, "V(S)"],
  [O, "V(O)"],
  [A, "V(A)"],
  [B, "V(B)"],
];

export const moreExamples = defineSlide({
  title: "Interpretation: More Examples",
  pages: "11",
  notes: `
    The lecture's four spaces in words, with their dimensions from the knot vectors, and the chain they form.

    Steps: "V(S)": cubics on $[0, 1]$, dimension 4. "V(O)": defect 1 at 2, dimension 5. "V(A)": defect 2 at 2,
    dimension 6. "V(B)": defect 1 at 1 and 2 at 2, dimension 7. "V(O) ⊂ V(A) ⊂ V(B)" shows the inclusions on
    three knot axes, each added knot marked. At the bottom the room can type its own knot vector; it starts at
    [0,0,1,1,2,3,3], degree 2, dimension $7 - 2 + 1 = 6$.

    Ask the room: is every function of $V(O)$ in $V(A)$, and the other way round? Answer: yes one way: in $V(O)$
    a function is $C^2$ at 2, hence $C^1$ there. Not the other way: a function of $V(A)$ may have a jump in
    $f''$ at 2.

    Misconception: adding a knot does not add a condition; it removes one. More knots, weaker continuity, a
    bigger space. The lecture's arrows $V(O) \\to V(A) \\to V(B)$ are inclusions.
  `,
  steps: STEPS,
  state: { knots: knotState({ knots: [0, 0, 1, 1, 2, 3, 3], degree: 2 }) },
  layout: { columns: "figure", dense: true },
  build({ text, figure, set }) {
    para(text, "What each knot vector's space is, in words, and its dimension, counted from the knot vector.");
    // The chain, in words and drawn: at the last step (on a phone it takes no room before it).
    const last = block(text, "div", { from: "V(O) ⊂ V(A) ⊂ V(B)", className: "chain-part" });
    para(last, "$V(O) \\subset V(A) \\subset V(B)$", { className: "count-sum" });
    const chain = para(last, "", { className: "chain" });
    const chainHolder = block(last, "div");

    // The four knot vectors are there from the start; each step says what one of them is, and its dimension.
    const table = block(figure, "table", { className: "examples-table more-examples" });
    table.innerHTML =
      `<thead><tr><th scope="col"></th><th scope="col">knot vector</th><th scope="col">the space</th>` +
      `<th scope="col">dim</th></tr></thead>`;
    const body = block(table, "tbody");
    for (const [e, from] of SPACES) {
      const row = block(body, "tr");
      row.innerHTML = `<th scope="row">V(${e.name})</th><td class="knots">[${e.knots.join("")}]</td>`;
      block(row, "td", { from }).textContent = describeSpace(e.knots, e.degree);
      block(row, "td", { from }).textContent = String(dimension(e.knots, e.degree));
    }
    const plus = (small: NamedKnots, big: NamedKnots) => addedKnots(small.knots, big.knots)!.map(formatFraction);
    chain.textContent =
      `A is O with the knot ${plus(O, A).join(", ")} added, B is A with ${plus(A, B).join(", ")} added: adding ` +
      "knots only adds freedom, each space lies inside the next, and the dimensions grow " +
      `${dimension(O.knots, O.degree)}, ${dimension(A.knots, A.degree)}, ${dimension(B.knots, B.degree)}.`;

    // The chain drawn: O, A and B on three knot axes, one under the other, each added knot marked beside its stack.
    const cf = frame(chainHolder, {
      width: 420,
      height: 2 * ROW + 68,
      x: [0, 4],
      y: [0, 1],
      label: "",
      layers: ["rows"],
      margin: { top: 0, right: 20, bottom: 0, left: 60 },
    });
    [O, A, B].forEach((ex, i, all) => {
      const baseline = 40 + i * ROW;
      const g = cf.layer("rows").append("g").attr("class", "chain-row");
      knotAxis(g, { x: cf.x, baseline }).draw(ex.knots, ex.degree);
      g.append("text")
        .attr("class", "chain-name")
        .attr("x", 0)
        .attr("y", baseline)
        .attr("dy", "0.35em")
        .text(`V(${ex.name})`);
      const added = i === 0 ? [] : addedKnots(all[i - 1]!.knots, ex.knots)!;
      g.selectAll("text.added")
        .data(added)
        .join("text")
        .attr("class", "added")
        .attr("x", (k) => cf.x(k))
        .attr("dx", "0.6em")
        .attr("y", baseline - 12)
        .text((k) => `+${formatFraction(k)}`);
    });
    cf.describe(`V(O) ⊂ V(A) ⊂ V(B): ${chain.textContent}`);

    const yours = block(figure, "div", { className: "your-vector" });
    const field = knotField(yours, { examples: [], label: "Your own knot vector", input: (knots) => set({ knots }) });
    const answer = block(yours, "p", { className: "your-answer details" });
    answer.setAttribute("aria-live", "polite");

    return ({ knots: value }, _step, how) => {
      field.show(value, how.cause === "load");
      const { knots, degree } = value;
      answer.textContent =
        `V([${knots.map(formatFraction).join(",")}]) is ${describeSpace(knots, degree)}; its dimension is ` +
        `${knots.length} − ${degree} + 1 = ${dimension(knots, degree)}.`;
    };
  },
});
