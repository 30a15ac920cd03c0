import { evaluateByInsertion, type InsertionEvaluation } from "./evaluateByInsertion.js";
import type { Spline } from "./types.js";

/**
 * One point of de Boor's triangular table: p_(i,r), the point that the r-th insertion of t made
 * (r = 0: a control point of the spline). Indices are 0-based; the lecture names it p with
 * subscripts i + 1 and r.
 */
export interface DeBoorCell {
  /** Its column r: how many insertions of t made it (0: a control point of the spline). */
  column: number;
  /** Its place in the column, from the top (0-based). */
  row: number;
  /** de Boor's index i: the cell is p_(i,r); column r holds i = first + r .. last. */
  index: number;
  /** Its place in the polygon after r insertions (0-based): the point it is on the figure. */
  position: number;
  /** The point itself. */
  point: number[];
  /** Its Greville abscissa in the polygon after r insertions (where it stands over the t axis). */
  abscissa: number;
  /**
   * How it was made: (1 - weight) times the cell `left` plus weight times the cell `right` of
   * the column before, each given as its row there; null in column 0.
   */
  from: { left: number; right: number; weight: number } | null;
}

/** de Boor's triangular table for f(t), with the insertions it is read from. */
export interface DeBoorTable {
  t: number;
  /** The columns, one per insertion after the control points of column 0; each one shorter than the last. */
  columns: DeBoorCell[][];
  /** f(t): the point of the last column (one cell), equal to `evaluate(spline, t)`. */
  value: number[];
  /** How often t occurred in the knot vector at the start (s): the table has D - s + 1 columns. */
  multiplicityBefore: number;
  /** The evaluation by insertion the table is read from. */
  evaluation: InsertionEvaluation;
}

/**
 * de Boor's triangular table (the scheme as C.K. Shene's notes draw it) for the lecture's
 * evaluation at t: column 0 holds the D - s + 1 control points that f(t) depends on (s: the
 * multiplicity of t), and column r the D - s - r + 1 points that the r-th insertion of t made;
 * each cell is a convex combination of two neighbouring cells of the column before, with the
 * insertion's weight. The last column is one point, f(t). Read off `evaluateByInsertion`'s steps,
 * so the same numbers; it throws exactly when that does (see `checkParameter`).
 */
export function deBoorTable(spline: Spline, t: number): DeBoorTable {
  const evaluation = evaluateByInsertion(spline, t);
  const { steps, multiplicityBefore } = evaluation;
  let columns: DeBoorCell[][];
  if (steps.length === 0) {
    // t already occurs D times: f(t) is a control point, the table one cell.
    const i = evaluation.index;
    columns = [[{ column: 0, row: 0, index: i, position: i, point: [...evaluation.value], abscissa: t, from: null }]];
  } else {
    // The r-th insertion (t at position k of the new knots, s times there before) makes the points
    // k - D + 1 .. k - s of the new polygon, point i from the old i - 1 and i. Read by position, not
    // by weight: a weight that rounds to 0 (t a hair from a knot) still makes a cell.
    const D = spline.degree;
    const first = steps[0]!;
    const start = first.position - D;
    const zero: DeBoorCell[] = [];
    for (let j = start; j <= first.position - first.multiplicityBefore; j++)
      zero.push({
        column: 0,
        row: j - start,
        index: j,
        position: j,
        point: [...spline.points[j]!],
        abscissa: first.grevilleBefore[j]!,
        from: null,
      });
    columns = [zero];
    steps.forEach((step, s) => {
      const r = s + 1;
      const column: DeBoorCell[] = [];
      for (let i = step.position - D + 1; i <= step.position - step.multiplicityBefore; i++) {
        const row = column.length;
        column.push({
          column: r,
          row,
          index: start + r + row,
          position: i,
          point: [...step.spline.points[i]!],
          abscissa: step.grevilleAfter[i]!,
          from: { left: row, right: row + 1, weight: step.weights[i]!.weight },
        });
      }
      columns.push(column);
    });
  }
  const last = columns[columns.length - 1]![0]!;
  return { t, columns, value: [...last.point], multiplicityBefore, evaluation };
}
