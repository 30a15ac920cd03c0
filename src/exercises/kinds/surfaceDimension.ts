/**
 * The dimension of a tensor-product spline space from its two knot vectors, typed as a whole number.
 * The kernel counts it (surfaceDimension): one basis function N_i(u) M_j(v) per pair, so the two
 * curve dimensions multiply. The typical mistake, adding them, is named.
 */
import { distinctKnots, surfaceDimension } from "../../kernel/index.js";
import { formatFraction } from "../../figures/fraction.js";
import { prose } from "../../figures/math.js";
import { readWhole } from "../answers.js";
import type { Exercise } from "../exercise.js";
import { knotsTex, randomKnots, type KnotProblem } from "../problems.js";
import { knotPicture } from "./knotPicture.js";

export interface SurfaceProblem {
  /** The knot vector and degree in u (along a row of the net) and in v (down a column). */
  readonly u: KnotProblem;
  readonly v: KnotProblem;
}

/** The step of "Surfaces: Decoupling and Dimension" that counts the dimension: "The dimension count" (its 4th). */
export const SURFACE_COUNT_STEP = 4;

const count = (p: SurfaceProblem) => surfaceDimension(p.u.knots, p.u.degree, p.v.knots, p.v.degree);
const pieces = (k: KnotProblem) => distinctKnots(k.knots, k.degree).length - 1;

export const surfaceDimensionExercise: Exercise<SurfaceProblem, number> = {
  id: "surface-dimension",
  name: "The dimension of a tensor-product space",
  generate(random) {
    const degrees = [1, 2, 2, 3, 3];
    const u = randomKnots(random, { degrees, interior: [1, 2] });
    const v = randomKnots(random, { degrees, interior: [1, 2] });
    return { u, v };
  },
  question: ({ u, v }) =>
    "What is the dimension of the tensor-product spline space of degree " +
    `$D_u = ${u.degree}$ on $\\beta_u = ${knotsTex(u.knots)}$ in $u$ and $D_v = ${v.degree}$ on ` +
    `$\\beta_v = ${knotsTex(v.knots)}$ in $v$?`,
  answer: {
    type: "typed",
    label: "dimension =",
    format: "a whole number",
    read: (text) => readWhole(text),
    write: (n) => String(n),
  },
  solve: (p) => count(p).total,
  check(p, answer) {
    const d = count(p);
    const [mu, mv] = [p.u.knots.length, p.v.knots.length];
    if (answer === d.total) {
      return {
        correct: true,
        message: `Yes: (${mu} − ${p.u.degree} + 1) · (${mv} − ${p.v.degree} + 1) = ${d.u} · ${d.v} = ${d.total}.`,
      };
    }
    const say = (message: string) => ({ correct: false, message: `You have ${answer}${message}` });
    if (answer === d.u + d.v) {
      return say(
        ` = ${d.u} + ${d.v}, the sum of the two curve dimensions. But each pair of a function in u and one in v ` +
          "gives its own basis function Nᵢ(u) Mⱼ(v): the dimensions multiply.",
      );
    }
    if (answer === mu * mv) {
      return say(
        `, ${mu} · ${mv}: the numbers of knots multiplied. Each direction has m − D + 1 basis functions, not m: ` +
          "count each again.",
      );
    }
    if (answer === mu + mv) {
      return say(
        `, ${mu} + ${mv}: the numbers of knots added. Count the basis functions of each direction, m − D + 1, ` +
          "then pair every one in u with every one in v.",
      );
    }
    if (answer === d.u || answer === d.v) {
      const which = answer === d.u ? "u" : "v";
      return say(
        `: that is the dimension in ${which} alone. A surface has a basis function Nᵢ(u) Mⱼ(v) for every pair ` +
          "of one in u and one in v.",
      );
    }
    const patches = pieces(p.u) * pieces(p.v);
    if (answer === patches) {
      return say(
        `: the number of patches, ${pieces(p.u)} · ${pieces(p.v)}. The space is not one function per patch: ` +
          "count its basis functions Nᵢ(u) Mⱼ(v), one per point of the control net.",
      );
    }
    if (answer === (p.u.degree + 1) * (p.v.degree + 1)) {
      return say(
        `, ${p.u.degree + 1} · ${p.v.degree + 1}: the coefficients of one patch alone. The knots inside add ` +
          "basis functions: count each direction with m − D + 1.",
      );
    }
    // One direction miscounted by one: the product with the other direction's right count.
    for (const [dir, right, other, m, D] of [
      ["u", d.u, d.v, mu, p.u.degree],
      ["v", d.v, d.u, mv, p.v.degree],
    ] as const) {
      for (const off of [right - 1, right + 1]) {
        if (off > 0 && answer === off * other) {
          // Written as the count is, u first: (in u) · (in v).
          const product = dir === "u" ? `${off} · ${other}` : `${other} · ${off}`;
          return say(
            ` = ${product}: count the basis functions in ${dir} again: m − D + 1 with m = ${m} knots and D = ${D}.`,
          );
        }
      }
    }
    return say(
      "; count each direction's basis functions, m − D + 1 (the knots counted with their repeats), then pair " +
        "every one in u with every one in v.",
    );
  },
  hint: () =>
    "A basis function of the surface is a product $N_i(u)\\, M_j(v)$ of one in $u$ and one in $v$. How many such " +
    "pairs are there?",
  solution(p) {
    const d = count(p);
    const dir = (name: "u" | "v", k: KnotProblem, n: number, what: string) =>
      `In $${name}$: $D_${name} = ${k.degree}$ and $\\beta_${name}$ has $m_${name} = ${k.knots.length}$ knots, so ` +
      `$\\dim V(\\beta_${name}) = ${k.knots.length} - ${k.degree} + 1 = ${n}$: ${what}.`;
    return [
      dir("u", p.u, d.u, "the control points of a row of the net"),
      dir("v", p.v, d.v, "the rows of the net"),
      `One basis function $N_i(u)\\, M_j(v)$ for each pair: $\\dim = ${d.u} \\cdot ${d.v} = ${d.total}$, the ` +
        `points of a net of ${d.v} rows of ${d.u}. Not the sum, $${d.u} + ${d.v} = ${d.u + d.v}$.`,
    ];
  },
  showMe: () => ({
    title: "Surfaces: Decoupling and Dimension",
    step: SURFACE_COUNT_STEP,
    params: {},
    label: "See the rule, on its own net, on “Decoupling and Dimension”",
  }),
  figure(host, p) {
    for (const [name, k] of [
      ["u", p.u],
      ["v", p.v],
    ] as const) {
      host.append(prose(`In $${name}$, degree $${k.degree}$:`, "p"));
      knotPicture(host, k, {
        caption:
          `The knot vector in ${name}, [${k.knots.map(formatFraction).join(", ")}], on an axis, each knot a stack ` +
          "of dots, one for each time it occurs.",
      });
    }
  },
  perturb: (p, answer, random) => {
    const d = count(p);
    return random.pick([d.u + d.v, answer + random.pick([-1, 1]), answer - d.u, answer + d.v]);
  },
};
