import { defineSlide } from "../deck/slide.js";
import { formatFraction } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
import { groups } from "../figures/groups.js";
import { knotAxis, sub, sup } from "../figures/knotAxis.js";
import { knotFrame } from "../figures/knotFrame.js";
import { keepPlaced, placeLabel } from "../figures/labelSpot.js";
import { planeFigure } from "../figures/planeFigure.js";
import { xy, type XY } from "../figures/xy.js";
import { clampEnds, derivativeAt, periodicSpline, type Spline } from "../kernel/index.js";
import { END_DEGREE, END_POINTS, endKnots, planePoints } from "../lecture/index.js";
import { block, bullets, para } from "./layout.js";

const D = END_DEGREE;
const pair = (p: readonly number[]) => `(${p[0]!.toFixed(2)}, ${p[1]!.toFixed(2)})`;
/** Equal to 9 digits, relative to the size of the numbers (derivatives grow with their order). */
const agree = (a: readonly number[], b: readonly number[]) =>
  Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!) <= 1e-9 * Math.max(1, Math.hypot(a[0]!, a[1]!));
const ORDER = ["f", "f′", "f″", "f‴", "f⁗"];

export const endClosed = defineSlide({
  title: "End Conditions: Closed",
  pages: "",
  notes: `
    The same seven points, closed: repeat the first $D = 3$ points at the end, $p_8 = p_1$, $p_9 = p_2$,
    $p_{10} = p_3$, on uniform knots $[-2,-1,0,\\ldots,9]$, 12 knots for 10 points. The domain is
    $[b_3, b_{10}] = [0, 7]$.

    Steps: "Repeat the first D points" draws the new leg $p_7 p_1$ (dashed) and names the repeats; the curve is
    still the floating one. "A closed curve": with the repeats the curve closes. "The seam": $f(0) = f(7)$, and
    the table shows $f, f', f''$ equal at both sides: $C^2 = C^{D-1}$, as at any simple knot; $f'''$ jumps,
    as at every knot of a cubic. Drag $p_1$: its repeat moves with it, the seam stays smooth.

    Ask the room: why repeat $D$ points and not just one? Answer: the last span uses $p_7, \\ldots, p_{10}$,
    the first $p_1, \\ldots, p_4$; with three repeats the pieces on both sides of the seam meet as at any simple
    knot. Repeating only $p_1$ closes the polygon, not the curve.

    Misconception: "a closed curve has a special point where it starts". Its parameter starts somewhere, but
    as a curve the seam is a knot like any other.
  `,
  steps: ["Repeat the first D points", "A closed curve", "The seam"],
  state: { p: planePoints(END_POINTS) },
  layout: { columns: "even" },
  build({ text, figure, set, state }) {
    para(text, "The same polygon once more, on uniform knots: it has two ends and a gap.");
    bullets(text, [
      [
        "To close the polygon, repeat its first $D$ points at the end: $p_1, \\ldots, p_n, p_1, \\ldots, p_D$; " +
          "take uniform knots.",
        "Repeat the first D points",
      ],
      ["The curve closes: it ends where it starts. Moving $p_1$ moves its repeat too.", "A closed curve"],
      [
        "At the seam $f, f', \\ldots, f^{(D-1)}$ agree: the curve is $C^{D-1}$ there, as at any simple knot.",
        "The seam",
      ],
    ]);
    const table = block(text, "table", { className: "seam-table", from: "The seam" });
    const message = para(figure, "", { className: "state-message" });
    message.setAttribute("role", "status");
    const fig = planeFigure(figure, {
      layers: ["wrap"],
      over: ["seam"],
      height: 330,
      margin: { top: 24, right: 24, bottom: 24, left: 24 },
      onMove(i, to) {
        message.textContent = set({ p: state().p.map((q, j) => (j === i ? to : q)) }) ?? "";
      },
    });
    const f = fig.frame;
    const k = knotFrame(figure, { height: 96, layers: ["domain", "axis"] });
    const axis = knotAxis(k.layer("axis"), { x: k.x, baseline: 48 });
    const band = k.layer("domain").append("rect").attr("class", "domain-band").attr("y", 6).attr("height", 46);
    const bandLabel = k.layer("domain").append("text").attr("class", "domain-label").attr("y", 4);
    const status = para(figure, "", { className: "caption" });

    return ({ p }, step) => {
      const n = p.length;
      const closed = periodicSpline(p, D);
      const wrapping = step.from("Repeat the first D points");
      const closing = step.from("A closed curve");
      const seam = step.from("The seam");
      // Before the curve closes: the floating curve of the same polygon, on uniform knots.
      const open: Spline = { degree: D, knots: endKnots(1, 1, n), points: p };
      const shown = closing ? closed.spline : open;
      fig.curve.draw(clampEnds(shown).spline);
      // The repeats named while the polygon is wrapped ("p₁ = p₈"); once the curve closes, the caption names them.
      const repeats = wrapping && !closing;
      const nameOf = (i: number) => `p${sub(i + 1)}${repeats && i < D ? ` = p${sub(i + n + 1)}` : ""}`;
      // While the new leg p_n p_1 is drawn the polygon is closed: the names of p₁ and p_n go off that leg too.
      fig.polygon.draw(p, { textOf: nameOf, closed: wrapping });
      // The leg the repeats add: from p_n back to p_1 (the legs p₁p₂ ... are the polygon's own).
      f.layer("wrap")
        .selectAll("line")
        .data(wrapping ? [[p[n - 1]!, p[0]!] as const] : [])
        .join("line")
        .attr("class", "wrap-edge")
        .attr("x1", ([a]) => r2(f.x(a[0])))
        .attr("y1", ([a]) => r2(f.y(a[1])))
        .attr("x2", ([, b]) => r2(f.x(b[0])))
        .attr("y2", ([, b]) => r2(f.y(b[1])));
      const knots = shown.knots;
      k.x.domain([knots[0]!, knots[knots.length - 1]!]);
      axis.draw(knots, D);
      const dom = closing ? closed.domain : null;
      k.show("domain", dom !== null);
      if (dom !== null) {
        band.attr("x", r2(k.x(dom.from))).attr("width", r2(k.x(dom.to) - k.x(dom.from)));
        bandLabel
          .attr("x", r2(k.x((dom.from + dom.to) / 2)))
          .attr("text-anchor", "middle")
          .text(`domain [b${sub(dom.fromKnot)}, b${sub(dom.toKnot)}] = [${dom.from}, ${dom.to}]`);
      }
      const clamped = clampEnds(closed.spline).spline;
      const { from, to } = closed.domain;
      const rows = Array.from({ length: D + 1 }, (_, r) => {
        const a = derivativeAt(clamped, from, r);
        const b = derivativeAt(clamped, to, r);
        return { r, a, b, same: agree(a, b) };
      });
      const seamPoint = xy(rows[0]!.a);
      const marks = groups(f.layer("seam"), "seam-point", seam ? [seamPoint] : [], (g) => {
        g.append("circle").attr("class", "value").attr("r", 6);
        g.append("text").attr("class", "point-label");
      });
      marks
        .select("circle")
        .attr("cx", (q: XY) => r2(f.x(q[0])))
        .attr("cy", (q: XY) => r2(f.y(q[1])));
      const names = marks.select<SVGTextElement>("text").text(`f(${from}) = f(${to})`);
      keepPlaced(f.svg.node(), "seam-point", () =>
        names.each(function (q) {
          placeLabel(this, [f.x(q[0]), f.y(q[1])], { prefer: [1, 0], clear: 10 });
        }),
      );
      table.innerHTML =
        `<tr><th scope="col">seam</th><th scope="col">t = ${from}</th><th scope="col">t = ${to}</th>` +
        `<th scope="col"></th></tr>` +
        rows
          .map(
            ({ r, a, b, same }) =>
              `<tr class="${same ? "equal" : "jump"}"><th scope="row">${ORDER[r] ?? `f${sup(r)}`}</th>` +
              `<td>${pair(a)}</td><td>${pair(b)}</td><td>${same ? "equal" : "differ"}</td></tr>`,
          )
          .join("");
      const smooth = rows.filter((x) => x.same).length;
      const wrapped = closed.wrapped.map((j) => `p${sub(j + 1)}`).join(", ");
      if (!wrapping) {
        status.textContent =
          `On uniform knots [${open.knots.join(",")}] the curve floats: it has two ends, ` + `and a gap between them.`;
      } else if (!closing) {
        status.textContent = `The polygon ${wrapped}: ${n + D} points, the first ${D} repeated.`;
      } else if (!seam) {
        status.textContent =
          `${n + D} points on ${knots.length} uniform knots [${formatFraction(knots[0]!)}, …, ` +
          `${formatFraction(knots[knots.length - 1]!)}]: f(${from}) = ${pair(rows[0]!.a)}, ` +
          `f(${to}) = ${pair(rows[0]!.b)}.`;
      } else {
        status.textContent =
          `At the seam f(${from}) = f(${to}) = ${pair(seamPoint)}; ` +
          `the derivatives of orders 0 to ${smooth - 1} agree: C${sup(smooth - 1)}` +
          (smooth === D ? `, and ${ORDER[D] ?? `the derivative of order ${D}`} jumps, as at every knot.` : ".");
      }
      f.describe(`A closed cubic B-spline on ${n} control points. ${status.textContent}`);
      k.describe(
        `The uniform knots [${knots.join(", ")}]` +
          (dom === null
            ? "."
            : `; the domain [${dom.from}, ${dom.to}] runs from knot ${dom.fromKnot} to knot ${dom.toKnot}.`),
      );
    };
  },
});
