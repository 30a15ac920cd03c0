/**
 * The picture of a described space: its interval [a, b] on an axis, a tick at each breakpoint with
 * the continuity the pieces meet with there (C²) above it and its value below. It shows what the
 * question says, never the knot vector (no stacks of dots: their heights are the answer).
 */
import { formatFraction } from "../../figures/fraction.js";
import { r2 } from "../../figures/frame.js";
import { groups } from "../../figures/groups.js";
import { knotFrame } from "../../figures/knotFrame.js";
import { sup } from "../../figures/knotAxis.js";
import type { SpaceProblem } from "./knotVector.js";

/** The axis line's height in the figure; the continuities stand above it, the values below. */
const BASELINE = 46;

export function spacePicture(host: HTMLElement, p: SpaceProblem): void {
  const [a, b] = p.domain;
  const f = knotFrame(host, { height: BASELINE + 40, layers: ["axis"] });
  f.x.domain([a, b]);
  const g = f.layer("axis");
  g.append("line")
    .attr("class", "knot-axis-line")
    .attr("x1", r2(f.x(a)))
    .attr("x2", r2(f.x(b)))
    .attr("y1", BASELINE)
    .attr("y2", BASELINE);
  const marks = [
    { at: a, above: "" },
    ...p.breaks.map((br) => ({ at: br.at, above: `C${sup(br.continuity)}` })),
    { at: b, above: "" },
  ];
  // The continuity labels take the look of "Knot Vector"'s defect labels (shown: show-defects).
  const mark = groups(g.classed("show-defects", true), "space-mark", marks, (m) => {
    m.append("line").attr("class", "knot-axis-line");
    m.append("text").attr("class", "knot-value").attr("text-anchor", "middle");
    m.append("text").attr("class", "knot-defect").attr("text-anchor", "middle");
  }).attr("transform", (m) => `translate(${r2(f.x(m.at))},${BASELINE})`);
  mark.select("line").attr("y1", -8).attr("y2", 8);
  mark
    .select("text.knot-value")
    .attr("y", 12)
    .attr("dy", "1em")
    .text((m) => formatFraction(m.at));
  mark
    .select("text.knot-defect")
    .attr("y", -12)
    .text((m) => m.above);
  f.describe(
    `The interval from ${formatFraction(a)} to ${formatFraction(b)}, with the pieces meeting ` +
      p.breaks.map((br) => `C${br.continuity} at ${formatFraction(br.at)}`).join(", ") +
      ".",
  );
}
