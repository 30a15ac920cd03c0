import { formatFraction } from "./fraction.js";
import { frame, r2, type Frame } from "./frame.js";
import { knotAxis, sub } from "./knotAxis.js";
import { keepPlaced, textWidth } from "./labelSpot.js";

export interface InsertionAxisOptions {
  /** The figure's width in its own units (its height is fixed: the knots and two rows of labels). */
  width: number;
  /** The parameter's domain. */
  x: [number, number];
  /** Left and right margins, to line the axis up with a figure above it (default 40 and 16). */
  left?: number;
  right?: number;
  /** What the figure is, for a screen reader (its text alternative until the slide describes it). */
  label: string;
  /** Clicking the axis picks this parameter (for inserting a knot there). */
  onPick?(t: number): void;
}

/** What one draw shows: the knots, the abscissae before the insertion and, once asked, those after it. */
export interface InsertionAxisDraw {
  knots: readonly number[];
  degree: number;
  /** Gr of the old knot vector, labelled ξ₁ = ..., ξ₂ = ... on the first row. */
  before: readonly number[];
  /** Gr of the new knot vector, labelled η₁ = ... on the second row; null for none yet. */
  after: readonly number[] | null;
}

export interface InsertionAxis {
  frame: Frame;
  draw(d: InsertionAxisDraw): void;
}

/** The height of the figure in its units: the knot stacks above the line, two rows of labels under it. */
const HEIGHT = 112;
const BASELINE = 46;

/**
 * A knot axis for one knot insertion: each knot as a stack of dots, and under the line the Greville
 * abscissae, those of the old knot vector (ξᵢ) on one row and those of the new one (ηᵢ) on the
 * row below, each label under its own abscissa with its exact value. The rows are placed in em, so
 * labels do not collide at any label size.
 */
export function insertionAxis(parent: HTMLElement, o: InsertionAxisOptions): InsertionAxis {
  const f = frame(parent, {
    width: o.width,
    height: HEIGHT,
    x: o.x,
    y: [0, 1],
    label: o.label,
    layers: ["axis", "rows"],
    margin: { top: 8, right: o.right ?? 16, bottom: 8, left: o.left ?? 40 },
  });
  const axis = knotAxis(f.layer("axis"), {
    x: f.x,
    baseline: BASELINE,
    values: false,
    ...(o.onPick === undefined ? {} : { onPick: (t: number) => o.onPick?.(t) }),
  });
  const rows = f.layer("rows");
  /**
   * One row's labels, kept apart: where two would touch, the row shows the names only (the values
   * are in the slide's text), and labels still too close move apart along the row, left to right
   * and then back from the right end.
   */
  function spread(nodes: SVGTextElement[], row: readonly { x: number; name: string }[]): void {
    const measure = () => nodes.map((t) => textWidth(t));
    let widths = measure();
    if (widths.some((w) => w === null) || nodes.length < 2) return;
    const gap = 0.5 * widths[0]!.em;
    const xs = row.map((m) => f.x(m.x));
    const crowded = (w: typeof widths) =>
      xs.some((x, i) => i > 0 && x - xs[i - 1]! < (w[i]!.width + w[i - 1]!.width) / 2 + gap);
    if (crowded(widths)) {
      nodes.forEach((t, i) => (t.textContent = row[i]!.name));
      widths = measure();
    }
    const at = [...xs];
    for (let i = 1; i < at.length; i++)
      at[i] = Math.max(at[i]!, at[i - 1]! + (widths[i - 1]!.width + widths[i]!.width) / 2 + gap);
    const [, right] = f.x.range() as [number, number];
    const last = at.length - 1;
    at[last] = Math.min(at[last]!, right + o.width * 0.02);
    for (let i = last - 1; i >= 0; i--)
      at[i] = Math.min(at[i]!, at[i + 1]! - (widths[i]!.width + widths[i + 1]!.width) / 2 - gap);
    nodes.forEach((t, i) => t.setAttribute("x", String(r2(at[i]!))));
  }
  /** What the axis was last drawn from: dragging the control points redraws it with the same knots. */
  let drawn = "";
  return {
    frame: f,
    draw(d) {
      const inputs = JSON.stringify([d.knots, d.degree, d.before, d.after]);
      if (inputs === drawn) return;
      drawn = inputs;
      axis.draw(d.knots, d.degree);
      const marks = [
        ...d.before.map((x, i) => ({
          cls: "xi",
          x,
          name: `ξ${sub(i + 1)}`,
          text: `ξ${sub(i + 1)}=${formatFraction(x)}`,
          dy: "0.9em",
        })),
        ...(d.after ?? []).map((x, i) => ({
          cls: "eta",
          x,
          name: `η${sub(i + 1)}`,
          text: `η${sub(i + 1)}=${formatFraction(x)}`,
          dy: "2.15em",
        })),
      ];
      const texts = rows
        .selectAll<SVGTextElement, (typeof marks)[number]>("text")
        .data(marks)
        .join("text")
        .attr("class", (m) => m.cls)
        .attr("text-anchor", "middle")
        .attr("x", (m) => r2(f.x(m.x)))
        .attr("y", BASELINE + 6)
        .attr("dy", (m) => m.dy)
        .text((m) => m.text);
      keepPlaced(f.svg.node(), "rows", () => {
        texts.attr("x", (m) => r2(f.x(m.x))).text((m) => m.text);
        for (const cls of ["xi", "eta"])
          spread(
            texts.filter((m) => m.cls === cls).nodes(),
            marks.filter((m) => m.cls === cls),
          );
      });
    },
  };
}
