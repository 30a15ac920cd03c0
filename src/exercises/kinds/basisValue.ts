/**
 * The value f_i(t) of one basis function (numbered from 0, as on "Basis Functions"), for a small
 * knot vector: typed as a fraction or a decimal. The kernel computes it (`basis`), and the worked
 * solution is the lecture's construction: f_i is the spline of the control values that are 1 in
 * place i + 1 and 0 elsewhere, evaluated at t by inserting t (de Boor's table on those values).
 */
import { formatFraction, fractionTex, toFraction } from "../../figures/fraction.js";
import { basis, deBoorTable, dimension, support } from "../../kernel/index.js";
import { functionSpline } from "../../lecture/index.js";
import { coarseMessage, compare, readTyped, written, type Typed } from "../answers.js";
import type { Exercise } from "../exercise.js";
import { knotParams, knotsTex, randomKnots, type KnotProblem } from "../problems.js";
import type { Random } from "../random.js";
import { fName, times } from "./names.js";
import { parameterPicture } from "./parameterPicture.js";

export interface BasisValueProblem extends KnotProblem {
  /** Which basis function (0-based). */
  readonly i: number;
  readonly t: number;
}

const exact = (value: number): Typed => ({ value, text: written(value), decimals: null });

/** The control values of f_i: 1 in place i + 1, 0 elsewhere. */
const unit = (p: BasisValueProblem): number[] =>
  Array.from({ length: dimension(p.knots, p.degree) }, (_, j) => (j === p.i ? 1 : 0));

const valueAt = (p: BasisValueProblem, i = p.i): number => basis(p.knots, p.degree, p.t)[i]!;

const isZero = (v: number): boolean => Math.abs(v) < 1e-12;

/** The halves of the domain [a, b], ends included. */
function halves(a: number, b: number): number[] {
  return Array.from({ length: Math.round((b - a) * 2) + 1 }, (_, k) => a + k / 2);
}

/**
 * f_i(t) with every weight of de Boor's table taken from the wrong side ((w) · left + (1 − w) · right):
 * the value of that typical mistake, from the kernel's own table.
 */
function swapped(p: BasisValueProblem): number {
  const table = deBoorTable(functionSpline(p, unit(p)), p.t);
  let column = table.columns[0]!.map((c) => c.point[0]!);
  for (const cells of table.columns.slice(1)) {
    column = cells.map((c) => c.from!.weight * column[c.from!.left]! + (1 - c.from!.weight) * column[c.from!.right]!);
  }
  return column[0]!;
}

/** A problem whose answer is a fraction with a denominator of 64 at most (a cubic can reach 576). */
function generate(random: Random): BasisValueProblem {
  let p = draw(random);
  for (let tries = 0; tries < 20 && toFraction(valueAt(p), 64) === null; tries++) p = draw(random);
  return p;
}

function draw(random: Random): BasisValueProblem {
  const degree = random.pick([1, 2, 2, 3]);
  const { knots } = randomKnots(random, { degrees: [degree], interior: degree === 3 ? [1, 1] : [1, 2] });
  const i = random.int(0, dimension(knots, degree) - 1);
  const [a, b] = support(knots, degree, i);
  const all = halves(knots[0]!, knots[knots.length - 1]!);
  const inside = all.filter((t) => t > a && t < b);
  // Outside the support, or at an end of it inside the domain (at the domain's ends f₀ and the last are 1).
  const [lo, hi] = [all[0]!, all[all.length - 1]!];
  const outside = all.filter((t) => t < a || t > b || (t === a && a > lo) || (t === b && b < hi));
  const t = random.chance(0.15) && outside.length > 0 ? random.pick(outside) : random.pick(inside);
  return { knots, degree, i, t };
}

export const basisValueExercise: Exercise<BasisValueProblem, Typed> = {
  id: "basis-value",
  name: "The value of a basis function",
  generate,
  question: (p) =>
    `For $D = ${p.degree}$ and $\\beta = ${knotsTex(p.knots)}$, what is $f_{${p.i}}(t)$ at ` +
    `$t = ${fractionTex(p.t)}$ (the basis functions numbered from $f_0$, as on “Basis Functions”)?`,
  answer: {
    type: "typed",
    label: "fᵢ(t) =",
    format: "a fraction, such as 2/7, or decimals",
    read: (text) => readTyped(text),
    write: (v) => v.text,
  },
  solve: (p) => exact(valueAt(p)),
  check(p, answer) {
    const right = valueAt(p);
    const f = fName(p.i);
    const t = formatFraction(p.t);
    const match = compare(answer, right);
    if (match === "equal") return { correct: true, message: `Yes: ${f}(${t}) = ${written(right)}.` };
    if (match === "coarse") return { correct: false, message: coarseMessage(answer, right) };
    const [a, b] = support(p.knots, p.degree, p.i);
    const you = `You have ${answer.text}`;
    if (answer.value < 0 || answer.value > 1) {
      return {
        correct: false,
        message:
          `${you}, but the values of a basis function lie between 0 and 1: they are never negative, and at ` +
          "each t they sum to 1.",
      };
    }
    if (isZero(right)) {
      return {
        correct: false,
        message:
          `${you}. Look first at where ${f} is not zero, its support, and at where t = ${t} lies: a basis ` +
          "function is zero outside its support and at its ends.",
      };
    }
    if (answer.value === 0) {
      return {
        correct: false,
        message:
          `${you}, but ${f} is not zero at t = ${t}: t lies inside its support (${formatFraction(a)}, ` +
          `${formatFraction(b)}), where it is positive.`,
      };
    }
    const n = dimension(p.knots, p.degree);
    for (const j of [p.i - 1, p.i + 1]) {
      if (j < 0 || j >= n || valueAt(p, j) === right || compare(answer, valueAt(p, j)) !== "equal") continue;
      return {
        correct: false,
        message:
          `${you}: that is ${fName(j)}(${t}), the basis function ${j < p.i ? "before" : "after"} ${f}. They are ` +
          `numbered from f₀, the basis function of p₁: ${f} has its control value 1 in place ${p.i + 1}.`,
      };
    }
    const mirror = swapped(p);
    if (Math.abs(mirror - right) > 1e-12 && compare(answer, mirror) === "equal") {
      return {
        correct: false,
        message:
          `${you}: a weight taken from the wrong side. Each new value is (1 − w) · left + w · right, where w is ` +
          "how far the new abscissa lies from the left one towards the right one: the nearer it is to the " +
          "right one, the more the right value counts.",
      };
    }
    return {
      correct: false,
      message:
        `${you}, not ${f}(${t}). Evaluate the spline of the control values [${unit(p).join(", ")}] at ` +
        `t = ${t}, inserting t until it occurs D = ${times(p.degree)}.`,
    };
  },
  hint: (p) =>
    `$f_{${p.i}}$ is the spline of the control values 1 in place ${p.i + 1}, 0 elsewhere. Evaluate it at $t$ as ` +
    "the lecture does, inserting $t$ until it occurs $D$ times; only the values that act at $t$ matter.",
  solution(p) {
    const values = unit(p);
    const t = fractionTex(p.t);
    const f = `f_{${p.i}}`;
    const lines = [`$${f}$ is the spline whose control values are $[${values.join(", ")}]$: 1 in place ${p.i + 1}.`];
    const right = valueAt(p);
    const [a, b] = support(p.knots, p.degree, p.i);
    if (isZero(right)) {
      lines.push(
        `It is zero outside its support $[${fractionTex(a)}, ${fractionTex(b)}]$ and at its ends; ` +
          `$t = ${t}$ is ${p.t === a || p.t === b ? "an end of it" : "outside it"}. So $${f}(${t}) = 0$.`,
      );
      return lines;
    }
    const table = deBoorTable(functionSpline(p, values), p.t);
    const [first, ...rest] = table.columns;
    if (rest.length === 0) {
      lines.push(
        `$t = ${t}$ occurs $D = ${p.degree}$ times in $\\beta$ already: $${f}(${t})$ is the control value in ` +
          `place ${first![0]!.index + 1}, $${fractionTex(first![0]!.point[0]!)}$.`,
      );
      return lines;
    }
    lines.push(
      `At $t = ${t}$ the values that act are those of ` +
        `${first!.map((c) => `$p_{${c.index + 1}}$`).join(", ")}: ` +
        `$${first!.map((c) => fractionTex(c.point[0]!)).join(", ")}$.`,
    );
    let before = first!;
    rest.forEach((cells, r) => {
      lines.push(
        `Insertion ${r + 1} of $t$: ` +
          cells
            .map((c) => {
              const w = c.from!.weight;
              const [l, q] = [before[c.from!.left]!.point[0]!, before[c.from!.right]!.point[0]!];
              return (
                `$${fractionTex(1 - w)} \\cdot ${fractionTex(l)} + ${fractionTex(w)} \\cdot ${fractionTex(q)} = ` +
                `${fractionTex(c.point[0]!)}$`
              );
            })
            .join("; ") +
          ".",
      );
      before = cells;
    });
    lines.push(`So $${f}(${t}) = ${fractionTex(table.value[0]!)}$.`);
    return lines;
  },
  showMe: (p) => ({
    title: "Basis Functions: any knot vector",
    step: 0,
    params: knotParams(p),
    label: `See ${fName(p.i)} on “Basis Functions: any knot vector”`,
  }),
  figure: (host, p) => parameterPicture(host, p, p.t),
  perturb: (_p, answer, random) => exact(answer.value + random.pick([-1 / 4, -1 / 8, 1 / 8, 1 / 4])),
};
