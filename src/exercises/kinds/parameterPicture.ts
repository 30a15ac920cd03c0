/**
 * The picture of a problem on a knot vector at a parameter t: the knots on an axis, each a stack of
 * dots, values below, and t as a dashed line with its value above. It shows the data only: no span,
 * no support, no weight, no basis function.
 */
import { formatFraction } from "../../figures/fraction.js";
import { r2 } from "../../figures/frame.js";
import { knotAxis } from "../../figures/knotAxis.js";
import { knotFrame } from "../../figures/knotFrame.js";
import { knotRuns } from "../../kernel/index.js";
import type { KnotProblem } from "../problems.js";

/** Room above the stacks for t's label, in SVG units (about 1.1 a pixel beside an exercise). */
const LABEL = 30;

export function parameterPicture(host: HTMLElement, p: KnotProblem, t: number, o: { caption?: string } = {}): void {
  const most = Math.max(...knotRuns(p.knots).map((r) => r.multiplicity));
  const baseline = LABEL + 20 + most * 12;
  const f = knotFrame(host, { height: baseline + 40, layers: ["axis", "t"] });
  const [a, b] = [p.knots[0]!, p.knots[p.knots.length - 1]!];
  f.x.domain([a, b]);
  knotAxis(f.layer("axis"), { x: f.x, baseline }).draw(p.knots, p.degree);
  const x = r2(f.x(t));
  const g = f.layer("t");
  g.append("line")
    .attr("class", "parameter-line")
    .attr("x1", x)
    .attr("x2", x)
    .attr("y1", LABEL - 4)
    .attr("y2", baseline + 6);
  // Near an end the label reads inwards, so that it stays inside the figure.
  const where = (t - a) / (b - a);
  g.append("text")
    .attr("class", "t-label")
    .attr("x", x)
    .attr("y", LABEL - 10)
    .attr("text-anchor", where < 0.15 ? "start" : where > 0.85 ? "end" : "middle")
    .text(`t = ${formatFraction(t)}`);
  f.describe(
    o.caption ??
      `The knot vector [${p.knots.map(formatFraction).join(", ")}] on an axis, each knot a stack of dots, and ` +
        `t = ${formatFraction(t)} ` +
        "marked on it.",
  );
}
