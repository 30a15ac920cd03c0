import { controlPolygon, type XY } from "../figures/controlPolygon.js";
import { curveLayer } from "../figures/curve.js";
import { frame } from "../figures/frame.js";
import { knotAxis } from "../figures/knotAxis.js";
import type { SlideSpec } from "../deck/types.js";
import { dimension, type Spline } from "../kernel/index.js";
import { pointsLink } from "./layout.js";

const KNOTS = [0, 0, 0, 1, 2, 3, 4, 4, 4];
const DEFAULT: XY[] = [
  [0.4, 1.2],
  [1.2, 3.6],
  [2.6, 0.6],
  [4, 3.3],
  [5.4, 0.9],
  [6.8, 3.4],
  [7.6, 1.6],
];

export const title: SlideSpec = {
  title: "B-Splines",
  pages: "1",
  steps: [],
  build(root, ctx) {
    root.classList.add("title-slide");
    root.innerHTML = `
      <p class="author">Milind Sohoni</p>
      <p class="hint">Press <kbd>→</kbd> or <kbd>Space</kbd> to step through, <kbd>O</kbd> for the contents, <kbd>?</kbd> for every key. Drag the points.</p>`;
    const holder = document.createElement("div");
    holder.className = "title-figure";
    root.append(holder);
    let points = DEFAULT.map((p) => [...p] as XY);
    const f = frame(holder, {
      width: 1000,
      height: 330,
      x: [0, 8],
      y: [0, 4],
      label: "",
      layers: ["curve", "polygon", "knots"],
      margin: { top: 10, right: 10, bottom: 50, left: 10 },
    });
    const spline = (): Spline => ({ degree: 3, knots: KNOTS, points });
    const curve = curveLayer(f.layer("curve"), { x: f.x, y: f.y });
    const axis = knotAxis(f.layer("knots"), { x: f.x.copy().domain([0, 4]), baseline: 305 });
    const polygon = controlPolygon(f.layer("polygon"), {
      x: f.x,
      y: f.y,
      clamp: { x: [0, 8], y: [0, 4] },
      label: (i, p) => `control point ${i + 1} at (${p[0].toFixed(1)}, ${p[1].toFixed(1)})`,
      onMove(i, to) {
        points = points.map((p, j) => (j === i ? to : p));
        curve.update(spline(), i);
        polygon.update(points, i);
        describe();
      },
      onEnd: () => ctx.stateChanged(),
    });
    const describe = () =>
      f.describe(
        `A cubic B-spline on the knot vector [${KNOTS.join(",")}]: ${dimension(KNOTS, 3)} control points, which can be dragged.`,
      );
    const draw = () => {
      curve.draw(spline());
      polygon.draw(points);
      axis.draw(KNOTS, 3);
      describe();
    };
    draw();
    return {
      show: () => draw(),
      ...pointsLink(
        () => points,
        (p) => ((points = p), draw()),
        DEFAULT,
      ),
    };
  },
};
