import type { KnotVector } from "../deck/codecs.js";
import { defineSlide, type How, type Slide, type Step } from "../deck/slide.js";
import { formatFraction } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
import { groups } from "../figures/groups.js";
import { insertionLayer } from "../figures/insertionLayer.js";
import { knotField, type KnotField } from "../figures/knotField.js";
import { pieceColour } from "../figures/palette.js";
import { planeFigure, type PlaneFigure } from "../figures/planeFigure.js";
import { xys, type XY } from "../figures/xy.js";
import { decouple, type Spline } from "../kernel/index.js";
import { agreement } from "../lecture/index.js";
import {
  CHECKS_PER_PIECE,
  DECOUPLE_EXAMPLES,
  DECOUPLE_KNOTS,
  bezierPoint,
  checkPieces,
  plan,
  splineFor,
} from "../lecture/decoupling.js";
import { para } from "./layout.js";

const QUESTION =
  "Question: what is the connection between piece-wise Bézier and B-spline? For the knot vector $\\beta$, " +
  "insert each $\\beta_i$ so that the multiplicity becomes $D$. Now read off the control points for each segment!";

/** "1 insertion", "3 insertions". */
const count = (n: number, word: string) => `${n} ${word}${n === 1 ? "" : "s"}`;

/** A Bézier polygon of the decoupled spline, drawn in the colour of piece i. */
interface Piece {
  points: readonly XY[];
  i: number;
}

/** What the three Decoupling pages share: the question, two lines of status, the knot field, one figure. */
interface View {
  status: HTMLElement;
  detail: HTMLElement;
  field: KnotField;
  fig: PlaneFigure;
  insertion: ReturnType<typeof insertionLayer>;
  /** Draws the Bézier polygons (and, with curves, each one's curve by de Casteljau) in the slide's own layer. */
  pieces(pieces: readonly Piece[], curves: boolean): void;
  /** The figure's text alternative: the title, the knot vector, and what the two lines say. */
  describe(title: string, v: KnotVector): void;
}

/** The shared view, laid out in the columns of a Decoupling page. */
function view(
  { text, figure }: { text: HTMLElement; figure: HTMLElement },
  set: (patch: { knots: KnotVector }) => string | null,
): View {
  para(text, QUESTION);
  const status = para(text, "", { className: "eval-status" });
  const detail = para(text, "", { className: "caption" });
  const field = knotField(figure, { examples: DECOUPLE_EXAMPLES, input: (knots) => set({ knots }) });
  const fig = planeFigure(figure, { readonly: true, height: 400, samplesPerSpan: 50, layers: ["pieces", "insertion"] });
  const f = fig.frame;
  const insertion = insertionLayer(f.layer("insertion"), { x: f.x, y: f.y, labels: false });
  const px = (q: XY) => `${r2(f.x(q[0]))},${r2(f.y(q[1]))}`;
  return {
    status,
    detail,
    field,
    fig,
    insertion,
    pieces(pieces, curves) {
      const g = groups(f.layer("pieces"), "bezier-piece", pieces, (piece) => {
        piece.append("polyline");
        piece.append("path").attr("class", "piece-curve");
      });
      g.attr("stroke", (p) => pieceColour(p.i)).attr("color", (p) => pieceColour(p.i));
      g.select("polyline").attr("points", (p) => p.points.map(px).join(" "));
      g.select("path.piece-curve").attr("d", (p) =>
        curves
          ? Array.from({ length: 41 }, (_, k) => `${k === 0 ? "M" : "L"}${px(bezierPoint(p.points, k / 40))}`).join("")
          : null,
      );
      g.selectAll<SVGCircleElement, XY>("circle")
        .data((p) => p.points)
        .join("circle")
        .attr("r", 5)
        .attr("cx", (q) => r2(f.x(q[0])))
        .attr("cy", (q) => r2(f.y(q[1])));
    },
    describe(title, v) {
      f.describe(
        `${title}: the B-spline on [${v.knots.map(formatFraction).join(", ")}], degree ${v.degree}. ` +
          `${status.textContent} ${detail.textContent}`,
      );
    },
  };
}

type State = { knots: typeof DECOUPLE_KNOTS };

/** What a Decoupling page draws from: the knot vector, its spline and the spline decoupled. */
interface Decoupled {
  knots: KnotVector;
  spline: Spline;
  run: ReturnType<typeof decouple>;
}

/**
 * A Decoupling page: the shared view and state (the knot vector). Its render shows the state in
 * the field, decouples the spline, lets the page draw its part, and describes the figure.
 */
function decouplingSlide<const N extends string>(o: {
  title: string;
  pages: string;
  /** The page's own speaker notes. */
  notes: string;
  steps: readonly N[];
  render(page: View, decoupled: Decoupled, step: Step<N>, how: How<State>): void;
}): Slide {
  return defineSlide({
    title: o.title,
    pages: o.pages,
    notes: o.notes,
    steps: o.steps,
    state: { knots: DECOUPLE_KNOTS },
    layout: { columns: "even", dense: true },
    build(scene) {
      const page = view(scene, scene.set);
      return ({ knots }, step, how) => {
        page.field.show(knots, how.cause === "load");
        const spline = splineFor(knots);
        o.render(page, { knots, spline, run: decouple(spline) }, step, how);
        page.describe(o.title, knots);
      };
    },
  });
}

const knotText = (knots: readonly number[]) => `[${knots.map(formatFraction).join(", ")}]`;

const PLAN = "What must be inserted";

export const decoupling = decouplingSlide({
  title: "Decoupling",
  pages: "25",
  notes: `
    The lecture's question: what is the connection between piece-wise Bézier and B-splines? Its answer: insert
    each knot until its multiplicity is $D$, then read off the control points of each segment. The figure is the
    spline of B = [0,0,0,1,2,2,4,4,4] with 7 control points.

    Step: "What must be inserted" reads the plan off the knot vector: raise 1 (now once) 2 more times, and 2
    (now twice) 1 more time: 3 insertions in all. Type another knot vector and the plan changes; one with no
    interior knot is already one Bézier curve.

    Ask the room: how many insertions in general? Answer: for each interior knot, $D$ minus its multiplicity.
    The ends already occur $D$ times, so they need none.

    Misconception: decoupling does not approximate the B-spline by Bézier curves. Every insertion leaves the
    curve exactly where it is, so the Bézier pieces are the spline itself, written differently. The next two
    pages make the insertions and show the pieces.
  `,
  steps: [PLAN],
  render(page, { knots, spline, run }, step) {
    const total = run.steps.length;
    page.fig.draw(spline);
    page.insertion.draw(null, 0);
    page.pieces([], false);
    const p = plan(knots);
    page.status.textContent = `${spline.points.length} control points, degree ${knots.degree}.`;
    page.detail.textContent = step.before(PLAN)
      ? `The knot vector ${knotText(knots.knots)}.`
      : p.length === 0
        ? "There is no interior knot: the spline is already one Bézier curve."
        : `Raise ${p
            .map((k) => `${formatFraction(k.value)} (now ${count(k.has, "time")}) ${count(k.more, "more time")}`)
            .join(", ")}: ${count(total, "insertion")} in all.`;
  },
});

/** The insertions shown one per step; the rest are made at once. */
const ONE_BY_ONE = ["The first insertion", "The second insertion", "The third insertion"] as const;
const REST = "Every remaining insertion";
const APART = "The polygon falls apart";

export const decouplingInsertions = decouplingSlide({
  title: "Decoupling: the insertions",
  pages: "26",
  notes: `
    The plan of the last page carried out on B = [0,0,0,1,2,2,4,4,4]. The curve stays fixed while the polygon
    changes.

    Steps: "The first insertion": 1 now occurs 2 times, 8 control points. "The second insertion": 1 occurs 3
    times. "The third insertion": 2 occurs 3 times. For a knot vector that needs more, "Every remaining
    insertion" makes the rest at once; here it says nothing remains. "The polygon falls apart": every interior
    knot has multiplicity 3, and the polygon splits into 3 Bézier polygons of 4 points each.

    Ask the room: 3 pieces of 4 points each, yet the last knot vector [0,0,0,1,1,1,2,2,2,4,4,4] has 10 control
    points, not 12. Why? Answer: neighbouring pieces share their junction point; that shared point is the $C^0$
    join of "Option 2".

    Misconception: after decoupling the pieces are not free again. Their polygons still satisfy the smoothness
    relations of the knot vector; moving one Bézier point alone would break them.
  `,
  steps: [...ONE_BY_ONE, REST, APART],
  render(page, { knots, spline, run }, step, how) {
    const total = run.steps.length;
    const D = knots.degree;
    // The insertion this step makes by itself (0 for the first), or -1 at the other steps.
    const own = ONE_BY_ONE.findIndex((name) => step.is(name));
    const made = step.before(ONE_BY_ONE[0]) ? 0 : own >= 0 ? Math.min(own + 1, total) : total;
    // The polygon after each number of insertions, none made to all of them.
    const polygons = [spline, ...run.steps.map((s) => s.spline)];
    const shown = polygons[made]!;
    const current = run.steps[own] ?? null;
    const apart = step.from(APART);
    // The curve is the spline's: no insertion changes it.
    page.fig.curve.draw(spline);
    page.fig.polygon.draw(xys(shown.points));
    page.fig.show("polygon", current === null && !apart);
    if (current === null) page.insertion.draw(null, 0);
    else {
      page.insertion.draw(
        { before: xys(polygons[own]!.points), after: xys(current.spline.points), weights: current.weights },
        how.ms,
      );
    }
    page.pieces(apart ? run.segments.map((s, i) => ({ points: xys(s.points), i })) : [], false);
    const single = ONE_BY_ONE.length;
    const points = count(shown.points.length, "control point");
    let said: string;
    if (step.before(ONE_BY_ONE[0])) said = `${count(total, "insertion")} to make: one per step.`;
    else if (current !== null) {
      said =
        `Insertion ${own + 1} of ${total}: ${formatFraction(current.t)} now occurs ` +
        `${current.multiplicityAfter} times; ${points}.`;
    } else if (own >= 0) {
      said = `No insertion ${own + 1}: ${total === 0 ? "there is none to make" : `all ${total} are made`}.`;
    } else if (step.is(REST)) {
      said =
        total > single
          ? `The remaining ${count(total - single, "insertion")} at once: ${points}.`
          : `Nothing remains: all ${count(total, "insertion")} are made.`;
    } else {
      said =
        `Every interior knot has multiplicity ${D}: the polygon falls apart into ` +
        `${count(run.segments.length, "Bézier polygon")} of ${D + 1} points each.`;
    }
    page.status.textContent = said;
    page.detail.textContent = `Knot vector now ${knotText(shown.knots)}.`;
  },
});

const PIECES = "The pieces";
const PULL = "Pull them apart";
const EACH = "Each is a Bézier curve";

export const decouplingPieces = decouplingSlide({
  title: "Decoupling: the Bézier pieces",
  pages: "27",
  notes: `
    The result of decoupling: the Bézier pieces of the spline of B, each in its colour.

    Steps: "The pieces": 3 Bézier pieces of degree 3, on [0, 1], [1, 2] and [2, 4]. "Pull them apart" separates
    them sideways so each polygon is seen on its own. "Each is a Bézier curve" draws each piece by de Casteljau
    on its own 4 points; the caption checks it against the B-spline at 21 points per piece.

    Ask the room: what is the evaluation cost now, and how does this answer "An Issue"? Answer: a point needs
    only the 4 points of its piece, 6 interpolations, however long the curve is; moving a point changes a few
    pieces only.

    Misconception: the pieces are not on intervals of equal length: [2, 4] is twice as long as the others, and
    de Casteljau runs on each piece's own parameter from 0 to 1. Close the loop: Option 2 (joined Bézier pieces)
    and B-splines are the same curves; the knot vector keeps track of the smoothness that Option 2 had to impose
    by hand.
  `,
  steps: [PIECES, PULL, EACH],
  render(page, { knots, spline, run }, step) {
    // The pieces, each in its colour; pulled apart around the middle.
    const spread = step.from(PULL) ? 0.45 : 0;
    const mid = (run.segments.length - 1) / 2;
    page.fig.draw(spline, { visible: { polygon: false, curve: step.before(PULL) } });
    page.insertion.draw(null, 0);
    page.pieces(
      run.segments.map((s, i) => ({ points: xys(s.points).map(([x, y]): XY => [x + (i - mid) * spread, y]), i })),
      step.from(EACH),
    );
    const worst = checkPieces(spline);
    const intervals = run.segments.map((s) => `[${formatFraction(s.interval[0])}, ${formatFraction(s.interval[1])}]`);
    page.status.textContent = step.before(PIECES)
      ? "The decoupled polygon."
      : `${count(run.segments.length, "Bézier piece")} of degree ${knots.degree}, on ${intervals.join(", ")}.`;
    page.detail.textContent = step.from(EACH)
      ? `Each piece, drawn by de Casteljau on its own ${knots.degree + 1} points, is the B-spline on its ` +
        `interval: at ${CHECKS_PER_PIECE} points per piece the two are ${agreement(worst)}.`
      : "";
  },
});
