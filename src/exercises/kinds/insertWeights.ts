/**
 * The weights of one knot insertion: t inserted into the lecture's O, each new point that is a true
 * combination written q_j = (1 − w_j) p_(j−1) + w_j p_j, where η_j = (1 − w_j) ξ_(j−1) + w_j ξ_j.
 * Typed as a list of fractions; the kernel's insertKnot trace (its weights) is the answer. Drawn on
 * O with a random t, as "The Knot Insertion" is built on O and takes t: Show me opens it with this t.
 */
import { writeNumber } from "../../deck/codecs.js";
import { formatFraction, fractionTex } from "../../figures/fraction.js";
import { insertKnot, type Insertion, type InsertionWeight } from "../../kernel/index.js";
import { O, O_VALUES, etaTex, functionSpline, qTex } from "../../lecture/index.js";
import { compare, readTypedList, type Typed } from "../answers.js";
import type { Exercise } from "../exercise.js";
import { knotsTex, listTex } from "../problems.js";
import { exact, gridInside, knotsWithT, named } from "./insertionCommon.js";

export interface InsertWeightsProblem {
  /** The knot inserted into O. */
  readonly t: number;
}

/** The knots that may be inserted into O: halves and thirds inside it (2 too: it occurs once). */
const T_CHOICES = gridInside(O.knots[0]!, O.knots[O.knots.length - 1]!, [2, 3]);

const insertion = (p: InsertWeightsProblem): Insertion => insertKnot(functionSpline(O, O_VALUES), p.t);
/** The new points that combine two old ones (the others are old points). */
const mixedOf = (ins: Insertion): InsertionWeight[] => ins.weights.filter((w) => w.left !== w.right);
/** "w₂, w₃ and w₄" (or "q₂, ..."). */
const nameList = (letter: string, ws: readonly InsertionWeight[]): string => {
  const names = ws.map((w) => named(letter, w.index + 1));
  return names.length === 1 ? names[0]! : `${names.slice(0, -1).join(", ")} and ${names[names.length - 1]!}`;
};
/** "w_2, w_3, w_4" as TeX. */
const nameTex = (letter: string, ws: readonly InsertionWeight[]): string =>
  ws.map((w) => `${letter}_${w.index + 1}`).join(", ");

export const insertWeightsExercise: Exercise<InsertWeightsProblem, Typed[]> = {
  id: "insert-weights",
  name: "The weights of inserting t",
  generate: (random) => ({ t: random.pick(T_CHOICES) }),
  question(p) {
    const mixed = mixedOf(insertion(p));
    return (
      `Insert $t = ${fractionTex(p.t)}$ into $O = ${knotsTex(O.knots)}$ $(D = ${O.degree})$. The new points ` +
      `$${nameTex("q", mixed)}$ are $q_j = (1 - w_j)\\, p_{j-1} + w_j\\, p_j$: what are $${nameTex("w", mixed)}$?`
    );
  },
  answer: {
    type: "typed",
    label: "Weights:",
    format: "fractions in order, such as 1/6 5/6",
    read: (text) => readTypedList(text, "weights"),
    write: (ws) => ws.map((w) => w.text).join(" "),
  },
  solve: (p) => mixedOf(insertion(p)).map((w) => exact(w.weight)),
  check(p, answer) {
    const ins = insertion(p);
    const mixed = mixedOf(ins);
    if (answer.length !== mixed.length) {
      return {
        correct: false,
        message:
          `You typed ${answer.length} weight${answer.length === 1 ? "" : "s"}; type ${mixed.length}, one for each ` +
          `of ${nameList("q", mixed)}, in that order. The other new points are old points: they need no weight.`,
      };
    }
    const matches = answer.map((a, i) => compare(a, mixed[i]!.weight));
    if (matches.every((m) => m === "equal")) {
      return {
        correct: true,
        message:
          `Yes: ${mixed.map((w) => `${named("w", w.index + 1)} = ${formatFraction(w.weight)}`).join(", ")}; ` +
          "each η lies that far along from its left ξ to its right one.",
      };
    }
    if (answer.every((a, i) => compare(a, 1 - mixed[i]!.weight) === "equal")) {
      return {
        correct: false,
        message:
          "These are the weights of the other side, 1 − w. Each w is the share of the right-hand old point: how " +
          "far the new abscissa η lies from the left ξ toward the right one.",
      };
    }
    const i = matches.findIndex((m) => m !== "equal");
    const a = answer[i]!;
    const w = mixed[i]!;
    const j = w.index + 1;
    const wj = named("w", j);
    if (matches[i] === "coarse") {
      return {
        correct: false,
        message:
          `${a.text} for ${wj} is rounded to ${a.decimals === 1 ? "one decimal" : `${a.decimals} decimals`}: give ` +
          "it as a fraction, or with two decimals or more.",
      };
    }
    const [xl, xr] = [ins.grevilleBefore[w.left]!, ins.grevilleBefore[w.right]!];
    const gap = `from ${named("ξ", j - 1)} = ${formatFraction(xl)} to ${named("ξ", j)} = ${formatFraction(xr)}`;
    if (compare(a, 1 - w.weight) === "equal") {
      return {
        correct: false,
        message:
          `For ${wj} you have ${a.text}, the share of ${named("p", j - 1)}, the left-hand point. ${wj} is the ` +
          `share of ${named("p", j)}: how far ${named("η", j)} lies along the way ${gap}.`,
      };
    }
    if (compare(a, (p.t - xl) / (xr - xl)) === "equal") {
      return {
        correct: false,
        message:
          `For ${wj} you placed t = ${formatFraction(p.t)} on the way ${gap}. It is the new abscissa ` +
          `${named("η", j)} that lies there: the average of knots ${j} to ${j + O.degree - 1} of A.`,
      };
    }
    if (a.value < 0 || a.value > 1) {
      return {
        correct: false,
        message:
          `${wj} = ${a.text} is not between 0 and 1: ${named("η", j)} lies between ${named("ξ", j - 1)} and ` +
          `${named("ξ", j)}, so its weight is a fraction of the way ${gap}.`,
      };
    }
    return {
      correct: false,
      message:
        `${wj} is not ${a.text}: work out ${named("η", j)} (the average of knots ${j} to ${j + O.degree - 1} of A), ` +
        `then how far along it lies ${gap}.`,
    };
  },
  hint: () =>
    "Each $w_j$ places the new abscissa $\\eta_j$ (an average of 3 consecutive knots of $A$) between the old " +
    "$\\xi_{j-1}$ and $\\xi_j$: $\\eta_j = (1 - w_j)\\, \\xi_{j-1} + w_j\\, \\xi_j$.",
  solution(p) {
    const ins = insertion(p);
    const mixed = mixedOf(ins);
    const copies = ins.weights.filter((w) => w.left === w.right);
    return [
      `Inserting $t = ${fractionTex(p.t)}$ into $O$ gives $A = ${knotsTex(ins.spline.knots)}$.`,
      `$Gr(O) = \\{${listTex(ins.grevilleBefore)}\\}$ and $Gr(A) = \\{${listTex(ins.grevilleAfter)}\\}$: each ` +
        `$\\eta_j$ is the average of ${O.degree} consecutive knots of $A$.`,
      `Each new abscissa between two old ones: ${etaTex(ins)
        .map((e) => `$${e}$`)
        .join(", ")}.`,
      `So $${nameTex("w", mixed)} = ${listTex(mixed.map((w) => w.weight))}$: ${qTex(ins)
        .map((q) => `$${q}$`)
        .join(", ")}. The other new points are old ones: ` +
        copies.map((w) => `$q_${w.index + 1} = p_${w.left + 1}$`).join(", ") +
        ".",
    ];
  },
  showMe: (p) => ({
    title: "The Knot Insertion",
    step: 3,
    params: { t: writeNumber(p.t) },
    label: "Show me the weights",
  }),
  figure: (host, p) =>
    knotsWithT(host, {
      knots: O.knots,
      degree: O.degree,
      t: p.t,
      greville: true,
      caption:
        `The knot vector O = [${O.knots.join(",")}] on an axis, the knot t = ${formatFraction(p.t)} to insert ` +
        "marked over it, and the Greville abscissae of O under it.",
    }),
  perturb(_p, answer, random) {
    const i = random.int(0, answer.length - 1);
    const w = answer[i]!.value;
    const other = Math.abs(w - 0.5) > 1e-9 && random.chance(0.3);
    const to = other ? 1 - w : w + random.pick([-1 / 4, -1 / 6, -1 / 12, 1 / 12, 1 / 6, 1 / 4]);
    return answer.map((a, k) => (k === i ? exact(to) : a));
  },
};
