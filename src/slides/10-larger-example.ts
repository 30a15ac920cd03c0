import { functionFigure } from "../figures/functionFigure.js";
import { formatFraction } from "../figures/fraction.js";
import { frame, r2 } from "../figures/frame.js";
import { insertField } from "../figures/insertField.js";
import { knotAxis } from "../figures/knotAxis.js";
import type { SlideSpec } from "../deck/types.js";
import { SplineError, dimension, evaluateMany, insertKnot, type Spline } from "../kernel/index.js";
import { columns, linkNumber, para, reveal, toolbar } from "./layout.js";

const O = [0, 0, 0, 2, 4, 4, 4];
const VALUES = [0.5, 2.6, 0.8, 2.9, 1.3];
/** The lecture's chain: O, then A = O + 2, then B = A + 1. */
const LECTURE = [2, 1];

export const largerExample: SlideSpec = {
  title: "Pictorially, a larger example",
  pages: "10",
  steps: ["Insert 2: O becomes A", "Insert 1: A becomes B", "dim V = length − D + 1"],
  build(root, ctx) {
    const { text, figure } = columns(root, "even");
    root.classList.add("dense");
    para(
      text,
      "Start from $V(O)$, $O = [0,0,0,2,4,4,4]$, and a function in it. Insert knots one at a time; click the knot axis to insert one where you like.",
    );
    const table = document.createElement("table");
    table.className = "insert-table";
    text.append(table);
    para(
      text,
      "Each insertion adds exactly one control point, and the function stays the same: the same function, now written in a space with one more dimension.",
      1,
    );
    para(
      text,
      "Thus by an insertion of a knot, the dimension increases by exactly 1. It is easy to show now that $\\dim V(A) = \\mathrm{length}(A) - D + 1$.",
      3,
    );
    const message = para(text, "", 0);
    message.classList.add("knot-message");
    message.setAttribute("role", "status");

    let mine: number[] = [];
    let step = 0;
    const base: Spline = { degree: 3, knots: O, points: VALUES.map((v) => [v]) };
    /** The chain of splines on screen: O, the lecture's insertions up to this step, then the reader's. */
    const inserted = () => [...LECTURE.slice(0, Math.min(step, 2)), ...mine];
    /** Insertions that cannot be made (a knot already D times) are left out, and said so. */
    const chain = (): Spline[] => {
      const splines = [base];
      for (const t of inserted()) {
        try {
          splines.push(insertKnot(splines[splines.length - 1]!, t).spline);
        } catch {
          splines.push(splines[splines.length - 1]!);
        }
      }
      return splines;
    };
    const fig = functionFigure(figure, {
      width: 620,
      height: 320,
      yDomain: [-0.5, 3.5],
      readonly: true,
      onChange: () => {},
    });
    const ghost = fig.frame.layer("graph").insert("path", ":first-child").attr("class", "ghost-graph");
    const axisFrame = frame(figure, {
      width: 620,
      height: 70,
      x: [0, 4],
      y: [0, 1],
      label: "The knot axis: click it to insert a knot",
      layers: ["axis"],
      margin: { top: 8, right: 16, bottom: 8, left: 40 },
    });
    const axis = knotAxis(axisFrame.layer("axis"), {
      x: axisFrame.x,
      baseline: 44,
      onPick: (t) => insert(Math.round(t * 20) / 20),
    });
    axisFrame.svg.classed("pickable", true);
    const tools = toolbar(figure, [["Reset", () => ((mine = []), draw(), ctx.stateChanged()), "Back to O"]]);
    insertField(tools, (t) => (insert(t), null));

    function insert(t: number): void {
      const last = chain()[chain().length - 1]!;
      try {
        insertKnot(last, t);
      } catch (e) {
        message.textContent = e instanceof SplineError ? e.message : String(e);
        return;
      }
      message.textContent = "";
      mine = [...mine, t];
      draw();
      ctx.stateChanged();
    }

    function draw(): void {
      const splines = chain();
      const current = splines[splines.length - 1]!;
      fig.draw(current);
      axisFrame.x.domain([0, 4]);
      axis.draw(current.knots, current.degree);
      const ts = Array.from({ length: 161 }, (_, i) => (4 * i) / 160);
      const before = evaluateMany(base, ts);
      const after = evaluateMany(current, ts);
      let gap = 0;
      ts.forEach((_, i) => (gap = Math.max(gap, Math.abs(after[i]! - before[i]!))));
      ghost.attr(
        "d",
        ts.map((t, i) => `${i === 0 ? "M" : "L"}${r2(fig.frame.x(t))},${r2(fig.frame.y(before[i]!))}`).join(""),
      );
      const rows = splines.map((s, i) => {
        const t = i === 0 ? "" : formatFraction(inserted()[i - 1]!);
        const skipped = i > 0 && s === splines[i - 1];
        const name = i === 0 ? "O" : i === 1 && step >= 1 ? "A" : i === 2 && step >= 2 ? "B" : "";
        return `<tr class="${i === splines.length - 1 && i > 0 ? "new" : ""}"><td>${name}</td><td>${t === "" ? "" : skipped ? `${t}: already 3 times, left out` : `+ ${t}`}</td><td class="knots">[${s.knots.map(formatFraction).join(",")}]</td><td>${s.knots.length}</td><td>${dimension(s.knots, s.degree)}</td></tr>`;
      });
      table.innerHTML = `<thead><tr><th scope="col"></th><th scope="col">inserted</th><th scope="col">knot vector</th><th scope="col">length</th><th scope="col">dim V</th></tr></thead><tbody>${rows.join("")}</tbody>`;
      fig.frame.describe(
        `A cubic spline function after ${splines.length - 1} insertion${splines.length === 2 ? "" : "s"}: knot vector [${current.knots.map(formatFraction).join(", ")}], ${current.points.length} control values; it differs from the first by at most ${gap.toExponential(1)}.`,
      );
    }

    return {
      show(k) {
        step = k;
        reveal(root, k);
        draw();
      },
      state: () => (mine.length === 0 ? {} : { ins: mine.join(",") }),
      restore(params) {
        const ins = params.get("ins");
        const ts = ins === null ? [] : ins.split(",").map(linkNumber);
        if (ts.some((t) => t === null || t <= 0 || t >= 4))
          return "The inserted knots in this link could not be read (numbers strictly between 0 and 4); the slide keeps its own.";
        // Knots that cannot be inserted (already 3 times) are shown as left out, in the table.
        mine = ts as number[];
        return null;
      },
    };
  },
};
