import { knotEditor, type KnotVectorValue } from "../figures/knotEditor.js";
import { formatFraction } from "../figures/fraction.js";
import { frame } from "../figures/frame.js";
import { knotAxis } from "../figures/knotAxis.js";
import type { SlideSpec } from "../deck/types.js";
import { dimension } from "../kernel/index.js";
import { describeSpace } from "../lecture/describe.js";
import { EXAMPLES } from "./08-knot-vector.js";
import { columns, knotVectorLink, para, reveal } from "./layout.js";

const NAMES = ["S", "O", "A", "B"];

/** The knots of `bigger` that `smaller` lacks (as a multiset), or null if smaller is not inside it. */
export function addedKnots(smaller: readonly number[], bigger: readonly number[]): number[] | null {
  const rest = [...bigger];
  for (const k of smaller) {
    const i = rest.indexOf(k);
    if (i < 0) return null;
    rest.splice(i, 1);
  }
  return rest;
}

export const moreExamples: SlideSpec = {
  title: "Interpretation: More Examples",
  pages: "11",
  steps: ["V(S)", "V(O)", "V(A)", "V(B)", "V(O) ⊂ V(A) ⊂ V(B)"],
  build(root, ctx) {
    const { text, figure } = columns(root, "figure");
    root.classList.add("dense");
    para(text, "What each knot vector's space is, in words, and its dimension from the kernel.");
    const chain = para(text, "", 5);
    chain.classList.add("count-sum");
    para(text, "Adding knots only adds freedom: each space lies inside the next.", 5);
    const chainHolder = document.createElement("div");
    chainHolder.dataset.from = "5";
    text.append(chainHolder);
    const examples = NAMES.map((n) => EXAMPLES.find((e) => e.name === n)!);
    const table = document.createElement("table");
    table.className = "examples-table more-examples";
    table.innerHTML = `<thead><tr><th scope="col"></th><th scope="col">knot vector</th><th scope="col">the space</th><th scope="col">dim</th></tr></thead><tbody>${examples
      .map(
        (e, i) =>
          `<tr data-from="${i + 1}"><th scope="row">V(${e.name})</th><td class="knots">[${e.knots.join("")}]</td><td>${describeSpace(e.knots, e.degree)}</td><td>${dimension(e.knots, e.degree)}</td></tr>`,
      )
      .join("")}</tbody>`;
    figure.append(table);
    const [, O, A, B] = examples;
    const plus = (small: KnotVectorValue, big: KnotVectorValue) =>
      addedKnots(small.knots, big.knots)!.map(formatFraction).join(", ");
    chain.textContent = `V(O) ⊂ V(A) ⊂ V(B): A is O with the knot ${plus(O!, A!)} added, B is A with ${plus(A!, B!)} added, and the dimensions grow ${dimension(O!.knots, 3)}, ${dimension(A!.knots, 3)}, ${dimension(B!.knots, 3)}.`;

    // The chain drawn: O, A and B on three knot axes, each added knot marked.
    const cf = frame(chainHolder, {
      width: 420,
      height: 262,
      x: [0, 4],
      y: [0, 1],
      label: "",
      layers: ["rows"],
      margin: { top: 10, right: 20, bottom: 10, left: 60 },
    });
    [O!, A!, B!].forEach((ex, i) => {
      const g = cf.layer("rows").append("g").attr("class", "chain-row");
      knotAxis(g, { x: cf.x, baseline: 56 + i * 90 }).draw(ex.knots, ex.degree);
      g.append("text")
        .attr("class", "chain-name")
        .attr("x", 6)
        .attr("y", 56 + i * 90 - 4)
        .text(`V(${ex.name})`);
      const added = i === 0 ? [] : addedKnots([O!, A!, B!][i - 1]!.knots, ex.knots)!;
      g.selectAll("text.added")
        .data(added)
        .join("text")
        .attr("class", "added")
        .attr("text-anchor", "middle")
        .attr("x", (k) => cf.x(k))
        .attr("y", 56 + i * 90 - 44)
        .text((k) => `+${formatFraction(k)}`);
    });
    cf.describe(chain.textContent);

    const yours = document.createElement("div");
    yours.className = "your-vector";
    const heading = document.createElement("h3");
    heading.textContent = "Your own knot vector";
    const answer = document.createElement("p");
    answer.className = "your-answer";
    answer.setAttribute("aria-live", "polite");
    const DEFAULT: KnotVectorValue = { knots: [0, 0, 1, 1, 2, 3, 3], degree: 2 };
    let value: KnotVectorValue = DEFAULT;
    const editor = knotEditor({
      initial: DEFAULT,
      examples: [],
      onChange(v) {
        value = v;
        draw();
        ctx.stateChanged();
      },
    });
    yours.append(heading, editor.element, answer);
    figure.append(yours);

    function draw(): void {
      answer.textContent = `V([${value.knots.join(",")}]) is ${describeSpace(value.knots, value.degree)}; its dimension is ${value.knots.length} − ${value.degree} + 1 = ${dimension(value.knots, value.degree)}.`;
    }
    draw();

    return {
      show(k) {
        reveal(root, k);
      },
      ...knotVectorLink(editor, DEFAULT),
    };
  },
};
