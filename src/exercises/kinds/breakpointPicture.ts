/**
 * The picture of a knot vector with one breakpoint asked about: the knots on an axis, each a stack
 * of dots (as knotPicture draws them), and over the breakpoint asked about a pointer "Cᵏ?". It
 * shows the data (how often each knot occurs), never the continuity.
 */
import { formatFraction } from "../../figures/fraction.js";
import { r2 } from "../../figures/frame.js";
import { knotFrame } from "../../figures/knotFrame.js";
import { knotAxis } from "../../figures/knotAxis.js";
import { knotRuns } from "../../kernel/index.js";
import type { KnotProblem } from "../problems.js";

/** Pixels a dot of a stack takes, and the first dot's height over the axis (as knotAxis draws them). */
const DOT = 12;
const FIRST = 9;

export function breakpointPicture(host: HTMLElement, p: KnotProblem, at: number): void {
  const runs = knotRuns(p.knots);
  const most = Math.max(...runs.map((r) => r.multiplicity));
  const here = runs.find((r) => r.value === at)!;
  // Room over the highest stack for the pointer's label and arrow.
  const baseline = 50 + most * DOT;
  const f = knotFrame(host, { height: baseline + 30, layers: ["axis", "pointer"] });
  f.x.domain([runs[0]!.value, runs[runs.length - 1]!.value]);
  knotAxis(f.layer("axis"), { x: f.x, baseline }).draw(p.knots, p.degree);
  const top = baseline - FIRST - (here.multiplicity - 1) * DOT - 10;
  const pointer = f.layer("pointer").attr("transform", `translate(${r2(f.x(at))},0)`);
  pointer
    .append("path")
    .attr("class", "knot-axis-line")
    .attr("d", `M0,${r2(top)} l0,-14 M-5,${r2(top - 6)} L0,${r2(top)} L5,${r2(top - 6)}`)
    .attr("fill", "none");
  pointer
    .append("text")
    .attr("class", "knot-value")
    .attr("text-anchor", "middle")
    .attr("y", r2(top - 18))
    .text("Cᵏ?");
  f.describe(
    `The knot vector ${p.knots.map(formatFraction).join(", ")} on an axis, each knot a stack of dots; the ` +
      `breakpoint ${formatFraction(at)} is marked with a question: which Cᵏ?`,
  );
}
