import { defineSlide } from "../deck/slide.js";
import { surfaceQuads } from "../figures/surfaceQuads.js";
import type { XYZ } from "../figures/surfaceView.js";
import {
  decoupleSurface,
  dimension,
  distinctKnots,
  surfaceDimension,
  surfaceIsolines,
  type Surface,
} from "../kernel/index.js";
import { SURFACE_KNOTS as K, netRows, netState, surfaceOf, tiltState, turnState } from "../lecture/index.js";
import { bullets, para } from "./layout.js";
import { netView } from "./netView.js";

const dims = surfaceDimension(K.knots, K.degree, K.knots, K.degree);
const interior = distinctKnots(K.knots, K.degree).slice(1, -1);
const countOf = (s: Surface) => ({ u: s.points[0]!.length, v: s.points.length });

export const surfaceDecoupling = defineSlide({
  title: "Surfaces: Decoupling and Dimension",
  pages: "",
  notes: `
    Decoupling (the pages "Decoupling" to "Decoupling: the Bézier pieces") in two directions, and the
    dimension count. The same net over $O$.

    Steps: "Insert in u": in every row, insert the interior knot 2 until its multiplicity is $D = 3$: each
    row gains 2 points, the net has 5 rows of 7; the surface does not move. "Insert in v": the same in every
    column: 7 rows of 7. "Bézier patches": the net falls apart into 4 bicubic Bézier patches of 4 by 4
    points, two neighbours sharing a row of points; the patches are shaded alternately and their edges are
    the thick isolines at the knots. "The dimension count": one basis function $N_i(u) M_j(v)$ per net
    point, so $\\dim = 5 \\cdot 5 = 25$, the product of the dimensions of the two curve spaces.

    Ask the room: what is the dimension of the space of bicubic surfaces over $A = [0,0,0,2,2,4,4,4]$ in $u$
    and $O$ in $v$? Answer: $6 \\cdot 5 = 30$.

    Misconception: the dimension of the surface space is not the sum $5 + 5$; every pair of a $u$-function
    and a $v$-function is a basis function of its own, so the dimensions multiply.
  `,
  steps: ["Insert in u", "Insert in v", "Bézier patches", "The dimension count"],
  state: { net: netState(), turn: turnState(), tilt: tiltState() },
  layout: { columns: "even", dense: true },
  build({ text, figure, set, state }) {
    para(
      text,
      "Decoupling, as for curves: insert each knot until its multiplicity is $D$, then read off the Bézier " +
        "pieces. On a surface, once in each direction.",
    );
    bullets(text, [
      [
        `Insert in $u$: in every row, the knot ${interior.join(", ")} until it occurs $D = ${K.degree}$ times.`,
        "Insert in u",
      ],
      ["Insert in $v$: the same in every column of the new net.", "Insert in v"],
      [
        `Read off the Bézier patches: ${K.degree + 1} by ${K.degree + 1} points each; neighbours share an edge.`,
        "Bézier patches",
      ],
      [
        "The dimension count: one basis function $N_i(u)\\, M_j(v)$ per point of the net, so " +
          `$\\dim = ${dims.u} \\cdot ${dims.v} = ${dims.total}$: the product of the dimensions ` +
          `$\{m - D + 1 = ${K.knots.length} - ${K.degree} + 1}$ of the two curve spaces.`,
        "The dimension count",
      ],
    ]);
    const view = netView(figure, { label: "A bicubic surface and its control net.", net: () => state().net, set });
    const status = para(figure, "", { className: "caption" });

    return ({ net, turn, tilt }, step) => {
      const s = surfaceOf(net);
      const d = decoupleSurface(s);
      const shown = step.from("Insert in v") ? d.surface : step.from("Insert in u") ? d.halfway : s;
      const editable = shown === s;
      const size = countOf(shown);
      // The points the insertions made: those of the refined net that are not points of the original one.
      const original = new Set(net.map((p) => p.join(",")));
      const patches = step.from("Bézier patches");
      const quads = surfaceQuads(s, { between: 1 }).map((q) => ({
        ...q,
        className: patches ? `${(q.patch[0] + q.patch[1]) % 2 === 1 ? "patch-odd" : "patch-even"}` : "",
      }));
      view.draw({
        view: { turn, tilt },
        net: editable ? netRows(net) : shown.points.map((row) => row.map((p): XYZ => [p[0]!, p[1]!, p[2]!])),
        draggable: editable,
        classOf: (k) => (editable || original.has(shown.points.flat()[k]!.join(",")) ? null : "new-point"),
        quads,
        // The edges of the patches: the isolines at the interior knots, thick.
        lines: patches
          ? surfaceIsolines(s, { u: interior, v: interior }, 40).map((l) => ({
              points: l.points,
              className: "patch-boundary",
            }))
          : [],
        marks: [],
        filled: true,
      });
      const [nu, nv] = [dimension(shown.knotsU, K.degree), dimension(shown.knotsV, K.degree)];
      if (step.before("Insert in u")) {
        status.textContent =
          `${size.v} rows of ${size.u} control points over O in u and in v. ` +
          "Drag a point, or the background to turn the view.";
      } else if (step.is("Insert in u")) {
        status.textContent =
          `Each row now has ${nu} points (knots in u: [${shown.knotsU.join(",")}]); ` +
          `${size.v} rows of ${size.u}, the new points hollow. The surface has not moved.`;
      } else if (step.is("Insert in v")) {
        status.textContent = `Each column now has ${nv} points: ${size.v} rows of ${size.u}.`;
      } else if (step.is("Bézier patches")) {
        const side = d.patches[0]!.points.length;
        status.textContent =
          `${d.patches.length} Bézier patches of ${side} by ${side} points, ` +
          `${interior.length + 1} by ${interior.length + 1}, shaded alternately, the thick lines their edges.`;
      } else {
        status.textContent =
          `dim = ${dims.u} · ${dims.v} = ${dims.total} for O in u and in v; ` +
          `the decoupled net has ${nu} · ${nv} = ${nu * nv}: the dimension over its knots, whose patches ` +
          "only need to join continuously.";
      }
      view.frame.describe(`A bicubic surface and a net of ${size.v} rows of ${size.u} points. ${status.textContent}`);
    };
  },
});
