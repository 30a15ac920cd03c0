import { optional, points } from "../deck/codecs.js";
import { defineSlide } from "../deck/slide.js";
import type { Box } from "../figures/constrain.js";
import { formatFraction, fractionTex } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
import { groups } from "../figures/groups.js";
import { sub } from "../figures/knotAxis.js";
import { prose } from "../figures/math.js";
import { functionFigure } from "../figures/functionFigure.js";
import { planeFigure } from "../figures/planeFigure.js";
import { xiMarks } from "../figures/xiMarks.js";
import { overGreville, type XY } from "../figures/xy.js";
import { distinctKnots, greville, knotRuns } from "../kernel/index.js";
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

    Steps: at first the knots of O on the line, a dot for each (0 and 4 three times, 2 once). "Gr(β) on the
    real line" marks the 5 abscissae 0, 2/3, 2, 10/3, 4: two of them are no knots. "A control point over each ξᵢ"
    puts the points $(\\xi_i, p_i)$ above them; drag them up and down. "The polygon, and its curve" draws the
    spline, and the button "Plane curve / function" switches to the same knot vector with points free in the
    plane.

    Ask the room: for a function, can I drag a control point sideways? Answer: no. Its position along the axis
    is $\\xi_i$, fixed by the knot vector; only its value moves. In the plane both coordinates are data.

    Misconception: the control points sit over the Greville abscissae, not over the knots (2/3 and 10/3 are no
    knots of O), and the curve passes through them only at the two ends. The next pages refine the polygon by
    inserting knots.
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
    const runs = knotRuns(O.knots);
    const holder = block(figure, "div");
    const fig = functionFigure(holder, {
      width: 620,
      height: 380,
      yDomain: [...Y],
      // The ticks at the knots; the ξᵢ get a row of their own under them.
      xTicks: (sp) => distinctKnots(sp.knots, sp.degree),
      breakLabels: false,
      // No 0 beside the axis: the control point over ξ₁ = 0 has its name there.
      yTicks: [1, 2, 3],
      margin: { top: 14, right: 30, bottom: 40, left: 40 },
      onChange(v) {
        message.textContent = set({ v }) ?? "";
      },
      under: ["knots"],
      layers: ["marks"],
      points: { textOf: (i) => `p${sub(i + 1)}` },
    });
    const planeHolder = block(figure, "div");
    const planeFig = planeFigure(planeHolder, {
      width: 620,
      height: 380,
      box: PLANE,
      margin: { top: 30, right: 30, bottom: 30, left: 40 },
      name: (i) => `control point ${i + 1}`,
      points: { textOf: (i) => `p${sub(i + 1)}` },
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
    const caption = para(figure, "", { className: "caption" });
    figure.insertBefore(caption, tools);

    return ({ v, plane }, step) => {
      const marks = step.from("Gr(β) on the real line");
      const polygon = step.from("A control point over each ξᵢ");
      const curve = step.from("The polygon, and its curve");
      holder.hidden = plane !== null;
      planeHolder.hidden = plane === null;
      fig.draw(functionOf(v), { visible: { polygon, graph: curve, breaks: false } });
      const f = fig.frame;
      // The labels' row under the plot, clear of the y axis, which goes on below 0.
      xiMarks(f.layer("marks"), f.x, f.y(0), marks ? xi : [], { row: f.y(Y[0]) - f.y(0) });
      // The knots of O on the axis, a dot for each: 0 and 4 three times, 2 once.
      const stacks = groups(
        f.layer("knots"),
        "knot",
        runs,
        () => undefined,
        (r) => String(r.value),
      ).attr("transform", (r) => `translate(${r2(f.x(r.value))},${r2(f.y(0))})`);
      stacks
        .selectAll<SVGCircleElement, number>("circle")
        .data((r) => Array.from({ length: r.multiplicity }, (_, j) => j))
        .join("circle")
        .attr("class", "knot-dot")
        .attr("r", 3.5)
        .attr("cy", (j) => -10 - j * 8);
      const knotsText = `[${O.knots.join(",")}]`;
      const notKnots = xi.filter((x) => !runs.some((r) => Math.abs(r.value - x) < 1e-9)).map(formatFraction);
      const words =
        plane !== null
          ? "The same knot vector with the points free in the plane: the curve is traced by a parameter $t$."
          : curve
            ? "The spline with these control points: it follows the polygon, and meets it only at its ends."
            : polygon
              ? "A control point $(\\xi_i, p_i)$ over each $\\xi_i$, and the control polygon through them."
              : marks
                ? `$Gr(O) = \\{${xi.map(fractionTex).join(", ")}\\}$, averages of ${O.degree} consecutive knots: ` +
                  `${notKnots.join(" and ")} are no knots.`
                : `The knots of $\\beta = O = ${knotsText}$ on the real line, a dot for each.`;
      caption.replaceChildren(prose(words, "span"));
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
