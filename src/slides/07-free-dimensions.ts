import { frame, r2 } from "../figures/frame.js";
import { tween } from "../figures/motion.js";
import { knotAxis, sub } from "../figures/knotAxis.js";
import { knotEditor, type KnotVectorValue } from "../figures/knotEditor.js";
import { pieceColour } from "../figures/palette.js";
import type { SlideSpec } from "../deck/types.js";
import { countDimension, dimension } from "../kernel/index.js";
import { EXAMPLES } from "./08-knot-vector.js";
import { columns, knotVectorLink, para, reveal, toolbar } from "./layout.js";

const DEFAULT: KnotVectorValue = { knots: [0, 0, 0, 1, 2, 2, 4, 4, 4], degree: 3 };

export const freeDimensions: SlideSpec = {
  title: "Free Dimensions",
  pages: "7",
  steps: ["p₁ is free: D + 1 coefficients", "Each further piece brings its defect", "The count"],
  build(root, ctx) {
    const { text, figure } = columns(root, "even");
    root.classList.add("dense");
    para(
      text,
      "Thus if $p_1$ is known and the defect at $\\alpha_2$ is $d_2$, then exactly $d_2$ more conditions are needed to define $p_2$ completely.",
    );
    para(
      text,
      "Carrying on like this, we see that, roughly speaking, the degrees of freedom of a piece-wise polynomial function $f$ are",
    );
    para(text, "$D + 1 + d_2 + d_3 + \\ldots + d_{k-1}$", 0, "div").classList.add("display-math");
    const sum = para(text, "", 3);
    sum.classList.add("count-sum");
    const link = document.createElement("p");
    link.className = "caption";
    link.innerHTML = `The data D, α and dᵢ are written as one knot vector: see <a href="${ctx.linkTo("Knot Vector")}">Knot Vector</a>. Change it below and the count replays.`;
    text.append(link);

    let value: KnotVectorValue = { knots: [...DEFAULT.knots], degree: DEFAULT.degree };
    let step = 0;
    const editor = knotEditor({
      initial: DEFAULT,
      examples: EXAMPLES.filter((e) => e.name !== "D (as printed)"),
      label: "Knot vector",
      onChange(v) {
        value = v;
        draw(true);
        ctx.stateChanged();
      },
    });
    figure.append(editor.element);
    toolbar(editor.element.querySelector<HTMLElement>(".knot-examples")!, [
      ["Reset", () => editor.set(DEFAULT.knots, DEFAULT.degree)],
    ]).classList.add("inline-tools");
    const f = frame(figure, {
      width: 620,
      height: 330,
      x: [0, 4],
      y: [0, 1],
      label: "",
      layers: ["axis", "boxes"],
      margin: { top: 10, right: 30, bottom: 10, left: 30 },
    });
    const axis = knotAxis(f.layer("axis"), { x: f.x, baseline: 70, defects: true });
    f.layer("axis").classed("show-defects", true);

    function draw(replay: boolean): void {
      const { knots, degree } = value;
      const count = countDimension(knots, degree);
      const alphas = count.breakpoints;
      f.x.domain([alphas[0]!, alphas[alphas.length - 1]!]);
      axis.draw(knots, degree);
      // One box per piece: what it brings, and the running total under it.
      const boxes = count.pieces.map((p, i) => ({
        i,
        x0: f.x(p.interval[0]),
        x1: f.x(p.interval[1]),
        brings: i === 0 ? degree + 1 : count.junctions[i - 1]!.defect,
        why: i === 0 ? "D + 1" : `d${sub(i + 1)}`,
        total: count.running[i]!,
        shown: step >= 2 || (step >= 1 && i === 0),
      }));
      const g = f
        .layer("boxes")
        .selectAll<SVGGElement, (typeof boxes)[number]>("g.piece-box")
        .data(boxes)
        .join((enter) => {
          const e = enter.append("g").attr("class", "piece-box");
          e.append("rect");
          e.append("text").attr("class", "brings");
          e.append("text").attr("class", "why");
          e.append("text").attr("class", "total");
          return e;
        })
        .classed("shown", (b) => b.shown);
      // The pieces arrive one after another when the step is played; at once otherwise.
      tween(g, replay ? ctx.duration() : 0, { opacity: (b) => (b.shown ? 1 : 0) }, (b) => b.i * 450);
      g.select("rect")
        .attr("x", (b) => r2(b.x0 + 3))
        .attr("width", (b) => r2(Math.max(8, b.x1 - b.x0 - 6)))
        .attr("y", 120)
        .attr("height", 110)
        .attr("rx", 8)
        .attr("fill", (b) => pieceColour(b.i));
      g.select("text.brings")
        .attr("x", (b) => r2((b.x0 + b.x1) / 2))
        .attr("y", 172)
        .attr("text-anchor", "middle")
        .text((b) => `+${b.brings}`);
      g.select("text.why")
        .attr("x", (b) => r2((b.x0 + b.x1) / 2))
        .attr("y", 200)
        .attr("text-anchor", "middle")
        .text((b) => `p${sub(b.i + 1)}: ${b.why}`);
      g.select("text.total")
        .attr("x", (b) => r2((b.x0 + b.x1) / 2))
        .attr("y", 262)
        .attr("text-anchor", "middle")
        .text((b) => `= ${b.total}`);
      const terms = [String(degree + 1), ...count.junctions.map((j) => String(j.defect))];
      sum.textContent = `Here: ${terms.join(" + ")} = ${count.dimension}, which is m − D + 1 = ${knots.length} − ${degree} + 1 = ${dimension(knots, degree)}.`;
      f.describe(
        `The count for [${knots.join(", ")}], degree ${degree}: ${
          boxes
            .filter((b) => b.shown)
            .map((b) => `p${b.i + 1} brings ${b.brings}, total ${b.total}`)
            .join("; ") || "nothing counted yet"
        }.`,
      );
    }

    return {
      show(k, animate) {
        step = k;
        reveal(root, k);
        draw(animate);
      },
      ...knotVectorLink(editor, DEFAULT),
    };
  },
};
