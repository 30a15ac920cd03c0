/**
 * f(t) by de Boor's algorithm, for the spline function of "Evaluation" (the lecture's B with its seven
 * control values) at a t drawn from the seed (quarters inside B): typed as a number, exact or a
 * decimal correctly rounded to two places or more. The kernel's de Boor table gives the answer and
 * every number of the worked solution; Show me opens "de Boor's Triangular Table" at this t, which
 * builds that table for that spline.
 */
import { writeNumber } from "../../deck/codecs.js";
import { formatFraction, fractionTex } from "../../figures/fraction.js";
import { r2 } from "../../figures/frame.js";
import { functionFigure } from "../../figures/functionFigure.js";
import { deBoorTable, evaluate, type DeBoorCell, type DeBoorTable } from "../../kernel/index.js";
import { sub, sup } from "../../figures/knotAxis.js";
import { overGreville } from "../../figures/xy.js";
import { B, B_VALUES, functionSpline } from "../../lecture/index.js";
import { compare, readTyped, type Typed } from "../answers.js";
import type { Exercise } from "../exercise.js";
import { knotsTex } from "../problems.js";
import { decimal, exact, gridInside, insertions, isShort, named, times, tMark } from "./insertionCommon.js";

export interface DeBoorValueProblem {
  /** Where f is evaluated. */
  readonly t: number;
}

const D = B.degree;
const spline = functionSpline(B, B_VALUES);
/** Quarters inside B: numbers a student can write, with weights of small denominators. */
const T_CHOICES = gridInside(B.knots[0]!, B.knots[B.knots.length - 1]!, [4]);
/** An answer this close to f(t), yet not f(t) correctly rounded, is a slip in the arithmetic. */
const CLOSE = 0.02;

const tableOf = (p: DeBoorValueProblem): DeBoorTable => deBoorTable(spline, p.t);
/** A cell's name as the table slide writes it: p₅ for column 0, p₆² after two insertions. */
const cellName = (c: DeBoorCell): string => `p${sub(c.index + 1)}${c.column === 0 ? "" : sup(c.column)}`;
const cellTex = (c: DeBoorCell): string => `p_{${c.index + 1}}${c.column === 0 ? "" : `^{${c.column}}`}`;
/** "= 0.85" or "\approx 1.4172" as TeX. */
const valueTex = (v: number): string => `${isShort(v) ? "=" : "\\approx"} ${decimal(v)}`;
/** "1.3", or "1.4172 (to 4 decimals)". */
const valueText = (v: number): string => (isShort(v) ? decimal(v) : `${decimal(v)} (to 4 decimals)`);
/** The answer written for the field: exact, or to 6 decimals. */
const typedText = (v: number): string => String(Number(v.toFixed(6)));

/** The height of the control polygon over Gr(B) at t: the straight line between the two points around t. */
function polygonAt(t: number): number {
  const points = overGreville(spline);
  for (let i = 1; i < points.length; i++) {
    const [[x0, y0], [x1, y1]] = [points[i - 1]!, points[i]!];
    if (t <= x1) return y0 + ((t - x0) / (x1 - x0)) * (y1 - y0);
  }
  return points[points.length - 1]![1];
}

/** The table made with every weight on the wrong side: each cell a·left + (1 − a)·right. Its tip. */
function mirroredTip(table: DeBoorTable): number {
  let column = table.columns[0]!.map((c) => c.point[0]!);
  for (const cells of table.columns.slice(1)) {
    const before = column;
    column = cells.map((c) => c.from!.weight * before[c.from!.left]! + (1 - c.from!.weight) * before[c.from!.right]!);
  }
  return column[0]!;
}

export const deBoorValueExercise: Exercise<DeBoorValueProblem, Typed> = {
  id: "de-boor-value",
  name: "f(t) by de Boor",
  generate: (random) => ({ t: random.pick(T_CHOICES) }),
  question: (p) =>
    `$f$ is the cubic spline on $B = ${knotsTex(B.knots)}$ with the control values ` +
    `$${B_VALUES.map(decimal).join(", ")}$ over $Gr(B)$. Compute $f(${fractionTex(p.t)})$ by de Boor's algorithm.`,
  answer: {
    type: "typed",
    label: "f(t) =",
    format: "a fraction, or two decimals or more",
    read: (text) => readTyped(text),
    write: (a) => a.text,
  },
  solve: (p) => {
    const v = tableOf(p).value[0]!;
    return exact(v, typedText(v));
  },
  check(p, a) {
    const table = tableOf(p);
    const v = table.value[0]!;
    const t = formatFraction(p.t);
    const match = compare(a, v);
    if (match === "equal") {
      return { correct: true, message: `Yes: f(${t}) = ${valueText(v)}, the last point of de Boor's table.` };
    }
    const wrong = (message: string) => ({ correct: false, message });
    if (match === "coarse") {
      const d = a.decimals ?? 0;
      return wrong(
        d >= 2
          ? `${a.text} is f(${t}) cut off after ${d} decimals: round the last one (${v.toFixed(d)}), or give it as ` +
              "a fraction."
          : `${a.text} is f(${t}) rounded to one decimal: give it with two decimals or more, or as a fraction.`,
      );
    }
    const first = table.columns[0]!;
    const values = first.map((c) => c.point[0]!);
    const [lo, hi] = [Math.min(...values), Math.max(...values)];
    const acting = `${cellName(first[0]!)} to ${cellName(first[first.length - 1]!)}`;
    if (a.value < lo - 1e-9 || a.value > hi + 1e-9) {
      return wrong(
        `${a.text} cannot be f(${t}): f(t) is a convex combination of the control values that play a role at t ` +
          `(${acting}), so it lies between the smallest and the largest of them, ${decimal(lo)} and ${decimal(hi)}.`,
      );
    }
    const m = table.multiplicityBefore;
    const control = B_VALUES.findIndex((c) => compare(a, c) === "equal");
    if (control >= 0) {
      return wrong(
        `You have ${a.text}, the control value ${named("p", control + 1)}. f(t) is a control value only where t ` +
          `occurs D = ${D} times; ${t} occurs ${m === 0 ? "nowhere" : times(m)} ` +
          `in B: insert it until it occurs ${D} times, then read f(t) off.`,
      );
    }
    const last = table.columns.length - 1;
    const cell = table.columns
      .slice(1, last)
      .flat()
      .find((c) => compare(a, c.point[0]!) === "equal");
    if (cell !== undefined) {
      return wrong(
        `You have ${cellName(cell)} = ${a.text}, a point after ${insertions(cell.column)} of t. Insert t again, ` +
          "until one point is left: that one is f(t).",
      );
    }
    if (compare(a, polygonAt(p.t)) === "equal") {
      return wrong(
        `${a.text} is the height of the control polygon at t, not of the curve: the curve runs near its polygon, ` +
          `not on it. Insert t until it occurs D = ${D} times; then the polygon passes through f(t).`,
      );
    }
    if (compare(a, mirroredTip(table)) === "equal") {
      return wrong(
        "It looks as if each weight went to the wrong side. A new point is (1 − a) times its left neighbour plus " +
          "a times its right one, where a is how far its new abscissa lies from the left old one toward the right.",
      );
    }
    if (Math.abs(a.value - v) <= CLOSE) {
      return wrong(
        `Close, but ${a.text} is not f(${t}) correctly rounded: a slip, or rounding too early. Keep three or four ` +
          "decimals in the steps (or work with fractions), and round only at the end.",
      );
    }
    return wrong(
      `That is not f(${t}). Start from the ${first.length} control values that play a role at t, ${acting}, and ` +
        `insert t ${times(last)}: each insertion makes one point fewer, until one is left.`,
    );
  },
  hint: () =>
    `Insert $t$ until it occurs $D = ${D}$ times. Each new value is $(1 - a)$ times its left neighbour plus $a$ ` +
    "times its right one, where $a$ places the new abscissa $\\eta$ between the two old ones.",
  solution(p) {
    const table = tableOf(p);
    const [first, ...rest] = table.columns as [DeBoorCell[], ...DeBoorCell[][]];
    const m = table.multiplicityBefore;
    const v = table.value[0]!;
    const direct = evaluate(spline, p.t)[0]!;
    const tip = table.columns[table.columns.length - 1]![0]!;
    const values = (cells: readonly DeBoorCell[]) =>
      cells.map((c) => `${cellTex(c)} ${valueTex(c.point[0]!)}`).join(",\\ ");
    return [
      `$t = ${formatFraction(p.t)}$ occurs ${m === 0 ? "nowhere" : times(m)} in $B$: ${insertions(rest.length)}, ` +
        `from $${values(first)}$. Each new value is $p_i^r = (1 - a)\\, p_{i-1}^{r-1} + a\\, p_i^{r-1}$.`,
      ...rest.map(
        (cells, r) =>
          `Insertion ${r + 1}, $a = ${cells.map((c) => formatFraction(c.from!.weight)).join(", ")}$: ` +
          `$${values(cells)}$.`,
      ),
      `So $f(${formatFraction(p.t)}) = ${cellTex(tip)} ${valueTex(v)}$` +
        (Math.abs(direct - v) < 1e-9 ? ", as evaluating $f$ directly gives." : "."),
    ];
  },
  showMe: (p) => ({
    title: "de Boor's Triangular Table",
    step: 4,
    params: { t: writeNumber(p.t) },
    label: "Show me the table",
  }),
  figure(host, p) {
    const top = 36;
    const fig = functionFigure(host, {
      width: 640,
      height: 210,
      yDomain: [0, 3.2],
      // No 0 up the side: p₁'s name stands there.
      yTicks: [1, 2, 3],
      breakLabels: false,
      readonly: true,
      margin: { top, right: 30, bottom: 26, left: 40 },
      layers: ["mark"],
      points: { textOf: (i) => named("p", i + 1) },
    });
    // The polygon only: the graph would show f(t).
    fig.draw(spline, { visible: { graph: false } });
    const f = fig.frame;
    const [bottom] = f.y.range() as [number, number];
    const [a, b] = [B.knots[0]!, B.knots[B.knots.length - 1]!];
    tMark(f.layer("mark"), {
      x: r2(f.x(p.t)),
      top,
      bottom,
      where: (p.t - a) / (b - a),
      name: `t = ${formatFraction(p.t)}`,
    });
    f.describe(
      `The control polygon of f on B: ${overGreville(spline)
        .map(([x, y], i) => `p${i + 1} = ${decimal(y)} over ${formatFraction(x)}`)
        .join(", ")}; t = ${formatFraction(p.t)} is marked. The graph of f is not drawn.`,
    );
  },
  perturb(_p, answer, random) {
    const v = answer.value;
    const by = random.pick([-0.3, -0.1, -0.05, 0.05, 0.1, 0.3]);
    return exact(v + by, typedText(v + by));
  },
};
