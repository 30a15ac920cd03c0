/**
 * How many dimensions has V(β)? Typed as a whole number; the kernel counts it the lecture's way
 * (countDimension: D + 1 coefficients per piece, D − d + 1 relations at a knot of multiplicity d).
 */
import { countDimension, dimension, multiplicity } from "../../kernel/index.js";
import { formatFraction } from "../../figures/fraction.js";
import { readWhole } from "../answers.js";
import type { Exercise } from "../exercise.js";
import { knotParams, knotsTex, randomKnots, sumTex, type KnotProblem } from "../problems.js";
import { knotPicture } from "./knotPicture.js";

export const dimensionExercise: Exercise<KnotProblem, number> = {
  id: "dimension",
  name: "The dimension of V(β)",
  generate: (random) => randomKnots(random, { degrees: [1, 2, 3], interior: [1, 3] }),
  question: ({ knots, degree }) =>
    `What is the dimension of $V(\\beta)$, for the degree $D = ${degree}$ and $\\beta = ${knotsTex(knots)}$?`,
  answer: {
    type: "typed",
    label: "dim V(β) =",
    format: "a whole number",
    read: (text) => readWhole(text),
    write: (n) => String(n),
  },
  solve: ({ knots, degree }) => dimension(knots, degree),
  check(p, answer) {
    const right = dimension(p.knots, p.degree);
    const count = countDimension(p.knots, p.degree);
    const m = p.knots.length;
    if (answer === right) {
      return { correct: true, message: `Yes: ${m} − ${p.degree} + 1 = ${right}.` };
    }
    if (answer === m) {
      return {
        correct: false,
        message:
          `You have ${answer}, the number of knots. Each knot is not a free number: count the coefficients of ` +
          `the ${count.pieces.length} pieces, then take away the relations at the junctions.`,
      };
    }
    if (answer === count.unknowns) {
      return {
        correct: false,
        message:
          `You have ${answer}: that is every coefficient of the ${count.pieces.length} pieces, ` +
          `${count.pieces.length} · ${p.degree + 1}, before the pieces are joined. Take away the relations at ` +
          "the junctions.",
      };
    }
    // The most telling junction: the one of highest multiplicity (the one most often miscounted).
    const junction = [...count.junctions].sort((a, b) => b.defect - a.defect)[0];
    if (junction === undefined) {
      return {
        correct: false,
        message: `You have ${answer}; there is no knot inside: the space is the polynomials of degree ${p.degree}.`,
      };
    }
    const d = multiplicity(p.knots, junction.at);
    return {
      correct: false,
      message:
        `You have ${answer}; count the junction relations again: the knot ${formatFraction(junction.at)} has ` +
        `multiplicity ${d}, so only ${p.degree === d ? "the values" : `derivatives 0 to ${p.degree - d}`} agree ` +
        `there: ${p.degree - d + 1} ` +
        `relation${p.degree - d + 1 === 1 ? "" : "s"}, and it leaves ${d} free.`,
    };
  },
  hint: ({ degree }) =>
    `Each piece is a polynomial of degree ${degree}, with ${degree + 1} coefficients. At a knot of ` +
    `multiplicity $d$ inside, the derivatives $0, \\dots, ${degree} - d$ must agree: that is $${degree} - d + 1$ ` +
    "relations. Or count the knots, as the lecture does at the end.",
  solution(p) {
    const c = countDimension(p.knots, p.degree);
    const lines = [
      `There are ${c.pieces.length} pieces of degree ${p.degree}: ${c.pieces.length} · ${p.degree + 1} = ` +
        `${c.unknowns} coefficients.`,
    ];
    if (c.junctions.length > 0) {
      lines.push(
        "At the knots inside, " +
          c.junctions
            .map(
              (j) =>
                `${formatFraction(j.at)} (multiplicity ${multiplicity(p.knots, j.at)}) gives ` +
                `${j.relations.length} relation${j.relations.length === 1 ? "" : "s"}`,
            )
            .join(", ") +
          `: ${c.relations} in all.`,
      );
    }
    lines.push(
      `So $\\dim V(\\beta) = ${c.unknowns} - ${c.relations} = ${c.dimension}$, and piece by piece ` +
        `$${sumTex([p.degree + 1, ...c.junctions.map((j) => j.defect)])} = ${c.dimension}$.`,
      `The knot count says the same: $m - D + 1 = ${p.knots.length} - ${p.degree} + 1 = ${c.dimension}$.`,
    );
    return lines;
  },
  showMe: (p) => ({
    title: "Free Dimensions",
    step: 3,
    params: knotParams(p),
    label: "See it counted on “Free Dimensions”",
  }),
  figure: (host, p) => knotPicture(host, p),
  perturb: (_p, answer, random) => answer + random.pick([-2, -1, 1, 2]),
};
