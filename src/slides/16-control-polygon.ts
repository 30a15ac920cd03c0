import { numbers, optional, points } from "../deck/codecs.js";
import { defineSlide } from "../deck/slide.js";
import { constrainToBox, type Box } from "../figures/constrain.js";
import { curveLayer } from "../figures/curve.js";
import { formatFraction } from "../figures/fraction.js";
import { frame } from "../figures/frame.js";
import { functionFigure } from "../figures/functionFigure.js";
import { draggablePoints } from "../figures/points.js";
import { xiMarks } from "../figures/xiMarks.js";
import { overGreville, type XY } from "../figures/xy.js";
import { greville, type Spline } from "../kernel/index.js";
import { O, O_VALUES } from "../lecture/index.js";
import { columns, para, toolbar } from "./layout.js";

/** Where the control values (up and down) and the plane points (anywhere) may go. */
const Y: readonly [number, number] = [-0.5, 3.5];
const PLANE: Box = { x: [-0.3, 4.3], y: Y };
const functionOf = (values: readonly number[]): Spline => ({
  degree: O.degree,
  knots: O.knots,
  points: values.map((v) => [v]),
});

export const controlPolygonSlide = defineSlide({
  title: "The Control Polygon",
  pages: "16",
  steps: ["Gr(β) on the real line", "A control point over each ξᵢ", "The polygon, and its curve"],
  state: {
    v: numbers({
      what: "the control values",
      initial: O_VALUES,
      length: O_VALUES.length,
      min: Y[0],
      max: Y[1],
    }),
    plane: optional(points({ what: "the plane points", initial: overGreville(functionOf(O_VALUES)), box: PLANE })),
  },
  build({ root, set, state }) {
    const { text, figure } = columns(root, "even");
    root.classList.add("dense");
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
    const holder = document.createElement("div");
    figure.append(holder);
    const fig = functionFigure(holder, {
      width: 620,
      height: 380,
      yDomain: [...Y],
      onChange(v) {
        message.textContent = set({ v }) ?? "";
      },
      layers: ["marks"],
    });
    const planeHolder = document.createElement("div");
    figure.append(planeHolder);
    const pf = frame(planeHolder, {
      width: 620,
      height: 380,
      x: [...PLANE.x],
      y: [...PLANE.y],
      label: "",
      layers: ["curve", "polygon"],
      margin: { top: 14, right: 16, bottom: 26, left: 40 },
    });
    const planeCurve = curveLayer(pf.layer("curve"), { x: pf.x, y: pf.y, samplesPerSpan: 60 });
    const planePolygon = draggablePoints(pf.layer("polygon"), {
      x: pf.x,
      y: pf.y,
      constrain: constrainToBox(PLANE),
      labelOf: (i, p) => `control point ${i + 1} at (${p[0].toFixed(2)}, ${p[1].toFixed(2)})`,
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
    const message = para(figure, "");
    message.classList.add("knot-message");
    message.setAttribute("role", "status");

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
      pf.show("polygon", polygon);
      pf.show("curve", curve);
      if (plane !== null) {
        planeCurve.draw({ degree: O.degree, knots: O.knots, points: plane });
        planePolygon.draw(plane);
        pf.describe(
          `The same knot vector O with ${plane.length} control points in the plane: ` +
            `${plane.map((p) => `(${p[0].toFixed(1)}, ${p[1].toFixed(1)})`).join(", ")}.`,
        );
      }
    };
  },
});
