/**
 * The page that `npm run bench` drags in Chromium: a cubic spline with 1000 control points on
 * non-uniform knots, drawn exactly (a cubic Bézier segment per knot span) with the deck's own
 * figure toolkit. The curve redraws only what changed, and the kernel recomputes only the
 * Bezier pieces the moved point acts on (curveLayer's update, through withPoint). For comparison,
 * ?mode=rebuild redraws only what changed but hands the figure a spline it cannot derive from the
 * one it drew (a new knots array on every move), so that the kernel checks it and computes all its
 * pieces anew, as before withPoint; ?mode=full redraws everything on each move.
 */
import { draggablePoints } from "../src/figures/points.js";
import type { XY } from "../src/figures/xy.js";
import { curveLayer } from "../src/figures/curve.js";
import { frame } from "../src/figures/frame.js";
import type { Spline } from "../src/kernel/index.js";

const N = 1000;
const mode = new URLSearchParams(location.search).get("mode");
const full = mode === "full";
let seed = 7;
const rand = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
const knots: number[] = [0, 0, 0];
let x = 0;
for (let i = 0; i < N - 4; i++) knots.push((x += 0.5 + rand()));
x += 0.5 + rand();
knots.push(x, x, x);
let points: XY[] = Array.from({ length: N }, (_, i) => [(x * i) / (N - 1), 2 + 1.5 * Math.sin(i / 7) + rand()]);
const f = frame(document.getElementById("figure")!, {
  width: 1200,
  height: 500,
  x: [0, x],
  y: [0, 5],
  label: "drag benchmark",
  layers: ["curve", "polygon"],
});
const spline = (): Spline => ({ degree: 3, knots, points });
const curve = curveLayer(f.layer("curve"), { x: f.x, y: f.y, samplesPerSpan: 24 });
const times: number[] = [];
const polygon = draggablePoints(f.layer("polygon"), {
  x: f.x,
  y: f.y,
  radius: 3,
  labelOf: (i) => `point ${i + 1}`,
  onMove(i, to) {
    const t0 = performance.now();
    points = points.map((p, j) => (j === i ? to : p));
    if (full) {
      curve.draw(spline());
      polygon.draw(points);
    } else {
      curve.update(mode === "rebuild" ? { degree: 3, knots: [...knots], points } : spline(), i);
      polygon.update(points, i);
    }
    times.push(performance.now() - t0);
  },
});
curve.draw(spline());
polygon.draw(points);
Object.assign(window, {
  __dragTimes: times,
  __samples: curve.paths().reduce((n, d) => n + (d.match(/[MLQC]/g)?.length ?? 0), 0),
});
document.body.dataset.ready = "true";
