import { defineSlide } from "../deck/slide.js";
import { formatFraction, fractionTex } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
import { groups } from "../figures/groups.js";
import { knotFrame } from "../figures/knotFrame.js";
import { sub } from "../figures/knotAxis.js";
import { knotField } from "../figures/knotField.js";
import { tex } from "../figures/math.js";
import { tween } from "../figures/motion.js";
import { breakpoints, greville, knotRuns } from "../kernel/index.js";
import { O, S, VALID_EXAMPLES, knotState } from "../lecture/index.js";
import { block, para } from "./layout.js";

/** The label of ξᵢ₊₁ (the lecture counts from 1). */
const xiText = (i: number, x: number) => `ξ${sub(i + 1)}=${formatFraction(x)}`;

/**
 * A row for each label (0, 1, 2) so that labels centred at x (pixels) do not overlap in a row:
 * each takes the first row whose last label ends before it begins. The widths are estimated for
 * the largest labels the figure shows (a phone's, 22 units to the em), so every size fits.
 */
function labelRows(labels: readonly { x: number; text: string }[]): number[] {
  const em = 22;
  const ends: number[] = [];
  return labels.map(({ x, text }) => {
    const half = (text.length * 0.62 * em) / 2 + 4;
    let row = ends.findIndex((end) => end <= x - half);
    if (row < 0) row = Math.min(ends.length, 2);
    ends[row] = x + half;
    return row;
  });
}

export const generalCase = defineSlide({
  title: "The General Case",
  pages: "15",
  notes: `
    The Greville abscissae of any knot vector: averages of $D$ consecutive knots. The boxes are the knots of O =
    [0,0,0,2,4,4,4]; each bracket is a window of $D = 3$ of them, dropped onto the number line at its average.

    Steps: "The first window": $\\xi_1 = (0+0+0)/3 = 0$. "The window slides": one window after another, and $Gr
    = \\{0, 2/3, 2, 10/3, 4\\}$. "What the averages say": $|Gr| = 5 = m - D + 1$; the first and last knots are
    in $Gr$, and so is any knot of multiplicity $D$; $Gr([0,0,0,1,1,1]) = \\{0, 1/3, 2/3, 1\\}$, the Bézier
    points of "Greville Abscissa".

    Ask the room: 2 is in $Gr(O)$; is that because 2 is a knot? Answer: no, it is the average $(0 + 2 + 4)/3$,
    which happens to equal a knot. Pick A in the field: 2 occurs twice there, yet
    $Gr(A) = \\{0, 2/3, 4/3, 8/3, 10/3, 4\\}$ has no 2. Only a knot of multiplicity $D$ is certain to
    appear.

    Erratum on the slide: the lecture calls this knot vector A and writes $Gr(A)$; it is O, the knot vector of
    the examples.
  `,
  steps: ["The first window", "The window slides", "What the averages say"],
  state: { knots: knotState(O) },
  layout: { columns: "even", dense: true },
  build({ text, figure, set }) {
    para(
      text,
      "We pick the knot vector $O = [0,0,0,2,4,4,4]$. We define $Gr(O)$ to be the averages of $D$ consecutive " +
        "knots in the knot vector:",
    );
    para(text, "$\\xi_i = \\dfrac{\\beta_i + \\beta_{i+1} + \\ldots + \\beta_{i+D-1}}{D}$", {
      tag: "div",
      className: "display-math",
    });
    const result = para(text, "", "The window slides");
    const claims = block(text, "ul", { from: "What the averages say" });

    const field = knotField(figure, { examples: VALID_EXAMPLES, input: (knots) => set({ knots }) });
    const f = knotFrame(figure, { height: 330, layers: ["boxes", "windows", "line"] });
    // Under the figure, where there is room: the text column holds the lecture's words.
    para(
      figure,
      "Corrected: the lecture names this knot vector A and writes Gr(A); it is O, the knot vector of the examples.",
      { from: "What the averages say", className: "correction" },
    );
    const bezier = greville(S.knots, S.degree);

    return (state, step, how) => {
      field.show(state.knots, how.cause === "load");
      const { knots, degree } = state.knots;
      const m = knots.length;
      const xi = greville(knots, degree);
      const a = knots[0]!;
      const b = knots[m - 1]!;
      f.x.domain([a, b]);
      const boxW = Math.min(64, 560 / m);
      const left = 310 - (boxW * m) / 2;
      const boxes = knots.map((k, i) => ({ k, i, x: left + i * boxW }));
      const g = groups(f.layer("boxes"), "knot-box", boxes, (box) => {
        box.append("rect");
        box.append("text").attr("text-anchor", "middle");
      });
      g.select("rect")
        .attr("x", (d) => r2(d.x + 2))
        .attr("y", 10)
        .attr("width", r2(boxW - 4))
        .attr("height", 40)
        .attr("rx", 5);
      g.select("text")
        .attr("x", (d) => r2(d.x + boxW / 2))
        .attr("y", 30)
        .attr("dominant-baseline", "central")
        .text((d) => formatFraction(d.k));
      // The number line, its knot values under it, and a row (or more) of ξ labels under those.
      const yLine = 206;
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
        .attr("y", yLine)
        .attr("dy", "1.4em")
        .text((v) => formatFraction(v));
      // One window per Greville abscissa: a bracket over D knots, and a drop to xi on the line.
      const count = step.from("The window slides") ? xi.length : step.from("The first window") ? 1 : 0;
      const rows = labelRows(xi.map((x, i) => ({ x: f.x(x), text: xiText(i, x) })));
      const windows = xi.slice(0, count).map((x, i) => ({
        x,
        i,
        row: rows[i]!,
        x0: left + i * boxW,
        x1: left + (i + degree) * boxW,
      }));
      const w = groups(
        f.layer("windows"),
        "window",
        windows,
        (win) => {
          win.append("path").attr("class", "bracket");
          win.append("line").attr("class", "drop");
          win.append("circle").attr("r", 6);
          win.append("text").attr("class", "xi-label").attr("text-anchor", "middle");
        },
        (d) => String(d.i),
      );
      w.select("path")
        .attr("d", (d) => `M${r2(d.x0 + 3)},58 l0,8 L${r2(d.x1 - 3)},66 l0,-8`)
        .attr("transform", (d) => `translate(0, ${(d.i % 3) * 6})`);
      w.select("line")
        .attr("x1", (d) => r2((d.x0 + d.x1) / 2))
        .attr("y1", (d) => 68 + (d.i % 3) * 6)
        .attr("x2", (d) => r2(f.x(d.x)))
        .attr("y2", yLine);
      w.select("circle")
        .attr("cx", (d) => r2(f.x(d.x)))
        .attr("cy", yLine);
      w.select("text")
        .attr("x", (d) => r2(f.x(d.x)))
        .attr("y", yLine)
        .attr("dy", (d) => `${2.8 + 1.25 * d.row}em`)
        .text((d) => xiText(d.i, d.x));
      // Sliding: the windows after the first appear one after another (at once when jumping).
      if (how.ms > 0) w.filter((d) => d.i > 0).attr("opacity", 0);
      tween(w, how.ms, { opacity: () => 1 }, (_d, i) => i * 350);
      result.innerHTML = `Thus ${tex(`Gr = \\{${xi.map(fractionTex).join(", ")}\\}`)}.`;
      const multD = breakpoints(knots, degree)
        .filter((bp) => bp.multiplicity === degree)
        .map((bp) => bp.value);
      const ends = `The first and last knots, ${formatFraction(a)} and ${formatFraction(b)}, are in Gr`;
      const interior =
        multD.length > 0
          ? `; so is every knot of multiplicity D, here ${multD.map(formatFraction).join(", ")}`
          : "; in fact any knot of multiplicity D is";
      claims.innerHTML = [
        `${tex(`|Gr| = ${xi.length} = m - D + 1 = ${m} - ${degree} + 1`)}.`,
        `${ends}${interior}.`,
        `${tex(`Gr([${S.knots.join(",")}]) = \\{${bezier.map(fractionTex).join(", ")}\\}`)}.`,
      ]
        .map((c) => `<li>${c}</li>`)
        .join("");
      const dropped = xi.slice(0, count).map(formatFraction).join(", ");
      f.describe(
        `The knot vector [${knots.map(formatFraction).join(", ")}] of degree ${degree}; ${count} of its ` +
          `${xi.length} windows of ${degree} knots dropped onto the line: ${dropped}.`,
      );
    };
  },
});
