/**
 * `<bspline-evaluate>`: f(t) by de Boor's algorithm, as the lecture builds it: insert t until its
 * multiplicity is D, one step per insertion (the kernel's evaluateByInsertion trace), then read f(t)
 * off the polygon: it is the control point whose Greville abscissa is t.
 */
import { evaluateByInsertion, type InsertionEvaluation, type Spline } from "../kernel/index.js";
import { fixed, formatFraction } from "../figures/fraction.js";
import { r2 } from "../figures/frame.js";
import { insertionLayer } from "../figures/insertionLayer.js";
import { planeFigure } from "../figures/planeFigure.js";
import { xys, type XY } from "../figures/xy.js";
import { SplineElement, type ElementState, type Figure } from "./base.js";
import { HEIGHT, knotStrip, planeBox, SUB, WIDTH } from "./plane.js";

const ordinal = (k: number) => ["first", "second", "third", "fourth", "fifth", "sixth"][k] ?? `${k + 1}th`;

export class BsplineEvaluate extends SplineElement {
  protected stepNames(spline: Spline, t: number): readonly string[] {
    const run = evaluateByInsertion(spline, t);
    return [...run.steps.map((_, k) => `The ${ordinal(k)} insertion of t`), "Read off f(t)"];
  }
  protected build(host: HTMLElement, state: ElementState): Figure {
    let shown: Spline = state.spline;
    const fig = planeFigure(host, {
      width: WIDTH,
      height: HEIGHT,
      box: planeBox(state.spline.points),
      over: ["insertion", "value"],
      name: (i) => `p${SUB(i + 1)}`,
      points: { textOf: (i) => `p${SUB(i + 1)}` },
      onMove: (i, to: XY) => this.moved(shown.points.map((p, k) => (k === i ? [...to] : [...p]))),
    });
    const layer = insertionLayer(fig.frame.layer("insertion"), { x: fig.frame.x, y: fig.frame.y, labels: false });
    const value = fig.frame.layer("value").append("g").attr("class", "element-value");
    value.append("circle").attr("r", 8).attr("class", "curve-point");
    value.append("text").attr("dy", "-1em").attr("text-anchor", "middle");
    const strip = knotStrip(host, state.spline, { greville: false });
    return {
      draw: (s) => {
        shown = s.spline;
        const run: InsertionEvaluation = evaluateByInsertion(s.spline, s.t);
        fig.draw(s.spline);
        const k = Math.min(s.step, run.steps.length);
        const ins = k > 0 ? run.steps[k - 1]! : null;
        const before = k > 1 ? run.steps[k - 2]!.spline : s.spline;
        layer.draw(
          ins === null ? null : { before: xys(before.points), after: xys(ins.spline.points), weights: ins.weights },
          0,
        );
        strip.draw(ins === null ? s.spline.knots : ins.spline.knots, s.spline.degree);
        const reading = s.step > run.steps.length;
        value.attr("visibility", reading ? "visible" : "hidden");
        if (reading) {
          const [x, y] = run.value as [number, number];
          value.attr("transform", `translate(${r2(fig.frame.x(x))},${r2(fig.frame.y(y))})`);
          value.select("text").text(`f(${formatFraction(s.t)})`);
        }
        fig.frame.describe(this.describe(s));
      },
    };
  }
  protected describe(s: ElementState): string {
    const run = evaluateByInsertion(s.spline, s.t);
    const t = formatFraction(s.t);
    const D = s.spline.degree;
    if (s.step === 0) {
      const need = run.steps.length;
      return `To evaluate at t = ${t}, insert t until it occurs ${D} times: ${need} insertion${need === 1 ? "" : "s"}.`;
    }
    if (s.step <= run.steps.length) {
      const ins = run.steps[s.step - 1]!;
      const m = ins.multiplicityAfter;
      const n = ins.spline.points.length;
      return `Insertion ${s.step}: t now occurs ${m} time${m === 1 ? "" : "s"}; the new polygon has ${n} points.`;
    }
    const [x, y] = run.value;
    return (
      `t is now a Greville abscissa: f(${t}) = (${fixed(x!)}, ${fixed(y!)}) is control point ${run.index + 1} ` +
      "of the last polygon."
    );
  }
}
