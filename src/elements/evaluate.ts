/**
 * `<bspline-evaluate>`: f(t) by de Boor's algorithm, as the lecture builds it: insert t until its
 * multiplicity is D, one step per insertion (the kernel's evaluateByInsertion trace), then read f(t)
 * off the polygon: it is the control point whose Greville abscissa is t.
 */
import { evaluateByInsertion, type InsertionEvaluation, type Spline } from "../kernel/index.js";
import { fixed, formatFraction } from "../figures/fraction.js";
import { insertionLayer } from "../figures/insertionLayer.js";
import { SplineElement, type ElementState, type Figure } from "./base.js";
import { curveFigure, curveMark, insertionStep, knotStrip } from "./plane.js";

const ordinal = (k: number) => ["first", "second", "third", "fourth", "fifth", "sixth"][k] ?? `${k + 1}th`;

export class BsplineEvaluate extends SplineElement {
  protected stepNames(spline: Spline, t: number): readonly string[] {
    const run = evaluateByInsertion(spline, t);
    return [...run.steps.map((_, k) => `The ${ordinal(k)} insertion of t`), "Read off f(t)"];
  }
  protected build(host: HTMLElement, state: ElementState): Figure {
    const fig = curveFigure(host, state.spline, ["insertion", "value"], (i, to) => this.movePoint(i, to));
    const layer = insertionLayer(fig.frame.layer("insertion"), { x: fig.frame.x, y: fig.frame.y, labels: false });
    const value = curveMark(fig.frame, "value", 8);
    const strip = knotStrip(host, state.spline, { greville: false });
    return {
      draw: (s, moved) => {
        const run: InsertionEvaluation = evaluateByInsertion(s.spline, s.t);
        fig.redraw(s.spline, moved);
        const k = Math.min(s.step, run.steps.length);
        layer.draw(insertionStep(run.steps, k, s.spline), 0);
        strip.draw(k === 0 ? s.spline.knots : run.steps[k - 1]!.spline.knots, s.spline.degree);
        value.at(s.step > run.steps.length ? run.value : null, `f(${formatFraction(s.t)})`);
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
