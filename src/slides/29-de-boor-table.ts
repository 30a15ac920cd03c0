import { defineSlide } from "../deck/slide.js";
import type { Selection } from "d3-selection";
import { snapValue } from "../figures/constrain.js";
import { fixed, formatFraction } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
import { functionFigure } from "../figures/functionFigure.js";
import { groups } from "../figures/groups.js";
import { keepPlaced, placeLabel } from "../figures/labelSpot.js";
import { sub, sup } from "../figures/knotAxis.js";
import { parameterMarker } from "../figures/parameterMarker.js";
import { overGreville } from "../figures/xy.js";
import { deBoorTable, evaluate, type DeBoorCell, type DeBoorTable } from "../kernel/index.js";
import { agreement, B, B_VALUES, functionSpline, parameterState } from "../lecture/index.js";
import { block, para } from "./layout.js";

/** The lecture's example of Evaluation: B = [0,0,0,1,2,2,4,4,4] with its seven control values. */
const spline = functionSpline(B, B_VALUES);
/** One step per insertion of t, each filling one column of the table: at most D of them. */
const INSERTIONS = ["Insert t once: column 1", "Insert t again: column 2", "Insert t a third time: column 3"] as const;
const READ = "f(t): the tip of the triangle";
const ORDINAL = ["first", "second", "third"];

/** A cell's name: p with its index (from 1) and, after r insertions, r above it (p₅¹); column 0 is p₅. */
const nameOf = (c: DeBoorCell): string => `p${sub(c.index + 1)}${c.column === 0 ? "" : sup(c.column)}`;
const cellKey = (c: DeBoorCell): string => `${c.column}:${c.row}`;

export const deBoorTableSlide = defineSlide({
  title: "de Boor's Triangular Table",
  pages: "",
  part: "Beyond the lecture",
  notes: `
    The page "Evaluation" as a table, as C.K. Shene's notes draw it: the cubic on B = [0,0,0,1,2,2,4,4,4],
    $t$ starts at 3. Column 0 holds the $D + 1$ points that play a role; each insertion of $t$ makes the next
    column, one point shorter. The last column is one point: $f(t)$.

    Steps: at the start column 0 is filled with $p_4$ to $p_7$. "Insert t once: column 1" fills $p_5^1, p_6^1,
    p_7^1$; "Insert t again: column 2" and "Insert t a third time: column 3" the next two. "f(t): the tip of the
    triangle" reads $p_7^3 = 1.808 = f(3)$. Point at a cell (or Tab to it): its point lights on the figure, and
    the other way round. Drag $t$ and the table is built again.

    Ask the room: why does every column have one point fewer? Answer: an insertion changes only the points
    between two old ones that straddle $t$; a point of the next column needs two neighbours of this one.

    Misconception: the table is not a second algorithm. Its cells are the new points of the insertions of
    "Evaluation"; where $t$ is already a knot (try 2) fewer insertions are needed.
  `,
  steps: [...INSERTIONS, READ],
  state: {
    t: parameterState(spline, 3),
  },
  layout: { columns: "even", dense: true },
  build({ text, figure, setAndReplay, linkTo }) {
    const intro = para(
      text,
      " as a table. Column 0: the control points that play a role. Each insertion of $t$ fills the next " +
        "column, each point from two of the column before, with the insertion's weight $a$:",
    );
    // The page by its title, as a link: a slide's number changes when slides come in before it.
    const evaluation = document.createElement("a");
    evaluation.href = linkTo("Evaluation");
    evaluation.textContent = "Evaluation";
    intro.prepend("The insertions of ", evaluation);
    para(text, "$p_i^r = (1 - a)\\, p_{i-1}^{r-1} + a\\, p_i^{r-1}$");
    const table = block(text, "table", { className: "de-boor-table" });
    const how = para(text, "", { className: "caption" });
    how.classList.add("de-boor-how");
    how.setAttribute("role", "status");
    para(text, "Point at a cell or a point, or Tab to it: the other lights up.", { className: "caption" });

    const margin = { top: 14, right: 16, bottom: 50, left: 40 };
    const fig = functionFigure(figure, {
      width: 640,
      height: 400,
      yDomain: [-0.8, 3.5],
      breakLabels: false,
      margin,
      readonly: true,
      layers: ["history", "edge", "cells", "marker"],
    });
    const f = fig.frame;
    const message = block(figure, "p", { className: "state-message", role: "status" });
    const status = para(figure, "", { className: "caption" });
    status.classList.add("de-boor-status");
    const marker = parameterMarker(f.layer("marker"), {
      x: f.x,
      baseline: f.height - margin.bottom,
      top: 14,
      snap: (v) => snapValue(v, 0.05),
      onMove(t) {
        message.textContent = setAndReplay({ t }) ?? "";
      },
    });

    /** The cell pointed at or focused (transient: a link does not keep it). */
    let lit: string | null = null;
    let run: DeBoorTable | null = null;
    let shown = 0;
    let says = "";
    const cells = new Map<string, HTMLTableCellElement>();

    /** What the line under the table says about a cell. */
    function made(c: DeBoorCell): string {
      if (c.from === null)
        return `${nameOf(c)} = ${fixed(c.point[0]!)}: a control point of B, over ξ${sub(c.index + 1)}.`;
      const before = run!.columns[c.column - 1]!;
      const [l, r] = [before[c.from.left]!, before[c.from.right]!];
      const a = c.from.weight;
      return (
        `${nameOf(c)} = ${formatFraction(1 - a)}·${nameOf(l)} + ${formatFraction(a)}·${nameOf(r)} = ` +
        `${fixed(c.point[0]!)}, over ${formatFraction(c.abscissa)}.`
      );
    }

    function light(key: string | null): void {
      lit = key;
      const cell = run?.columns.flat().find((c) => cellKey(c) === key && c.column <= shown);
      // Its two parents in the column before: marked too, and on the figure the edge between them, which
      // the point lies on (its abscissa is the same combination of theirs).
      const parents =
        cell?.from == null ? [] : [cell.from.left, cell.from.right].map((row) => run!.columns[cell.column - 1]![row]!);
      const parentKeys = new Set(parents.map(cellKey));
      for (const [k, td] of cells) {
        td.classList.toggle("lit", k === key);
        td.classList.toggle("parent", parentKeys.has(k));
      }
      f.layer("cells")
        .selectAll<SVGGElement, DeBoorCell>("g.cell-point")
        .classed("lit", (c) => cellKey(c) === key)
        .classed("parent", (c) => parentKeys.has(cellKey(c)));
      f.layer("edge")
        .selectAll("line")
        .data(parents.length === 2 ? [parents] : [])
        .join("line")
        .attr("class", "parent-edge")
        .attr("x1", ([a]) => r2(f.x(a!.abscissa)))
        .attr("y1", ([a]) => r2(f.y(a!.point[0]!)))
        .attr("x2", ([, b]) => r2(f.x(b!.abscissa)))
        .attr("y2", ([, b]) => r2(f.y(b!.point[0]!)));
      how.textContent = cell === undefined ? says : made(cell);
    }

    /**
     * Where a point's name would best go. The points of the columns after the first lie close together, round
     * the curve: column 1's names below them, the later columns' above, so that neighbouring columns' names do
     * not meet. A point of column 0 (a control point) is named away from its neighbours in the column: above a
     * peak, below a valley.
     */
    function above(c: DeBoorCell): boolean {
      if (c.column > 0) return c.column > 1;
      const column = run!.columns[0]!;
      const near = [column[c.row - 1], column[c.row + 1]].filter((n) => n !== undefined);
      return near.length === 0 || c.point[0]! >= near.reduce((s, n) => s + n.point[0]!, 0) / near.length;
    }

    /**
     * The names on the figure: every point of the table so far, as the table and the text name them. The
     * newest column's are placed first, where they like best; each earlier column's then keeps clear of them.
     */
    function labels(texts: Selection<SVGTextElement, DeBoorCell, SVGGElement, unknown>): void {
      texts.text(nameOf);
      const order: { text: SVGTextElement; c: DeBoorCell }[] = [];
      texts.each(function (c) {
        order.push({ text: this, c });
      });
      order.sort((a, b) => b.c.column - a.c.column);
      const placed = new Set<SVGTextElement>();
      keepPlaced(f.svg.node(), "de-boor-cells", () => {
        placed.clear();
        for (const { text, c } of order) {
          placeLabel(text, [f.x(c.abscissa), f.y(c.point[0]!)], {
            prefer: [0, above(c) ? -1 : 1],
            // Clear of the dot (radius 7, the tip's 9) by a few units.
            clear: 12,
            // Names not placed yet are not in the way: where they were before does not matter.
            skip: (t) => t.classList.contains("cell-label") && !placed.has(t),
            // The points lie close together: each name nearer its own dot than any other.
            ownNearest: true,
          });
          placed.add(text);
        }
      });
    }

    /** The table, as Shene draws it: column r stands r half-rows lower, each cell between its two parents. */
    function buildTable(t: DeBoorTable): void {
      cells.clear();
      table.replaceChildren();
      const n0 = t.columns[0]!.length;
      const caption = document.createElement("caption");
      caption.className = "visually-hidden";
      caption.textContent = `de Boor's table at t = ${formatFraction(t.t)}`;
      const head = document.createElement("tr");
      t.columns.forEach((_c, r) => {
        const th = document.createElement("th");
        th.scope = "col";
        th.textContent = r === 0 ? "points" : `insertion ${r}`;
        head.append(th);
      });
      const body = document.createElement("tbody");
      const rows = Array.from({ length: 2 * n0 }, () => document.createElement("tr"));
      const gap = (row: number, span: number) => {
        const td = document.createElement("td");
        td.className = "gap";
        td.rowSpan = span;
        rows[row]!.append(td);
      };
      t.columns.forEach((column, r) => {
        if (r > 0) gap(0, r);
        column.forEach((c, j) => {
          const td = document.createElement("td");
          td.className = "cell";
          td.rowSpan = 2;
          td.dataset.cell = cellKey(c);
          td.addEventListener("mouseenter", () => light(cellKey(c)));
          td.addEventListener("focus", () => light(cellKey(c)));
          td.addEventListener("mouseleave", () => light(null));
          td.addEventListener("blur", () => light(null));
          rows[r + 2 * j]!.append(td);
          cells.set(cellKey(c), td);
        });
        if (r > 0) gap(2 * n0 - r, r);
      });
      const thead = document.createElement("thead");
      thead.append(head);
      body.append(...rows);
      table.append(caption, thead, body);
    }

    let builtFor: number | null = null;
    return ({ t }, step) => {
      run = deBoorTable(spline, t);
      if (builtFor !== t) {
        buildTable(run);
        builtFor = t;
        lit = null;
      }
      const needed = run.columns.length - 1;
      const reached = INSERTIONS.filter((name) => step.from(name)).length;
      const now = INSERTIONS.findIndex((name) => step.is(name));
      shown = Math.min(reached, needed);
      const reading = step.from(READ);
      // The cells filled so far: each its name and value, and focusable; the others wait, empty.
      for (const c of run.columns.flat()) {
        const td = cells.get(cellKey(c))!;
        const filled = c.column <= shown;
        td.textContent = filled ? `${nameOf(c)} = ${fixed(c.point[0]!)}` : "";
        td.classList.toggle("newest", filled && c.column === shown && shown > 0);
        td.classList.toggle("tip", filled && reading && c.column === needed);
        if (filled) {
          td.tabIndex = 0;
          td.setAttribute("aria-label", `${nameOf(c)} = ${fixed(c.point[0]!)}`);
        } else {
          td.removeAttribute("tabindex");
          td.removeAttribute("aria-label");
        }
      }

      // The figure: f, the polygon of B, the polygons of the insertions so far, and the table's points.
      fig.draw(spline);
      marker.draw(t);
      const polygons = run.evaluation.steps.slice(0, shown).map((s, i) => ({ i, points: overGreville(s.spline) }));
      f.layer("history")
        .selectAll<SVGPolylineElement, (typeof polygons)[number]>("polyline")
        .data(polygons)
        .join("polyline")
        .attr("class", "history-polygon")
        .attr("points", (h) => h.points.map((p) => `${r2(f.x(p[0]))},${r2(f.y(p[1]))}`).join(" "));
      const shownCells = run.columns.slice(0, shown + 1).flat();
      const points = groups(
        f.layer("cells"),
        "cell-point",
        shownCells,
        (g) => {
          // Pointed at (the point, or the larger unseen circle a finger can hit) or focused, it lights its cell.
          g.on("mouseenter", (_e, c) => light(cellKey(c))).on("mouseleave", () => light(null));
          g.append("circle").attr("class", "cell-hit").attr("aria-hidden", "true");
          g.append("circle")
            .attr("class", "cell-dot")
            .attr("tabindex", 0)
            .attr("role", "button")
            .on("focus", (_e, c) => light(cellKey(c)))
            .on("blur", () => light(null));
          g.append("text").attr("class", "point-label cell-label");
        },
        cellKey,
      );
      f.svg.attr("role", "group");
      points.attr("class", (c) =>
        ["cell-point", `column-${c.column}`, c.column === shown && shown > 0 ? "newest" : ""]
          .concat(reading && c.column === needed ? ["value"] : [])
          .join(" ")
          .trim(),
      );
      // A group is kept by its place in the table ("column:row"), which another t fills with another cell:
      // `select` hands each child the group's cell now (selectAll would leave it the one it was made with).
      for (const circle of ["circle.cell-hit", "circle.cell-dot"])
        points
          .select<SVGCircleElement>(circle)
          .attr("cx", (c) => r2(f.x(c.abscissa)))
          .attr("cy", (c) => r2(f.y(c.point[0]!)));
      points
        .select("circle.cell-dot")
        .attr("r", (c) => (reading && c.column === needed ? 9 : 7))
        .attr("aria-label", (c) => `${nameOf(c)} = ${fixed(c.point[0]!)}, over ${formatFraction(c.abscissa)}`);

      const s = run.multiplicityBefore;
      const tip = run.columns[needed]![0]!;
      if (step.index === 0) {
        says =
          s === spline.degree
            ? `t = ${formatFraction(t)} occurs ${s} times in B: f(t) is the control point ${nameOf(tip)}, ` +
              "and the table is that one cell."
            : `t = ${formatFraction(t)}: the ${run.columns[0]!.length} points ` +
              `${run.columns[0]!.map(nameOf).join(", ")} play a role. They are column 0.`;
      } else if (now >= 0) {
        says =
          now < needed
            ? `The ${ORDINAL[now]} insertion of t makes ${run.columns[now + 1]!.map(nameOf).join(", ")}: ` +
              "each from its two neighbours in the column before."
            : `No ${ORDINAL[now]} insertion: t now occurs ${spline.degree} times, so the table has ` +
              `${needed + 1} column${needed === 0 ? "" : "s"}.`;
      } else {
        const gap = Math.abs(tip.point[0]! - evaluate(spline, t)[0]!);
        says =
          `The last column is one point: f(${formatFraction(t)}) = ${nameOf(tip)} = ${fixed(tip.point[0]!)}; ` +
          `evaluating f directly gives ${fixed(evaluate(spline, t)[0]!)}: ${agreement(gap)}.`;
      }
      status.textContent =
        `t = ${formatFraction(t)} occurs ${s === 0 ? "nowhere" : `${s} time${s === 1 ? "" : "s"}`} in ` +
        `B = [${B.knots.join(",")}]: ${needed} insertion${needed === 1 ? "" : "s"}, ` +
        `${needed + 1} column${needed === 0 ? "" : "s"}. Drag t.`;
      labels(points.select<SVGTextElement>("text"));
      light(lit !== null && cells.has(lit) ? lit : null);
      f.describe(`The graph of f on B with the points of de Boor's table at t = ${formatFraction(t)}. ${says}`);
    };
  },
});
