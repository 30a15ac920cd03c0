import { scaleLinear } from "d3-scale";
import { controlPolygon, type XY } from "../figures/controlPolygon.js";
import { curveLayer } from "../figures/curve.js";
import { svgPoint } from "../figures/drag.js";
import { frame, r2 } from "../figures/frame.js";
import { tween } from "../figures/motion.js";
import type { SlideSpec } from "../deck/types.js";
import { basis, deCasteljau, evaluateMany, type Spline } from "../kernel/index.js";
import { columns, decodePoints, encodePoints, para, reveal, toolbar } from "./layout.js";

/** A long curve with many convolutions: the lecture's picture, as control points. */
const DEFAULT: XY[] = [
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

/** The Bezier curve of points, as the kernel's degree n spline on the knot vector [0..0, 1..1]. */
export function bezierSpline(points: readonly XY[]): Spline {
  const D = points.length - 1;
  return { degree: D, knots: [...Array<number>(D).fill(0), ...Array<number>(D).fill(1)], points };
}

export const anIssue: SlideSpec = {
  title: "An Issue",
  pages: "2",
  steps: [
    "Option 1: one Bézier curve",
    "de Casteljau at one point",
    "The cost grows as the square",
    "Every point pulls on the whole curve",
  ],
  build(root, ctx) {
    const { text, figure } = columns(root, "figure");
    para(text, "Suppose we are to model a long curve with many convolutions. How does the Bézier paradigm do?");
    para(
      text,
      "Option 1: use as many control points as required to model the curve: one Bézier curve through all of them.",
      1,
    );
    para(
      text,
      "Problem: as the number of control points increases, the time to evaluate, which is $O(n^2)$, increases as the square of this quantity. This can be very expensive.",
      3,
    );
    const chartHolder = document.createElement("div");
    chartHolder.className = "cost-chart-holder";
    chartHolder.dataset.from = "3";
    text.append(chartHolder);

    let points = DEFAULT.map((p) => [...p] as XY);
    let step = 0;
    /** At the last step, before the reader drags anything, the middle point is shown moved. */
    let touched = false;
    let dragging = false;
    let dragBase: XY[] | null = null;
    let movedIndex = Math.floor(DEFAULT.length / 2);
    const demoIndex = () => Math.floor(points.length / 2);
    const displaced = (ps: readonly XY[]): XY[] =>
      ps.map((p, j) => (j === demoIndex() ? ([p[0], p[1] > 2 ? p[1] - 1.4 : p[1] + 1.4] as XY) : p));
    /** The control points on screen: derived from (points, step, touched), nothing else. */
    const shown = (): XY[] => (step >= 4 && !touched ? displaced(points) : points);
    const f = frame(figure, {
      width: 720,
      height: 420,
      x: [0, 8],
      y: [0, 4],
      label: "",
      layers: ["ghost", "curve", "levels", "polygon"],
      margin: { top: 12, right: 12, bottom: 12, left: 12 },
    });
    f.svg.classed("draggable", true);
    const ghost = f.layer("ghost").append("path").attr("class", "ghost-curve");
    const curve = curveLayer(f.layer("curve"), { x: f.x, y: f.y, samplesPerSpan: SAMPLES, className: "bezier" });
    const levelsLayer = f.layer("levels");
    const chartFrame = frame(chartHolder, {
      width: 420,
      height: 150,
      x: [2, MAX_POINTS],
      y: [0, 1],
      label: "",
      layers: ["bars"],
      margin: { top: 8, right: 8, bottom: 30, left: 8 },
    });
    const chart = chartFrame.layer("bars");

    const polygon = controlPolygon(f.layer("polygon"), {
      x: f.x,
      y: f.y,
      clamp: { x: [0, 8], y: [0, 4] },
      label: (i, p) => `control point ${i + 1} of ${points.length} at (${p[0].toFixed(2)}, ${p[1].toFixed(2)})`,
      onMove(i, to) {
        if (!dragging) {
          // A drag starts from what is on screen; the ghost keeps the curve as it was.
          points = shown();
          touched = true;
          dragBase = points;
          dragging = true;
        }
        points = points.map((p, j) => (j === i ? to : p));
        movedIndex = i;
        draw(0);
      },
      onEnd: () => {
        dragging = false;
        ctx.stateChanged();
      },
    });

    // Clicking on the figure's background adds a control point at the end of the polygon.
    f.svg.on("click", (event: MouseEvent) => {
      if ((event.target as Element).closest(".handle")) return;
      const pt = svgPoint(f.svg.node()!, event);
      if (pt === null || points.length >= MAX_POINTS) return;
      setPoints([...points, [f.x.invert(pt.x), f.y.invert(pt.y)]]);
    });

    const tools = toolbar(figure, [
      [
        "Add point",
        () => setPoints([...points, nextPoint(points)]),
        "Add a control point at the end (or click the figure)",
      ],
      [
        "Remove point",
        () => setPoints(points.length > 3 ? points.slice(0, -1) : points),
        "Remove the last control point",
      ],
      ["Reset", () => setPoints(DEFAULT.map((p) => [...p] as XY)), "Back to the lecture's example"],
    ]);
    tools.classList.add("no-swipe");
    const cost = para(figure, "", 2);
    cost.classList.add("caption");
    const pull = para(figure, "", 4);
    pull.classList.add("caption");

    function setPoints(next: XY[]): void {
      points = next.slice(0, MAX_POINTS);
      touched = false;
      dragBase = null;
      draw(0);
      ctx.stateChanged();
    }

    /**
     * Everything on screen from (points, step). `moved` names a point just dragged from `before`,
     * to show what the drag changed.
     */
    function draw(ms: number): void {
      const visible = shown();
      const n = visible.length - 1;
      const spline = bezierSpline(visible);
      curve.draw(spline);
      polygon.draw(visible);
      f.layer("curve").classed("later", step < 1);
      const construction = deCasteljau(visible, S);
      const perPoint = construction.interpolations;
      cost.replaceChildren(
        `${points.length} control points, degree n = ${n}: de Casteljau takes n(n+1)/2 = ${perPoint} interpolations per point, ${(perPoint * (SAMPLES + 1)).toLocaleString("en")} for the ${SAMPLES + 1} points drawn.`,
      );

      // de Casteljau's levels at s = 1/2, from the kernel's construction.
      const levels = step >= 2 ? construction.levels.slice(1) : [];
      const lv = levelsLayer
        .selectAll<SVGGElement, number[][]>("g.level")
        .data(levels)
        .join((enter) => {
          const g = enter.append("g").attr("class", "level");
          g.append("polyline");
          return g;
        });
      lv.select("polyline").attr("points", (level) =>
        level.map((p) => `${r2(f.x(p[0]!))},${r2(f.y(p[1]!))}`).join(" "),
      );
      lv.selectAll<SVGCircleElement, number[]>("circle")
        .data((level) => level)
        .join("circle")
        .attr("r", 2.5)
        .attr("cx", (p) => r2(f.x(p[0]!)))
        .attr("cy", (p) => r2(f.y(p[1]!)));
      levelsLayer
        .selectAll("circle.value")
        .data(step >= 2 ? [construction.value] : [])
        .join("circle")
        .attr("class", "value")
        .attr("r", 6)
        .attr("cx", (p) => r2(f.x(p[0]!)))
        .attr("cy", (p) => r2(f.y(p[1]!)));

      drawChart(step >= 3, n, ms);
      drawPull(visible);
      f.describe(
        `${step >= 1 ? "One Bézier curve" : "A long curve's"} ${points.length} control points${step >= 2 ? `; de Casteljau at s = 1/2 takes ${perPoint} interpolations` : ""}.`,
      );
    }

    /** Interpolations per point against the number of control points, each bar from the kernel. */
    function drawChart(visible: boolean, n: number, ms: number): void {
      const counts = COUNTS;
      const cx = chartFrame.x;
      const cy = scaleLinear()
        .domain([0, counts[counts.length - 1]!.cost])
        .range([chartFrame.y(0), chartFrame.y(1)]);
      const bars = chart
        .selectAll<SVGRectElement, (typeof counts)[number]>("rect.bar")
        .data(counts)
        .join("rect")
        .attr("class", "bar");
      // The bars grow when the step is reached (from 0 when tweened; at once otherwise).
      if (!visible) bars.attr("y", cy(0)).attr("height", 0);
      tween(bars, visible ? ms : 0, {
        x: (d) => r2(cx(d.points) - 6),
        width: () => 12,
        y: (d) => r2(visible ? cy(d.cost) : cy(0)),
        height: (d) => r2(visible ? cy(0) - cy(d.cost) : 0),
      });
      bars.classed("current", (d) => d.points === n + 1);
      chart
        .selectAll("text.chart-label")
        .data([0])
        .join("text")
        .attr("class", "chart-label")
        .attr("x", 8)
        .attr("y", 140)
        .text(`interpolations per point of the curve, for 2 to ${MAX_POINTS} control points: now ${n + 1}`);
      chartFrame.describe(
        `A bar chart: de Casteljau's interpolations per point grow as n(n+1)/2, from 1 for 2 control points to ${counts[counts.length - 1]!.cost} for ${MAX_POINTS}; this curve has ${n + 1}.`,
      );
    }

    /** What moving one point changed: the old curve as a ghost, and how much of the curve moved. */
    function drawPull(visible: readonly XY[]): void {
      if (step < 4) {
        ghost.attr("d", null);
        pull.replaceChildren("");
        return;
      }
      const base = touched ? (dragBase ?? visible) : points;
      const which = touched ? movedIndex : demoIndex();
      const ts = Array.from({ length: SAMPLES + 1 }, (_, i) => i / SAMPLES);
      const a = evaluateMany(bezierSpline(base), ts);
      const b = evaluateMany(bezierSpline(visible), ts);
      let changed = 0;
      for (let i = 0; i <= SAMPLES; i++)
        if (Math.hypot(a[2 * i]! - b[2 * i]!, a[2 * i + 1]! - b[2 * i + 1]!) > 1e-12) changed++;
      // Where the moved point's basis function is positive, the point pulls on the curve.
      const spline = bezierSpline(visible);
      const reach = ts.filter((t) => basis(spline.knots, spline.degree, t)[which]! > 0).length;
      ghost.attr(
        "d",
        ts.map((_, i) => `${i === 0 ? "M" : "L"}${r2(f.x(a[2 * i]!))},${r2(f.y(a[2 * i + 1]!))}`).join(""),
      );
      pull.replaceChildren(
        changed === 0
          ? "Drag any control point: the dashed curve will keep where the curve was."
          : `Control point ${which + 1} pulls on ${reach} of the ${SAMPLES + 1} points drawn (its basis function is positive there); ${changed} moved by more than 10⁻¹². Dashed: the curve before.`,
      );
    }

    return {
      show(k, animate) {
        if (k !== step) dragBase = null;
        step = k;
        reveal(root, k);
        draw(animate ? ctx.duration() : 0);
      },
      state: () => ({
        ...(encodePoints(points) === encodePoints(DEFAULT) ? {} : { p: encodePoints(points) }),
        ...(touched ? { moved: "1" } : {}),
      }),
      restore(params) {
        // moved=1: the reader has moved a point, so the last step no longer shows the demonstration's move.
        const p = params.get("p");
        const decoded = p === null ? DEFAULT.map((q) => [...q]) : decodePoints(p, 2);
        if (decoded === null || decoded.length < 3 || decoded.length > MAX_POINTS) {
          return `The control points in this link could not be read (they should be 3 to ${MAX_POINTS} pairs x,y); "An Issue" keeps what it shows.`;
        }
        points = decoded as [number, number][];
        touched = params.get("moved") === "1";
        dragBase = null;
        return null;
      },
    };
  },
};

function nextPoint(points: readonly XY[]): XY {
  const last = points[points.length - 1]!;
  const prev = points[points.length - 2] ?? last;
  return [Math.min(7.9, last[0] + 0.4), prev[1] > 2 ? 3.4 : 0.6];
}
