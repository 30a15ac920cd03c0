import { optional, points } from "../deck/codecs.js";
import { defineSlide } from "../deck/slide.js";
import type { Box } from "../figures/constrain.js";
import { formatFraction } from "../figures/fraction.js";
import { functionFigure } from "../figures/functionFigure.js";
import { planeFigure } from "../figures/planeFigure.js";
import { xiMarks } from "../figures/xiMarks.js";
import { overGreville, type XY } from "../figures/xy.js";
import { greville } from "../kernel/index.js";
import { O, O_VALUES, controlValues, functionSpline } from "../lecture/index.js";
import { block, para, toolbar } from "./layout.js";

/** Where the control values (up and down) and the plane points (anywhere) may go. */
const Y: readonly [number, number] = [-0.5, 3.5];
const PLANE: Box = { x: [-0.3, 4.3], y: Y };
const functionOf = (values: readonly number[]) => functionSpline(O, values);

export const controlPolygonSlide = defineSlide({
  title: "The Control Polygon",
  pages: "16",
  notes: `
    One control point per Greville abscissa. The figure is a function on O: $Gr(O)$ on the real line, a value
    over each $\\xi_i$, and the curve.

    Steps: "Gr(β) on the real line" marks the 5 abscissae 0, 2/3, 2, 10/3, 4. "A control point over each ξᵢ"
    puts the points $(\\xi_i, p_i)$ above them; drag them up and down. "The polygon, and its curve" draws the
    spline, and the button "Plane curve / function" switches to the same knot vector with points free in the
    plane.

    Ask the room: for a function, can I drag a control point sideways? Answer: no. Its position along the axis
    is $\\xi_i$, fixed by the knot vector; only its value moves. In the plane version both coordinates are data,
    and the curve is traced by a parameter $t$ that is no longer the horizontal axis.

    Misconception: the control points sit over the Greville abscissae, not over the knots (2/3 and 10/3 are no knots
    of O), and the curve does not pass through them, except at the two ends. The polygon is a rough sketch of the
    function; the next pages refine it by inserting knots until it touches the curve.
  `,
  steps: ["Gr(β) on the real line", "A control point over each ξᵢ", "The polygon, and its curve"],
  state: {
    v: controlValues(O_VALUES, Y),
    plane: optional(points({ what: "the plane points", initial: overGreville(functionOf(O_VALUES)), box: PLANE })),
  },
  layout: { columns: "even", dense: true },
  build({ text, figure, set, state }) {
    para(
      text,
      "Assign to each element $\\xi_i$ of $Gr(\\beta)$ a control point. Locate the set $Gr(\\beta)$ on the real " +
        "line and form the control polygon.",
    );
    para(
      text,
      "For a function the control point over $\\xi_i$ is $(\\xi_i, p_i)$: drag the values up and down.",
      "A control point over each ξᵢ",
    );
    para(
      text,
      "The same construction makes a plane curve when the points may move in both directions: switch below.",
      "The polygon, and its curve",
    );
    const xi = greville(O.knots, O.degree);
    const holder = block(figure, "div");
    const fig = functionFigure(holder, {
      width: 620,
      height: 380,
      yDomain: [...Y],
      onChange(v) {
        message.textContent = set({ v }) ?? "";
      },
      layers: ["marks"],
    });
    const planeHolder = block(figure, "div");
    const planeFig = planeFigure(planeHolder, {
      width: 620,
      height: 380,
      box: PLANE,
      margin: { top: 14, right: 16, bottom: 26, left: 40 },
      name: (i) => `control point ${i + 1}`,
      onMove(i, to) {
        const plane = (state().plane ?? []).map((p, j): XY => (j === i ? to : p));
        message.textContent = set({ plane }) ?? "";
      },
    });
    const tools = toolbar(figure, [
      [
        "Plane curve / function",
        () => {
          const { v, plane } = state();
          message.textContent = set({ plane: plane === null ? overGreville(functionOf(v)) : null }) ?? "";
        },
      ],
    ]);
    tools.dataset.from = "The polygon, and its curve";
    const message = block(figure, "p", { className: "knot-message", role: "status" });

    return ({ v, plane }, step) => {
      const marks = step.from("Gr(β) on the real line");
      const polygon = step.from("A control point over each ξᵢ");
      const curve = step.from("The polygon, and its curve");
      holder.hidden = plane !== null;
      planeHolder.hidden = plane === null;
      fig.draw(functionOf(v), { visible: { polygon, graph: curve } });
      const f = fig.frame;
      xiMarks(f.layer("marks"), f.x, f.y(0) + 2, marks ? xi : []);
      f.describe(
        `Gr(O) = {${xi.map(formatFraction).join(", ")}} on the real line` +
          (polygon ? `, with the control values ${v.map((p) => p.toFixed(2)).join(", ")} over them` : "") +
          (curve ? ", and the curve they control" : "") +
          ".",
      );
      planeFig.show("polygon", polygon);
      planeFig.show("curve", curve);
      if (plane !== null) {
        planeFig.draw({ degree: O.degree, knots: O.knots, points: plane });
        planeFig.frame.describe(
          `The same knot vector O with ${plane.length} control points in the plane: ` +
            `${plane.map((p) => `(${p[0].toFixed(1)}, ${p[1].toFixed(1)})`).join(", ")}.`,
        );
      }
    };
  },
});
