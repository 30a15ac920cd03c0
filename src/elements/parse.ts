/**
 * The attributes of the figure elements, read once at the boundary (Observable Plot's way: loose
 * input normalized, the core strict): `knots="0 0 0 2 4 4 4"`, `degree="3"`, `points="0,0 1,2 3,2"`
 * (x,y pairs; or one number each for a function), `t="1/2"`, `step="2"`. Each reader returns the
 * value or a message in words a student understands; none throws. Pure.
 */
import { checkKnots, checkParameter, checkSpline, type Spline } from "../kernel/index.js";
import { parseKnotText, readNumber } from "../figures/parseKnots.js";

export type Parsed<T> = { ok: true; value: T } | { ok: false; message: string };

const ok = <T>(value: T): Parsed<T> => ({ ok: true, value });
const no = <T>(message: string): Parsed<T> => ({ ok: false, message });

/** The largest degree an element draws. */
export const MAX_DEGREE = 6;
/** The most control points an element draws. */
export const MAX_POINTS = 60;

export function readDegree(text: string | null, fallback: number): Parsed<number> {
  if (text === null || text.trim() === "") return ok(fallback);
  const d = readNumber(text);
  if (d === null || !Number.isInteger(d) || d < 1 || d > MAX_DEGREE) {
    return no(`The degree "${short(text)}" must be a whole number from 1 to ${MAX_DEGREE}.`);
  }
  return ok(d);
}

/** A knot vector of the lecture's form for the degree: the kernel's checkKnots says what to change. */
export function readKnots(text: string | null, degree: number, fallback: readonly number[]): Parsed<number[]> {
  if (text === null || text.trim() === "") return ok([...fallback]);
  const parsed = parseKnotText(text);
  if (!parsed.ok) return no(`The knots "${short(text)}": ${parsed.message}`);
  const problems = checkKnots(parsed.knots, degree);
  if (problems.length > 0) return no(`The knots [${parsed.knots.join(", ")}]: ${problems[0]!.message}`);
  return ok(parsed.knots);
}

/**
 * Control points: "x,y x,y ..." or "x,y; x,y" (a curve in the plane: a comma inside each point), or
 * "v v v" (a function: its control values, separated by spaces). `count` is the number the knot
 * vector needs (m − D + 1). No points (null): the element draws its own.
 */
export function readPoints(text: string | null, count: number): Parsed<number[][]> | { ok: true; value: null } {
  if (text === null || text.trim() === "") return { ok: true, value: null };
  const trimmed = text.trim();
  // "x,y" pairs when there is a comma or a semicolon; else one value per point, for a function.
  const pairs = /[,;]/.test(trimmed);
  const entries = trimmed
    .replace(/\s*,\s*/g, ",")
    .split(/[\s;]+/)
    .filter((e) => e !== "");
  if (entries.length > MAX_POINTS)
    return no(`That is ${entries.length} points; an element draws at most ${MAX_POINTS}.`);
  const points: number[][] = [];
  for (const [i, e] of entries.entries()) {
    const coords = pairs ? e.split(",") : [e];
    const values = coords.map((c) => readNumber(c));
    if (values.some((v) => v === null) || (pairs && coords.length !== 2)) {
      return no(`Point ${i + 1} ("${short(e)}") is not ${pairs ? "two numbers x,y" : "a number"}.`);
    }
    points.push(values as number[]);
  }
  if (points.length !== count) {
    return no(
      `The knot vector needs ${count} control points (its length − its degree + 1); the points give ${points.length}.`,
    );
  }
  return ok(points);
}

/** A spline from its parts, checked by the kernel (the first problem is the message). */
export function readSpline(degree: number, knots: readonly number[], points: readonly number[][]): Parsed<Spline> {
  const spline: Spline = { degree, knots, points };
  const problems = checkSpline(spline);
  return problems.length > 0 ? no(problems[0]!.message) : ok(spline);
}

/** A parameter t of the spline's domain. */
export function readT(text: string | null, spline: Spline, fallback: number): Parsed<number> {
  if (text === null || text.trim() === "") return ok(fallback);
  const t = readNumber(text);
  if (t === null) return no(`The parameter t "${short(text)}" is not a number.`);
  const problems = checkParameter(spline, t);
  return problems.length > 0 ? no(problems[0]!.message) : ok(t);
}

/** A step from 0 to `last`. */
export function readStep(text: string | null, last: number): Parsed<number> {
  if (text === null || text.trim() === "") return ok(0);
  const s = readNumber(text);
  if (s === null || !Number.isInteger(s) || s < 0)
    return no(`The step "${short(text)}" must be a whole number from 0.`);
  return ok(Math.min(s, last));
}

/** Points written back as an attribute: "x,y x,y" (or "v v v"). */
export function writePoints(points: readonly (readonly number[])[]): string {
  const n = (v: number) => String(Math.round(v * 1000) / 1000);
  return points.map((p) => p.map(n).join(",")).join(" ");
}

function short(s: string): string {
  return s.length > 40 ? `${s.slice(0, 37)}...` : s;
}
