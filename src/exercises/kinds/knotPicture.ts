/**
 * The picture of a knot-vector problem: the knots on an axis, each a stack of dots, values below.
 * It shows the data, never the answer (no Greville marks, no defects, no count).
 */
import { knotFrame } from "../../figures/knotFrame.js";
import { knotAxis } from "../../figures/knotAxis.js";
import { knotsTex } from "../problems.js";
import type { KnotProblem } from "../problems.js";

export function knotPicture(host: HTMLElement, p: KnotProblem, o: { caption?: string } = {}): void {
  const most = Math.max(...countRuns(p.knots));
  // Tight above the stacks and room for the values under the axis: the picture leaves the worked solution room.
  const f = knotFrame(host, { height: 42 + most * 12, layers: ["axis"] });
  f.x.domain([p.knots[0]!, p.knots[p.knots.length - 1]!]);
  knotAxis(f.layer("axis"), { x: f.x, baseline: 10 + most * 12 }).draw(p.knots, p.degree);
  f.describe(o.caption ?? `The knot vector ${knotsTex(p.knots)} on an axis, each knot a stack of dots.`);
}

function countRuns(knots: readonly number[]): number[] {
  const runs: number[] = [];
  knots.forEach((k, i) => {
    if (i > 0 && k === knots[i - 1]) runs[runs.length - 1]!++;
    else runs.push(1);
  });
  return runs;
}
