import { controlPolygon, type XY } from "../figures/controlPolygon.js";
import { curveLayer } from "../figures/curve.js";
import { formatFraction } from "../figures/fraction.js";
import { frame } from "../figures/frame.js";
import { functionFigure } from "../figures/functionFigure.js";
import { xiMarks } from "../figures/xiMarks.js";
import type { SlideSpec } from "../deck/types.js";
import { greville, type Spline } from "../kernel/index.js";
import { O as LECTURE_O, O_VALUES } from "../lecture/index.js";

const O = LECTURE_O.knots;
import { columns, decodePoints, decodeValues, encodeValues, para, reveal, toolbar } from "./layout.js";

export const controlPolygonSlide: SlideSpec = {
  title: "The Control Polygon",
  pages: "16",
  steps: ["Gr(β) on the real line", "A control point over each ξᵢ", "The polygon, and its curve"],
  build(root, ctx) {
    const { text, figure } = columns(root, "even");
    root.classList.add("dense");
    para(
      text,
      "Assign to each element $\\xi_i$ of $Gr(\\beta)$ a control point. Locate the set $Gr(\\beta)$ on the real line and form the control polygon.",
    );
    para(text, "For a function the control point over $\\xi_i$ is $(\\xi_i, p_i)$: drag the values up and down.", 2);
    para(
      text,
      "The same construction makes a plane curve when the points may move in both directions: switch below.",
      3,
    );
    const xi = greville(O, 3);
    let values = [...O_VALUES];
    let plane: XY[] | null = null;
    let step = 0;
    const holder = document.createElement("div");
    figure.append(holder);
    const fig = functionFigure(holder, {
      width: 620,
      height: 380,
      yDomain: [-0.5, 3.5],
      onChange(v) {
        values = v;
        draw();
      },
      onEnd: () => ctx.stateChanged(),
      layers: ["marks"],
    });
    const planeHolder = document.createElement("div");
    figure.append(planeHolder);
    const pf = frame(planeHolder, {
      width: 620,
      height: 380,
      x: [-0.3, 4.3],
      y: [-0.5, 3.5],
      label: "",
      layers: ["curve", "polygon"],
      margin: { top: 14, right: 16, bottom: 26, left: 40 },
    });
    const planeCurve = curveLayer(pf.layer("curve"), { x: pf.x, y: pf.y, samplesPerSpan: 60 });
    const planePolygon = controlPolygon(pf.layer("polygon"), {
      x: pf.x,
      y: pf.y,
      clamp: { x: [-0.3, 4.3], y: [-0.5, 3.5] },
      label: (i, p) => `control point ${i + 1} at (${p[0].toFixed(2)}, ${p[1].toFixed(2)})`,
      onMove(i, to) {
        plane = (plane ?? []).map((p, j) => (j === i ? to : p));
        draw();
      },
      onEnd: () => ctx.stateChanged(),
    });
    const tools = toolbar(figure, [
      [
        "Plane curve / function",
        () => ((plane = plane === null ? xi.map((x, i): XY => [x, values[i]!]) : null), draw(), ctx.stateChanged()),
      ],
      ["Reset", () => ((values = [...O_VALUES]), (plane = null), draw(), ctx.stateChanged())],
    ]);
    tools.dataset.from = "3";

    function draw(): void {
      holder.hidden = plane !== null;
      planeHolder.hidden = plane === null;
      const spline: Spline = { degree: 3, knots: O, points: values.map((v) => [v]) };
      fig.draw(spline);
      fig.frame.svg.classed("hide-polygon", step < 2).classed("hide-graph", step < 3);
      const f = fig.frame;
      xiMarks(f.layer("marks"), f.x, f.y(0) + 2, step >= 1 ? xi : []);
      f.describe(
        `Gr(O) = {${xi.map(formatFraction).join(", ")}} on the real line${step >= 2 ? `, with the control values ${values.map((v) => v.toFixed(2)).join(", ")} over them` : ""}${step >= 3 ? ", and the curve they control" : ""}.`,
      );
      pf.svg.classed("hide-polygon", step < 2).classed("hide-curve", step < 3);
      if (plane !== null) {
        planeCurve.draw({ degree: 3, knots: O, points: plane });
        planePolygon.draw(plane);
        pf.describe(
          `The same knot vector O with 5 control points in the plane: ${plane.map((p) => `(${p[0].toFixed(1)}, ${p[1].toFixed(1)})`).join(", ")}.`,
        );
      }
    }

    return {
      show(k) {
        step = k;
        reveal(root, k);
        draw();
      },
      state: () => {
        const s: Record<string, string> = {};
        if (encodeValues(values) !== encodeValues(O_VALUES)) s.v = encodeValues(values);
        if (plane !== null) s.plane = plane.map((p) => p.map((x) => Math.round(x * 1000) / 1000).join(",")).join(";");
        return s;
      },
      restore(params) {
        const v = decodeValues(params.get("v"), O_VALUES.length);
        if (v === null)
          return `The control values in this link could not be read (${O_VALUES.length} numbers); the slide keeps its own.`;
        const p = params.get("plane");
        const pts = p === null ? null : decodePoints(p, 2);
        if (p !== null && (pts === null || pts.length !== 5))
          return "The plane points in this link could not be read (5 pairs x,y); the slide keeps what it shows.";
        values = v ?? [...O_VALUES];
        plane = pts as XY[] | null;
        return null;
      },
    };
  },
};
