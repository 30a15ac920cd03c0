/**
 * What the exercises on knot insertion and evaluation share: the parameters they draw (numbers a
 * student can write: halves, thirds, quarters), a kernel value as a typed answer, the names of
 * points with subscripts, and the picture of a knot vector with the parameter t marked over it.
 * The picture shows the problem (the knots, t, and where asked the old Greville abscissae), never
 * the answer.
 */
import { formatFraction } from "../../figures/fraction.js";
import { r2, type G } from "../../figures/frame.js";
import { knotAxis, sub } from "../../figures/knotAxis.js";
import { knotFrame } from "../../figures/knotFrame.js";
import { knotRuns } from "../../kernel/index.js";
import { written, type Typed } from "../answers.js";

/** Every multiple of 1/denominator strictly between lo and hi, for each denominator (each value once). */
export function gridInside(lo: number, hi: number, denominators: readonly number[]): number[] {
  const out = new Set<number>();
  for (const d of denominators) for (let k = Math.floor(lo * d) + 1; k / d < hi; k++) if (k / d > lo) out.add(k / d);
  return [...out].sort((a, b) => a - b);
}

/** A kernel value as an exact typed answer: what `solve` returns, written as the student would type it. */
export const exact = (value: number, text = written(value)): Typed => ({ value, text, decimals: null });

/** A value as a decimal a student reads: exact when it has at most 4 decimals ("1.3"), else to 4 ("1.4172"). */
export function decimal(v: number): string {
  const four = Number(v.toFixed(4));
  return String(four === 0 ? 0 : four);
}

/** Whether `decimal(v)` is v itself (no rounding). */
export const isShort = (v: number): boolean => Math.abs(Number(v.toFixed(4)) - v) < 1e-12;

/** "p₃", "q₁₂": a point's name with its subscript (1-based). */
export const named = (letter: string, i: number): string => `${letter}${sub(i)}`;

/** "once", "twice", "3 times". */
export const times = (n: number): string => (n === 1 ? "once" : n === 2 ? "twice" : `${n} times`);

/** "1 insertion", "3 insertions". */
export const insertions = (n: number): string => `${n} insertion${n === 1 ? "" : "s"}`;

/**
 * The knots on an axis, each a stack of dots with its value under it, and t marked by a dotted line
 * with its name above the stacks (as the other exercises' pictures mark it); with `greville` the
 * Greville abscissae of the knots (ξ₁ = ...) under the line.
 */
export function knotsWithT(
  host: HTMLElement,
  o: { knots: readonly number[]; degree: number; t: number; greville?: boolean; caption: string },
): void {
  const most = Math.max(...knotRuns(o.knots).map((r) => r.multiplicity));
  // Room above the stacks for t's name.
  const label = 30;
  const baseline = label + 20 + most * 12;
  const f = knotFrame(host, { height: baseline + (o.greville === true ? 70 : 32), layers: ["axis", "t"] });
  const [a, b] = [o.knots[0]!, o.knots[o.knots.length - 1]!];
  f.x.domain([a, b]);
  knotAxis(f.layer("axis"), { x: f.x, baseline, greville: o.greville === true }).draw(o.knots, o.degree);
  const where = (o.t - a) / (b - a);
  tMark(f.layer("t"), { x: r2(f.x(o.t)), top: label, bottom: baseline + 6, where, name: `t = ${formatFraction(o.t)}` });
  f.describe(o.caption);
}

/**
 * t on a figure: a dotted line from `top` to `bottom` at pixel x, its name above the line (near an
 * end of the domain, `where` under 0.15 or over 0.85, the name reads inwards to stay in the figure).
 */
export function tMark(g: G, o: { x: number; top: number; bottom: number; where: number; name: string }): void {
  g.append("line")
    .attr("class", "parameter-line")
    .attr("x1", o.x)
    .attr("x2", o.x)
    .attr("y1", o.top - 4)
    .attr("y2", o.bottom);
  g.append("text")
    .attr("class", "t-label")
    .attr("x", o.x)
    .attr("y", o.top - 10)
    .attr("text-anchor", o.where < 0.15 ? "start" : o.where > 0.85 ? "end" : "middle")
    .text(o.name);
}
