import { defineSlide } from "../deck/slide.js";
import { r2 } from "../figures/frame.js";
import { groups } from "../figures/groups.js";
import { knotAxis, sub } from "../figures/knotAxis.js";
import { knotFrame } from "../figures/knotFrame.js";
import { planeFigure } from "../figures/planeFigure.js";
import { xy, type XY } from "../figures/xy.js";
import { basis, derivativeAt, evaluate, splineDomain, type Spline } from "../kernel/index.js";
import { END_DEGREE, END_POINTS, endKnots, planePoints } from "../lecture/index.js";
import { bullets, para } from "./layout.js";

const D = END_DEGREE;
/** The lecture's clamped knot vector for the seven points: [0,0,0,1,2,3,4,4,4]. */
const KNOTS = endKnots(D, D);
const spline = (p: readonly XY[]): Spline => ({ degree: D, knots: KNOTS, points: p });
const two = (p: readonly number[]) => `(${p[0]!.toFixed(2)}, ${p[1]!.toFixed(2)})`;
const same = (a: readonly number[], b: readonly number[]) => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!) < 1e-9;

export const endClamped = defineSlide({
  title: "End Conditions: Clamped",
  pages: "",
  notes: `
    The first of three slides on what the knot vector does at its ends, which the lecture's Wrap-Up lists as
    missing. All three use the same seven points, open at the bottom. This one is the lecture's own rule:
    the cubic knot vector [0,0,0,1,2,3,4,4,4], whose ends occur $D = 3$ times. This is called clamped.

    Steps: "Ends of multiplicity D" marks the two end knots on the axis. "The curve starts at p₁": $f(0) =
    p_1$ and $f(4) = p_7$, because at $b_1$ only the first basis function is non-zero (it is 1).
    "Tangent to the first leg": the dashed lines show $f'(0) = 3 (p_2 - p_1)$ and $f'(4) = 3 (p_7 - p_6)$,
    along the first and the last leg. Drag $p_2$: the start stays, its direction turns.

    Ask the room: if I drag $p_2$, does the start of the curve move? Answer: no, $f(0) = p_1$ whatever the
    other points; only the direction in which the curve leaves $p_1$ changes.

    Misconception: "a B-spline passes through its control points". Only the two end points, and only
    because the ends are clamped; the next slide takes that away.
  `,
  steps: ["Ends of multiplicity D", "The curve starts at p₁", "Tangent to the first leg"],
  state: { p: planePoints(END_POINTS) },
  layout: { columns: "even" },
  build({ text, figure, set, state }) {
    para(
      text,
      "The lecture's knot vectors have ends of multiplicity $D$: $b_1 = \\dots = b_D$ and " +
        "$b_{m-D+1} = \\dots = b_m$. Here $D = 3$ and seven control points. Drag them.",
    );
    bullets(text, [
      [
        `Such a knot vector is called clamped: $[${KNOTS.join(",")}]$, its two ends marked on the axis. ` +
          "The curve lives on $[b_1, b_m]$.",
        "Ends of multiplicity D",
      ],
      [
        "The curve starts at the first control point and ends at the last: at $b_1$ the basis function of " +
          "$p_1$ is 1 and all the others are 0.",
        "The curve starts at p₁",
      ],
      [
        "It leaves $p_1$ along the first leg of the polygon, and arrives at $p_n$ along the last: " +
          "$f'(b_1) = D\\,(p_2 - p_1) / (b_{D+1} - b_1)$.",
        "Tangent to the first leg",
      ],
    ]);
    const message = para(figure, "", { className: "state-message" });
    message.setAttribute("role", "status");
    const fig = planeFigure(figure, {
      under: ["tangent"],
      over: ["ends"],
      height: 330,
      margin: { top: 24, right: 24, bottom: 24, left: 24 },
      onMove(i, to) {
        message.textContent = set({ p: state().p.map((q, j) => (j === i ? to : q)) }) ?? "";
      },
    });
    const f = fig.frame;
    // Room under the axis's values for the ends' names, a line below them.
    const k = knotFrame(figure, { height: 100, layers: ["axis", "ends"] });
    const domain = splineDomain(KNOTS, D);
    k.x.domain([domain.from, domain.to]);
    k.describe(`The clamped knot vector [${KNOTS.join(", ")}]: each end occurs ${D} times.`);
    const axis = knotAxis(k.layer("axis"), { x: k.x, baseline: 48 });
    // Each end's name under its stack of D dots and its value, inwards, as the text writes it: b₁ = b₂ = b₃ (not
    // colour alone). A line below the values, so that it meets no dot of an inner knot, however short the axis.
    const m = KNOTS.length;
    const endNames = [
      { at: domain.from, side: 1, text: Array.from({ length: D }, (_, i) => `b${sub(i + 1)}`).join(" = ") },
      { at: domain.to, side: -1, text: Array.from({ length: D }, (_, i) => `b${sub(m - D + 1 + i)}`).join(" = ") },
    ];
    const status = para(figure, "", { className: "caption" });

    return ({ p }, step) => {
      const s = spline(p);
      const n = p.length;
      const starts = step.from("The curve starts at p₁");
      const tangents = step.from("Tangent to the first leg");
      const start = evaluate(s, domain.from);
      const end = evaluate(s, domain.to);
      fig.draw(s, {
        points: {
          textOf: (i) =>
            starts && i === 0 ? `p₁ = f(0)` : starts && i === n - 1 ? `p${sub(n)} = f(4)` : `p${sub(i + 1)}`,
        },
      });
      const marked = step.from("Ends of multiplicity D");
      axis.draw(KNOTS, D, { ends: marked });
      k.layer("ends")
        .selectAll("text")
        .data(marked ? endNames : [])
        .join("text")
        .attr("class", "knot-value end-name")
        .attr("x", (e) => r2(k.x(e.at)))
        // One line under the values (knotAxis writes them 20 under the line at 48), as the defects are.
        .attr("y", 48 + 20)
        .attr("dy", "1.2em")
        .attr("text-anchor", (e) => (e.side > 0 ? "start" : "end"))
        .text((e) => e.text);
      // The ends of the curve, from the kernel, where the text says they are.
      const ends = starts ? [xy(start), xy(end)] : [];
      groups(f.layer("ends"), "curve-end", ends, (g) => g.append("circle").attr("class", "value").attr("r", 6))
        .select("circle")
        .attr("cx", (q) => r2(f.x(q[0])))
        .attr("cy", (q) => r2(f.y(q[1])));
      // The tangents at both ends, f'(b) scaled by (b_(D+1) - b_1) / D, a third more: past p₂ (and p₆).
      const d0 = derivativeAt(s, domain.from, 1);
      const d1 = derivativeAt(s, domain.to, 1);
      const h0 = (KNOTS[D]! - KNOTS[0]!) / D;
      const h1 = (KNOTS[KNOTS.length - 1]! - KNOTS[KNOTS.length - 1 - D]!) / D;
      const lines = tangents
        ? [
            { from: start, d: d0.map((x) => x * h0 * 1.35) },
            { from: end, d: d1.map((x) => -x * h1 * 1.35) },
          ].filter((l) => Math.hypot(l.d[0]!, l.d[1]!) > 1e-9)
        : [];
      f.layer("tangent")
        .selectAll("line")
        .data(lines)
        .join("line")
        .attr("class", "end-tangent")
        .attr("x1", (l) => r2(f.x(l.from[0]!)))
        .attr("y1", (l) => r2(f.y(l.from[1]!)))
        .attr("x2", (l) => r2(f.x(l.from[0]! + l.d[0]!)))
        .attr("y2", (l) => r2(f.y(l.from[1]! + l.d[1]!)));
      const w = basis(KNOTS, D, domain.from);
      const factor = D / (KNOTS[D]! - KNOTS[0]!);
      const leg = [factor * (p[1]![0] - p[0]![0]), factor * (p[1]![1] - p[0]![1])];
      const lastLeg = [factor * (p[n - 1]![0] - p[n - 2]![0]), factor * (p[n - 1]![1] - p[n - 2]![1])];
      if (!starts) {
        status.textContent =
          `Degree ${D}, ${KNOTS.length} knots, ${n} control points (m − D + 1 = ${KNOTS.length} − ${D} + 1); ` +
          `the curve lives on [b₁, b${sub(KNOTS.length)}] = [${domain.from}, ${domain.to}].`;
      } else if (!tangents) {
        status.textContent =
          `f(0) = ${two(start)}${same(start, p[0]!) ? " = p₁" : ""} and f(4) = ${two(end)}` +
          `${same(end, p[n - 1]!) ? ` = p${sub(n)}` : ""}: at t = 0 the basis functions are ` +
          `${w.map((v) => (v === 0 ? "0" : v.toFixed(2).replace(/\.00$/, ""))).join(", ")}.`;
      } else {
        status.textContent =
          `f′(0) = ${two(d0)}${same(d0, leg) ? ` = ${factor} (p₂ − p₁)` : ""}, and f′(4) = ${two(d1)}` +
          `${same(d1, lastLeg) ? ` = ${factor} (p${sub(n)} − p${sub(n - 1)})` : ""}: each end's tangent is along ` +
          "its leg of the polygon (dashed).";
      }
      f.describe(`A clamped cubic B-spline with ${n} control points. ${status.textContent}`);
    };
  },
});
