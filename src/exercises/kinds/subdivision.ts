/**
 * One round of corner cutting (Chaikin, with the lecture's ends): the new point or points on one
 * leg of a polygon of seven points with whole coordinates, typed as numbers. The kernel cuts the
 * corners (cornerCut) and, for the worked solution, inserts every midpoint of the quadratic's spans
 * (subdivide): the same points.
 */
import { cornerCut, subdivide } from "../../kernel/index.js";
import { writeNumber } from "../../deck/codecs.js";
import { formatFraction, fractionTex } from "../../figures/fraction.js";
import { frame, r2 } from "../../figures/frame.js";
import { sub } from "../../figures/knotAxis.js";
import { PLANE_BOX } from "../../figures/planeFrame.js";
import { pointLayer } from "../../figures/points.js";
import type { XY } from "../../figures/xy.js";
import { agreement } from "../../lecture/agreement.js";
import { coarseMessage, compare, readTypedList, written, type Typed } from "../answers.js";
import type { Exercise } from "../exercise.js";
import type { Random } from "../random.js";

export interface CornerProblem {
  /** Seven points in the plane box [0, 8] × [0, 4], whole numbers, x increasing. */
  readonly points: readonly XY[];
  /** The leg asked about, 0-based: from points[leg] to points[leg + 1]. */
  readonly leg: number;
}

/** As many points as "Subdivision: Corner Cutting" has, so that its link can carry this polygon. */
export const CORNER_POINTS = 7;
const DEGREE = 2;

const exact = (v: number): Typed => ({ value: v, text: written(v), decimals: null });
const name = (i: number) => `p${sub(i + 1)}`;
const pair = (q: readonly number[]) => `(${formatFraction(q[0]!)}, ${formatFraction(q[1]!)})`;
const pairTex = (q: readonly number[]) => `(${fractionTex(q[0]!)}, ${fractionTex(q[1]!)})`;
/** The point at the fraction u of the way from a to b. */
const along = (a: XY, b: XY, u: number): number[] => [(1 - u) * a[0] + u * b[0], (1 - u) * a[1] + u * b[1]];
const isEndLeg = (p: CornerProblem) => p.leg === 0 || p.leg === p.points.length - 2;

/** The knots of the quadratic the polygon is the control polygon of: [0, 0, 1, ..., L, L], evenly spaced. */
export function cornerKnots(n: number): number[] {
  const L = n - DEGREE;
  return [0, 0, ...Array.from({ length: L - 1 }, (_, i) => i + 1), L, L];
}

/** The new points corner cutting puts on the leg, in order from its first point (the kernel's). */
export function legCuts(p: CornerProblem): number[][] {
  return cornerCut(p.points)
    .cuts.filter((c) => c.leg === p.leg)
    .map((c) => c.point);
}

/** Whether the typed numbers are these points' coordinates, x then y, in this order. */
function matches(answer: readonly Typed[], points: readonly (readonly number[])[]): boolean {
  const flat = points.flat();
  return answer.length === flat.length && answer.every((t, i) => compare(t, flat[i]!) === "equal");
}

/** Seven points with x increasing (seven of 0 .. 8) and y from 0 to 4, no three in a row on a line. */
function polygon(random: Random): XY[] {
  const xs = random.sample([0, 1, 2, 3, 4, 5, 6, 7, 8], CORNER_POINTS);
  for (let tries = 0; ; tries++) {
    const ys = xs.map(() => random.int(0, 4));
    const points = xs.map((x, i): XY => [x, ys[i]!]);
    const straight = points.slice(2).some((c, i) => {
      const [a, b] = [points[i]!, points[i + 1]!];
      return (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]) === 0;
    });
    if (!straight || tries > 40) return points;
  }
}

/** What is wrong with one typed point that should be q, in words ("" when it is right). */
function pointSlip(t: readonly Typed[], q: readonly number[], which: string, a: string, b: string): string {
  const x = compare(t[0]!, q[0]!) === "equal";
  const y = compare(t[1]!, q[1]!) === "equal";
  if (x && y) return "";
  if (compare(t[0]!, q[1]!) === "equal" && compare(t[1]!, q[0]!) === "equal") {
    return `Your ${which} point has its y before its x: give x first.`;
  }
  if (x)
    return `Your ${which} point has the right x but not the right y: mix the y's of ${a} and ${b} as you did the x's.`;
  if (y)
    return `Your ${which} point has the right y but not the right x: mix the x's of ${a} and ${b} as you did the y's.`;
  return "";
}

export const subdivisionExercise: Exercise<CornerProblem, readonly Typed[]> = {
  id: "subdivision",
  name: "One round of corner cutting",
  generate(random) {
    const points = polygon(random);
    const leg = random.chance(0.25) ? random.pick([0, CORNER_POINTS - 2]) : random.int(1, CORNER_POINTS - 3);
    return { points, leg };
  },
  question: (p) =>
    "Cut every corner of $p_1, \\dots, p_7$ once, with the lecture's ends. Which new points lie on the leg " +
    `from $p_{${p.leg + 1}} = ${pairTex(p.points[p.leg]!)}$ to $p_{${p.leg + 2}} = ` +
    `${pairTex(p.points[p.leg + 1]!)}$, in order from $p_{${p.leg + 1}}$?`,
  answer: {
    type: "typed",
    label: "new points:",
    format: "x and y of each: (1/2, 5) (9/2, 6)",
    read(text) {
      // A point may be typed as (x, y): the brackets of each are dropped, the numbers kept in order.
      const list = readTypedList(text.replace(/[()]/g, " "), "coordinates");
      if (!list.ok) return list;
      if (list.value.length % 2 === 1) {
        const n = list.value.length;
        return {
          ok: false,
          message: `That is ${n === 1 ? "one number" : `${n} numbers`}: give each point as two, its x and its y.`,
        };
      }
      return list;
    },
    write: (answer) =>
      Array.from(
        { length: answer.length / 2 },
        (_, i) => `(${written(answer[2 * i]!.value)}, ${written(answer[2 * i + 1]!.value)})`,
      ).join(" "),
  },
  solve: (p) => legCuts(p).flat().map(exact),
  check(p, answer) {
    const cuts = legCuts(p);
    const a = p.points[p.leg]!;
    const b = p.points[p.leg + 1]!;
    const [A, B] = [name(p.leg), name(p.leg + 1)];
    const end = isEndLeg(p);
    if (matches(answer, cuts)) {
      return {
        correct: true,
        message: end
          ? `Yes: the end leg is cut once, at its middle: 1/2 (${A} + ${B}) = ${pair(cuts[0]!)}.`
          : `Yes: 3/4 ${A} + 1/4 ${B} = ${pair(cuts[0]!)} and 1/4 ${A} + 3/4 ${B} = ${pair(cuts[1]!)}.`,
      };
    }
    const flat = cuts.flat();
    if (answer.length === flat.length) {
      const coarse = answer.findIndex((t, i) => compare(t, flat[i]!) === "coarse");
      if (coarse >= 0 && answer.every((t, i) => compare(t, flat[i]!) !== "different")) {
        return { correct: false, message: coarseMessage(answer[coarse]!, flat[coarse]!) };
      }
    }
    const middle = along(a, b, 1 / 2);
    const quarters = [along(a, b, 1 / 4), along(a, b, 3 / 4)];
    const kept = p.leg === 0 ? a : b;
    if (end) {
      if (matches(answer, quarters)) {
        return {
          correct: false,
          message:
            "You cut the end leg at 1/4 and 3/4, as Chaikin's own rule does. With the lecture's ends the curve " +
            `starts at ${name(0)} and ends at ${name(p.points.length - 1)}: these stay, and each end leg is cut ` +
            "once, at its middle.",
        };
      }
      if (matches(answer, [kept]) || matches(answer, p.leg === 0 ? [a, middle] : [middle, b])) {
        return {
          correct: false,
          message:
            `${name(p.leg === 0 ? 0 : p.points.length - 1)} stays as it is: it is not a new point. The new point ` +
            "on an end leg is its middle.",
        };
      }
      if (answer.length !== 2) {
        return {
          correct: false,
          message:
            `${A}${B} is an end leg: with the lecture's ends, corner cutting puts one new point on it. Give its x ` +
            "and its y.",
        };
      }
      if (matches(answer, [quarters[0]!]) || matches(answer, [quarters[1]!])) {
        return {
          correct: false,
          message:
            "That point is a quarter of the leg's length from one of its ends, where an inner leg is cut; an end " +
            "leg, with the lecture's ends, is cut at its middle.",
        };
      }
      const slip = pointSlip(answer, cuts[0]!, "new", A, B);
      return {
        correct: false,
        message:
          slip !== ""
            ? slip
            : `The new point on an end leg is its middle, 1/2 (${A} + ${B}): the average of the x's, and of the y's.`,
      };
    }
    if (answer.length === 2) {
      return {
        correct: false,
        message: matches(answer, [middle])
          ? `You have the middle of the leg, where only the end legs are cut. ${A}${B} is an inner leg: it is cut ` +
            "at 1/4 and at 3/4 of its length."
          : `${A}${B} is an inner leg: corner cutting puts two new points on it, at 1/4 and at 3/4 of its length. ` +
            `Give both, the one nearer ${A} first.`,
      };
    }
    if (answer.length !== 4) {
      return {
        correct: false,
        message:
          `Give only the new points on the leg ${A}${B}, x and y of each: corner cutting keeps two there, at 1/4 ` +
          "and at 3/4 of its length.",
      };
    }
    if (matches(answer, [cuts[1]!, cuts[0]!])) {
      return {
        correct: false,
        message: `Those are the two points, the other way round: give first the one nearer ${A}, a quarter of the way.`,
      };
    }
    if (matches(answer, [along(a, b, 1 / 3), along(a, b, 2 / 3)])) {
      return {
        correct: false,
        message: "You cut the leg into thirds; corner cutting keeps the points at 1/4 and at 3/4 of its length.",
      };
    }
    if (matches(answer, [middle, middle])) {
      return {
        correct: false,
        message: "Both are the middle of the leg; the two new points lie on either side of it, at 1/4 and at 3/4.",
      };
    }
    const [first, second] = [answer.slice(0, 2), answer.slice(2, 4)];
    const firstRight = matches(first, [cuts[0]!]);
    const secondRight = matches(second, [cuts[1]!]);
    const rule = (u: string, wa: string, wb: string) => `${u} of the way from ${A}: ${wa} ${A} + ${wb} ${B}`;
    if (firstRight) {
      const slip = pointSlip(second, cuts[1]!, "second", A, B);
      return {
        correct: false,
        message: `Your first point is right. ${slip !== "" ? slip : `The second is ${rule("3/4", "1/4", "3/4")}.`}`,
      };
    }
    if (secondRight) {
      const slip = pointSlip(first, cuts[0]!, "first", A, B);
      return {
        correct: false,
        message: `Your second point is right. ${slip !== "" ? slip : `The first is ${rule("1/4", "3/4", "1/4")}.`}`,
      };
    }
    return {
      correct: false,
      message:
        `Neither point is right. The first is ${rule("1/4", "3/4", "1/4")} (the nearer point weighs more); the ` +
        `second is ${rule("3/4", "1/4", "3/4")}. Work out x and y alike.`,
    };
  },
  hint: () =>
    "Each inner leg keeps its points at a quarter and three quarters of its length, each end leg its middle. " +
    "A quarter of the way from $a$ to $b$ is $\\tfrac34 a + \\tfrac14 b$.",
  solution(p) {
    const cuts = legCuts(p);
    const a = p.points[p.leg]!;
    const b = p.points[p.leg + 1]!;
    const [i, j] = [p.leg + 1, p.leg + 2];
    const mix = (wa: number, wb: number, q: readonly number[]) =>
      `${fractionTex(wa)} p_{${i}} + ${fractionTex(wb)} p_{${j}} = (${fractionTex(wa)} \\cdot ${fractionTex(a[0])} ` +
      `+ ${fractionTex(wb)} \\cdot ${fractionTex(b[0])},\\ ${fractionTex(wa)} \\cdot ${fractionTex(a[1])} + ` +
      `${fractionTex(wb)} \\cdot ${fractionTex(b[1])}) = ${pairTex(q)}`;
    const lines = isEndLeg(p)
      ? [
          `$p_{${i}} p_{${j}}$ is an end leg: with the lecture's ends, $p_{${p.leg === 0 ? 1 : p.points.length}}$ ` +
            "stays and the leg is cut once, at its middle.",
          `$${mix(1 / 2, 1 / 2, cuts[0]!)}$.`,
        ]
      : [
          `$p_{${i}} p_{${j}}$ is an inner leg: it is cut at $\\tfrac14$ and at $\\tfrac34$ of its length.`,
          `At $\\tfrac14$: $${mix(3 / 4, 1 / 4, cuts[0]!)}$.`,
          `At $\\tfrac34$: $${mix(1 / 4, 3 / 4, cuts[1]!)}$.`,
        ];
    // The same points by knot insertion: every midpoint of the quadratic's spans inserted.
    const knots = cornerKnots(p.points.length);
    const inserted = subdivide({ degree: DEGREE, knots, points: p.points }, 1)[1]!.spline.points;
    const start = cornerCut(p.points).cuts.findIndex((c) => c.leg === p.leg) + 1;
    const gap = Math.max(
      ...cuts.map((q, k) => Math.hypot(q[0]! - inserted[start + k]![0]!, q[1]! - inserted[start + k]![1]!)),
    );
    lines.push(
      `Inserting the middle of every span of the quadratic's knots $[${knots.join(",")}]$ gives ` +
        `${cuts.length === 1 ? "it" : "them"} too, ${agreement(gap)}: corner cutting is knot insertion.`,
    );
    return lines;
  },
  showMe: (p) => ({
    title: "Subdivision: Corner Cutting",
    step: 1,
    params: { p: p.points.map((q) => `${writeNumber(q[0])},${writeNumber(q[1])}`).join(";") },
    label: "See it on “Corner Cutting”",
  }),
  figure: (host, p) => cornerPicture(host, p),
  perturb(p, answer, random) {
    const k = random.int(0, answer.length - 1);
    const moved = answer.map((t, i) => (i === k ? exact(t.value + random.pick([-1 / 4, 1 / 4, -1 / 2, 1 / 2])) : t));
    const options = [moved];
    if (answer.length === 4) options.push([answer[2]!, answer[3]!, answer[0]!, answer[1]!]);
    const mid = along(p.points[p.leg]!, p.points[p.leg + 1]!, 1 / 2);
    if (!isEndLeg(p)) options.push(mid.map(exact));
    return random.pick(options);
  },
};

/** Whole numbers from a to b. */
const wholes = ([a, b]: readonly [number, number]) => Array.from({ length: b - a + 1 }, (_, i) => a + i);

/**
 * The picture of the problem: the polygon p₁ .. p₇ on the plane box with its whole coordinates on two
 * axes a little off it (so that no point sits on an axis or its numbers), the leg asked about thick.
 * No new point: they are the answer.
 */
export function cornerPicture(host: HTMLElement, p: CornerProblem): void {
  // Room between the axes and the points for the names of the points: left of the first (its name
  // goes away from p₂), and under a point at the bottom of a dip (its name goes down).
  const room = 1.1;
  const f = frame(host, {
    // Low enough that the worked solution fits under it on the stage.
    width: 620,
    height: 250,
    x: [PLANE_BOX.x[0] - room, PLANE_BOX.x[1] + 0.4],
    y: [PLANE_BOX.y[0] - room, PLANE_BOX.y[1] + 0.5],
    label: "",
    layers: ["axes", "leg", "polygon"],
    margin: { top: 10, right: 10, bottom: 34, left: 34 },
  });
  const axes = f.layer("axes").attr("class", "layer layer-axes axes");
  const [left, right] = f.x.range() as [number, number];
  const [bottom, top] = f.y.range() as [number, number];
  axes.append("line").attr("x1", left).attr("x2", right).attr("y1", bottom).attr("y2", bottom);
  axes.append("line").attr("x1", left).attr("x2", left).attr("y1", bottom).attr("y2", top);
  for (const x of wholes(PLANE_BOX.x)) {
    const at = r2(f.x(x));
    axes
      .append("line")
      .attr("x1", at)
      .attr("x2", at)
      .attr("y1", bottom)
      .attr("y2", bottom - 6);
    axes.append("text").attr("x", at).attr("y", bottom).attr("dy", "1.1em").attr("text-anchor", "middle").text(x);
  }
  for (const y of wholes(PLANE_BOX.y)) {
    const at = r2(f.y(y));
    axes
      .append("line")
      .attr("x1", left)
      .attr("x2", left + 6)
      .attr("y1", at)
      .attr("y2", at);
    axes
      .append("text")
      .attr("x", left)
      .attr("dx", "-0.4em")
      .attr("y", at)
      .attr("dominant-baseline", "central")
      .attr("text-anchor", "end")
      .text(y);
  }
  const [a, b] = [p.points[p.leg]!, p.points[p.leg + 1]!];
  f.layer("leg")
    .append("line")
    .attr("class", "exercise-leg")
    .attr("x1", r2(f.x(a[0])))
    .attr("y1", r2(f.y(a[1])))
    .attr("x2", r2(f.x(b[0])))
    .attr("y2", r2(f.y(b[1])));
  pointLayer(f.layer("polygon"), {
    x: f.x,
    y: f.y,
    textOf: (i) => name(i),
    labelOf: (i, q) => `${name(i)} at ${pair(q)}`,
  }).draw(p.points);
  f.describe(
    `The polygon ${p.points.map((q, i) => `${name(i)} ${pair(q)}`).join(", ")}; the leg from ${name(p.leg)} to ` +
      `${name(p.leg + 1)} drawn thick.`,
  );
}
