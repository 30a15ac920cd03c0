/**
 * The continuity at a breakpoint of a given β: the pieces of every spline in V(β) meet C^k there,
 * k = D − d for a knot of multiplicity d. Typed as k, or as C1, C^1, C¹. The kernel's breakpoints
 * give k (and each breakpoint's multiplicity, for the typical mistakes).
 */
import { breakpoints, type Breakpoint } from "../../kernel/index.js";
import { formatFraction, fractionTex as ft } from "../../figures/fraction.js";
import { sup } from "../../figures/knotAxis.js";
import { readWhole, type Read } from "../answers.js";
import type { Exercise } from "../exercise.js";
import { knotParams, knotsTex, randomKnots, type KnotProblem } from "../problems.js";
import { breakpointPicture } from "./breakpointPicture.js";

/** A knot vector, and the breakpoint asked about. */
export interface ContinuityProblem extends KnotProblem {
  readonly at: number;
}

const f = formatFraction;
const C = (k: number) => `C${sup(k)}`;
const TIMES = ["once", "twice", "three times", "four times", "five times", "six times"];
const times = (n: number) => TIMES[n - 1] ?? `${n} times`;
const SUPERSCRIPTS = "⁰¹²³⁴⁵⁶⁷⁸⁹";

/** The breakpoint asked about, as the kernel reads the knot vector. */
function asked(p: ContinuityProblem): Breakpoint {
  return breakpoints(p.knots, p.degree).find((b) => b.value === p.at)!;
}

/** "2", "C2", "c^2", "C^{2}", "C²": the k of C^k. */
export function readContinuity(text: string): Read<number> {
  const typed = text.trim();
  const how = "type the k of Cᵏ, such as 5 or C5.";
  if (typed === "") return { ok: false, message: `Type the continuity: ${how}` };
  const entry = typed
    .replace(/[⁰¹²³⁴⁵⁶⁷⁸⁹]/g, (s) => String(SUPERSCRIPTS.indexOf(s)))
    .replace(/^c\s*\^?\s*\{?\s*([^{}]*?)\s*\}?$/i, "$1");
  const read = readWhole(entry);
  if (read.ok) return read;
  const shown = typed.length > 24 ? `${typed.slice(0, 21)}...` : typed;
  return { ok: false, message: `"${shown}" is not a continuity: ${how}` };
}

export const continuityExercise: Exercise<ContinuityProblem, number> = {
  id: "continuity",
  name: "The continuity at a knot",
  generate(random) {
    const p = randomKnots(random, { degrees: [2, 3, 3, 4], interior: [1, 3] });
    return { ...p, at: random.pick(breakpoints(p.knots, p.degree)).value };
  },
  question: (p) =>
    `Every spline of degree $D = ${p.degree}$ on $\\beta = ${knotsTex(p.knots)}$ is $C^k$ at the breakpoint ` +
    `$${ft(p.at)}$. What is the largest such $k$?`,
  answer: {
    type: "typed",
    label: "k =",
    format: "a whole number k (5 or C5 both mean C⁵)",
    read: readContinuity,
    write: (k) => String(k),
  },
  solve: (p) => asked(p).continuity,
  check(p, k) {
    const D = p.degree;
    const bp = asked(p);
    const d = bp.multiplicity;
    const at = f(p.at);
    if (k === bp.continuity) {
      return {
        correct: true,
        message: `Yes: ${at} occurs ${times(d)}, and ${D} − ${d} = ${k}: the pieces meet ${C(k)} there.`,
      };
    }
    const no = (message: string) => ({ correct: false, message });
    if (k === d) {
      return no(
        `You have ${k}: that is how often ${at} occurs, its multiplicity (the defect d). The continuity is ` +
          `what the defect leaves of the degree D = ${D}.`,
      );
    }
    const other = breakpoints(p.knots, D).find((o) => o.value !== p.at && o.continuity === k);
    if (other !== undefined && k >= 0) {
      return no(
        `You have ${C(k)}: that is the continuity at ${f(other.value)}, another breakpoint. Look at the knot ` +
          `${at}: how often does it occur?`,
      );
    }
    if (k === bp.continuity + 1) {
      return no(
        `You have ${k}: that is how many derivatives agree at ${at}, counting the values (the 0th) too. ` +
          `Cᵏ names the highest derivative that agrees.`,
      );
    }
    if (k >= D) {
      return no(
        `You have ${C(k)}: pieces of degree ${D} that meet ${C(D)} or better are one polynomial, with no ` +
          `breakpoint at all. Each time ${at} occurs, one derivative less agrees there.`,
      );
    }
    if (k < 0) {
      return no(
        `You have ${k}: the pieces always meet at least ${C(0)} (their values agree), since no knot occurs ` +
          `more than D = ${D} times. Count how often ${at} occurs.`,
      );
    }
    return no(
      `You have ${C(k)}; count again how often ${at} occurs in β: each time it occurs, one derivative less of ` +
        `the pieces agrees there, starting from ${C(D)}.`,
    );
  },
  hint: (p) =>
    `Count how often $${ft(p.at)}$ occurs in $\\beta$: that is its defect $d$. At a knot of defect $d$ the ` +
    "derivatives $0, \\dots, D - d$ of the two pieces agree.",
  solution(p) {
    const D = p.degree;
    const bp = asked(p);
    const d = bp.multiplicity;
    return [
      `The knot $${ft(p.at)}$ occurs ${times(d)} in $\\beta$: its defect is $d = ${d}$.`,
      `At a breakpoint of defect $d$, the derivatives $0, \\dots, D - d$ of the two pieces agree: here ` +
        `$0, \\dots, ${D} - ${d} = ${bp.continuity}$.`,
      `So every spline of $V(\\beta)$ is $C^{${bp.continuity}}$ at $${ft(p.at)}$: $k = ${bp.continuity}$.`,
    ];
  },
  showMe: (p) => ({
    title: "Knot Vector",
    step: 3,
    params: knotParams(p),
    label: "See each breakpoint's continuity on “Knot Vector”",
  }),
  figure: (host, p) => breakpointPicture(host, p, p.at),
  perturb: (p, k, random) => {
    const d = asked(p).multiplicity;
    const near = [k - 1, k + 1, d].filter((x) => x !== k);
    return random.pick(near);
  },
};
