import { defineSlide } from "../deck/slide.js";
import { knotAxis } from "../figures/knotAxis.js";
import { planeFigure } from "../figures/planeFigure.js";
import type { XY } from "../figures/xy.js";
import { dimension } from "../kernel/index.js";
import { planePoints } from "../lecture/index.js";
import { block } from "./layout.js";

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

/**
 * What the title page says under its title, and the class of its body. build() writes it; the build writes it
 * into index.html too, under the title, so that the page's first paint shows it where the deck puts it
 * (vite.config.ts).
 */
export const titleWords = {
  className: "title-slide",
  html: `
      <p class="author">Milind Sohoni</p>
      <p class="hint caption">Press <kbd>→</kbd> or <kbd>Space</kbd> to step through, <kbd>O</kbd> for the contents,
        <kbd>?</kbd> for every key. Drag the points.</p>`,
};

export const title = defineSlide({
  title: "B-Splines",
  pages: "1",
  notes: `
    The title page, and already the whole lecture in one picture: a cubic B-spline on the knot vector
    [0,0,0,1,2,3,4,4,4] with its 7 control points. The axis under the curve shows the knots, one dot per occurrence.
    There are no steps; the room can drag any point.

    Drag the second point slowly and let the room watch: only the left part of the curve follows, the part over
    [0, 2]. Then drag the middle one, the 4th: it pulls on the whole curve. Say that by the end of the hour they
    will know why, how to count the 7 points from the knot vector, and how to evaluate the curve by inserting
    knots.

    Ask the room: if I drag one point, does the whole curve move? Answer: it depends on the point and the knots.
    The 2nd point acts on [0, 2] only, the 1st on [0, 1]; a single Bézier curve would move everywhere, and that is
    the issue of the next page.

    Misconception: the curve is not a smooth line drawn through the points. It passes through the first and the
    last control point only; the others pull on it from a distance.
  `,
  steps: [],
  state: {
    p: planePoints(DEFAULT),
  },
  build({ root, state, set }) {
    root.classList.add(titleWords.className);
    root.innerHTML = titleWords.html;
    const fig = planeFigure(block(root, "div", { className: "title-figure" }), {
      width: 1000,
      height: 330,
      margin: { top: 10, right: 10, bottom: 50, left: 10 },
      over: ["knots"],
      // Named as every plane figure names its points, to 0.01: an arrow key moves 1% of the box.
      name: (i) => `control point ${i + 1}`,
      onMove: (i, to) => set({ p: state().p.map((q, j) => (j === i ? to : q)) }),
    });
    const f = fig.frame;
    const axis = knotAxis(f.layer("knots"), {
      x: f.x.copy().domain([KNOTS[0]!, KNOTS[KNOTS.length - 1]!]),
      baseline: 305,
    });
    axis.draw(KNOTS, DEGREE);
    f.describe(
      `A cubic B-spline on the knot vector [${KNOTS.join(",")}]: ` +
        `${dimension(KNOTS, DEGREE)} control points, which can be dragged.`,
    );

    return ({ p }) => fig.draw({ degree: DEGREE, knots: KNOTS, points: p });
  },
});
