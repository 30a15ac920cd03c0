import { controlPolygon, type XY } from "../figures/controlPolygon.js";
import { curveLayer } from "../figures/curve.js";
import { formatFraction } from "../figures/fraction.js";
import { frame, r2 } from "../figures/frame.js";
import { insertionLayer } from "../figures/insertionLayer.js";
import type { KnotEditor, KnotVectorValue } from "../figures/knotEditor.js";
import { pieceColour } from "../figures/palette.js";
import type { SlideContext, SlideSpec, SlideView } from "../deck/types.js";
import { deCasteljau, decouple, type Spline } from "../kernel/index.js";
import { DECOUPLE_DEFAULT, checkPieces, decouplingEditor, plan, splineFor } from "./decoupling-model.js";
import { columns, knotVectorLink, para, reveal } from "./layout.js";

const QUESTION =
  "Question: what is the connection between piece-wise Bézier and B-spline? For the knot vector $\\beta$, insert each $\\beta_i$ so that the multiplicity becomes $D$. Now read off the control points for each segment!";

type Stage = "plan" | "insert" | "pieces";

/** The three Decoupling pages share one figure, drawn in three stages. */
function decouplingSlide(title: string, pages: string, stage: Stage, steps: string[]): SlideSpec {
  return {
    title,
    pages,
    steps,
    build(root: HTMLElement, ctx: SlideContext): SlideView {
      const { text, figure } = columns(root, "even");
      root.classList.add("dense");
      para(text, QUESTION);
      const status = para(text, "");
      status.classList.add("eval-status");
      const detail = para(text, "");
      detail.classList.add("caption");
      let value: KnotVectorValue = DECOUPLE_DEFAULT;
      let step = 0;
      const editor: KnotEditor = decouplingEditor((v) => {
        value = v;
        draw(0);
        ctx.stateChanged();
      });
      figure.append(editor.element);
      const f = frame(figure, {
        width: 620,
        height: 400,
        x: [0, 8],
        y: [0, 4],
        label: "",
        layers: ["curve", "pieces", "insertion", "polygon"],
        margin: { top: 12, right: 12, bottom: 12, left: 12 },
      });
      const curve = curveLayer(f.layer("curve"), { x: f.x, y: f.y, samplesPerSpan: 50 });
      const insertion = insertionLayer(f.layer("insertion"), { x: f.x, y: f.y, labels: false });
      const polygon = controlPolygon(f.layer("polygon"), {
        x: f.x,
        y: f.y,
        readonly: true,
        onMove: () => {},
        label: () => "",
      });

      function draw(ms: number): void {
        const spline = splineFor(value);
        const D = value.degree;
        const run = decouple(spline);
        const total = run.steps.length;
        curve.draw(spline);
        const xy = (s: Spline) => s.points.map((p) => [p[0]!, p[1]!] as XY);
        let shown: Spline = spline;
        let pieces: { points: XY[]; i: number }[] = [];
        insertion.draw(null, 0);
        if (stage === "plan") {
          polygon.draw(xy(spline));
          const p = plan(value);
          status.textContent = `${spline.points.length} control points, degree ${D}.`;
          detail.textContent =
            step === 0
              ? `The knot vector [${value.knots.join(", ")}].`
              : p.length === 0
                ? "There is no interior knot: the spline is already one Bézier curve."
                : `Raise ${p.map((k) => `${formatFraction(k.value)} (now ${k.has} time${k.has === 1 ? "" : "s"}) ${k.more} more time${k.more === 1 ? "" : "s"}`).join(", ")}: ${total} insertion${total === 1 ? "" : "s"} in all.`;
        } else if (stage === "insert") {
          // Step k shows insertion k; step 4 does every remaining one; step 5 colours the pieces.
          const k = step === 0 ? 0 : step <= 3 ? Math.min(step, total) : total;
          shown = k === 0 ? spline : run.steps[k - 1]!.spline;
          const current = step >= 1 && step <= 3 && step <= total ? run.steps[step - 1]! : null;
          if (current !== null) {
            const before = step === 1 ? spline : run.steps[step - 2]!.spline;
            insertion.draw({ before: xy(before), after: xy(current.spline), weights: current.weights }, ms);
          }
          polygon.draw(current === null && step < 5 ? xy(shown) : []);
          if (step >= 5)
            pieces = run.segments.map((s, i) => ({ points: s.points.map((p) => [p[0]!, p[1]!] as XY), i }));
          status.textContent =
            step === 0
              ? `${total} insertion${total === 1 ? "" : "s"} to make: one per step.`
              : step <= 3
                ? step <= total
                  ? `Insertion ${step} of ${total}: ${formatFraction(run.steps[step - 1]!.t)} now occurs ${run.steps[step - 1]!.multiplicityAfter} times; ${shown.points.length} control points.`
                  : `No insertion ${step}: all ${total} are made.`
                : step === 4
                  ? total > 3
                    ? `The remaining ${total - 3} insertions at once: ${shown.points.length} control points.`
                    : `Nothing remains: all ${total} insertions are made.`
                  : `Every interior knot has multiplicity ${D}: the polygon falls apart into ${run.segments.length} Bézier polygons of ${D + 1} points each.`;
          detail.textContent = `Knot vector now [${shown.knots.map(formatFraction).join(", ")}].`;
        } else {
          // The pieces, each in its colour; from step 2 pulled apart around the middle.
          const spread = step >= 2 ? 0.45 : 0;
          const mid = (run.segments.length - 1) / 2;
          pieces = run.segments.map((s, i) => ({
            points: s.points.map((p) => [p[0]! + (i - mid) * spread, p[1]!] as XY),
            i,
          }));
          polygon.draw([]);
          f.layer("curve").classed("later", step >= 2);
          const worst = checkPieces(spline);
          status.textContent =
            step === 0
              ? "The decoupled polygon."
              : `${run.segments.length} Bézier pieces of degree ${D}, on ${run.segments.map((s) => `[${formatFraction(s.interval[0])}, ${formatFraction(s.interval[1])}]`).join(", ")}.`;
          detail.textContent =
            step >= 3
              ? `Each piece, drawn by de Casteljau on its own ${D + 1} points, is the B-spline on its interval: they differ by at most ${worst === 0 ? "0" : worst.toExponential(1)} at 21 points per piece.`
              : "";
        }
        const g = f
          .layer("pieces")
          .selectAll<SVGGElement, (typeof pieces)[number]>("g.bezier-piece")
          .data(pieces)
          .join((e) => {
            const gg = e.append("g").attr("class", "bezier-piece");
            gg.append("polyline");
            gg.append("path").attr("class", "piece-curve");
            return gg;
          });
        g.attr("stroke", (p) => pieceColour(p.i)).attr("color", (p) => pieceColour(p.i));
        g.select("polyline").attr("points", (p) => p.points.map((q) => `${r2(f.x(q[0]))},${r2(f.y(q[1]))}`).join(" "));
        g.select("path.piece-curve").attr("d", (p) => {
          if (stage !== "pieces" || step < 3) return null;
          return Array.from({ length: 41 }, (_, k) => k / 40)
            .map((s, k) => {
              const v = deCasteljauPoint(p.points, s);
              return `${k === 0 ? "M" : "L"}${r2(f.x(v[0]))},${r2(f.y(v[1]))}`;
            })
            .join("");
        });
        g.selectAll<SVGCircleElement, XY>("circle")
          .data((p) => p.points)
          .join("circle")
          .attr("r", 5)
          .attr("cx", (q) => r2(f.x(q[0])))
          .attr("cy", (q) => r2(f.y(q[1])));
        f.describe(
          `${title}: the B-spline on [${value.knots.join(", ")}], degree ${D}. ${status.textContent} ${detail.textContent}`,
        );
      }

      return {
        show(k, animate) {
          step = k;
          reveal(root, k);
          draw(animate ? ctx.duration() : 0);
        },
        ...knotVectorLink(editor, DECOUPLE_DEFAULT),
      };
    },
  };
}

const deCasteljauPoint = (points: readonly XY[], s: number): XY => {
  const v = deCasteljau(points, s).value;
  return [v[0]!, v[1]!];
};

export const decoupling = decouplingSlide("Decoupling", "25", "plan", ["What must be inserted"]);
export const decouplingInsertions = decouplingSlide("Decoupling: the insertions", "26", "insert", [
  "The first insertion",
  "The second insertion",
  "The third insertion",
  "Every remaining insertion",
  "The polygon falls apart",
]);
export const decouplingPieces = decouplingSlide("Decoupling: the Bézier pieces", "27", "pieces", [
  "The pieces",
  "Pull them apart",
  "Each is a Bézier curve",
]);
