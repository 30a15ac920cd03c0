import { formatFraction, fractionTex } from "../figures/fraction.js";
import { frame, r2 } from "../figures/frame.js";
import { sub } from "../figures/knotAxis.js";
import { knotEditor, type KnotVectorValue } from "../figures/knotEditor.js";
import { tex } from "../figures/math.js";
import { tween } from "../figures/motion.js";
import type { SlideSpec } from "../deck/types.js";
import { breakpoints, greville, knotRuns } from "../kernel/index.js";
import { EXAMPLES } from "./08-knot-vector.js";
import { columns, knotVectorLink, para, reveal } from "./layout.js";

const DEFAULT: KnotVectorValue = { knots: [0, 0, 0, 2, 4, 4, 4], degree: 3 };

export const generalCase: SlideSpec = {
  title: "The General Case",
  pages: "15",
  steps: ["The first window", "The window slides", "What the averages say"],
  build(root, ctx) {
    const { text, figure } = columns(root, "even");
    root.classList.add("dense");
    para(
      text,
      "We pick the knot vector $O = [0,0,0,2,4,4,4]$. We define $Gr(O)$ to be the averages of $D$ consecutive knots in the knot vector:",
    );
    para(text, "$\\xi_i = \\dfrac{\\beta_i + \\beta_{i+1} + \\ldots + \\beta_{i+D-1}}{D}$", 0, "div").classList.add(
      "display-math",
    );
    const result = para(text, "", 2);
    const claims = document.createElement("ul");
    claims.dataset.from = "3";
    text.append(claims);
    para(
      text,
      "Corrected: the lecture names this knot vector A and writes Gr(A); it is O, the knot vector of the examples.",
      3,
    ).classList.add("correction");

    let value: KnotVectorValue = DEFAULT;
    let step = 0;
    const editor = knotEditor({
      initial: DEFAULT,
      examples: EXAMPLES.filter((e) => e.name !== "D (as printed)"),
      onChange(v) {
        value = v;
        draw(0);
        ctx.stateChanged();
      },
    });
    figure.append(editor.element);
    const f = frame(figure, {
      width: 620,
      height: 330,
      x: [0, 4],
      y: [0, 1],
      label: "",
      layers: ["boxes", "windows", "line"],
      margin: { top: 10, right: 30, bottom: 10, left: 30 },
    });

    function draw(ms: number): void {
      const { knots, degree } = value;
      const m = knots.length;
      const xi = greville(knots, degree);
      const a = knots[0]!;
      const b = knots[m - 1]!;
      f.x.domain([a, b]);
      const boxW = Math.min(52, 560 / m);
      const left = 310 - (boxW * m) / 2;
      const boxes = knots.map((k, i) => ({ k, i, x: left + i * boxW }));
      const g = f
        .layer("boxes")
        .selectAll<SVGGElement, (typeof boxes)[number]>("g.knot-box")
        .data(boxes)
        .join((e) => {
          const gg = e.append("g").attr("class", "knot-box");
          gg.append("rect");
          gg.append("text").attr("text-anchor", "middle");
          return gg;
        });
      g.select("rect")
        .attr("x", (d) => r2(d.x + 2))
        .attr("y", 10)
        .attr("width", r2(boxW - 4))
        .attr("height", 34)
        .attr("rx", 5);
      g.select("text")
        .attr("x", (d) => r2(d.x + boxW / 2))
        .attr("y", 33)
        .text((d) => formatFraction(d.k));
      // The number line.
      const yLine = 270;
      const line = f.layer("line");
      line
        .selectAll("line.axis")
        .data([0])
        .join("line")
        .attr("class", "axis knot-axis-line")
        .attr("x1", f.x(a))
        .attr("x2", f.x(b))
        .attr("y1", yLine)
        .attr("y2", yLine);
      line
        .selectAll<SVGTextElement, number>("text.tick")
        .data(knotRuns(knots).map((r) => r.value))
        .join("text")
        .attr("class", "tick knot-value")
        .attr("text-anchor", "middle")
        .attr("x", (v) => r2(f.x(v)))
        .attr("y", yLine + 40)
        .text((v) => formatFraction(v));
      // One window per Greville abscissa: a bracket over D knots, and a drop to xi on the line.
      const count = step === 0 ? 0 : step === 1 ? 1 : xi.length;
      const windows = xi.slice(0, count).map((x, i) => ({ x, i, x0: left + i * boxW, x1: left + (i + degree) * boxW }));
      const w = f
        .layer("windows")
        .selectAll<SVGGElement, (typeof windows)[number]>("g.window")
        .data(windows, (d) => String(d.i))
        .join((e) => {
          const gg = e.append("g").attr("class", "window");
          gg.append("path").attr("class", "bracket");
          gg.append("line").attr("class", "drop");
          gg.append("circle").attr("r", 6);
          gg.append("text").attr("class", "xi-label").attr("text-anchor", "middle");
          return gg;
        });
      w.select("path")
        .attr("d", (d) => `M${r2(d.x0 + 3)},52 l0,8 L${r2(d.x1 - 3)},60 l0,-8`)
        .attr("transform", (d) => `translate(0, ${(d.i % 3) * 6})`);
      w.select("line")
        .attr("x1", (d) => r2((d.x0 + d.x1) / 2))
        .attr("y1", (d) => 62 + (d.i % 3) * 6)
        .attr("x2", (d) => r2(f.x(d.x)))
        .attr("y2", yLine);
      w.select("circle")
        .attr("cx", (d) => r2(f.x(d.x)))
        .attr("cy", yLine);
      w.select("text")
        .attr("x", (d) => r2(f.x(d.x)))
        .attr("y", (d) => yLine - 14 - (d.i % 2) * 16)
        .text((d) => `ξ${sub(d.i + 1)}=${formatFraction(d.x)}`);
      // Sliding: the windows after the first appear one after another (at once when jumping).
      if (ms > 0) w.filter((d) => d.i > 0).attr("opacity", 0);
      tween(w, ms, { opacity: () => 1 }, (_d, i) => i * 350);
      result.innerHTML = `Thus ${tex(`Gr = \\{${xi.map(fractionTex).join(", ")}\\}`)}.`;
      const multD = breakpoints(knots, degree)
        .filter((bp) => bp.multiplicity === degree)
        .map((bp) => bp.value);
      const s = [0, 0, 0, 1, 1, 1];
      claims.innerHTML = [
        `${tex(`|Gr| = ${xi.length} = m - D + 1 = ${m} - ${degree} + 1`)}.`,
        `The first and last knots, ${formatFraction(a)} and ${formatFraction(b)}, are in Gr${multD.length > 0 ? `; so is every knot of multiplicity D, here ${multD.map(formatFraction).join(", ")}` : "; in fact any knot of multiplicity D is"}.`,
        `${tex(
          `Gr([0,0,0,1,1,1]) = \\{${greville(s, 3)
            .map((v) => fractionTex(v))
            .join(", ")}\\}`,
        )}.`,
      ]
        .map((c) => `<li>${c}</li>`)
        .join("");
      f.describe(
        `The knot vector [${knots.join(", ")}] of degree ${degree}; ${count} of its ${xi.length} windows of ${degree} knots dropped onto the line: ${xi.slice(0, count).map(formatFraction).join(", ")}.`,
      );
    }

    return {
      show(k, animate) {
        step = k;
        reveal(root, k);
        draw(animate ? ctx.duration() : 0);
      },
      ...knotVectorLink(editor, DEFAULT),
    };
  },
};
