/**
 * `<bspline-dimension>`: the dimension of V(β) counted the lecture's way, stepped: the first piece
 * is free (D + 1 coefficients), each later piece brings the multiplicity of the knot before it
 * (the kernel's countDimension), and the sum is m − D + 1.
 */
import { countDimension, type Spline } from "../kernel/index.js";
import { formatFraction } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
import { knotAxis } from "../figures/knotAxis.js";
import { knotFrame } from "../figures/knotFrame.js";
import { SplineElement, type ElementState, type Figure } from "./base.js";
import { SUB } from "./plane.js";

export class BsplineDimension extends SplineElement {
  protected override usesPoints(): boolean {
    return false;
  }
  protected override shapeOf(s: ElementState): string {
    return JSON.stringify([s.spline.knots, s.spline.degree]);
  }
  protected stepNames(spline: Spline): readonly string[] {
    const c = countDimension(spline.knots, spline.degree);
    return [
      ...c.junctions.map((j, i) => `p${SUB(i + 2)} brings the multiplicity of ${formatFraction(j.at)}`),
      "The count",
    ];
  }
  protected build(host: HTMLElement, state: ElementState): Figure {
    const { knots } = state.spline;
    const most = Math.max(...knots.map((k) => knots.filter((x) => x === k).length));
    const f = knotFrame(host, { height: 110 + most * 12, layers: ["pieces", "axis"] });
    f.x.domain([knots[0]!, knots[knots.length - 1]!]);
    const baseline = 50 + most * 12;
    const axis = knotAxis(f.layer("axis"), { x: f.x, baseline, defects: true });
    const pieces = f.layer("pieces");
    return {
      draw: (s) => {
        const c = countDimension(s.spline.knots, s.spline.degree);
        axis.draw(s.spline.knots, s.spline.degree, { defects: true });
        const shown = c.pieces.slice(0, s.step + 1);
        const sel = pieces
          .selectAll<SVGGElement, (typeof c.pieces)[number]>("g.piece-count")
          .data(shown)
          .join((enter) => {
            const g = enter.append("g").attr("class", "piece-count");
            g.append("rect").attr("class", "piece-box");
            g.append("text").attr("text-anchor", "middle");
            return g;
          });
        sel
          .select("rect")
          .attr("x", (p) => r2(f.x(p.interval[0]) + 3))
          .attr("width", (p) => r2(f.x(p.interval[1]) - f.x(p.interval[0]) - 6))
          .attr("y", 4)
          .attr("height", 30)
          .attr("rx", 4);
        sel
          .select("text")
          .attr("x", (p) => r2((f.x(p.interval[0]) + f.x(p.interval[1])) / 2))
          .attr("y", 25)
          .text((p, i) =>
            i === 0 ? `p${SUB(1)}: +${s.spline.degree + 1}` : `p${SUB(p.index)}: +${c.junctions[i - 1]!.defect}`,
          );
        f.describe(this.describe(s));
      },
    };
  }
  protected describe(s: ElementState): string {
    const { knots, degree } = s.spline;
    const c = countDimension(knots, degree);
    const terms = [degree + 1, ...c.junctions.map((j) => j.defect)];
    const last = s.step > c.junctions.length;
    const upTo = terms.slice(0, Math.min(terms.length, s.step + 1));
    const running = upTo.reduce((a, b) => a + b, 0);
    if (!last) {
      return s.step === 0
        ? `The first piece p${SUB(1)} is free: ${degree + 1} coefficients (degree ${degree}).`
        : `So far ${upTo.join(" + ")} = ${running}: each later piece brings the multiplicity of the knot before it.`;
    }
    return `dim V = ${terms.join(" + ")} = ${c.dimension} = m − D + 1 = ${knots.length} − ${degree} + 1.`;
  }
}
