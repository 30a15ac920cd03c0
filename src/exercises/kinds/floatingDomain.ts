/**
 * The domain of a knot vector whose ends occur fewer than D times (floating ends, beyond the
 * lecture): typed as its two ends. The kernel finds it (splineDomain with { ends: "at-most-D" }):
 * [b_D, b_(m−D+1)], from the D-th knot to the D-th from the end, repeats counted.
 */
import { knotRuns, splineDomain, type SplineDomain } from "../../kernel/index.js";
import { formatFraction, fractionTex } from "../../figures/fraction.js";
import { sub } from "../../figures/knotAxis.js";
import { coarseMessage, compare, readTypedList, written, type Typed } from "../answers.js";
import type { Exercise } from "../exercise.js";
import { knotsTex, type KnotProblem } from "../problems.js";
import type { Random } from "../random.js";
import { knotPicture } from "./knotPicture.js";

const GENERAL = { ends: "at-most-D" } as const;

/** The step of "End Conditions: Floating" that shades the domain: "The domain" (its 2nd step). */
export const FLOATING_DOMAIN_STEP = 2;

const ORDINALS = ["first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth"];
/** "third", "11th". */
export const ordinal = (k: number): string => ORDINALS[k - 1] ?? `${k}th`;
const times = (k: number) => (k === 1 ? "once" : k === 2 ? "twice" : `${k} times`);
const exact = (v: number): Typed => ({ value: v, text: written(v), decimals: null });

/**
 * A knot vector of the general form: degree 2 or 3, its start and its end each occurring 1 to D
 * times (not both D), the knots before the start and after the end spaced by 1 or 2, 1 to 3
 * interior knots each up to D − 1 times. All whole numbers.
 */
export function floatingKnots(random: Random): KnotProblem {
  const degree = random.pick([2, 3, 3]);
  let start = random.int(1, degree);
  let end = random.int(1, degree);
  if (start === degree && end === degree) {
    if (random.chance(0.5)) start = random.int(1, degree - 1);
    else end = random.int(1, degree - 1);
  }
  const from = random.int(0, 2);
  const before: number[] = [];
  let at = from;
  for (let i = 0; i < degree - start; i++) {
    at -= random.pick([1, 1, 2]);
    before.unshift(at);
  }
  const knots = [...before, ...Array.from({ length: start }, () => from)];
  at = from;
  for (let count = random.int(1, 3); count > 0; count--) {
    at += random.int(1, 2);
    for (let r = random.int(1, degree - 1); r > 0; r--) knots.push(at);
  }
  const to = at + random.int(1, 2);
  for (let i = 0; i < end; i++) knots.push(to);
  at = to;
  for (let i = 0; i < degree - end; i++) {
    at += random.pick([1, 1, 2]);
    knots.push(at);
  }
  return { knots, degree };
}

/** Where a student's end of the domain went wrong, in words: "your end, 6, is the last knot; ...". */
function endMessage(side: "start" | "end", v: number, p: KnotProblem): string {
  const D = p.degree;
  const list = side === "start" ? [...p.knots] : [...p.knots].reverse();
  const from = side === "start" ? "left" : "right";
  const verb = side === "start" ? "starts" : "ends";
  const at = list.flatMap((k, i) => (compare(exact(k), v) === "equal" ? [i + 1] : []));
  const yours = `your ${side}, ${formatFraction(v)},`;
  if (at.length === 0) {
    return `${yours} is not a knot: the domain ${verb} at the ${ordinal(D)} knot from the ${from}.`;
  }
  if (at[0] === 1) {
    return (
      `${yours} is the ${side === "start" ? "first" : "last"} knot; the curve ${verb} at the ${ordinal(D)} knot ` +
      `from the ${from}: the knots ${side === "start" ? "before" : "after"} it only shape the basis functions ` +
      `near the ${side}, where they do not sum to 1.`
    );
  }
  const values = knotRuns(p.knots).map((r) => r.value);
  const distinct = side === "start" ? values : values.reverse();
  if (distinct[D - 1] === v) {
    return (
      `${yours} is the ${ordinal(D)} different value from the ${from}; count the knots with their repeats: ` +
      "a knot that occurs twice counts twice."
    );
  }
  const first = at[0]!;
  const last = at[at.length - 1]!;
  const which = first === last ? `the ${ordinal(first)}` : `the ${ordinal(first)} to the ${ordinal(last)}`;
  return (
    `${yours} is ${which} knot from the ${from}; the domain ${verb} at the ${ordinal(D)}, for the degree ` +
    `D = ${D}: count ${D} knots from the ${from}, repeats included.`
  );
}

const capital = (s: string) => s.charAt(0).toUpperCase() + s.slice(1);

/** "b₃ = 0 occurs twice". */
function endWords(d: SplineDomain, side: 0 | 1): string {
  const k = side === 0 ? d.fromKnot : d.toKnot;
  const v = side === 0 ? d.from : d.to;
  return `$b_{${k}} = ${fractionTex(v)}$ occurs ${times(d.multiplicity[side])}`;
}

export const floatingDomainExercise: Exercise<KnotProblem, readonly Typed[]> = {
  id: "floating-domain",
  name: "The domain of a floating knot vector",
  generate: floatingKnots,
  question: ({ knots, degree }) =>
    `A spline of degree $D = ${degree}$ has the knot vector $b = ${knotsTex(knots)}$, whose ends do not both occur ` +
    "$D$ times. On which interval is the curve defined?",
  answer: {
    type: "typed",
    label: "domain =",
    format: "the start and the end, such as [1/2, 7/2]",
    read(text) {
      const list = readTypedList(text, "two ends of the domain");
      if (!list.ok) return list;
      if (list.value.length !== 2) {
        return {
          ok: false,
          message:
            `That is ${list.value.length === 1 ? "one number" : `${list.value.length} numbers`}; the domain is an ` +
            "interval: give its two ends, the start first.",
        };
      }
      return list;
    },
    write: (answer) => answer.map((t) => written(t.value)).join(", "),
  },
  solve({ knots, degree }) {
    const d = splineDomain(knots, degree, GENERAL);
    return [exact(d.from), exact(d.to)];
  },
  check(p, answer) {
    const d = splineDomain(p.knots, p.degree, GENERAL);
    const D = p.degree;
    const m = p.knots.length;
    const [a, b] = answer;
    if (a === undefined || b === undefined || answer.length !== 2) {
      return { correct: false, message: "The domain is an interval: give its two ends, the start first." };
    }
    const ma = compare(a, d.from);
    const mb = compare(b, d.to);
    if (ma === "equal" && mb === "equal") {
      return {
        correct: true,
        message:
          `Yes: [b${sub(d.fromKnot)}, b${sub(d.toKnot)}] = [${formatFraction(d.from)}, ${formatFraction(d.to)}], ` +
          `from the ${ordinal(D)} knot to the ${ordinal(D)} from the end.`,
      };
    }
    if (ma === "coarse") return { correct: false, message: coarseMessage(a, d.from) };
    if (mb === "coarse") return { correct: false, message: coarseMessage(b, d.to) };
    if (compare(a, d.to) === "equal" && compare(b, d.from) === "equal") {
      return {
        correct: false,
        message: "You have the two ends the other way round: give the start of the domain first, then its end.",
      };
    }
    const first = p.knots[0]!;
    const last = p.knots[m - 1]!;
    if (ma !== "equal" && mb !== "equal" && compare(a, first) === "equal" && compare(b, last) === "equal") {
      return {
        correct: false,
        message:
          `You have [${formatFraction(first)}, ${formatFraction(last)}], the first and the last knot, as in the ` +
          "lecture, whose ends occur D times. Here the curve lives where its basis functions sum to 1: from the " +
          `${ordinal(D)} knot to the ${ordinal(D)} from the end.`,
      };
    }
    const parts: string[] = [];
    if (ma === "equal") parts.push(`Your start, ${formatFraction(d.from)}, is right.`);
    else parts.push(capital(endMessage("start", a.value, p)));
    if (mb === "equal") parts.push(`Your end, ${formatFraction(d.to)}, is right.`);
    else parts.push(capital(endMessage("end", b.value, p)));
    return { correct: false, message: parts.join(" ") };
  },
  hint: ({ degree }) =>
    `The curve lives where its basis functions sum to 1: from $b_D$ to $b_{m-D+1}$ (here $D = ${degree}$), ` +
    "repeats counted.",
  solution(p) {
    const d = splineDomain(p.knots, p.degree, GENERAL);
    const D = p.degree;
    const m = p.knots.length;
    const end = (side: 0 | 1) => {
      const k = d.multiplicity[side];
      const point = side === 0 ? "$p_1$" : "its last control point";
      return k < D
        ? `fewer than $D$ times: the curve ${side === 0 ? "does not start" : "does not end"} at ${point}`
        : `that is $D$ times: the curve ${side === 0 ? "starts" : "ends"} at ${point}, as in the lecture`;
    };
    return [
      // Each comma inside its formula: a line may break after it, never before it.
      "Number the knots with their repeats: " +
        p.knots.map((k, i) => `$b_{${i + 1}} = ${fractionTex(k)}${i < m - 1 ? "," : ""}$`).join(" ") +
        `. There are $m = ${m}$ of them, and $D = ${D}$.`,
      `The curve lives on $[b_D, b_{m-D+1}] = [b_{${d.fromKnot}}, b_{${d.toKnot}}]$: there, and only there, its ` +
        `$m - D + 1 = ${m - D + 1}$ basis functions sum to 1. The knots outside only shape the basis functions near ` +
        "the ends.",
      `${capital(endWords(d, 0))}, ${end(0)}; ${endWords(d, 1)}, ${end(1)}.`,
      `So the domain is $[${fractionTex(d.from)}, ${fractionTex(d.to)}]$.`,
    ];
  },
  showMe: (p) => {
    // The slide draws a cubic on its own knots; for a cubic, its start occurs as often as this problem's.
    const start = splineDomain(p.knots, p.degree, GENERAL).multiplicity[0];
    return {
      title: "End Conditions: Floating",
      step: FLOATING_DOMAIN_STEP,
      params: p.degree === 3 ? { mult: String(start) } : {},
      label: "See the rule, on its own knots, on “Floating”",
    };
  },
  figure: (host, p) =>
    knotPicture(host, p, {
      caption:
        `The knot vector [${p.knots.map(formatFraction).join(", ")}] of degree ${p.degree} on an axis, each knot ` +
        "a stack of dots, one for each time it occurs.",
    }),
  perturb(p, answer, random: Random) {
    const [a, b] = answer as [Typed, Typed];
    const first = p.knots[0]!;
    const last = p.knots[p.knots.length - 1]!;
    const options: Typed[][] = [
      [exact(a.value + random.pick([-1, 1])), b],
      [a, exact(b.value + random.pick([-1, 1]))],
      [b, a],
    ];
    if (first !== a.value || last !== b.value) options.push([exact(first), exact(last)]);
    return random.pick(options);
  },
};
