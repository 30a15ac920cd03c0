import { scaleLinear } from "d3-scale";
import { flag } from "../deck/codecs.js";
import { defineSlide } from "../deck/slide.js";
import { constrainToBox } from "../figures/constrain.js";
import { casteljauLevels } from "../figures/casteljauLevels.js";
import { curveLayer } from "../figures/curve.js";
import { svgPoint } from "../figures/drag.js";
import { frame, r2 } from "../figures/frame.js";
import { tween } from "../figures/motion.js";
import { PLANE_BOX, planeFrame } from "../figures/planeFrame.js";
import { draggablePoints } from "../figures/points.js";
import { xy, xys, type XY } from "../figures/xy.js";
import { basis, deCasteljau, evaluateMany } from "../kernel/index.js";
import { bezierSpline, planePoints } from "../lecture/index.js";
import { block, para, paras, toolbar } from "./layout.js";

/** A long curve with many convolutions: the lecture's picture, as control points. */
const DEFAULT: readonly XY[] = [
  [0.3, 1],
  [0.9, 3.4],
  [1.8, 0.4],
  [2.6, 3.6],
  [3.4, 0.5],
  [4.1, 3.2],
  [4.9, 0.7],
  [5.6, 3.5],
  [6.4, 0.6],
  [7.1, 3.1],
  [7.7, 1.4],
];
const MIN_POINTS = 3;
const MAX_POINTS = 24;
const SAMPLES = 200;
/** The parameter at which de Casteljau's construction is drawn. */
const S = 0.5;

/** Interpolations per point for 2 to MAX_POINTS control points, counted by the kernel's de Casteljau. */
const COUNTS = Array.from({ length: MAX_POINTS - 1 }, (_, i) => {
  const k = i + 2;
  return {
    points: k,
    cost: deCasteljau(
      Array.from({ length: k }, (): XY => [0, 0]),
      0,
    ).interpolations,
  };
});

/** The point the last step moves, before the reader has moved one: the middle one. */
const demoIndex = (ps: readonly XY[]) => Math.floor(ps.length / 2);

/** How far the last step's demonstration moves the middle point: across the curve, into the open. */
const DEMO_MOVE = 2.2;
/**
 * The control points with the middle one moved down or up (the last step's demonstration): across the curve, so
 * that it stands clear of the curve and of the dashed curve before, with room for its name.
 */
const displaced = (ps: readonly XY[]): XY[] =>
  ps.map((p, j): XY => {
    if (j !== demoIndex(ps)) return p;
    const [lo, hi] = PLANE_BOX.y;
    const y = p[1] > (lo + hi) / 2 ? Math.max(lo + 0.2, p[1] - DEMO_MOVE) : Math.min(hi - 0.2, p[1] + DEMO_MOVE);
    return [p[0], y];
  });

/** A point of the curve moved when it moved by more than 10^-DIGITS; else it is the same to DIGITS decimal places. */
const DIGITS = 12;

/** Where "Add point" puts a new last point: a little to the right, on the other side of the middle. */
function nextPoint(ps: readonly XY[]): XY {
  const last = ps[ps.length - 1]!;
  const prev = ps[ps.length - 2] ?? last;
  return [Math.min(7.9, last[0] + 0.4), prev[1] > 2 ? 3.4 : 0.6];
}

export const anIssue = defineSlide({
  title: "An Issue",
  pages: "2",
  notes: `
    One Bézier curve for a long wiggly shape: 11 control points, so degree $n = 10$. Points can be added (button
    or a click on the figure) and removed.

    Steps: "Option 1: one Bézier curve" draws the curve. "de Casteljau at one point" shows every level of the
    construction at $s = 1/2$: the caption says $n(n+1)/2 = 55$ interpolations per point, 11,055 for the 201
    points drawn. "The cost grows as the square" adds the bar chart, 2 to 24 control points. "Every point pulls
    on the whole curve" moves the middle point across the curve and names it; the dashed curve is where the curve
    was, and de Casteljau's construction steps aside. The bar of this curve carries its count.

    Ask the room: from 12 to 24 control points, how much more work per point? Answer: 66 against 276 interpolations
    per point (the caption gives them as you add points), about four times: double the points, four times the work.

    Misconception: "more control points give more local control". Not in one Bézier curve: every basis function
    is positive on the whole open interval, so moving any point moves almost every point of the curve. Cost and
    locality together motivate piecewise curves.
  `,
  steps: [
    "Option 1: one Bézier curve",
    "de Casteljau at one point",
    "The cost grows as the square",
    "Every point pulls on the whole curve",
  ],
  state: {
    p: planePoints(DEFAULT, { count: [MIN_POINTS, MAX_POINTS] }),
    // The reader has moved a point, so the last step no longer shows the demonstration's move.
    moved: flag({ what: `the value of "moved"` }),
  },
  layout: { columns: "even" },
  build({ text, figure, state, set }) {
    paras(text, [
      "Suppose we are to model a long curve with many convolutions. How does the Bézier paradigm do?",
      [
        "Option 1: use as many control points as required to model the curve: one Bézier curve through all of them.",
        "Option 1: one Bézier curve",
      ],
      [
        "Problem: as the number of control points increases, the time to evaluate, which is $O(n^2)$, increases " +
          "as the square of this quantity. This can be very expensive.",
        "The cost grows as the square",
      ],
    ]);
    const chartHolder = block(text, "div", { className: "cost-chart-holder", from: "The cost grows as the square" });

    const f = planeFrame(figure, { width: 720, height: 420, layers: ["ghost", "curve", "levels", "polygon"] });
    f.svg.classed("draggable", true);
    const ghost = f.layer("ghost").append("path").attr("class", "ghost-curve");
    const curve = curveLayer(f.layer("curve"), { x: f.x, y: f.y, samplesPerSpan: SAMPLES, className: "bezier" });
    const levelsLayer = f.layer("levels");
    const levelsOf = casteljauLevels(levelsLayer, { x: f.x, y: f.y, r: 2.5 });
    const chartFrame = frame(chartHolder, {
      width: 540,
      height: 190,
      x: [2, MAX_POINTS],
      y: [0, 1],
      label: "",
      layers: ["bars"],
      // Room above the tallest bar for the count over this curve's bar.
      margin: { top: 26, right: 14, bottom: 56, left: 14 },
    });
    const chart = chartFrame.layer("bars");

    /** The control points on screen, from (state, step): the demonstration's move until the reader moves one. */
    let onScreen: readonly XY[] = DEFAULT;
    /** A drag's "before": the points when it started (the dashed curve), and the point it moves. */
    let dragBase: readonly XY[] | null = null;
    let dragging = false;
    let movedIndex = demoIndex(DEFAULT);

    const polygon = draggablePoints(f.layer("polygon"), {
      x: f.x,
      y: f.y,
      constrain: constrainToBox(PLANE_BOX),
      labelOf: (i, p) => `control point ${i + 1} of ${state().p.length} at (${p[0].toFixed(2)}, ${p[1].toFixed(2)})`,
      onMove(i, to) {
        // A drag starts from what is on screen; the dashed curve keeps the curve as it was.
        if (!dragging) dragBase = onScreen;
        dragging = true;
        movedIndex = i;
        set({ p: onScreen.map((p, j) => (j === i ? to : p)), moved: true });
      },
      onEnd: () => {
        dragging = false;
      },
    });

    const tools = toolbar(figure, [
      [
        "Add point",
        () => change([...state().p, nextPoint(state().p)]),
        "Add a control point at the end (or click the figure)",
      ],
      ["Remove point", () => change(state().p.slice(0, -1)), "Remove the last control point"],
    ]);
    tools.classList.add("no-swipe");
    const message = block(tools, "span", { className: "knot-message", role: "status" });
    const cost = para(figure, "", { from: "de Casteljau at one point", className: "caption" });
    const pull = para(figure, "", { from: "Every point pulls on the whole curve", className: "caption" });

    /** A new polygon from a button or a click: the demonstration's move shows on it again. */
    function change(next: readonly XY[]): void {
      const problem = set({ p: next, moved: false });
      message.textContent = problem === null ? "" : `The control polygon ${problem}`;
      if (problem === null) dragBase = null;
    }

    // Clicking on the figure (not on the polygon) adds a control point at the end of the polygon.
    f.svg.on("click", (event: MouseEvent) => {
      if (
        f
          .layer("polygon")
          .node()!
          .contains(event.target as Node)
      )
        return;
      const pt = svgPoint(f.svg.node()!, event);
      if (pt !== null) change([...state().p, [f.x.invert(pt.x), f.y.invert(pt.y)]]);
    });

    /** Interpolations per point against the number of control points, each bar from the kernel. */
    function drawChart(visible: boolean, n: number, ms: number): void {
      const cx = chartFrame.x;
      const cy = scaleLinear()
        .domain([0, COUNTS[COUNTS.length - 1]!.cost])
        .range([chartFrame.y(0), chartFrame.y(1)]);
      const bars = chart
        .selectAll<SVGRectElement, (typeof COUNTS)[number]>("rect.cost-bar")
        .data(COUNTS)
        .join("rect")
        .attr("class", "cost-bar");
      // The bars grow when the step is reached (from 0 when tweened; at once otherwise).
      if (!visible) bars.attr("y", cy(0)).attr("height", 0);
      tween(bars, visible ? ms : 0, {
        x: (d) => r2(cx(d.points) - 6),
        width: () => 12,
        y: (d) => r2(visible ? cy(d.cost) : cy(0)),
        height: (d) => r2(visible ? cy(0) - cy(d.cost) : 0),
      });
      bars.classed("current", (d) => d.points === n + 1);
      // This curve's bar carries its count, not only its colour: over its top, ending at its right edge (the bars
      // to its left are shorter, so the number stays clear of them).
      chart
        .selectAll<SVGTextElement, (typeof COUNTS)[number]>("text.chart-current")
        .data(visible ? COUNTS.filter((d) => d.points === n + 1) : [])
        .join("text")
        .attr("class", "chart-label chart-current")
        .attr("text-anchor", "end")
        .attr("x", (d) => r2(cx(d.points) + 6))
        .attr("y", (d) => r2(cy(d.cost)))
        .attr("dy", "-0.35em")
        .text((d) => String(d.cost));
      // Under the bars: how many control points (the first, the middle and the last bar), then what they count.
      const base = cy(0);
      const ticks = [2, (2 + MAX_POINTS) / 2, MAX_POINTS];
      chart
        .selectAll<SVGTextElement, number>("text.chart-tick")
        .data(visible ? ticks : [])
        .join("text")
        .attr("class", "chart-label chart-tick")
        .attr("text-anchor", "middle")
        .attr("x", (k) => r2(cx(k)))
        .attr("y", r2(base))
        .attr("dy", "1.1em")
        .text((k) => String(k));
      chart
        .selectAll("text.chart-title")
        .data(visible ? [0] : [])
        .join("text")
        .attr("class", "chart-label chart-title")
        .attr("text-anchor", "middle")
        .attr("x", r2((cx(2) + cx(MAX_POINTS)) / 2))
        .attr("y", r2(base))
        .attr("dy", "2.3em")
        .text(`interpolations per point, for 2 to ${MAX_POINTS} control points`);
      chartFrame.describe(
        "A bar chart: de Casteljau's interpolations per point grow as n(n+1)/2, from 1 for 2 control points " +
          `to ${COUNTS[COUNTS.length - 1]!.cost} for ${MAX_POINTS}; this curve has ${n + 1}.`,
      );
    }

    /** What moving one point changed: the old curve dashed, and how much of the curve moved. */
    function drawPull(shown: readonly XY[], base: readonly XY[], which: number): void {
      const ts = Array.from({ length: SAMPLES + 1 }, (_, i) => i / SAMPLES);
      const spline = bezierSpline(shown);
      const a = evaluateMany(bezierSpline(base), ts);
      const b = evaluateMany(spline, ts);
      let changed = 0;
      for (let i = 0; i <= SAMPLES; i++) {
        if (Math.hypot(a[2 * i]! - b[2 * i]!, a[2 * i + 1]! - b[2 * i + 1]!) > 10 ** -DIGITS) changed++;
      }
      const still = SAMPLES + 1 - changed;
      // Where the moved point's basis function is positive, the point pulls on the curve.
      const reach = ts.filter((t) => basis(spline.knots, spline.degree, t)[which]! > 0).length;
      ghost.attr(
        "d",
        ts.map((_, i) => `${i === 0 ? "M" : "L"}${r2(f.x(a[2 * i]!))},${r2(f.y(a[2 * i + 1]!))}`).join(""),
      );
      pull.replaceChildren(
        changed === 0
          ? "Drag any control point: the dashed curve will keep where the curve was."
          : `Control point ${which + 1} pulls on ${reach} of the ${SAMPLES + 1} points drawn (its basis function ` +
              `is positive there): ${changed} moved` +
              (still === 0 ? "" : `, ${still} stayed the same to ${DIGITS} decimal places`) +
              ". Dashed: the curve before.",
      );
    }

    return ({ p, moved }, step, how) => {
      // A new step, a link or Reset: the dashed curve starts again from what is shown.
      if (how.cause !== "edit") dragBase = null;
      message.textContent = "";
      const pulling = step.from("Every point pulls on the whole curve");
      const shown = pulling && !moved ? displaced(p) : p;
      onScreen = shown;
      const n = shown.length - 1;
      curve.draw(bezierSpline(shown));
      // The point that pulls is named on the figure, as the caption names it.
      const which = moved ? movedIndex : demoIndex(p);
      polygon.draw(shown, { textOf: (i) => (pulling && i === which ? `point ${i + 1}` : null) });
      f.show("curve", step.from("Option 1: one Bézier curve"));
      const construction = deCasteljau(shown, S);
      const perPoint = construction.interpolations;
      // The equations stay on one line each.
      const equation = (text: string) =>
        Object.assign(document.createElement("span"), { className: "equation", textContent: text });
      cost.replaceChildren(
        `${p.length} control points, `,
        equation(`degree n = ${n}`),
        ": de Casteljau takes ",
        equation(`n(n+1)/2 = ${perPoint}`),
        ` interpolations per point, ${(perPoint * (SAMPLES + 1)).toLocaleString("en")} for the ${SAMPLES + 1} ` +
          "points drawn.",
      );

      // de Casteljau's levels at s = 1/2, from the kernel's construction; they step aside for the last step's pull.
      const casteljau = step.from("de Casteljau at one point") && !pulling;
      const levels = casteljau ? construction.levels.slice(1).map(xys) : [];
      levelsOf.draw(levels);
      levelsLayer
        .selectAll<SVGCircleElement, XY>("circle.value")
        .data(casteljau ? [xy(construction.value)] : [])
        .join("circle")
        .attr("class", "value")
        .attr("r", 6)
        .attr("cx", (q) => r2(f.x(q[0])))
        .attr("cy", (q) => r2(f.y(q[1])));

      drawChart(step.from("The cost grows as the square"), n, how.ms);
      if (pulling) drawPull(shown, moved ? (dragBase ?? shown) : p, which);
      else {
        ghost.attr("d", null);
        pull.replaceChildren("");
      }
      f.describe(
        `${step.from("Option 1: one Bézier curve") ? "One Bézier curve" : "A long curve's"} ${p.length} control ` +
          `points${casteljau ? `; de Casteljau at s = 1/2 takes ${perPoint} interpolations` : ""}` +
          `${pulling ? `; point ${which + 1} has moved, the dashed curve is the curve before` : ""}.`,
      );
    };
  },
});
