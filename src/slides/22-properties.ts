import { planeFigure } from "../figures/planeFigure.js";
import type { XY } from "../figures/controlPolygon.js";
import { rangeInput } from "../figures/rangeInput.js";
import { formatFraction } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
import type { SlideSpec } from "../deck/types.js";
import { basis, evaluate, evaluateMany, support, type Spline } from "../kernel/index.js";
import { EVAL_KNOTS } from "./19-evaluation.js";
import { columns, links, numberLink, para, pointsLink, reveal } from "./layout.js";

const POINTS: XY[] = [
  [0.4, 0.6],
  [1.0, 3.0],
  [2.6, 3.5],
  [3.8, 1.0],
  [5.2, 0.8],
  [6.2, 3.4],
  [7.6, 2.0],
];

/** The convex hull of a few points (monotone chain), counter-clockwise. */
export function hull(points: readonly XY[]): XY[] {
  const p = [...points].sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  if (p.length < 3) return p;
  const cross = (o: XY, a: XY, b: XY) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const lower: XY[] = [];
  for (const q of p) {
    while (lower.length >= 2 && cross(lower[lower.length - 2]!, lower[lower.length - 1]!, q) <= 0) lower.pop();
    lower.push(q);
  }
  const upper: XY[] = [];
  for (const q of [...p].reverse()) {
    while (upper.length >= 2 && cross(upper[upper.length - 2]!, upper[upper.length - 1]!, q) <= 0) upper.pop();
    upper.push(q);
  }
  return [...lower.slice(0, -1), ...upper.slice(0, -1)];
}

export const properties: SlideSpec = {
  title: "Properties",
  pages: "22",
  steps: ["f(t) is a convex combination", "Locality"],
  build(root, ctx) {
    const { text, figure } = columns(root, "even");
    root.classList.add("dense");
    para(text, "From the evaluation procedure, certain properties are obvious:");
    const list = document.createElement("ul");
    text.append(list);
    para(
      list,
      "The point $f(t)$ is a convex combination of the control points: in every stage of the de Boor algorithm the new points are convex combinations of earlier points. So $f(t)$ lies in the convex hull of the $D+1$ points that play a role (shaded). Drag $t$.",
      1,
      "li",
    );
    para(
      list,
      "Locality: if $\\beta_i \\le t < \\beta_{i+1}$, only $\\xi_{i-D+1}, \\ldots, \\xi_{i+1}$ play a role, so $f(t)$ is determined by $p_{i-D+1}, \\ldots, p_{i+1}$ alone. Drag a control point: the part of the curve that moves is highlighted, and it is exactly that point's support.",
      2,
      "li",
    );
    const status = para(text, "");
    status.classList.add("caption");
    let t = 2.6;
    const slider = rangeInput(figure, {
      label: "t",
      min: 0,
      max: 4,
      step: 0.01,
      value: t,
      onInput(v) {
        t = v;
        draw();
      },
      onChange: () => ctx.stateChanged(),
    });
    let step = 0;
    let points = POINTS.map((p) => [...p] as XY);
    let moved: { index: number; before: XY[] } | null = null;
    let dragging = false;
    const spline = (): Spline => ({ degree: 3, knots: EVAL_KNOTS, points });
    const {
      frame: f,
      curve,
      polygon,
    } = planeFigure(figure, {
      under: ["hull"],
      layers: ["moved"],
      over: ["point"],
      samplesPerSpan: 50,
      onMove(i, to) {
        // The highlight compares with the curve as it was when this drag (or key press) began.
        if (!dragging) moved = { index: i, before: points };
        dragging = true;
        points = points.map((p, j) => (j === i ? to : p));
        draw();
      },
      onEnd: () => {
        dragging = false;
        ctx.stateChanged();
      },
    });

    function draw(): void {
      slider.set(t);
      const s = spline();
      curve.draw(s);
      polygon.draw(points);
      const w = basis(EVAL_KNOTS, 3, t);
      const active = w
        .map((v, i) => ({ v, i }))
        .filter((a) => a.v > 0)
        .map((a) => a.i);
      const value = evaluate(s, t);
      const h = step >= 1 ? hull(active.map((i) => points[i]!)) : [];
      f.layer("hull")
        .selectAll("polygon")
        .data(step >= 1 ? [h] : [])
        .join("polygon")
        .attr("class", "hull")
        .attr("points", (d) => d.map((p) => `${r2(f.x(p[0]))},${r2(f.y(p[1]))}`).join(" "));
      f.layer("point")
        .selectAll("circle")
        .data(step >= 1 ? [value] : [])
        .join("circle")
        .attr("class", "value")
        .attr("r", 7)
        .attr("cx", (p) => r2(f.x(p[0]!)))
        .attr("cy", (p) => r2(f.y(p[1]!)));
      f.layer("polygon")
        .selectAll<SVGCircleElement, XY>("circle.handle")
        .classed("active-point", (_p, i) => step >= 1 && active.includes(i));
      // Locality: where the curve moved since the drag began, from the kernel, against the support.
      let movedText = "";
      if (step >= 2 && moved !== null) {
        const ts = Array.from({ length: 401 }, (_, i) => (4 * i) / 400);
        const a = evaluateMany({ ...s, points: moved.before }, ts);
        const b = evaluateMany(s, ts);
        const changed = ts.filter((_, i) => a[2 * i] !== b[2 * i] || a[2 * i + 1] !== b[2 * i + 1]);
        const [lo, hi] = support(EVAL_KNOTS, 3, moved.index);
        const seg = ts.filter((x) => x >= lo && x <= hi);
        const part = evaluateMany(s, seg);
        f.layer("moved")
          .selectAll("path")
          .data([seg])
          .join("path")
          .attr("class", "moved-part")
          .attr("d", (d) =>
            d.map((_, i) => `${i === 0 ? "M" : "L"}${r2(f.x(part[2 * i]!))},${r2(f.y(part[2 * i + 1]!))}`).join(""),
          );
        movedText =
          changed.length === 0
            ? ""
            : ` Moving p${moved.index + 1} changed the curve for t in [${formatFraction(changed[0]!)}, ${formatFraction(changed[changed.length - 1]!)}] (at 401 samples); its support is [${formatFraction(lo)}, ${formatFraction(hi)}].`;
      } else f.layer("moved").selectAll("path").remove();
      status.textContent = `At t = ${formatFraction(t)} the points p${active[0]! + 1} to p${active[active.length - 1]! + 1} play a role, with weights ${active.map((i) => w[i]!.toFixed(3)).join(", ")} (they sum to ${w.reduce((x, y) => x + y, 0).toFixed(3)}).${movedText}`;
      f.describe(`A cubic B-spline on [${EVAL_KNOTS.join(",")}] with 7 control points. ${status.textContent}`);
    }

    return {
      show(k) {
        step = k;
        if (k < 2) moved = null;
        reveal(root, k);
        draw();
      },
      ...links(
        numberLink(
          "t",
          () => t,
          (v) => (t = v),
          { initial: 2.6, min: 0, max: 4, what: "t" },
        ),
        pointsLink(
          () => points,
          (p) => (points = p),
          POINTS,
        ),
      ),
    };
  },
};
