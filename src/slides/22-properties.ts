import { defineSlide } from "../deck/slide.js";
import { formatFraction } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
import { convexHull } from "../figures/hull.js";
import { knotAxis, sub } from "../figures/knotAxis.js";
import { knotFrame } from "../figures/knotFrame.js";
import { keepPlaced, placeLabel } from "../figures/labelSpot.js";
import { planeFigure } from "../figures/planeFigure.js";
import { parameterSlider } from "../figures/parameterSlider.js";
import { xy, type XY } from "../figures/xy.js";
import { basis, distinctKnots, evaluate, evaluateMany, support, type Spline } from "../kernel/index.js";
import { B, parameterState, planePoints } from "../lecture/index.js";
import { groups } from "../figures/groups.js";
import { block, bullets, para } from "./layout.js";

/** Seven control points in the plane, one per Greville abscissa of B. */
const POINTS: readonly XY[] = [
  [0.4, 0.6],
  [1.0, 3.0],
  [2.6, 3.5],
  [3.8, 1.0],
  [5.2, 0.8],
  [6.2, 3.4],
  [7.6, 2.0],
];
const [low, high] = [B.knots[0]!, B.knots[B.knots.length - 1]!];
const spline = (p: readonly XY[]): Spline => ({ degree: B.degree, knots: B.knots, points: p });
/** Where the locality check compares the curve before and after a move. */
const SAMPLES = Array.from({ length: 401 }, (_, i) => low + ((high - low) * i) / 400);

export const properties = defineSlide({
  title: "Properties",
  pages: "22",
  notes: `
    Two properties read off the evaluation procedure, on the cubic spline of B = [0,0,0,1,2,2,4,4,4] with 7
    points in the plane. $t$ starts at 2.6.

    Steps: "f(t) is a convex combination": the point $f(t)$, the $D + 1$ points that play a role highlighted and
    their convex hull shaded. At 2.6 these are $p_4$ to $p_7$ with weights 0.229, 0.555, 0.189, 0.027, which sum
    to 1. Drag $t$ and watch the hull hop from one group of four to the next. "Locality": drag a control point;
    the part of the curve that moved is highlighted, and the caption compares it with that point's support.

    Ask the room: if I drag $p_1$, which part of the curve can move? Answer: only $t \\in [0, 1]$, its support;
    the rest of the curve does not change at all.

    Misconception: convex hull of all the control points is true but weak; the curve lies, piece by piece, in
    the hull of just $D + 1$ consecutive points. Note also the lecture's index typo $\\beta_{i_D+2}$, read as
    $\\beta_{i-D+2}$.
  `,
  steps: ["f(t) is a convex combination", "Locality"],
  state: {
    t: parameterState(spline(POINTS), 2.6),
    p: planePoints(POINTS),
  },
  layout: { columns: "even" },
  build({ text, figure, set, state }) {
    para(text, "From the evaluation procedure, certain properties are obvious:");
    bullets(text, [
      [
        "The point $f(t)$ is a convex combination of the control points: in every stage of the de Boor algorithm " +
          "the new points are convex combinations of earlier points. So $f(t)$ lies in the convex hull of the " +
          "$D+1$ points that play a role (shaded). Drag $t$.",
        "f(t) is a convex combination",
      ],
      [
        "Locality: if $\\beta_i \\le t < \\beta_{i+1}$, only $\\xi_{i-D+1}, \\ldots, \\xi_{i+1}$ play a role, so " +
          "$f(t)$ is determined by $p_{i-D+1}, \\ldots, p_{i+1}$ alone. Drag a control point: the part of the " +
          "curve that moves is highlighted, and it is exactly that point's support.",
        "Locality",
      ],
    ]);
    const slider = parameterSlider(figure, {
      min: low,
      max: high,
      value: state().t,
      onInput: (t) => (message.textContent = set({ t }) ?? ""),
    });
    const message = block(figure, "p", { className: "state-message", role: "status" });
    // Transient, not kept in a link: the polygon as it was when the drag (or key press) began.
    let moved: { index: number; before: readonly XY[] } | null = null;
    let dragging = false;
    const fig = planeFigure(figure, {
      under: ["hull"],
      layers: ["moved"],
      over: ["point"],
      samplesPerSpan: 50,
      height: 380,
      margin: { top: 24, right: 64, bottom: 24, left: 24 },
      onMove(i, to) {
        const before = state().p;
        if (!dragging) moved = { index: i, before };
        dragging = true;
        message.textContent = set({ p: before.map((q, j) => (j === i ? to : q)) }) ?? "";
      },
      onEnd: () => (dragging = false),
      name: (i) => `p${i + 1}`,
    });
    const f = fig.frame;
    // The knot axis of B under the plane: where t is, and the span [β_i, β_(i+1)) it is in.
    const k = knotFrame(figure, { height: 96, layers: ["span", "axis", "t"] });
    k.x.domain([low, high]);
    k.describe(`The knots of B = [${B.knots.join(", ")}], and t on them.`);
    const axis = knotAxis(k.layer("axis"), { x: k.x, baseline: 48 });
    axis.draw(B.knots, B.degree);
    const span = k.layer("span").append("rect").attr("class", "active-span").attr("y", 8).attr("height", 44);
    const tLine = k.layer("t").append("line").attr("class", "parameter-line").attr("y1", 4).attr("y2", 52);
    const tText = k.layer("t").append("text").attr("class", "t-label").attr("y", 4).attr("dy", "-0.3em");
    const status = para(figure, "", { className: "caption" });

    return ({ t, p }, step, how) => {
      // A link, Reset, or a step back before Locality forgets the last move.
      if (how.cause === "load" || step.before("Locality")) moved = null;
      const s = spline(p);
      slider.set(t);
      const w = basis(s.knots, s.degree, t);
      const active = w.flatMap((v, i) => (v > 0 ? [i] : []));
      const convex = step.from("f(t) is a convex combination");
      // Each point named; once the step is reached, the weight of each point that plays a role beside its name.
      fig.draw(s, {
        points: {
          classOf: (i) => (convex && active.includes(i) ? "active-point" : null),
          textOf: (i) => (convex && active.includes(i) ? `p${sub(i + 1)}: ${w[i]!.toFixed(2)}` : `p${sub(i + 1)}`),
        },
      });
      // The span of t: between the distinct knots around it (the last span is closed).
      const values = distinctKnots(B.knots, B.degree);
      const j = Math.max(0, Math.min(values.length - 2, values.filter((v) => v <= t).length - 1));
      const [from, to] = [values[j]!, values[j + 1]!];
      span.attr("x", r2(k.x(from))).attr("width", r2(k.x(to) - k.x(from)));
      tLine.attr("x1", r2(k.x(t))).attr("x2", r2(k.x(t)));
      tText
        .attr("x", r2(k.x(t)))
        .attr("text-anchor", t < (low + high) / 2 ? "start" : "end")
        .text(`t = ${formatFraction(t)}`);
      const hull = convex ? [convexHull(active.map((i) => p[i]!))] : [];
      f.layer("hull")
        .selectAll("polygon")
        .data(hull)
        .join("polygon")
        .attr("class", "hull")
        .attr("points", (d) => d.map((q) => `${r2(f.x(q[0]))},${r2(f.y(q[1]))}`).join(" "));
      // The point f(t), named as the text names it, where nothing is in the way.
      const value = groups(f.layer("point"), "value-point", convex ? [xy(evaluate(s, t))] : [], (g) => {
        g.append("circle").attr("class", "value").attr("r", 7);
        g.append("text").attr("class", "point-label").text("f(t)");
      });
      value
        .select("circle")
        .attr("cx", (q) => r2(f.x(q[0])))
        .attr("cy", (q) => r2(f.y(q[1])));
      const valueName = value.select<SVGTextElement>("text");
      keepPlaced(f.svg.node(), "value-name", () =>
        valueName.each(function (q) {
          placeLabel(this, [f.x(q[0]), f.y(q[1])], { prefer: [-0.7, -0.7], clear: 12 });
        }),
      );
      // Locality: where the curve moved since the drag began, from the samples, against the support.
      let movedText = "";
      let part = "";
      if (moved !== null) {
        const a = evaluateMany(spline(moved.before), SAMPLES);
        const b = evaluateMany(s, SAMPLES);
        const changed = SAMPLES.filter((_, i) => a[2 * i] !== b[2 * i] || a[2 * i + 1] !== b[2 * i + 1]);
        const [lo, hi] = support(s.knots, s.degree, moved.index);
        const seg = SAMPLES.filter((x) => x >= lo && x <= hi);
        const on = evaluateMany(s, seg);
        part = seg.map((_, i) => `${i === 0 ? "M" : "L"}${r2(f.x(on[2 * i]!))},${r2(f.y(on[2 * i + 1]!))}`).join("");
        movedText =
          changed.length === 0
            ? ""
            : ` Moving p${sub(moved.index + 1)} changed the curve for t in [${formatFraction(changed[0]!)}, ` +
              `${formatFraction(changed[changed.length - 1]!)}] (at ${SAMPLES.length} samples); ` +
              `its support is [${formatFraction(lo)}, ${formatFraction(hi)}].`;
      }
      f.layer("moved")
        .selectAll("path")
        .data(moved === null ? [] : [part])
        .join("path")
        .attr("class", "moved-part")
        .attr("d", (d) => d);
      const first = active[0]! + 1;
      const last = active[active.length - 1]! + 1;
      const sum = w.reduce((x, y) => x + y, 0);
      // Before "f(t) is a convex combination", the curve and where t is; which points play a role is that step's.
      status.textContent = convex
        ? `At t = ${formatFraction(t)} the points p${sub(first)} to p${sub(last)} play a role, with weights ` +
          `${active.map((i) => w[i]!.toFixed(3)).join(", ")} (they sum to ` +
          `${Math.abs(sum - 1) < 1e-12 ? "1" : sum.toFixed(3)}).` +
          movedText
        : `The cubic B-spline of B = [${B.knots.join(",")}] and its ${p.length} control points; ` +
          `t = ${formatFraction(t)}, ` +
          (t === from || t === to
            ? `on the knot ${formatFraction(t)}.`
            : `between the knots ${formatFraction(from)} and ${formatFraction(to)}.`);
      f.describe(`A cubic B-spline on [${B.knots.join(",")}] with ${p.length} control points. ${status.textContent}`);
    };
  },
});
