/**
 * Which control points act at t? On the cubic spline of "Properties" (its knot vector B), typed
 * as a list of indices (1-based, as the lecture's p₁). The kernel decides: the points whose basis
 * function is not zero at t (`basis`); locality (β_i ≤ t < β_(i+1): p_(i−D+1) .. p_(i+1)) explains
 * it, and a knot t shows where the rule's D + 1 points and the acting ones part.
 */
import { sub } from "../../figures/knotAxis.js";
import { writeNumber } from "../../deck/codecs.js";
import { fixed, formatFraction, fractionTex } from "../../figures/fraction.js";
import { basis, dimension, multiplicity, support } from "../../kernel/index.js";
import { B } from "../../lecture/index.js";
import { readTypedList, type Read } from "../answers.js";
import type { Exercise } from "../exercise.js";
import { knotsTex, listTex } from "../problems.js";
import { betaName, pList, pListTex, pName, range } from "./names.js";
import { parameterPicture } from "./parameterPicture.js";

export interface AtTProblem {
  readonly knots: readonly number[];
  readonly degree: number;
  readonly t: number;
}

/** The values of t off the knots: halves, thirds and quarters inside the domain. */
function offKnots(knots: readonly number[]): number[] {
  const [a, b] = [knots[0]!, knots[knots.length - 1]!];
  const out = new Set<number>();
  for (const q of [2, 3, 4]) for (let k = Math.ceil(a * q) + 1; k / q < b; k++) out.add(k / q);
  return [...out].filter((t) => !knots.includes(t)).sort((x, y) => x - y);
}

/** The knots inside the domain (each once). */
const insideKnots = (knots: readonly number[]): number[] =>
  [...new Set(knots)].filter((k) => k > knots[0]! && k < knots[knots.length - 1]!);

/** The i of β_i ≤ t < β_(i+1) (1-based): how many knots are at most t. */
const spanOf = (p: AtTProblem): number => p.knots.filter((k) => k <= p.t).length;

/** The lecture's D + 1 points for the span i: p_(i−D+1) .. p_(i+1), within 1 .. n. */
const ruleFor = (p: AtTProblem, i: number): number[] =>
  range(Math.max(1, i - p.degree + 1), Math.min(dimension(p.knots, p.degree), i + 1));

/** The points that act at t: those whose basis function is not zero there (1-based). */
const acting = (p: AtTProblem): number[] => basis(p.knots, p.degree, p.t).flatMap((w, j) => (w > 0 ? [j + 1] : []));

const sameList = (a: readonly number[], b: readonly number[]) => a.length === b.length && a.every((x, k) => x === b[k]);

/** "1 2 3", "p1, p2", "[2 3 4]": whole numbers from 1 (a p before each is allowed). */
function readIndices(text: string): Read<number[]> {
  const list = readTypedList(text.replace(/(^|[\s,;[{(])p_?(?=\d)/gi, "$1"), "indices of the points");
  if (!list.ok) return list;
  const out: number[] = [];
  for (const [k, entry] of list.value.entries()) {
    if (!Number.isInteger(entry.value) || entry.value < 1) {
      return {
        ok: false,
        message: `Entry ${k + 1} ("${entry.text}") is not an index: give whole numbers, as 2 for p₂.`,
      };
    }
    out.push(entry.value);
  }
  return { ok: true, value: out };
}

export const controlPointsExercise: Exercise<AtTProblem, number[]> = {
  id: "control-points-at-t",
  name: "Which control points act at t",
  generate(random) {
    const { knots, degree } = B;
    const t = random.chance(0.3) ? random.pick(insideKnots(knots)) : random.pick(offKnots(knots));
    return { knots, degree, t };
  },
  question: (p) =>
    `On the spline of “Properties” ($D = ${p.degree}$, $\\beta = ${knotsTex(p.knots)}$, points $p_1, \\dots, ` +
    `p_{${dimension(p.knots, p.degree)}}$), which control points act at $t = ${fractionTex(p.t)}$: which have a ` +
    "weight that is not zero in $f(t)$?",
  answer: {
    type: "typed",
    label: "Indices of the points:",
    format: "indices, such as 2 3 for p₂, p₃",
    read: readIndices,
    write: (indices) => indices.join(" "),
  },
  solve: acting,
  check(p, answer) {
    const right = acting(p);
    const n = dimension(p.knots, p.degree);
    const given = [...new Set(answer)].sort((x, y) => x - y);
    const D = p.degree;
    const t = formatFraction(p.t);
    const w = basis(p.knots, p.degree, p.t);
    const i = spanOf(p);
    const onKnot = p.knots.includes(p.t);
    if (sameList(given, right)) {
      const weights = right.map((j) => fixed(w[j - 1]!, 3)).join(", ");
      return {
        correct: true,
        message: onKnot
          ? `Yes: t = ${t} is a knot, so only ${right.length} points act: ${pList(right)}, with weights ${weights}.`
          : `Yes: ${betaName(i)} ≤ ${t} < ${betaName(i + 1)}, so ${pList(right)} act, with weights ${weights}.`,
      };
    }
    const outside = given.filter((j) => j > n);
    if (outside.length > 0) {
      return {
        correct: false,
        message: `There is no ${pName(outside[0]!)}: this spline has ${n} control points, ${pName(1)} to ${pName(n)}.`,
      };
    }
    const consecutive = given.every((j, k) => k === 0 || j === given[k - 1]! + 1);
    if (onKnot) {
      // The rule's points for the span to the right of t, or for the span to its left.
      const before = p.knots.filter((k) => k < p.t).length;
      for (const rule of [ruleFor(p, i), ruleFor(p, before)]) {
        if (!sameList(given, rule)) continue;
        return {
          correct: false,
          message:
            `You have ${pList(rule)}, locality's ${D + 1} points for a t just ` +
            `${rule[0] === ruleFor(p, i)[0] ? "after" : "before"} ${t}. But t = ${t} is a knot, and a basis ` +
            "function is zero at the ends of its support: check where each of these supports begins and ends.",
        };
      }
    } else if (consecutive && given.length === D + 1) {
      const shift = given[0]! - right[0]!;
      return {
        correct: false,
        message:
          `You have ${pList(given)}: ${D + 1} points, as many as act, but ` +
          `${Math.abs(shift) === 1 ? "one" : Math.abs(shift)} ` +
          `too far to the ${shift < 0 ? "left" : "right"}. Find the i with βᵢ ≤ t < βᵢ₊₁ again, counting ` +
          `from ${betaName(1)}, a repeated knot each time: then pᵢ₋${sub(D - 1)} to pᵢ₊₁ act.`,
      };
    } else if (consecutive && given.length === D && given.every((j) => right.includes(j))) {
      return {
        correct: false,
        message:
          `You have ${D} points; but between two knots D + 1 = ${D + 1} points act: for ` +
          `βᵢ ≤ t < βᵢ₊₁, the points pᵢ₋${sub(D - 1)} to pᵢ₊₁.`,
      };
    }
    const extra = given.filter((j) => !right.includes(j));
    const missing = right.filter((j) => !given.includes(j));
    if (extra.length > 0) {
      const e = extra[0]!;
      const [a, b] = support(p.knots, p.degree, e - 1);
      const end = p.t === a || p.t === b;
      return {
        correct: false,
        message:
          `${pName(e)} does not act at t = ${t}: its basis function is positive only on ` +
          `(${formatFraction(a)}, ${formatFraction(b)})${end ? `, and t = ${t} is an end of it` : ""}.` +
          (missing.length > 0 ? " And some of the points that act are missing." : ""),
      };
    }
    return {
      correct: false,
      message:
        `Some of the points that act at t = ${t} are missing: ${right.length} act there. Look for every point ` +
        "whose support contains t, not at its end.",
    };
  },
  hint: () =>
    "Find the span of $t$: the $i$ with $\\beta_i \\le t < \\beta_{i+1}$, counting the knots from $\\beta_1$, a " +
    "repeated knot each time. Locality names the $D + 1$ points that can act there; a point acts only inside its " +
    "support, not at an end of it.",
  solution(p) {
    const n = dimension(p.knots, p.degree);
    const D = p.degree;
    const i = spanOf(p);
    const t = fractionTex(p.t);
    const rule = ruleFor(p, i);
    const right = acting(p);
    const w = basis(p.knots, p.degree, p.t);
    const lines = [
      `Number the knots: $\\beta_1, \\dots, \\beta_{${p.knots.length}} = ${listTex(p.knots)}$. With $D = ${D}$ there ` +
        `are $${p.knots.length} - ${D} + 1 = ${n}$ control points.`,
      p.knots.includes(p.t)
        ? `$t = ${t}$ is the knot $\\beta_{${i}}$, and $\\beta_{${i}} \\le t < \\beta_{${i + 1}} = ` +
          `${fractionTex(p.knots[i]!)}$: so $i = ${i}$.`
        : `$t = ${t}$ lies in $[\\beta_{${i}}, \\beta_{${i + 1}}) = [${fractionTex(p.knots[i - 1]!)}, ` +
          `${fractionTex(p.knots[i]!)})$: so $i = ${i}$.`,
      `Locality: only $p_{i-${D - 1}}, \\dots, p_{i+1} = ${pListTex(rule)}$ can act at $t$.`,
    ];
    const idle = rule.filter((j) => !right.includes(j));
    if (idle.length > 0) {
      const r = multiplicity(p.knots, p.t);
      const supports = idle.map((j) => {
        const [a, b] = support(p.knots, p.degree, j - 1);
        return `$[${fractionTex(a)}, ${fractionTex(b)}]$`;
      });
      const one = idle.length === 1;
      lines.push(
        `But $t$ is a knot of multiplicity ${r}: the support${one ? "" : "s"} of $${pListTex(idle)}$, ` +
          `${supports.join(" and ")}, begin${one ? "s" : ""} at $t$, so ${one ? "its weight" : "their weights"} ` +
          `there ${one ? "is" : "are"} 0. That leaves ${D + 1 - r}: $${pListTex(right)}$.`,
      );
    }
    lines.push(
      `Their weights at $t$ are ${right.map((j) => fixed(w[j - 1]!, 3)).join(", ")}; they sum to 1: $f(t)$ is a ` +
        "convex combination of exactly these points.",
    );
    return lines;
  },
  showMe: (p) => ({
    title: "Properties",
    step: 1,
    params: { t: writeNumber(p.t) },
    label: "See them act on “Properties”",
  }),
  figure: (host, p) => parameterPicture(host, p, p.t),
  perturb(p, answer, random) {
    const n = dimension(p.knots, p.degree);
    const first = answer[0]!;
    const last = answer[answer.length - 1]!;
    const options: number[][] = [];
    if (first > 1) options.push(answer.map((j) => j - 1));
    if (last < n)
      options.push(
        answer.map((j) => j + 1),
        [...answer, last + 1],
      );
    if (answer.length > 1) options.push(answer.slice(0, -1));
    return random.pick(options);
  },
};
