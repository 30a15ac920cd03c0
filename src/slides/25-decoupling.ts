import type { KnotVector } from "../deck/codecs.js";
import { defineSlide, type How, type Slide, type Step } from "../deck/slide.js";
import { formatFraction } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
import { groups } from "../figures/groups.js";
import { insertionLayer } from "../figures/insertionLayer.js";
import { sub } from "../figures/knotAxis.js";
import { knotField, type KnotField } from "../figures/knotField.js";
import { pieceColour, polygonDash } from "../figures/palette.js";
import { planeFigure, type PlaneFigure } from "../figures/planeFigure.js";
import { xys, type XY } from "../figures/xy.js";
import { scaleLinear } from "d3-scale";
import { breakpoints, decouple, evaluateMany, knotRuns, type Spline } from "../kernel/index.js";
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

/** The figure, in SVG units (about 1.1 a pixel on the 1280x720 stage): the plane, and under it the knot strip. */
const WIDTH = 620;
const HEIGHT = 450;
/** The plane's bottom margin: the knot strip lives there, its axis this far above the figure's bottom. */
const STRIP = 124;
const BASELINE = HEIGHT - 36;
/** Up to this many knots on the curve carry their value; more are only ringed. */
const MAX_NAMED = 8;
/** The vertical gap between the dots of a stack of the knot strip (closer for a high degree). */
const DOT_GAP = 16;

/** What the knot strip shows besides the knot vector now. */
interface StripDraw {
  /** Occurrences still to insert, per knot value (drawn hollow above its stack, with "+n"). */
  pending?: ReadonlyMap<number, number>;
  /** The knot just inserted: its new top dot is ringed. */
  inserted?: number | null;
  /** The pieces' parameter intervals, each drawn on the axis in its piece's colour. */
  intervals?: readonly (readonly [number, number])[];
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
  /** Marks each interior knot on the curve of the spline, with its value (null: no marks). */
  knots(spline: Spline | null): void;
  /** The knot strip under the plane: each knot as a stack of dots, one per occurrence, and what `show` adds. */
  strip(v: KnotVector, show?: StripDraw): void;
  /** The figure's text alternative: the title, the knot vector, and what the two lines say. */
  describe(title: string, v: KnotVector): void;
}

/** Where a label goes around a mark: its direction (pixels, y down), and the anchor that keeps it off the mark. */
interface Around {
  dx: number;
  dy: number;
  anchor: "start" | "middle" | "end";
}

const AROUND: readonly Around[] = [
  [0, -1],
  [0, 1],
  [1, -1],
  [-1, -1],
  [1, 1],
  [-1, 1],
  [1, 0],
  [-1, 0],
].map(([x, y]): Around => {
  const l = Math.hypot(x!, y!);
  return { dx: x! / l, dy: y! / l, anchor: x! > 0 ? "start" : x! < 0 ? "end" : "middle" };
});

/**
 * The side of a mark whose label (a box of about w by h pixels, r pixels off the mark) is farthest
 * from every obstacle (points of the curve, the polygons and the labels placed before). Pure.
 */
function clearest(at: XY, obstacles: readonly XY[], w: number, h: number, r: number): Around {
  let best = AROUND[0]!;
  let score = -1;
  for (const a of AROUND) {
    const x = at[0] + a.dx * r;
    const y = at[1] + a.dy * r;
    const left = a.anchor === "start" ? x : a.anchor === "end" ? x - w : x - w / 2;
    const top = y - h / 2;
    let near = Infinity;
    for (const [px, py] of obstacles) {
      const ex = Math.max(left - px, 0, px - (left + w));
      const ey = Math.max(top - py, 0, py - (top + h));
      near = Math.min(near, Math.hypot(ex, ey));
    }
    // A clearer side wins by a margin; otherwise the earlier (above, then below) keeps it.
    if (near > score + 2) {
      best = a;
      score = near;
    }
  }
  return best;
}

/** Points every `step` pixels along a polyline, its corners included. */
function along(points: readonly XY[], step: number): XY[] {
  const out: XY[] = [...points];
  for (let i = 0; i + 1 < points.length; i++) {
    const [a, b] = [points[i]!, points[i + 1]!];
    const n = Math.ceil(Math.hypot(b[0] - a[0], b[1] - a[1]) / step);
    for (let k = 1; k < n; k++) out.push([a[0] + ((b[0] - a[0]) * k) / n, a[1] + ((b[1] - a[1]) * k) / n]);
  }
  return out;
}

/** The shared view, laid out in the columns of a Decoupling page. */
function view(
  { text, figure }: { text: HTMLElement; figure: HTMLElement },
  set: (patch: { knots: KnotVector }) => string | null,
): View {
  para(text, QUESTION);
  const status = para(text, "", { className: "eval-status" });
  status.classList.add("decouple-status");
  const detail = para(text, "", { className: "caption" });
  const field = knotField(figure, { examples: DECOUPLE_EXAMPLES, input: (knots) => set({ knots }) });
  const fig = planeFigure(figure, {
    readonly: true,
    width: WIDTH,
    height: HEIGHT,
    // The points of every example lie between 0.9 and 3.1: room for the labels round them, not more.
    box: { x: [0, 8], y: [0.45, 3.55] },
    margin: { top: 14, right: 12, bottom: STRIP, left: 12 },
    samplesPerSpan: 50,
    layers: ["pieces", "insertion"],
    over: ["knots", "strip"],
  });
  const f = fig.frame;
  const insertion = insertionLayer(f.layer("insertion"), { x: f.x, y: f.y, labels: false });
  const px = (q: XY) => `${r2(f.x(q[0]))},${r2(f.y(q[1]))}`;
  const pixel = (q: XY): XY => [f.x(q[0]), f.y(q[1])];
  // The knot strip: its own scale from the parameter t to the figure's width.
  const t = scaleLinear().range([40, WIDTH - 48]);
  const stripLayer = f.layer("strip");
  const under = stripLayer.append("g").attr("class", "strip-intervals");
  const line = stripLayer.append("line").attr("class", "knot-axis-line").attr("y1", BASELINE).attr("y2", BASELINE);
  stripLayer
    .append("text")
    .attr("class", "strip-name")
    .attr("x", WIDTH - 30)
    .attr("y", BASELINE)
    .attr("dy", "0.35em")
    .text("t");
  const stacks = stripLayer.append("g").attr("class", "strip-knots");
  let said = "";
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
      // Each piece's polygon its dash pattern too (as its interval on the strip): colour is not the only cue.
      // Its curve is solid, as every curve of the figure: a polygon is dashed, with its points.
      g.select("polyline")
        .attr("class", (p) => polygonDash(p.i))
        .attr("points", (p) => p.points.map(px).join(" "));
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
    knots(spline) {
      const values = spline === null ? [] : breakpoints(spline.knots, spline.degree).map((b) => b.value);
      const marks: { v: number; at: XY; side: Around }[] = [];
      if (spline !== null && values.length > 0) {
        const [a, b] = [spline.knots[0]!, spline.knots[spline.knots.length - 1]!];
        const ts = Array.from({ length: 241 }, (_, k) => a + ((b - a) * k) / 240);
        const curve = evaluateMany(spline, ts);
        // What a label must keep clear of: the curve, the polygon and the polygon after decoupling.
        const obstacles: XY[] = ts.map((_, k) => pixel([curve[2 * k]!, curve[2 * k + 1]!]));
        obstacles.push(...along(xys(spline.points).map(pixel), 6));
        obstacles.push(...along(xys(decouple(spline).spline.points).map(pixel), 6));
        const on = evaluateMany(spline, values);
        for (const [k, v] of values.entries()) {
          const at = pixel([on[2 * k]!, on[2 * k + 1]!]);
          const side = clearest(at, obstacles, 50, 20, 24);
          marks.push({ v, at, side });
          // The next label keeps clear of this one too.
          const cx = at[0] + side.dx * 24 + (side.anchor === "start" ? 25 : side.anchor === "end" ? -25 : 0);
          const cy = at[1] + side.dy * 24;
          for (const ox of [-25, 0, 25]) for (const oy of [-10, 0, 10]) obstacles.push([cx + ox, cy + oy]);
        }
      }
      const g = groups(f.layer("knots"), "knot-mark", marks, (mark) => {
        mark.append("circle").attr("r", 9);
        mark.append("text").attr("class", "knot-mark-label");
      });
      g.attr("transform", (m) => `translate(${r2(m.at[0])},${r2(m.at[1])})`);
      g.select("text")
        .attr("dx", (m) => `${r2(m.side.dx * 1.3)}em`)
        .attr("dy", (m) => `${r2(m.side.dy * 1.2 + 0.35)}em`)
        .attr("text-anchor", (m) => m.side.anchor)
        // Many knots: rings only (the knot strip still names them).
        .text((m) => (marks.length > MAX_NAMED ? "" : `t = ${formatFraction(m.v)}`));
    },
    strip(v, show = {}) {
      const runs = knotRuns(v.knots);
      const [a, b] = [runs[0]!.value, runs[runs.length - 1]!.value];
      t.domain([a, b]);
      line.attr("x1", r2(t(a))).attr("x2", r2(t(b)));
      under
        .selectAll("line")
        .data(show.intervals ?? [])
        .join("line")
        .attr("class", (_, i) => `strip-interval ${polygonDash(i)}`)
        .attr("stroke", (_, i) => pieceColour(i))
        .attr("x1", (d) => r2(t(d[0])))
        .attr("x2", (d) => r2(t(d[1])))
        .attr("y1", BASELINE)
        .attr("y2", BASELINE);
      // Stacks up to D dots high, within the strip whatever the degree.
      const gap = Math.min(DOT_GAP, 78 / v.degree);
      const data = runs.map((r) => ({
        value: r.value,
        has: r.multiplicity,
        more: show.pending?.get(r.value) ?? 0,
        inserted: show.inserted === r.value,
      }));
      const g = groups(
        stacks,
        "strip-knot",
        data,
        (e) => {
          e.append("text").attr("class", "knot-value").attr("text-anchor", "middle").attr("dy", "1.35em");
          e.append("text").attr("class", "pending-count").attr("x", 12).attr("dy", "0.35em");
        },
        (d) => String(d.value),
      ).attr("transform", (d) => `translate(${r2(t(d.value))},${BASELINE})`);
      // What the strip shows, for the figure's text alternative.
      said =
        "Under the curve, the knots: " +
        data
          .map(
            (d) =>
              `${formatFraction(d.value)} ${count(d.has, "time")}` +
              (d.more > 0 ? ` (${d.more} more to insert)` : "") +
              (d.inserted ? " (one just inserted)" : ""),
          )
          .join(", ") +
        ".";
      g.selectAll<SVGCircleElement, { k: number; cls: string }>("circle")
        .data((d) =>
          Array.from({ length: d.has + d.more }, (_, k) => ({
            k,
            cls: k >= d.has ? "pending-dot" : d.inserted && k === d.has - 1 ? "knot-dot inserted-dot" : "knot-dot",
          })),
        )
        .join("circle")
        .attr("class", (c) => c.cls)
        .attr("r", 6.5)
        .attr("cy", (c) => r2(-10 - c.k * gap));
      // Values from left to right, each far enough from the last one written (the last knot always).
      let last = -Infinity;
      const named = data.map((d, i) => {
        const x = t(d.value);
        const far = x - last >= 34 && (i === data.length - 1 || t(data[data.length - 1]!.value) - x >= 34);
        if (far || i === data.length - 1) last = x;
        return far || i === data.length - 1;
      });
      g.select("text.knot-value").text((d, i) => (named[i] === true ? formatFraction(d.value) : ""));
      g.select("text.pending-count")
        .attr("y", (d) => r2(-10 - (d.has + d.more - 1) * gap))
        // "+n" where there is room before the next stack (the hollow dots say it anyway).
        .text((d, i) =>
          d.more > 0 && (data[i + 1] === undefined || t(data[i + 1]!.value) - t(d.value) >= 44) ? `+${d.more}` : "",
        );
    },
    describe(title, v) {
      f.describe(
        `${title}: the B-spline on [${v.knots.map(formatFraction).join(", ")}], degree ${v.degree}. ` +
          `${status.textContent} ${detail.textContent} ${said}`,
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

/** The names of the B-spline's own control points, as the lecture numbers them: p₁, p₂, ... */
const pointName = (i: number) => `p${sub(i + 1)}`;

const knotText = (knots: readonly number[]) => `[${knots.map(formatFraction).join(", ")}]`;

const PLAN = "What must be inserted";

export const decoupling = decouplingSlide({
  title: "Decoupling",
  pages: "25",
  notes: `
    The lecture's question: what is the connection between piece-wise Bézier and B-splines? Its answer: insert
    each knot until its multiplicity is $D$, then read off the control points of each segment. The figure is the
    spline of B = [0,0,0,1,2,2,4,4,4] with its 7 control points $p_1, \\ldots, p_7$; its interior knots are
    ringed on the curve (t = 1, t = 2), and under it the knot strip has one dot for each time a knot occurs.

    Step: "What must be inserted" reads the plan off the knot vector: raise 1 (now once) 2 more times, and 2
    (now twice) 1 more time: 3 insertions in all, drawn as hollow dots on the strip (+2, +1). Type another knot
    vector and the plan changes; one with no interior knot is already one Bézier curve.

    Ask the room: how many insertions in general? Answer: for each interior knot, $D$ minus its multiplicity.
    The ends already occur $D$ times, so they need none.

    Misconception: decoupling does not approximate the B-spline by Bézier curves. Every insertion leaves the
    curve exactly where it is, so the Bézier pieces are the spline itself, written differently. The next two
    pages make the insertions and show the pieces.
  `,
  steps: [PLAN],
  render(page, { knots, spline, run }, step) {
    const total = run.steps.length;
    const p = plan(knots);
    page.fig.draw(spline, { visible: { polygon: true }, points: { textOf: pointName } });
    page.insertion.draw(null, 0);
    page.pieces([], false);
    page.knots(spline);
    // The plan: the occurrences each interior knot lacks, hollow above its stack.
    page.strip(knots, step.from(PLAN) ? { pending: new Map(p.map((k) => [k.value, k.more])) } : {});
    page.status.textContent = `${spline.points.length} control points, degree ${knots.degree}.`;
    page.detail.textContent = step.before(PLAN)
      ? `The knot vector ${knotText(knots.knots)}: under the curve, one dot for each time a knot occurs.`
      : p.length === 0
        ? "There is no interior knot: the spline is already one Bézier curve."
        : `Raise ${p
            .map((k) => `${formatFraction(k.value)} (now ${count(k.has, "time")}) ${count(k.more, "more time")}`)
            .join(", ")}: ${count(total, "insertion")} in all, the hollow dots.`;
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
    changes; on the knot strip each insertion fills one hollow dot (the new one in colour).

    Steps: "The first insertion": 1 now occurs 2 times, 8 control points. "The second insertion": 1 occurs 3
    times. "The third insertion": 2 occurs 3 times. For a knot vector that needs more, "Every remaining
    insertion" makes the rest at once; here it says nothing remains. "The polygon falls apart": every interior
    knot has multiplicity 3, and the polygon splits into 3 Bézier polygons of 4 points each; the strip colours
    each piece's interval. At t = 1 and t = 2 the curve now passes through a control point: the junctions.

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
    // The curve is the spline's: no insertion changes it. Its own polygon (before any) has its names.
    page.fig.curve.draw(spline);
    page.fig.show("curve", true);
    page.fig.polygon.draw(xys(shown.points), { textOf: made === 0 ? pointName : () => null });
    page.fig.show("polygon", current === null && !apart);
    page.knots(spline);
    // The insertions not made yet, hollow; the one this step made, ringed; at the end, the pieces' intervals.
    const pending = new Map<number, number>();
    for (const s of run.steps.slice(made)) pending.set(s.t, (pending.get(s.t) ?? 0) + 1);
    page.strip(
      { knots: shown.knots, degree: D },
      {
        pending,
        inserted: current?.t ?? null,
        intervals: apart ? run.segments.map((s) => s.interval) : [],
      },
    );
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

    Step 0 shows the decoupled polygon as one polygon (10 points), every knot 3 times on the strip. Steps: "The
    pieces": 3 Bézier pieces of degree 3, on [0, 1], [1, 2] and [2, 4], each polygon and its interval on the
    strip in the piece's colour and dash. "Pull them apart" separates
    them sideways so each polygon is seen on its own. "Each is a Bézier curve" draws each piece by de Casteljau
    on its own 4 points; the caption checks it against the B-spline at 21 points per piece.

    Ask the room: what is the evaluation cost now, and how does this answer "An Issue"? Answer: a point needs
    only the 4 points of its piece, 6 interpolations, however long the curve is; moving a point changes a few
    pieces only.

    Misconception: the pieces are not on intervals of equal length: [2, 4] is twice as long as the others, and
    de Casteljau runs on each piece's own parameter from 0 to 1. Close the loop: Option 2 (joined Bézier pieces)
    and B-splines are the same curves.
  `,
  steps: [PIECES, PULL, EACH],
  render(page, { knots, spline, run }, step) {
    // The pieces, each in its colour; pulled apart around the middle.
    const spread = step.from(PULL) ? 0.45 : 0;
    const mid = (run.segments.length - 1) / 2;
    const together = step.before(PULL);
    // Before the pieces are named, the decoupled polygon is one polygon, in the polygon's colours.
    page.fig.draw(spline, { visible: { polygon: step.before(PIECES), curve: together } });
    page.fig.polygon.draw(xys(run.spline.points), { textOf: () => null });
    page.insertion.draw(null, 0);
    page.pieces(
      step.before(PIECES)
        ? []
        : run.segments.map((s, i) => ({ points: xys(s.points).map(([x, y]): XY => [x + (i - mid) * spread, y]), i })),
      step.from(EACH),
    );
    page.knots(together ? spline : null);
    page.strip(
      { knots: run.spline.knots, degree: knots.degree },
      { intervals: step.from(PIECES) ? run.segments.map((s) => s.interval) : [] },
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
