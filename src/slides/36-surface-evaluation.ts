import { defineSlide } from "../deck/slide.js";
import { formatFraction } from "../figures/fraction.js";
import { sub } from "../figures/knotAxis.js";
import { rangeInput } from "../figures/rangeInput.js";
import { surfaceQuads } from "../figures/surfaceQuads.js";
import { evaluateMany, evaluateSurface, evaluateSurfaceByCurves, rowCurve, type Spline } from "../kernel/index.js";
import {
  SURFACE_KNOTS as K,
  coordinate as fmt,
  NET_SIZE,
  netRows,
  netState,
  surfaceOf,
  tiltState,
  turnState,
} from "../lecture/index.js";
import { number } from "../deck/codecs.js";
import { block, bullets, para } from "./layout.js";
import { netView } from "./netView.js";

const [low, high] = [K.knots[0]!, K.knots[K.knots.length - 1]!];
const parameter = (what: string, initial: number) => number({ what, initial, min: low, max: high, digits: 2 });
/** A curve of the figure, sampled by the kernel. */
const sampled = (curve: Spline, count = 40): number[][] => {
  const ts = Array.from({ length: count }, (_, i) => low + ((high - low) * i) / (count - 1));
  const flat = evaluateMany(curve, ts);
  return ts.map((_, i) => Array.from(flat.subarray(3 * i, 3 * i + 3)));
};
const times = (n: number) => (n === 0 ? "no insertion" : n === 1 ? "one insertion" : `${n} insertions`);

export const surfaceEvaluation = defineSlide({
  title: "Surfaces: Curves of Curves",
  pages: "",
  notes: `
    A point of a surface with nothing but the lecture's de Boor, applied twice. The net of the previous
    slide; $u = 1.2$ and $v = 2.5$ to start.

    Steps: "Evaluate each row at u": each row of the net is the control polygon of a cubic curve in $u$
    (solid); de Boor on each gives one point $q_j$ per row, 5 in all. "The row points are a polygon in v":
    these 5 points are the control polygon of a curve in $v$ (dashed), and that curve lies on the surface:
    it is the isoline at $u$. "Evaluate it at v": de Boor once more gives $S(u, v)$, the same point as
    evaluating the surface directly. Move the sliders and the steps play again.

    Ask the room: how many curve evaluations does one surface point cost for a net of $n_u \\times n_v$
    points? Answer: $n_v$ in $u$ plus one in $v$; and only $D_v + 1$ rows matter, by locality.

    Misconception: that the order matters. Columns in $v$ first, then $u$, give the same point: the double
    sum can be taken in either order.
  `,
  steps: ["Evaluate each row at u", "The row points are a polygon in v", "Evaluate it at v"],
  state: {
    net: netState(),
    turn: turnState(),
    tilt: tiltState(),
    u: parameter("the parameter u", 1.2),
    v: parameter("the parameter v", 2.5),
  },
  layout: { columns: "even", dense: true },
  build({ text, figure, set, setAndReplay, state }) {
    para(text, "A point $S(u, v)$ of the surface needs only the lecture's evaluation of curves, twice:");
    bullets(
      text,
      [
        [
          "Each row $j$ of the net is the control polygon of a curve in $u$. Evaluate it at $u$ " +
            "(de Boor: insert $u$ until its multiplicity is $D$): one point $q_j$ per row.",
          "Evaluate each row at u",
        ],
        [
          `The points $q_1, \\ldots, q_${NET_SIZE.v}$ are the control polygon of a curve in $v$: the curve ` +
            "$v \\mapsto S(u, v)$ on the surface.",
          "The row points are a polygon in v",
        ],
        ["Evaluate that curve at $v$: its point is $S(u, v)$.", "Evaluate it at v"],
      ],
      { ordered: true, className: "algorithm" },
    );
    const sliders = block(text, "div", { className: "surface-sliders" });
    const uSlider = rangeInput(sliders, {
      label: "u",
      min: low,
      max: high,
      step: 0.05,
      value: state().u,
      onInput: (u) => setAndReplay({ u }),
    });
    const vSlider = rangeInput(sliders, {
      label: "v",
      min: low,
      max: high,
      step: 0.05,
      value: state().v,
      onInput: (v) => setAndReplay({ v }),
    });
    const status = para(text, "", { className: "caption" });
    const view = netView(figure, {
      label: "A bicubic surface, evaluated as curves of curves.",
      net: () => state().net,
      set,
    });
    para(figure, "Drag the background to turn the view; drag a point (with Shift: its height).", {
      className: "caption",
    });

    return ({ net, turn, tilt, u, v }, step) => {
      uSlider.set(u);
      vSlider.set(v);
      const s = surfaceOf(net);
      const run = evaluateSurfaceByCurves(s, u, v);
      const rows = step.from("Evaluate each row at u");
      const polygon = step.from("The row points are a polygon in v");
      const done = step.from("Evaluate it at v");
      const lines = [
        ...(rows ? s.points.map((_, j) => ({ points: sampled(rowCurve(s, j)), className: "row-curve" })) : []),
        ...(polygon
          ? [
              { points: run.column.points, className: "column-polygon" },
              { points: sampled(run.column), className: "column-curve" },
            ]
          : []),
      ];
      const marks = [
        ...(rows
          ? run.rows.map((r, j) => ({ at: r.value, className: "row-value", text: `q${sub(j + 1)}`, radius: 6 }))
          : []),
        ...(done ? [{ at: run.value, className: "surface-value", text: "S(u, v)", radius: 8 }] : []),
      ];
      view.draw({ view: { turn, tilt }, net: netRows(net), quads: surfaceQuads(s), lines, marks, filled: true });
      const inserted = run.rows[0]!.steps.length;
      const inV = run.columnEvaluation.steps.length;
      const [U, V] = [formatFraction(u), formatFraction(v)];
      if (step.before("Evaluate each row at u")) {
        status.textContent = `u = ${U}, v = ${V}. The net has ${s.points.length} rows of ${s.points[0]!.length}.`;
      } else if (!polygon) {
        status.textContent =
          `Each of the ${run.rows.length} rows: ${times(inserted)} of u = ${U}, then its point ` +
          `(q₁ … q${sub(run.rows.length)}) is read off its polygon.`;
      } else if (!done) {
        status.textContent = `q₁ … q${sub(run.rows.length)}: a cubic curve in v over the same O, on the surface.`;
      } else {
        const direct = evaluateSurface(s, u, v);
        const same = direct.every((x, c) => Math.abs(x - run.value[c]!) <= 1e-12 * Math.max(1, Math.abs(x)));
        status.textContent =
          `${times(inV)} of v = ${V}: S(${U}, ${V}) = (${run.value.map(fmt).join(", ")}), ` +
          `${same ? "the same" : "not the same"} as evaluating the surface directly.`;
      }
      view.frame.describe(`A bicubic surface; u = ${U}, v = ${V}. ${status.textContent}`);
    };
  },
});
