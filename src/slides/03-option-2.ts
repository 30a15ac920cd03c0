import { defineSlide } from "../deck/slide.js";
import { constrainToBox } from "../figures/constrain.js";
import { curveLayer } from "../figures/curve.js";
import { r2 } from "../figures/frame.js";
import { sub } from "../figures/knotAxis.js";
import { pieceColour, pieceDash } from "../figures/palette.js";
import { PLANE_BOX, planeFrame } from "../figures/planeFrame.js";
import { draggablePoints } from "../figures/points.js";
import { xy, type XY } from "../figures/xy.js";
import { derivativeAt, evaluate } from "../kernel/index.js";
import { bezierSpline, planePoints } from "../lecture/index.js";
import { block, paras, toolbar } from "./layout.js";

/** Three cubic Bezier pieces end to end: piece i has the points 3i..3i+3; p_1..p_4 are 0, 3, 6, 9. */
const DEFAULT: readonly XY[] = [
  [0.4, 0.8],
  [1.0, 3.0],
  [2.0, 3.4],
  [2.8, 2.2],
  [3.6, 1.0],
  [4.6, 0.6],
  [5.4, 1.6],
  [6.0, 3.4],
  [7.0, 3.2],
  [7.6, 1.2],
];
const JUNCTIONS = [1, 2];
/**
 * How far apart, in pixels, the two tangents at a junction are drawn when they point the same way: each is moved
 * half of it to its own side, so that two equal tangents show as two lines side by side, not one over the other.
 */
const TANGENT_GAP = 8;
/** From this cosine of the angle between them (about 18°) up to 1, the tangents move apart, up to TANGENT_GAP. */
const ALIGNED = 0.95;

/** How far the tangents left and right are moved apart: 0 when they point well apart, 1 when they point alike. */
function alike(left: XY, right: XY): number {
  const l = Math.hypot(...left) * Math.hypot(...right);
  if (l < 1e-12) return 0;
  const cos = (left[0] * right[0] + left[1] * right[1]) / l;
  return Math.min(1, Math.max(0, (cos - ALIGNED) / (1 - ALIGNED)));
}

type Continuity = "C1" | "G1" | "C0";

/** The continuity at a junction from the two tangents there (each piece parameterised on [0, 1]). */
function continuityOf(left: XY, right: XY): Continuity {
  const scale = Math.max(1e-9, Math.hypot(...left), Math.hypot(...right));
  const diff = Math.hypot(left[0] - right[0], left[1] - right[1]);
  if (diff <= 1e-9 * scale) return "C1";
  const cross = left[0] * right[1] - left[1] * right[0];
  const dot = left[0] * right[0] + left[1] * right[1];
  return Math.abs(cross) <= 1e-9 * scale * scale && dot > 0 ? "G1" : "C0";
}

const WORDS: Record<Continuity, string> = {
  C1: "C¹: the tangents agree",
  G1: "only C⁰: the tangents are collinear but not in proportion (G¹)",
  C0: "only C⁰: the tangents point different ways",
};

const fmt = (v: XY) => `(${v.map((x) => (Math.abs(x) < 5e-3 ? "0" : x.toFixed(2))).join(", ")})`;
const inBox = (p: XY) =>
  p[0] >= PLANE_BOX.x[0] && p[0] <= PLANE_BOX.x[1] && p[1] >= PLANE_BOX.y[0] && p[1] <= PLANE_BOX.y[1];

/** Cubic piece i of the curve: the points 3i to 3i + 3. */
const piece = (ps: readonly XY[], i: number) => bezierSpline(ps.slice(3 * i, 3 * i + 4));

/** The tangents at junction j from the kernel: the left piece at its end, the right at its start. */
const tangents = (ps: readonly XY[], j: number) => ({
  left: xy(derivativeAt(piece(ps, j - 1), 1, 1)),
  right: xy(derivativeAt(piece(ps, j), 0, 1)),
});

export const option2 = defineSlide({
  title: "Option 2",
  pages: "3-4",
  notes: `
    Three cubic Bézier pieces joined end to end at $p_1, \\ldots, p_4$: 10 control points, the junctions dark
    and labelled.

    Steps: "C⁰: shared end points": the last point of $C_1$ is the first of $C_2$, one dot, so dragging can
    never break $C^0$. "The tangents at each junction" draws each piece's end and start tangent (at a third of
    their length, dashed like their curves, a few pixels apart so that two equal ones show side by side).
    "C¹ needs collinear neighbours, in proportion" adds the verdicts: in the starting picture, at $p_2$ the
    tangents agree ($C^1$), at $p_3$ they point different ways (only $C^0$). The button "Make C¹ at
    p3" mirrors the point before $p_3$ through it.

    Ask the room: if the two neighbours of $p_3$ are on one line with it but at different distances, is the join
    $C^1$? Answer: no. The tangents point the same way but differ in length: that is $G^1$, and the slide says
    so.

    Misconception: "looks smooth" is not $C^1$. And once $C^1$ is imposed, the pieces are no longer independent:
    moving one point forces its mirror. B-splines build this in.
  `,
  steps: ["C⁰: shared end points", "The tangents at each junction", "C¹ needs collinear neighbours, in proportion"],
  state: {
    p: planePoints(DEFAULT),
  },
  layout: { columns: "even", dense: true },
  build({ text, figure, state, set }) {
    paras(text, [
      "Option 2: several Bézier curves $C_1, C_2, C_3$ joined end to end at $p_1, \\ldots, p_4$.",
      "A good option, except that continuity at the junction points poses some problems.",
      [
        "$C^0$-continuity is easy to impose: make the last control point of $C_1$ the first of $C_2$. Here they " +
          "are one point, so dragging keeps $C^0$.",
        "C⁰: shared end points",
      ],
      [
        "At a junction, the end tangent of one piece meets the start tangent of the next (each dashed like its " +
          "curve, at a third of its length).",
        "The tangents at each junction",
      ],
      [
        "$C^1$ needs them equal: the neighbours of the junction collinear with it, at equal distances. Drag one " +
          "and watch it break.",
        "C¹ needs collinear neighbours, in proportion",
      ],
    ]);
    const f = planeFrame(figure, {
      width: 720,
      height: 440,
      layers: ["curves", "tangents", "names", "polygon"],
      margin: { top: 24, right: 24, bottom: 24, left: 24 },
    });
    const pieces = [0, 1, 2].map((i) =>
      curveLayer(f.layer("curves").append("g"), { x: f.x, y: f.y, samplesPerSpan: 64, className: `piece-${i}` }),
    );
    const polygon = draggablePoints(f.layer("polygon"), {
      x: f.x,
      y: f.y,
      constrain: constrainToBox(PLANE_BOX),
      classOf: (i) => (i % 3 === 0 ? "junction" : null),
      // The junctions carry their names, as the text writes them.
      textOf: (i) => (i % 3 === 0 ? `p${sub(i / 3 + 1)}` : null),
      labelOf: (i, p) =>
        `${i % 3 === 0 ? `junction point p${i / 3 + 1}` : `control point ${i + 1}`} ` +
        `at (${p[0].toFixed(2)}, ${p[1].toFixed(2)})`,
      onMove: (i, to) => set({ p: state().p.map((q, k) => (k === i ? to : q)) }),
    });
    const tools = toolbar(
      figure,
      JUNCTIONS.map((j): [string, () => void, string] => [
        `Make C¹ at p${sub(j + 1)}`,
        () => makeC1(j),
        `Move the point after p${sub(j + 1)} to mirror the one before it`,
      ]),
    );
    tools.dataset.from = "C¹ needs collinear neighbours, in proportion";
    const message = block(tools, "span", { className: "knot-message", role: "status" });
    const status = block(figure, "ul", {
      className: "junction-status caption",
      from: "C¹ needs collinear neighbours, in proportion",
    });

    /** Mirrors the point before junction j through it, as the point after it: C¹ there. */
    function makeC1(j: number): void {
      const ps = state().p;
      const at = ps[3 * j]!;
      const before = ps[3 * j - 1]!;
      const mirror: XY = [2 * at[0] - before[0], 2 * at[1] - before[1]];
      if (!inBox(mirror)) {
        message.textContent =
          `The mirror of the point before p${sub(j + 1)} falls outside the figure, at ${fmt(mirror)}: ` +
          `drag that point closer to p${sub(j + 1)} first.`;
        return;
      }
      const problem = set({ p: ps.map((p, k) => (k === 3 * j + 1 ? mirror : p)) });
      message.textContent = problem === null ? "" : `The control polygon ${problem}`;
    }

    return ({ p }, step) => {
      message.textContent = "";
      pieces.forEach((layer, i) => layer.draw(piece(p, i)));
      polygon.draw(p);
      const arrows = step.from("The tangents at each junction")
        ? JUNCTIONS.flatMap((j) => {
            const { left, right } = tangents(p, j);
            const at = p[3 * j]!;
            // Each piece's tangent is dashed like its curve. Where they point alike, the end tangent moves to one
            // side and the start one to the other (side), so that both still show; elsewhere both start at the
            // junction.
            const apart = alike(left, right);
            return [
              { from: at, d: left, piece: j - 1, side: apart, key: `${j}l` },
              { from: at, d: right, piece: j, side: -apart, key: `${j}r` },
            ];
          })
        : [];
      /** A tangent's ends in pixels, at a third of its length (so that it fits the figure), moved to its side. */
      const ends = (a: (typeof arrows)[number]) => {
        const [x1, y1] = [f.x(a.from[0]), f.y(a.from[1])];
        const [x2, y2] = [f.x(a.from[0] + a.d[0] / 3), f.y(a.from[1] + a.d[1] / 3)];
        const len = Math.max(1e-9, Math.hypot(x2 - x1, y2 - y1));
        const [nx, ny] = [((y1 - y2) / len) * a.side, ((x2 - x1) / len) * a.side];
        const h = TANGENT_GAP / 2;
        return { x1: r2(x1 + nx * h), y1: r2(y1 + ny * h), x2: r2(x2 + nx * h), y2: r2(y2 + ny * h) };
      };
      f.layer("tangents")
        .selectAll<SVGLineElement, (typeof arrows)[number]>("line.tangent")
        .data(arrows, (a) => a.key)
        .join("line")
        .attr("class", (a) => `tangent ${pieceDash(a.piece)}`)
        .attr("data-piece", (a) => a.piece + 1)
        .attr("stroke", (a) => pieceColour(a.piece))
        .each(function (a) {
          const e = ends(a);
          for (const k of ["x1", "y1", "x2", "y2"] as const) this.setAttribute(k, String(e[k]));
        });
      // Each curve's name off its middle, on the side away from its inner control points.
      const names = [0, 1, 2].map((i) => {
        const mid = xy(evaluate(piece(p, i), 0.5));
        const [a, b] = [p[3 * i + 1]!, p[3 * i + 2]!];
        const pull: XY = [(a[0] + b[0]) / 2 - mid[0], (a[1] + b[1]) / 2 - mid[1]];
        // Away from the inner points, in pixels (y down): an em and a bit past the curve.
        const dx = f.x(mid[0] + pull[0]) - f.x(mid[0]);
        const dy = f.y(mid[1] + pull[1]) - f.y(mid[1]);
        const len = Math.max(1e-9, Math.hypot(dx, dy));
        return { i, x: f.x(mid[0]), y: f.y(mid[1]), ux: -dx / len, uy: -dy / len };
      });
      f.layer("names")
        .selectAll<SVGTextElement, (typeof names)[number]>("text.bezier-name")
        .data(names)
        .join("text")
        .attr("class", "bezier-name")
        .attr("text-anchor", "middle")
        .attr("dominant-baseline", "central")
        .attr("x", (n) => r2(n.x))
        .attr("y", (n) => r2(n.y))
        .attr("dx", (n) => `${(1.3 * n.ux).toFixed(2)}em`)
        .attr("dy", (n) => `${(1.3 * n.uy).toFixed(2)}em`)
        .text((n) => `C${sub(n.i + 1)}`);
      const verdicts = JUNCTIONS.map((j) => {
        const { left, right } = tangents(p, j);
        return { j, c: continuityOf(left, right), left, right };
      });
      status.innerHTML = verdicts
        .map(
          ({ j, c, left, right }) =>
            `<li data-junction="${j + 1}" data-continuity="${c}">` +
            `At p${sub(j + 1)}: ${WORDS[c]} ${fmt(left)} and ${fmt(right)}</li>`,
        )
        .join("");
      f.describe(
        `Three cubic Bézier pieces joined at p2 and p3, with ${p.length} draggable control points. ` +
          verdicts.map(({ j, c }) => `At p${j + 1}: ${WORDS[c]}.`).join(" "),
      );
    };
  },
});
