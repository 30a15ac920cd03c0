import { number, optional } from "../deck/codecs.js";
import { defineSlide } from "../deck/slide.js";
import { formatFraction } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
import { groups } from "../figures/groups.js";
import { knotAxis, sub } from "../figures/knotAxis.js";
import { knotFrame } from "../figures/knotFrame.js";
import { keepPlaced, placeLabel } from "../figures/labelSpot.js";
import { animate } from "../figures/motion.js";
import { planeFigure } from "../figures/planeFigure.js";
import { rangeInput } from "../figures/rangeInput.js";
import { xy, type XY } from "../figures/xy.js";
import { clampEnds, splineDomain } from "../kernel/index.js";
import { END_DEGREE, END_POINTS, endKnots, planePoints } from "../lecture/index.js";
import { block, bullets, para } from "./layout.js";

const D = END_DEGREE;
const GENERAL = { ends: "at-most-D" } as const;
/** The steps that raise the multiplicity of the domain's start, b_D = 0: to 2, then to D. */
const RAISE = ["The start knot twice", "The start knot D times"] as const;
const two = (p: readonly number[]) => `(${p[0]!.toFixed(2)}, ${p[1]!.toFixed(2)})`;

/**
 * The knots with the start knot's multiplicity x, from 1 to D; between two whole multiplicities the
 * knots before the start are on their way onto it (what the slider drags, and the steps tween).
 */
function knotsAt(x: number): number[] {
  const k = Math.floor(x);
  const [a, b] = [endKnots(k, 1), endKnots(Math.min(D, k + 1), 1)];
  return a.map((v, i) => v + (b[i]! - v) * (x - k));
}

/**
 * The weights of f(t_0) on the control points, where t_0 is the start of the domain: the first
 * control point of the same curve clamped, for each unit polygon (the general form's basis functions).
 */
function startWeights(knots: readonly number[], n: number): number[] {
  return Array.from(
    { length: n },
    (_, i) =>
      clampEnds({ degree: D, knots, points: Array.from({ length: n }, (_, j) => [j === i ? 1 : 0]) }).spline
        .points[0]![0]!,
  );
}

export const endFloating = defineSlide({
  title: "End Conditions: Floating",
  pages: "",
  notes: `
    The same seven points on uniform knots $[-2,-1,0,1,2,3,4,5,6]$: no knot repeated, the ends float
    (unclamped). The interior knots and the domain [0, 4] are those of the last slide.

    Steps: "Uniform knots": the curve no longer touches $p_1$ or $p_7$. "The domain": with $m = 9$ knots the
    curve lives on $[b_D, b_{m-D+1}] = [b_3, b_7] = [0, 4]$, shaded; the knots outside only shape the basis
    functions near the ends. "Where the curve starts": $f(0) = \\tfrac16 p_1 + \\tfrac23 p_2 + \\tfrac16 p_3$.
    "The start knot twice" moves $b_1, b_2$ to $-1, 0$: $f(0)$ slides to the midpoint of $p_1 p_2$. "The start
    knot D times" gives $[0,0,0,1,\\ldots]$ and $f(0) = p_1$: clamped at this end, while the other floats.

    Ask the room: with the start knot twice, where does the curve start? Answer: on the first leg; one more
    repeat and it is $p_1$.

    Misconception: "the curve runs from the first knot to the last". Only on $[b_D, b_{m-D+1}]$ do the basis
    functions sum to 1; the lecture's clamped vectors hide this, since there $b_D = b_1$.
  `,
  steps: ["Uniform knots", "The domain", "Where the curve starts", ...RAISE],
  state: {
    p: planePoints(END_POINTS),
    /** The start knot's multiplicity, dragged (none: as the step says). */
    mult: optional(number({ what: "how often the start knot occurs", initial: 1, min: 1, max: D, digits: 2 })),
  },
  layout: { columns: "even" },
  build({ text, figure, set, state }) {
    para(text, "The same polygon on uniform knots, no knot repeated: the ends float.");
    bullets(text, [
      [
        `$b = [${endKnots(1, 1).join(",")}]$. The curve no longer starts at $p_1$: it starts inside the polygon.`,
        "Uniform knots",
      ],
      [
        "With $m$ knots, the curve lives on $[b_D, b_{m-D+1}]$, where the basis functions sum to 1 (shaded). " +
          "The lecture's vectors have $b_1 = b_D$, so there it is $[b_1, b_m]$.",
        "The domain",
      ],
      ["The start $f(b_D)$ is a mix of the first $D$ points, no longer $p_1$ alone.", "Where the curve starts"],
      [
        "Raise the multiplicity of the start $b_D$: the knots before it move onto it, and the start of the " +
          "curve moves onto the first leg, then onto $p_1$.",
        RAISE[0],
      ],
    ]);
    const message = para(figure, "", { className: "state-message" });
    message.setAttribute("role", "status");
    const fig = planeFigure(figure, {
      over: ["start"],
      height: 330,
      margin: { top: 24, right: 24, bottom: 24, left: 24 },
      onMove(i, to) {
        message.textContent = set({ p: state().p.map((q, j) => (j === i ? to : q)) }) ?? "";
      },
    });
    const f = fig.frame;
    const k = knotFrame(figure, { height: 96, layers: ["domain", "axis"] });
    const outer = endKnots(1, 1);
    k.x.domain([outer[0]!, outer[outer.length - 1]!]);
    const axis = knotAxis(k.layer("axis"), { x: k.x, baseline: 48 });
    const band = k.layer("domain").append("rect").attr("class", "domain-band").attr("y", 6).attr("height", 46);
    const bandLabel = k.layer("domain").append("text").attr("class", "domain-label").attr("y", 4);
    // From the step that asks where the curve starts: the start knot's multiplicity, to drag from 1 to D.
    const holder = block(figure, "div", { from: "Where the curve starts" });
    const slider = rangeInput(holder, {
      label: "start knot, times",
      min: 1,
      max: D,
      step: 0.05,
      value: 1,
      onInput: (v) => set({ mult: v }),
    });
    const status = para(figure, "", { className: "caption" });

    /** The multiplicity drawn last (transient: a tween starts from it), and the running tween. */
    let shown = 1;
    let stop: () => void = () => undefined;

    function draw(knots: readonly number[], p: readonly XY[], names: (i: number) => string): void {
      const { spline: clamped } = clampEnds({ degree: D, knots, points: p });
      fig.curve.draw(clamped);
      fig.polygon.draw(p, { textOf: (i) => names(i) });
      // Knots on their way onto the start (the slider between two whole multiplicities) are not written.
      axis.draw(knots, D, { labelled: (v) => Number.isInteger(v) });
      const dom = splineDomain(knots, D, GENERAL);
      band.attr("x", r2(k.x(dom.from))).attr("width", r2(k.x(dom.to) - k.x(dom.from)));
      bandLabel
        .attr("x", r2(k.x((dom.from + dom.to) / 2)))
        .attr("text-anchor", "middle")
        .text(
          `domain [b${sub(dom.fromKnot)}, b${sub(dom.toKnot)}] = ` +
            `[${formatFraction(dom.from)}, ${formatFraction(dom.to)}]`,
        );
    }

    return ({ p, mult }, step, how) => {
      const n = p.length;
      const target = mult ?? (step.from(RAISE[1]) ? D : step.from(RAISE[0]) ? 2 : 1);
      slider.set(target);
      const starting = step.from("Where the curve starts");
      const knots = knotsAt(target);
      // As read: to two decimals, exact fractions where they are.
      const shownKnots = knots.map((b) => formatFraction(Math.round(b * 100) / 100));
      const dom = splineDomain(knots, D, GENERAL);
      k.show("domain", step.from("The domain"));
      const names = (i: number) => `p${sub(i + 1)}`;
      const start = xy(clampEnds({ degree: D, knots, points: p }).spline.points[0]!);
      // The start of the curve, f(b_D), on top: where the clamped form's first point is.
      const marks = groups(f.layer("start"), "curve-start", starting ? [start] : [], (g) => {
        g.append("circle").attr("class", "value").attr("r", 6);
        g.append("text").attr("class", "point-label");
      });
      // The start point, and its name once it stops moving (placed where no curve or text is).
      const place = (q: XY, still: boolean) => {
        marks
          .select("circle")
          .attr("cx", r2(f.x(q[0])))
          .attr("cy", r2(f.y(q[1])));
        const names = marks.select<SVGTextElement>("text").text(still ? `f(${formatFraction(dom.from)})` : "");
        if (still)
          keepPlaced(f.svg.node(), "curve-start", () =>
            names.each(function () {
              placeLabel(this, [f.x(q[0]), f.y(q[1])], { prefer: [1, 0], clear: 10 });
            }),
          );
      };
      stop();
      const from = knotsAt(shown);
      const ms = shown === target ? 0 : how.ms;
      shown = target;
      stop = animate(ms, (t) => {
        const now = from.map((b, i) => b + (knots[i]! - b) * t);
        draw(now, p, names);
        place(xy(clampEnds({ degree: D, knots: now, points: p }).spline.points[0]!), t === 1);
      });
      const w = startWeights(knots, n);
      const mix = w
        .flatMap((v, i) => (v > 1e-12 ? [`${v === 1 ? "" : `${formatFraction(v)} `}p${sub(i + 1)}`] : []))
        .join(" + ");
      const gap = Math.hypot(start[0] - p[0]![0], start[1] - p[0]![1]);
      const m = knots.length;
      if (!starting) {
        status.textContent =
          `${m} knots, ${n} control points (m − D + 1 = ${m} − ${D} + 1)` +
          (step.from("The domain")
            ? `; the curve lives on [b${sub(dom.fromKnot)}, b${sub(dom.toKnot)}] = [${dom.from}, ${dom.to}].`
            : ".");
      } else {
        const times = dom.multiplicity[0] === 1 ? "once" : dom.multiplicity[0] === 2 ? "twice" : `${D} times`;
        status.textContent =
          `b = [${shownKnots.join(",")}]: the start 0 occurs ${times}, and f(0) = ${mix} = ${two(start)}` +
          (gap < 1e-9
            ? ": the curve starts at p₁, clamped as in the lecture; its other end still floats."
            : `, ${gap.toFixed(2)} from p₁.`);
      }
      f.describe(`A cubic B-spline on ${n} control points with a floating end. ${status.textContent}`);
      k.describe(
        `The knots [${shownKnots.join(", ")}]; the domain [${dom.from}, ${dom.to}] runs from knot ${dom.fromKnot} ` +
          `to knot ${dom.toKnot}; its start occurs ${dom.multiplicity[0]} time${dom.multiplicity[0] === 1 ? "" : "s"}.`,
      );
    };
  },
});
