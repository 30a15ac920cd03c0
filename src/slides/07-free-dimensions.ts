import { defineSlide } from "../deck/slide.js";
import { formatFraction } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
import { groups } from "../figures/groups.js";
import { knotFrame } from "../figures/knotFrame.js";
import { knotAxis, sub } from "../figures/knotAxis.js";
import { knotField } from "../figures/knotField.js";
import { tween } from "../figures/motion.js";
import { pieceColour } from "../figures/palette.js";
import { countDimension, dimension } from "../kernel/index.js";
import { B, VALID_EXAMPLES, knotState } from "../lecture/index.js";
import { block, para, paras } from "./layout.js";

export const freeDimensions = defineSlide({
  title: "Free Dimensions",
  pages: "7",
  notes: `
    The count of the lecture: $p_1$ is free, $D + 1$ coefficients; each later piece brings only its defect. The
    figure is the knot vector B = [0,0,0,1,2,2,4,4,4] on an axis, with one box per piece.

    Steps: "p₁ is free: D + 1 coefficients" shows the first box, +4. "Each further piece brings its defect"
    brings the others in turn: +1 at the knot 1, +2 at the knot 2, with the running totals 4, 5, 7. "The count"
    writes the sum: 4 + 1 + 2 = 7, which is $m - D + 1 = 9 - 3 + 1$. Type another knot vector in the field and
    the count replays.

    Ask the room: why does $p_2$ bring $d_2$ new numbers and not $D + 1$? Answer: $D + 1 - d_2$ of its
    coefficients are fixed by the relations with $p_1$ at $\\alpha_2$; only $d_2$ are left to choose.

    Misconception: the dimension counts free parameters, not pieces. B has 3 pieces and dimension 7, not 3, and
    not 3 times 4 = 12. Say why the lecture says "roughly speaking": the count needs the relations to be
    independent, which the next pages check on an example.
  `,
  steps: ["p₁ is free: D + 1 coefficients", "Each further piece brings its defect", "The count"],
  state: { knots: knotState(B) },
  layout: { columns: "even", dense: true },
  build({ text, figure, setAndReplay, linkTo }) {
    paras(text, [
      "Thus if $p_1$ is known and the defect at $\\alpha_2$ is $d_2$, then exactly $d_2$ more conditions are " +
        "needed to define $p_2$ completely.",
      "Carrying on like this, we see that, roughly speaking, the degrees of freedom of a piece-wise polynomial " +
        "function $f$ are",
    ]);
    para(text, "$D + 1 + d_2 + d_3 + \\ldots + d_{k-1}$", { tag: "div", className: "display-math" });
    const sum = para(text, "", { from: "The count", className: "count-sum" });
    block(text, "p", { className: "caption" }).innerHTML =
      "The data D, α and dᵢ are written as one knot vector: see " +
      `<a href="${linkTo("Knot Vector")}">Knot Vector</a>. ` +
      "Type another knot vector in the field above the figure, or choose " +
      `${VALID_EXAMPLES.map((e) => e.name)
        .join(", ")
        .replace(/, (?=[^,]*$)/, " or ")} there, and the count replays.`;

    const field = knotField(figure, {
      examples: VALID_EXAMPLES,
      label: "Knot vector",
      input: (knots) => setAndReplay({ knots }),
    });
    const f = knotFrame(figure, { height: 300, layers: ["axis", "boxes"] });
    const axis = knotAxis(f.layer("axis"), { x: f.x, baseline: 60, defects: true });

    return ({ knots: value }, step, how) => {
      field.show(value, how.cause === "load");
      const { knots, degree } = value;
      const count = countDimension(knots, degree);
      const alphas = count.breakpoints;
      f.x.domain([alphas[0]!, alphas[alphas.length - 1]!]);
      axis.draw(knots, degree, { defects: true });
      // One box per piece: what it brings, and the running total under it.
      const first = step.from("p₁ is free: D + 1 coefficients");
      const boxes = count.pieces.map((p, i) => ({
        i,
        x0: f.x(p.interval[0]),
        x1: f.x(p.interval[1]),
        brings: i === 0 ? degree + 1 : count.junctions[i - 1]!.defect,
        why: i === 0 ? "D + 1" : `d${sub(i + 1)}`,
        total: count.running[i]!,
        shown: step.from("Each further piece brings its defect") || (first && i === 0),
      }));
      const g = groups(f.layer("boxes"), "piece-box", boxes, (e) => {
        e.append("rect");
        e.append("text").attr("class", "brings");
        e.append("text").attr("class", "why");
        e.append("text").attr("class", "total");
      }).classed("shown", (b) => b.shown);
      // The pieces arrive one after another when the step is played; at once otherwise.
      tween(g, how.ms, { opacity: (b) => (b.shown ? 1 : 0) }, (b) => b.i * 450);
      g.select("rect")
        .attr("x", (b) => r2(b.x0 + 3))
        .attr("width", (b) => r2(Math.max(8, b.x1 - b.x0 - 6)))
        .attr("y", 128)
        .attr("height", 110)
        .attr("rx", 8)
        .attr("fill", (b) => pieceColour(b.i));
      g.select("text.brings")
        .attr("x", (b) => r2((b.x0 + b.x1) / 2))
        .attr("y", 180)
        .attr("text-anchor", "middle")
        .text((b) => `+${b.brings}`);
      g.select("text.why")
        .attr("x", (b) => r2((b.x0 + b.x1) / 2))
        .attr("y", 208)
        .attr("text-anchor", "middle")
        .text((b) => `p${sub(b.i + 1)}: ${b.why}`);
      g.select("text.total")
        .attr("x", (b) => r2((b.x0 + b.x1) / 2))
        .attr("y", 238)
        .attr("dy", "1.4em")
        .attr("text-anchor", "middle")
        .text((b) => `= ${b.total}`);
      const terms = [String(degree + 1), ...count.junctions.map((j) => String(j.defect))];
      // Each equation on one line: a line break never falls inside one.
      const equation = (text: string) => {
        const span = document.createElement("span");
        span.className = "equation";
        span.textContent = text;
        return span;
      };
      sum.replaceChildren(
        "Here: ",
        equation(`${terms.join(" + ")} = ${count.dimension}`),
        ", which is ",
        equation(`m − D + 1 = ${knots.length} − ${degree} + 1 = ${dimension(knots, degree)}`),
        ".",
      );
      const counted = boxes
        .filter((b) => b.shown)
        .map((b) => `p${b.i + 1} brings ${b.brings}, total ${b.total}`)
        .join("; ");
      f.describe(
        `The count for [${knots.map(formatFraction).join(", ")}], degree ${degree}: ` +
          `${counted === "" ? "nothing counted yet" : counted}.`,
      );
    };
  },
});
