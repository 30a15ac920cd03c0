import { points } from "../deck/codecs.js";
import { defineSlide } from "../deck/slide.js";
import { constrainToBox } from "../figures/constrain.js";
import { curveLayer } from "../figures/curve.js";
import { frame } from "../figures/frame.js";
import { knotAxis } from "../figures/knotAxis.js";
import { PLANE_BOX } from "../figures/planeFigure.js";
import { draggablePoints } from "../figures/points.js";
import type { XY } from "../figures/xy.js";
import { dimension } from "../kernel/index.js";

const KNOTS = [0, 0, 0, 1, 2, 3, 4, 4, 4];
const DEGREE = 3;
const DEFAULT: readonly XY[] = [
  [0.4, 1.2],
  [1.2, 3.6],
  [2.6, 0.6],
  [4, 3.3],
  [5.4, 0.9],
  [6.8, 3.4],
  [7.6, 1.6],
];

export const title = defineSlide({
  title: "B-Splines",
  pages: "1",
  steps: [],
  state: {
    p: points({ what: "the control polygon", initial: DEFAULT, box: PLANE_BOX }),
  },
  build({ root, state, set }) {
    root.classList.add("title-slide");
    root.innerHTML = `
      <p class="author">Milind Sohoni</p>
      <p class="hint">Press <kbd>→</kbd> or <kbd>Space</kbd> to step through, <kbd>O</kbd> for the contents,
        <kbd>?</kbd> for every key. Drag the points.</p>`;
    const holder = document.createElement("div");
    holder.className = "title-figure";
    root.append(holder);
    const f = frame(holder, {
      width: 1000,
      height: 330,
      x: [...PLANE_BOX.x],
      y: [...PLANE_BOX.y],
      label: "",
      layers: ["curve", "polygon", "knots"],
      margin: { top: 10, right: 10, bottom: 50, left: 10 },
    });
    const curve = curveLayer(f.layer("curve"), { x: f.x, y: f.y });
    const axis = knotAxis(f.layer("knots"), {
      x: f.x.copy().domain([KNOTS[0]!, KNOTS[KNOTS.length - 1]!]),
      baseline: 305,
    });
    const polygon = draggablePoints(f.layer("polygon"), {
      x: f.x,
      y: f.y,
      constrain: constrainToBox(PLANE_BOX),
      labelOf: (i, p) => `control point ${i + 1} at (${p[0].toFixed(1)}, ${p[1].toFixed(1)})`,
      onMove: (i, to) => set({ p: state().p.map((q, j) => (j === i ? to : q)) }),
    });
    axis.draw(KNOTS, DEGREE);
    f.describe(
      `A cubic B-spline on the knot vector [${KNOTS.join(",")}]: ` +
        `${dimension(KNOTS, DEGREE)} control points, which can be dragged.`,
    );

    return ({ p }) => {
      curve.draw({ degree: DEGREE, knots: KNOTS, points: p });
      polygon.draw(p);
    };
  },
});
