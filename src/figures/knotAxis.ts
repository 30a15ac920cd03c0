import type { ScaleLinear } from "d3-scale";
import { breakpoints, greville, knotRuns } from "../kernel/index.js";
import { formatFraction } from "./fraction.js";
import { svgPoint } from "./drag.js";
import { r2, type G } from "./frame.js";
import { groups } from "./groups.js";

export interface KnotAxisOptions {
  x: ScaleLinear<number, number>;
  /** Pixel height of the axis line. */
  baseline: number;
  /** Show the Greville abscissae below the axis. */
  greville?: boolean;
  /** Label each interior breakpoint with its defect and continuity. */
  defects?: boolean;
  /** Called with the parameter clicked on the axis (for inserting knots). */
  onPick?(t: number): void;
  /** Write each knot's value under the line (default true). */
  values?: boolean;
}

/**
 * A knot axis: each distinct knot as a stack of dots, one per occurrence, its value below as an
 * exact fraction where it is one; optionally the Greville abscissae and each breakpoint's defect.
 */
export interface KnotAxis {
  draw(knots: readonly number[], degree: number, show?: KnotAxisDraw): void;
}

/** What one draw of a knot axis shows besides the knots. */
export interface KnotAxisDraw {
  /**
   * Show each interior breakpoint's defect and continuity (the option `defects` writes them).
   * Default: hidden.
   */
  defects?: boolean;
  /** Mark the two end knots (each a stack of D dots in the lecture's convention) in their own colour. */
  ends?: boolean;
  /** Which knots have their value written under them (default: every one; a knot on its way somewhere may not). */
  labelled?: (value: number) => boolean;
}

export function knotAxis(g: G, o: KnotAxisOptions): KnotAxis {
  const y = o.baseline;
  const line = g.append("line").attr("class", "knot-axis-line");
  const hit = g.append("rect").attr("class", "knot-axis-hit").attr("fill", "transparent");
  const stacks = g.append("g").attr("class", "knot-stacks");
  const marks = g.append("g").attr("class", "greville-marks");
  if (o.onPick !== undefined) {
    const onPick = o.onPick.bind(o);
    const pick = (v: number) => onPick(v);
    hit.style("cursor", "copy").on("click", (event: MouseEvent) => {
      const pt = svgPoint(hit.node()!.ownerSVGElement!, event);
      if (pt !== null) pick(o.x.invert(pt.x));
    });
  }
  return {
    draw(knots, degree, show = {}) {
      stacks.classed("show-defects", show.defects === true);
      const runs = knotRuns(knots);
      const a = runs[0]!.value;
      const b = runs[runs.length - 1]!.value;
      line
        .attr("x1", r2(o.x(a)))
        .attr("x2", r2(o.x(b)))
        .attr("y1", y)
        .attr("y2", y);
      hit
        .attr("x", r2(o.x(a)))
        .attr("width", r2(o.x(b) - o.x(a)))
        .attr("y", y - 40)
        .attr("height", 56);
      // Defects only where they are written: so a knot vector of the general form (ends of
      // multiplicity under D, see the kernel's KnotOptions) can be drawn too.
      const defects = new Map(o.defects === true ? breakpoints(knots, degree).map((bp) => [bp.value, bp]) : []);
      const stack = groups(
        stacks,
        "knot",
        runs,
        (e) => {
          e.append("text").attr("class", "knot-value");
          e.append("text").attr("class", "knot-defect");
        },
        (r) => String(r.value),
      )
        .attr("transform", (r) => `translate(${r2(o.x(r.value))},${y})`)
        .attr("role", "img")
        .attr("aria-label", (r) => `knot ${formatFraction(r.value)}, multiplicity ${r.multiplicity}`)
        .classed("end-knot", (_r, i) => show.ends === true && (i === 0 || i === runs.length - 1));
      stack
        .selectAll<SVGCircleElement, number>("circle")
        .data((r) => Array.from({ length: r.multiplicity }, (_, i) => i))
        .join("circle")
        .attr("class", "knot-dot")
        .attr("r", 5)
        .attr("cx", 0)
        .attr("cy", (i) => -9 - i * 12);
      stack
        .select("text.knot-value")
        .attr("y", 20)
        .attr("text-anchor", "middle")
        .text((r) => (o.values === false || show.labelled?.(r.value) === false ? "" : formatFraction(r.value)));
      stack
        .select("text.knot-defect")
        // One line under the knot value, in ems: the two never overlap, whatever the label size.
        .attr("y", 20)
        .attr("dy", "1.2em")
        .attr("text-anchor", "middle")
        .text((r) => {
          const bp = defects.get(r.value);
          return o.defects === true && bp !== undefined ? `d=${bp.defect}, C${sup(bp.continuity)}` : "";
        });
      const xi = o.greville === true ? greville(knots, degree) : [];
      const tri = groups(marks, "greville", xi, (e) => {
        e.append("path").attr("d", "M0,0 L-5,9 L5,9 Z");
        // The name one line under the triangle's base, in ems: clear of it at every label size.
        e.append("text").attr("y", 9).attr("dy", "1.2em").attr("text-anchor", "middle");
      }).attr("transform", (v) => `translate(${r2(o.x(v))},${y + 26})`);
      tri.select("text").text((v, i) => `ξ${sub(i + 1)}=${formatFraction(v)}`);
    },
  };
}

const SUB = "₀₁₂₃₄₅₆₇₈₉";
const SUP = "⁰¹²³⁴⁵⁶⁷⁸⁹";
export function sup(n: number): string {
  return String(n)
    .split("")
    .map((d) => SUP[Number(d)] ?? d)
    .join("");
}
export function sub(n: number): string {
  return String(n)
    .split("")
    .map((d) => SUB[Number(d)] ?? d)
    .join("");
}
