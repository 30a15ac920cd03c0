/**
 * The new control points of one knot insertion, placed by dragging: the lecture's picture of
 * "Pictorially" (2 inserted into O, the control points in the plane), with the points of P drawn
 * from the seed. The student drags the new points q₃ and q₄ (the others are points of P) where the
 * insertion puts them; the kernel's insertKnot gives their places, and a place counts within a
 * tolerance of about 12 pixels of the figure as drawn (passed in the answer, capped). Show me opens
 * "Pictorially" with these points.
 */
import { constrainToBox } from "../../figures/constrain.js";
import { fixed, formatFraction } from "../../figures/fraction.js";
import { curveLayer } from "../../figures/curve.js";
import { sub } from "../../figures/knotAxis.js";
import { PLANE_BOX, planeFrame } from "../../figures/planeFrame.js";
import { draggablePoints, pointLayer } from "../../figures/points.js";
import { xy, type XY } from "../../figures/xy.js";
import { insertKnot, type Insertion, type InsertionWeight, type Spline } from "../../kernel/index.js";
import { O } from "../../lecture/index.js";
import type { DragFigure, Exercise } from "../exercise.js";
import type { Random } from "../random.js";
import { knotsTex } from "../problems.js";
import { decimal, named } from "./insertionCommon.js";

export interface InsertPointsProblem {
  /** The control points p₁ .. p₅ of O, in the plane. */
  readonly points: readonly XY[];
}

/** What the student placed: the new points in order (q₃, q₄), and how far off a place may be, in the plane's units. */
export interface PlacedPoints {
  readonly points: readonly XY[];
  readonly tolerance: number;
}

/** "Pictorially" inserts 2 into O. */
const T = 2;
/** A place counts within 12 pixels of the figure as drawn, and never more than this (in the plane's units)... */
export const MAX_TOLERANCE = 0.3;
/** ... nor less (a figure zoomed far in). */
export const MIN_TOLERANCE = 0.05;
/** The pixels of the figure (as drawn on the screen) a place may be off by. */
const PIXELS = 12;

/** The figure: the plane's box [0, 8] × [0, 4], one unit the same on both axes. */
const WIDTH = 640;
const MARGIN = 16;
const HEIGHT = (WIDTH - 2 * MARGIN) / 2 + 2 * MARGIN;

/** Where the points to drag wait at the start: a row along the bottom, under every point of P. */
const startOf = (k: number): XY => [3.4 + 1.2 * k, 0.35];

const splineOf = (p: InsertPointsProblem): Spline => ({ degree: O.degree, knots: O.knots, points: p.points });
const insertion = (p: InsertPointsProblem): Insertion => insertKnot(splineOf(p), T);
const mixedOf = (ins: Insertion): InsertionWeight[] => ins.weights.filter((w) => w.left !== w.right);
const targetsOf = (ins: Insertion): XY[] => mixedOf(ins).map((w) => xy(ins.spline.points[w.index]!));

const distance = (a: XY, b: XY): number => Math.hypot(a[0] - b[0], a[1] - b[1]);
/** How far along the segment from a to b the point nearest to x is (0 to 1), and how far x is from it. */
function onSegment(x: XY, a: XY, b: XY): { along: number; off: number } {
  const d: XY = [b[0] - a[0], b[1] - a[1]];
  const l2 = d[0] * d[0] + d[1] * d[1];
  const s = l2 === 0 ? 0 : Math.min(1, Math.max(0, ((x[0] - a[0]) * d[0] + (x[1] - a[1]) * d[1]) / l2));
  return { along: s, off: distance(x, [a[0] + s * d[0], a[1] + s * d[1]]) };
}
/** The distance from p to the line through a and b. */
const offLine = (p: XY, a: XY, b: XY): number =>
  Math.abs((b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])) / distance(a, b);

/** "(2.75, 3.25)". */
const at = (p: XY): string => `(${decimal(p[0])}, ${decimal(p[1])})`;
const edge = (i: number, j: number): string => `${named("p", i + 1)}${named("p", j + 1)}`;
const combination = (w: InsertionWeight): string =>
  `${named("q", w.index + 1)} = ${formatFraction(1 - w.weight)}·${named("p", w.left + 1)} + ` +
  `${formatFraction(w.weight)}·${named("p", w.right + 1)}`;

/** The x ranges of p₁ .. p₅ (left to right, as in the lecture's picture) and the range of every y, in halves. */
const X_RANGES: readonly (readonly [number, number])[] = [
  [0.5, 1],
  [2, 3],
  [3.5, 4.5],
  [5, 6],
  [6.5, 7.5],
];
const Y_RANGE = [1, 3.5] as const;
/** If no draw of the seed makes a clear corner (it nearly always does at once), the lecture's own shape. */
const FALLBACK: readonly XY[] = [
  [0.5, 1],
  [2, 3],
  [4, 3.5],
  [6, 1],
  [7.5, 3],
];

function drawPoints(random: Random): XY[] {
  const half = ([lo, hi]: readonly [number, number]) => random.int(lo * 2, hi * 2) / 2;
  for (let attempt = 0; attempt < 40; attempt++) {
    const points = X_RANGES.map((r): XY => [half(r), half(Y_RANGE)]);
    const [, p2, p3, p4] = points as [XY, XY, XY, XY, XY];
    // A corner at p₃ to cut, and edges long enough that a new point is never near an old one.
    if (offLine(p3, p2, p4) >= 0.75 && distance(p2, p3) >= 1.5 && distance(p3, p4) >= 1.5) return points;
  }
  return [...FALLBACK];
}

export const insertPointsExercise: Exercise<InsertPointsProblem, PlacedPoints> = {
  id: "insert-points",
  name: "The new control points",
  generate: (random) => ({ points: drawPoints(random) }),
  question: () =>
    `Inserting $t = ${T}$ into $O = ${knotsTex(O.knots)}$ $(D = ${O.degree})$ turns the polygon ` +
    "$P = (p_1, \\dots, p_5)$ into $Q = (q_1, \\dots, q_6)$, in which only $q_3$ and $q_4$ are new. Where are they?",
  answer: {
    type: "drag",
    label: "Drag q₃ and q₄ there (or focus one and use the arrow keys).",
    build: (host, p, onMove) => placingFigure(host, p, onMove),
    write: (a) => a.points.map((q, k) => `q${sub(k + 3)} = ${at(q)}`).join(", "),
  },
  solve: (p) => ({ points: targetsOf(insertion(p)), tolerance: 0 }),
  check(p, answer) {
    const ins = insertion(p);
    const mixed = mixedOf(ins);
    const targets = targetsOf(ins);
    const tol = Math.min(MAX_TOLERANCE, Math.max(MIN_TOLERANCE, answer.tolerance));
    const placed = answer.points;
    if (placed.length !== targets.length) {
      return { correct: false, message: `Place the ${targets.length} new points, each where the insertion puts it.` };
    }
    const near = (a: XY, b: XY) => distance(a, b) <= tol;
    if (placed.every((q, k) => near(q, targets[k]!))) {
      return {
        correct: true,
        message:
          `Yes: ${mixed.map(combination).join(" and ")}. The corner at ${named("p", mixed[0]!.right + 1)} is cut ` +
          "off, and the curve is the same.",
      };
    }
    if (placed.length === 2 && near(placed[0]!, targets[1]!) && near(placed[1]!, targets[0]!)) {
      const [a, b] = mixed as [InsertionWeight, InsertionWeight];
      return {
        correct: false,
        message:
          `${named("q", a.index + 1)} and ${named("q", b.index + 1)} are swapped: ${named("q", a.index + 1)} goes ` +
          `on the edge ${edge(a.left, a.right)}, ${named("q", b.index + 1)} on the edge ${edge(b.left, b.right)}.`,
      };
    }
    const k = placed.findIndex((q, i) => !near(q, targets[i]!));
    const q = placed[k]!;
    const w = mixed[k]!;
    const name = named("q", w.index + 1);
    const j = w.index + 1;
    const where =
      `as far along as ${named("η", j)} = ${formatFraction(w.eta)} lies from ` +
      `${named("ξ", j - 1)} = ${formatFraction(ins.grevilleBefore[w.left]!)} to ${named("ξ", j)} = ` +
      `${formatFraction(ins.grevilleBefore[w.right]!)}`;
    const belongs =
      `${name} combines ${named("p", w.left + 1)} and ${named("p", w.right + 1)}, so it lies on the edge ` +
      edge(w.left, w.right);
    if (near(q, startOf(k))) {
      return {
        correct: false,
        message: `${name} has not moved yet: drag it (or focus it and use the arrow keys) where the insertion puts it.`,
      };
    }
    const old = p.points.findIndex((o) => near(q, o));
    if (old === w.left || old === w.right) {
      return {
        correct: false,
        message:
          `${name} sits on ${named("p", old + 1)}, but it is a true combination of ${named("p", w.left + 1)} and ` +
          `${named("p", w.right + 1)}: it lies strictly between them, ${where}.`,
      };
    }
    if (old >= 0) {
      return { correct: false, message: `${name} sits on ${named("p", old + 1)}. ${belongs}.` };
    }
    const own = onSegment(q, p.points[w.left]!, p.points[w.right]!);
    if (own.off <= tol) {
      return {
        correct: false,
        message:
          `${name} is on its edge, ${edge(w.left, w.right)}, but at about ${fixed(own.along, 1)} of the way ` +
          `from ${named("p", w.left + 1)}; it goes ${where}.`,
      };
    }
    const other = p.points.findIndex((a, i) => i + 1 < p.points.length && onSegment(q, a, p.points[i + 1]!).off <= tol);
    if (other >= 0) {
      return { correct: false, message: `${name} is on the edge ${edge(other, other + 1)}. ${belongs}.` };
    }
    return {
      correct: false,
      message: `${name} is off the polygon P, but the new points lie on its edges: ${belongs}, ${where}.`,
    };
  },
  hint: () =>
    "The weights come from the knots alone. Each new point lies on an old edge, as far along as its new " +
    "abscissa $\\eta$ lies between the two old ones $\\xi$.",
  solution(p) {
    const ins = insertion(p);
    const mixed = mixedOf(ins);
    const copies = ins.weights.filter((w) => w.left === w.right);
    // Fractions written with a slash: the lines stay low, so the solution fits beside the figure.
    const f = formatFraction;
    const xi = ins.grevilleBefore;
    return [
      `Inserting ${T} into $O$ gives $A = ${knotsTex(ins.spline.knots)}$: ` +
        mixed
          .map(
            (w) =>
              `$\\eta_${w.index + 1} = ${f(w.eta)} = ${f(1 - w.weight)} \\cdot ${f(xi[w.left]!)} + ` +
              `${f(w.weight)} \\cdot ${f(xi[w.right]!)}$`,
          )
          .join(" and ") +
        ".",
      "The same weights on the points: " +
        mixed
          .map(
            (w) =>
              `$q_${w.index + 1} = ${f(1 - w.weight)}\\, p_${w.left + 1} + ${f(w.weight)}\\, p_${w.right + 1} = ` +
              `${at(xy(ins.spline.points[w.index]!))}$`,
          )
          .join(", ") +
        `; the others are $${copies.map((w) => `p_${w.left + 1}`).join(", ")}$: the corner at ` +
        `$p_${mixed[0]!.right + 1}$ is cut off, and the curve is the same.`,
    ];
  },
  showMe: (p) => ({
    title: "Pictorially",
    step: 4,
    params: { p: p.points.map((q) => `${q[0]},${q[1]}`).join(";") },
    label: "Show me the corner cut",
  }),
  perturb(_p, answer, random) {
    const k = random.int(0, answer.points.length - 1);
    const angle = random.next() * 2 * Math.PI;
    const by = 0.5 + random.next() / 2;
    return {
      tolerance: answer.tolerance,
      points: answer.points.map((q, i): XY =>
        i === k ? [q[0] + by * Math.cos(angle), q[1] + by * Math.sin(angle)] : q,
      ),
    };
  },
};

/** The plane with P (its curve, its polygon, its points named) and the new points to drag, waiting along the bottom. */
function placingFigure(host: HTMLElement, p: InsertPointsProblem, onMove: () => void): DragFigure<PlacedPoints> {
  const f = planeFrame(host, {
    width: WIDTH,
    height: HEIGHT,
    layers: ["curve", "old", "new"],
    margin: { top: MARGIN, right: MARGIN, bottom: MARGIN, left: MARGIN },
  });
  const spline = splineOf(p);
  const count = mixedOf(insertion(p)).length;
  const names = Array.from({ length: count }, (_, k) => `q${sub(k + 3)}`);
  curveLayer(f.layer("curve"), { x: f.x, y: f.y }).draw(spline);
  pointLayer(f.layer("old"), {
    x: f.x,
    y: f.y,
    textOf: (i) => named("p", i + 1),
    labelOf: (i, q) => `p${i + 1} at ${at(q)}`,
  }).draw(p.points);
  let current: XY[] = names.map((_, k) => startOf(k));
  const describe = () =>
    f.describe(
      `The control polygon P of O, with its curve: ${p.points.map((q, i) => `p${i + 1} at ${at(q)}`).join(", ")}. ` +
        `The new points to place: ${current.map((q, k) => `q${k + 3} at ${at(q)}`).join(", ")}.`,
    );
  const layer = draggablePoints(f.layer("new"), {
    x: f.x,
    y: f.y,
    edges: false,
    radius: 8,
    classOf: () => "free",
    textOf: (k) => names[k]!,
    labelOf: (k, q) => `q${k + 3} at (${q[0].toFixed(2)}, ${q[1].toFixed(2)})`,
    constrain: constrainToBox(PLANE_BOX),
    onMove(k, to) {
      current = current.map((q, i) => (i === k ? to : q));
      layer.update(current, k);
      describe();
      onMove();
    },
  });
  layer.draw(current);
  describe();
  return {
    value() {
      // A place counts within PIXELS of the figure as drawn: its plane units per pixel on the screen.
      const shown = f.svg.node()!.getBoundingClientRect().width;
      const pixelsPerUnit = (f.x(1) - f.x(0)) * (shown > 0 ? shown / WIDTH : 1);
      return { points: current.map((q): XY => [q[0], q[1]]), tolerance: PIXELS / pixelsPerUnit };
    },
    reset() {
      current = names.map((_, k) => startOf(k));
      layer.draw(current);
      describe();
    },
  };
}
