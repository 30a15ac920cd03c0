import { controlPolygon, type XY } from "../figures/controlPolygon.js";
import { curveLayer } from "../figures/curve.js";
import { frame, r2 } from "../figures/frame.js";
import { pieceColour } from "../figures/palette.js";
import type { SlideSpec } from "../deck/types.js";
import { derivativeAt, type Spline } from "../kernel/index.js";
import { columns, para, pointsLink, reveal, toolbar } from "./layout.js";

/** Three cubic Bezier pieces end to end: piece i has the points 3i..3i+3; p_1..p_4 are 0, 3, 6, 9. */
const DEFAULT: XY[] = [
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
const BEZIER = [0, 0, 0, 1, 1, 1];

export type Continuity = "C1" | "G1" | "C0";

/** The continuity at a junction from the two tangents there (each piece parameterised on [0, 1]). */
export function continuityOf(left: readonly number[], right: readonly number[]): Continuity {
  const scale = Math.max(1e-9, Math.hypot(left[0]!, left[1]!), Math.hypot(right[0]!, right[1]!));
  const diff = Math.hypot(left[0]! - right[0]!, left[1]! - right[1]!);
  if (diff <= 1e-9 * scale) return "C1";
  const cross = left[0]! * right[1]! - left[1]! * right[0]!;
  const dot = left[0]! * right[0]! + left[1]! * right[1]!;
  return Math.abs(cross) <= 1e-9 * scale * scale && dot > 0 ? "G1" : "C0";
}

const WORDS: Record<Continuity, string> = {
  C1: "C¹: the tangents agree",
  G1: "only C⁰: the tangents are collinear but not in proportion (G¹)",
  C0: "only C⁰: the tangents point different ways",
};

export const option2: SlideSpec = {
  title: "Option 2",
  pages: "3-4",
  steps: ["C⁰: shared end points", "The tangents at each junction", "C¹ needs collinear neighbours, in proportion"],
  build(root, ctx) {
    const { text, figure } = columns(root, "figure");
    root.classList.add("dense");
    para(text, "Option 2: several Bézier curves $C_1, C_2, C_3$ joined end to end at $p_1, \\ldots, p_4$.");
    para(text, "A good option, except that continuity at the junction points poses some problems.", 1);
    para(
      text,
      "$C^0$-continuity is easy to impose: make the last control point of $C_1$ the first of $C_2$. Here they are one point, so dragging keeps $C^0$.",
      1,
    );
    para(
      text,
      "At a junction, the end tangent of one piece meets the start tangent of the next (drawn at a third of their length).",
      2,
    );
    para(
      text,
      "$C^1$ needs them equal: the neighbours of the junction collinear with it, at equal distances. Drag one and watch it break.",
      3,
    );
    const status = document.createElement("ul");
    status.className = "junction-status";
    status.dataset.from = "3";
    text.append(status);

    let points = DEFAULT.map((p) => [...p] as XY);
    let step = 0;
    const f = frame(figure, {
      width: 720,
      height: 420,
      x: [0, 8],
      y: [0, 4],
      label: "",
      layers: ["curves", "tangents", "polygon", "labels"],
      margin: { top: 12, right: 12, bottom: 12, left: 12 },
    });
    const pieces = [0, 1, 2].map((i) =>
      curveLayer(f.layer("curves").append("g"), { x: f.x, y: f.y, samplesPerSpan: 64, className: `piece-${i}` }),
    );
    const piece = (i: number): Spline => ({ degree: 3, knots: BEZIER, points: points.slice(3 * i, 3 * i + 4) });
    const polygon = controlPolygon(f.layer("polygon"), {
      x: f.x,
      y: f.y,
      clamp: { x: [0, 8], y: [0, 4] },
      label: (i, p) =>
        `${i % 3 === 0 ? `junction point p${i / 3 + 1}` : `control point ${i + 1}`} at (${p[0].toFixed(2)}, ${p[1].toFixed(2)})`,
      onMove(i, to) {
        points = points.map((p, j) => (j === i ? to : p));
        draw();
      },
      onEnd: () => ctx.stateChanged(),
    });
    const tools = toolbar(figure, [
      ...JUNCTIONS.map((j): [string, () => void, string] => [
        `Make C¹ at p${j + 1}`,
        () => makeC1(j),
        `Move the point after p${j + 1} to mirror the one before it`,
      ]),
      ["Reset", () => set(DEFAULT.map((p) => [...p] as XY)), "Back to the first picture"],
    ]);
    tools.dataset.from = "3";

    function makeC1(j: number): void {
      const at = points[3 * j]!;
      const before = points[3 * j - 1]!;
      set(points.map((p, k) => (k === 3 * j + 1 ? ([2 * at[0] - before[0], 2 * at[1] - before[1]] as XY) : p)));
    }
    function set(next: XY[]): void {
      points = next;
      draw();
      ctx.stateChanged();
    }

    /** The tangents at junction j from the kernel: the left piece at its end, the right at its start. */
    const tangents = (j: number) => ({ left: derivativeAt(piece(j - 1), 1, 1), right: derivativeAt(piece(j), 0, 1) });

    function draw(): void {
      pieces.forEach((layer, i) => layer.draw(piece(i)));
      polygon.draw(points);
      f.layer("polygon")
        .selectAll<SVGCircleElement, XY>("circle.handle")
        .classed("junction", (_p, i) => i % 3 === 0);
      const arrowsData =
        step >= 2
          ? JUNCTIONS.flatMap((j) => {
              const { left, right } = tangents(j);
              const at = points[3 * j]!;
              // Drawn at a third of their length, so that they fit the figure.
              return [
                { from: at, d: left, colour: pieceColour(j - 1), key: `${j}l` },
                { from: at, d: right, colour: pieceColour(j), key: `${j}r` },
              ];
            })
          : [];
      f.layer("tangents")
        .selectAll<SVGLineElement, (typeof arrowsData)[number]>("line.tangent")
        .data(arrowsData, (a) => a.key)
        .join("line")
        .attr("class", "tangent")
        .attr("stroke", (a) => a.colour)
        .attr("x1", (a) => r2(f.x(a.from[0])))
        .attr("y1", (a) => r2(f.y(a.from[1])))
        .attr("x2", (a) => r2(f.x(a.from[0] + a.d[0]! / 3)))
        .attr("y2", (a) => r2(f.y(a.from[1] + a.d[1]! / 3)));
      const labels = [0, 1, 2, 3].map((j) => ({ j, at: points[3 * j]! }));
      f.layer("labels")
        .selectAll<SVGTextElement, (typeof labels)[number]>("text.junction-label")
        .data(labels)
        .join("text")
        .attr("class", "junction-label")
        .attr("x", (l) => r2(f.x(l.at[0]) + 10))
        .attr("y", (l) => r2(f.y(l.at[1]) + 20))
        .text((l) => `p${l.j + 1}`);
      const verdicts = JUNCTIONS.map((j) => {
        const { left, right } = tangents(j);
        return { j, c: continuityOf(left, right), left, right };
      });
      status.innerHTML = verdicts
        .map(
          ({ j, c, left, right }) =>
            `<li data-junction="${j + 1}" data-continuity="${c}">At p${j + 1}: ${WORDS[c]} ${fmt(left)} and ${fmt(right)}</li>`,
        )
        .join("");
      f.describe(
        `Three cubic Bézier pieces joined at p2 and p3, with ${points.length} draggable control points. ${verdicts.map(({ j, c }) => `At p${j + 1}: ${WORDS[c]}.`).join(" ")}`,
      );
    }

    return {
      show(k) {
        step = k;
        reveal(root, k);
        draw();
      },
      ...pointsLink(
        () => points,
        (p) => (points = p),
        DEFAULT,
      ),
    };
  },
};

const fmt = (v: readonly number[]) => `(${v.map((x) => (Math.abs(x) < 5e-3 ? "0" : x.toFixed(2))).join(", ")})`;
