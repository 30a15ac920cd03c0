import { defineSlide } from "../deck/slide.js";
import { isolineValues, surfaceQuads } from "../figures/surfaceQuads.js";
import { evaluateSurface, surfaceDimension, surfaceIsolines } from "../kernel/index.js";
import {
  NET_SIZE,
  SURFACE_KNOTS as K,
  coordinate,
  netPointName,
  netRows,
  netState,
  surfaceOf,
  tiltState,
  turnState,
} from "../lecture/index.js";
import { bullets, para } from "./layout.js";
import { netView } from "./netView.js";

const dims = surfaceDimension(K.knots, K.degree, K.knots, K.degree);
const nameOf = (k: number) => netPointName(k);
const CORNERS = [0, NET_SIZE.u * NET_SIZE.v - 1];
const fmt = coordinate;
const signed = (x: number) => String(x).replace("-", "−");

export const surfaces = defineSlide({
  title: "Tensor-Product Surfaces",
  pages: "",
  notes: `
    The lecture's last line lists tensor-product surfaces as missing. Two parameters $u$, $v$ and a net of
    control points $p_{ij}$: the lecture's $O$ in both directions, 5 rows of 5. Step 0 shows only the net.

    Steps: "Each row is a curve in u": hold $v$ fixed and $u \\mapsto S(u, v)$ is an ordinary cubic B-spline
    curve; the solid lines are these curves at $v = 0, 1, 2, 3, 4$. "Each column is a curve in v": the same
    with $u$ fixed, dashed. "The surface": both families together are the isolines of the surface, drawn on
    its patches in painter's order. Turn the view by dragging the background; drag a point to move it in
    the plane of the screen, with Shift to change only its height.

    Ask the room: if I lift $p_{33}$, the middle point, how much of the surface moves? Answer: only where
    both $N_3(u)$ and $M_3(v)$ are non-zero, the product of the two supports; locality carries over.

    Misconception: a surface is not one curve swept along another; every point of the net is free, and
    the surface is the sum of $N_i(u) M_j(v) p_{ij}$.
  `,
  steps: ["Each row is a curve in u", "Each column is a curve in v", "The surface"],
  state: { net: netState(), turn: turnState(), tilt: tiltState() },
  layout: { columns: "even", dense: true },
  build({ text, figure, set, state }) {
    para(
      text,
      "A curve has one parameter $t$ and a control polygon. A surface has two, $u$ and $v$, and a net of " +
        `control points $p_{ij}$: here ${dims.v} rows of ${dims.u}, over the lecture's ` +
        `$O = [${K.knots.join(",")}]$ in both directions.`,
    );
    bullets(text, [
      ["Hold $v$ fixed: $u \\mapsto S(u, v)$ is a cubic B-spline curve in $u$ (solid).", "Each row is a curve in u"],
      ["Hold $u$ fixed: a cubic B-spline curve in $v$ (dashed).", "Each column is a curve in v"],
      [
        "Together they are the isolines of the surface " +
          "$S(u,v) = \\sum_{j} \\sum_{i} N_i(u)\\, M_j(v)\\, p_{ij}$: " +
          `it starts at the corner $p_{11}$ and ends at $p_{${NET_SIZE.u}${NET_SIZE.v}}$.`,
        "The surface",
      ],
    ]);
    para(
      text,
      "Drag the background to turn the view (or focus it and use the arrow keys). Drag a point across the " +
        "screen; hold Shift to change only its height (or Page Up, Page Down).",
      { className: "caption" },
    );
    const view = netView(figure, {
      label: `A bicubic surface over a net of ${NET_SIZE.u} by ${NET_SIZE.v} control points.`,
      net: () => state().net,
      set,
    });
    const status = para(figure, "", { className: "caption" });

    return ({ net, turn, tilt }, step) => {
      const s = surfaceOf(net);
      const rows = step.from("Each row is a curve in u");
      const cols = step.from("Each column is a curve in v");
      const filled = step.from("The surface");
      const iso = (d: "u" | "v") => isolineValues(d === "u" ? s.knotsU : s.knotsV, K.degree);
      const lines = filled
        ? []
        : surfaceIsolines(s, { v: rows ? iso("v") : [], u: cols ? iso("u") : [] }, 40).map((l) => ({
            points: l.points,
            className: l.fixed === "v" ? "iso iso-u" : "iso iso-v",
          }));
      view.draw({
        view: { turn, tilt },
        net: netRows(net),
        textOf: (k) => (filled && CORNERS.includes(k) ? nameOf(k) : null),
        quads: filled ? surfaceQuads(s) : [],
        lines,
        marks: [],
        filled,
      });
      const [a, b] = [K.knots[0]!, K.knots[K.knots.length - 1]!];
      const first = evaluateSurface(s, a, a);
      const last = evaluateSurface(s, b, b);
      status.textContent = filled
        ? `S(${a}, ${a}) = (${first.map(fmt).join(", ")}) is p₁₁ and S(${b}, ${b}) = ` +
          `(${last.map(fmt).join(", ")}) is p₅₅. View turned ${signed(turn)}°, tilted ${tilt}°.`
        : `${dims.u} × ${dims.v} = ${dims.total} control points. View turned ${signed(turn)}°, tilted ${tilt}°.`;
      view.frame.describe(
        `${filled ? "A bicubic surface" : rows || cols ? "The isolines of a bicubic surface" : "A control net"} ` +
          `of ${dims.v} rows of ${dims.u} points. ${status.textContent}`,
      );
    };
  },
});
