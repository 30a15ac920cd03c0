/**
 * Typed codecs for a slide's state: each owns its default, its validation (with a message a
 * student understands) and its link encoding. The engine, never a slide, reads and writes links
 * through them. Pure: no DOM.
 */
import { checkKnots } from "../kernel/index.js";
import { toFraction } from "../figures/fraction.js";
import { readNumber } from "../figures/parseKnots.js";

export { readNumber };

export type Result<T> = { ok: true; value: T } | { ok: false; message: string };

const ok = <T>(value: T): Result<T> => ({ ok: true, value });
const no = <T>(message: string): Result<T> => ({ ok: false, message });

/** A piece of a slide's state. */
export interface Codec<T> {
  /** What the value is, in words, for messages: "the knot vector", "t". */
  readonly what: string;
  /** The lecture's value: what a link without this codec's keys means. */
  readonly initial: T;
  /** The link keys this codec uses, given its name in the slide's schema. */
  keys(name: string): readonly string[];
  /** The value a link carries; undefined when the link has none of this codec's keys. */
  decode(params: URLSearchParams, name: string): Result<T> | undefined;
  /** The link parameters of a value. */
  encode(value: T, name: string): Record<string, string>;
  /** Checks a value from the page (a drag, a field) and normalizes it (clamps, rounds). */
  check(value: T): Result<T>;
  equal(a: T, b: T): boolean;
}

/** Longest list a link may carry; longer ones are refused before they are read. */
export const MAX_LIST = 200;
/** Largest magnitude of a number in a link or field: the figures compute far inside floating point. */
export const MAX_MAGNITUDE = 1e6;

interface TextCodec<T> {
  what: string;
  initial: T;
  parse: (text: string) => Result<T>;
  format: (value: T) => string;
  check?: (value: T) => Result<T>;
}

/** A codec on one link key, from a parser and a formatter of its text. */
export function textCodec<T>(o: TextCodec<T>): Codec<T> {
  const check = o.check ?? ((v: T) => ok(v));
  return {
    what: o.what,
    initial: o.initial,
    keys: (name) => [name],
    decode(params, name) {
      const text = params.get(name);
      if (text === null) return undefined;
      if (text.length > 20 * MAX_LIST) return no(`${capital(o.what)} in this link is too long to be read.`);
      const parsed = o.parse(text);
      if (!parsed.ok) return no(`${capital(o.what)} in this link ("${shorten(text)}") ${parsed.message}`);
      const checked = check(parsed.value);
      if (checked.ok) return checked;
      // "... must be a number from 0 to 4." reads on from the value; a sentence of its own (the kernel's
      // "0 is an end of the domain ...") follows a colon.
      const joined = /^(is|are|must|has|have|cannot)\b/.test(checked.message) ? " " : " was refused: ";
      return no(`${capital(o.what)} in this link ("${shorten(text)}")${joined}${checked.message}`);
    },
    encode: (value, name) => ({ [name]: o.format(value) }),
    check,
    equal: (a, b) => o.format(a) === o.format(b),
  };
}

/**
 * A number as a link writes it: exactly as a fraction when it is one with a small denominator
 * (1/3 stays 1/3), else rounded to `digits` decimals.
 */
export function writeNumber(v: number, digits = 6): string {
  const f = toFraction(v, 100);
  if (f !== null && f.numerator / f.denominator === v) {
    return f.denominator === 1 ? String(f.numerator) : `${f.numerator}/${f.denominator}`;
  }
  return String(round(v, digits));
}

/** v exactly, when it is a fraction with a small denominator (1/3); else rounded to `digits` decimals. */
const keep = (v: number, digits: number): number => {
  const f = toFraction(v, 100);
  return f !== null && f.numerator / f.denominator === v ? v : round(v, digits);
};

const round = (v: number, digits: number): number => {
  const r = Number(v.toFixed(digits));
  return Object.is(r, -0) ? 0 : r;
};

function inRange(v: number, min: number, max: number, whole: boolean): string | null {
  if (whole && !Number.isInteger(v)) return `must be a whole number from ${writeNumber(min)} to ${writeNumber(max)}.`;
  if (v < min || v > max)
    return `must be ${whole ? "a whole number" : "a number"} from ${writeNumber(min)} to ${writeNumber(max)}.`;
  return null;
}

export interface NumberOptions {
  what: string;
  initial: number;
  min: number;
  max: number;
  whole?: boolean;
  /** Decimals kept (a drag's value is rounded to them). */
  digits?: number;
  /** A further rule on the value, for instance the kernel's checkInsertion: a message, or null. */
  refine?: (v: number) => string | null;
}

/** One number in [min, max]. */
export function number(o: NumberOptions): Codec<number> {
  const digits = o.digits ?? 6;
  return textCodec({
    what: o.what,
    initial: o.initial,
    parse(text) {
      const v = readNumber(text);
      return v === null ? no("is not a number.") : ok(v);
    },
    format: (v) => writeNumber(v, digits),
    check(v) {
      if (typeof v !== "number" || !Number.isFinite(v)) return no("is not a number.");
      // The value kept is the one checked: a rounding may not carry it past a rule.
      const kept = o.whole === true ? v : keep(v, digits);
      const problem = inRange(kept, o.min, o.max, o.whole === true) ?? o.refine?.(kept) ?? null;
      return problem === null ? ok(kept) : no(problem);
    },
  });
}

/** One of a few values, written as themselves. */
export function choice<const T extends string | number>(o: {
  what: string;
  initial: T;
  options: readonly T[];
}): Codec<T> {
  const list = o.options.map(String).join(", ");
  return textCodec({
    what: o.what,
    initial: o.initial,
    parse(text) {
      const found = o.options.find((c) => String(c) === text);
      return found === undefined ? no(`must be one of ${list}.`) : ok(found);
    },
    format: (v) => String(v),
    check: (v) => (o.options.includes(v) ? ok(v) : no(`must be one of ${list}.`)),
  });
}

/** Something that is on or off; on is written as 1. */
export function flag(o: { what: string; initial?: boolean }): Codec<boolean> {
  return textCodec({
    what: o.what,
    initial: o.initial ?? false,
    parse: (text) => (text === "1" ? ok(true) : text === "0" ? ok(false) : no("must be 1 or 0.")),
    format: (v) => (v ? "1" : "0"),
  });
}

function readList(text: string, separator: string, max: number): Result<number[]> {
  const entries = text.split(separator);
  if (entries.length > max) return no(`has too many entries (${entries.length}); at most ${max} are allowed.`);
  const values: number[] = [];
  for (const [i, e] of entries.entries()) {
    const v = readNumber(e);
    if (v === null) return no(`cannot be read: entry ${i + 1} ("${shorten(e)}") is not a number.`);
    values.push(v);
  }
  return ok(values);
}

export interface ListOptions {
  what: string;
  initial: readonly number[];
  /** Exactly this many, or a range of lengths. */
  length: number | readonly [number, number];
  min?: number;
  max?: number;
  /** Ends excluded from [min, max]. */
  open?: boolean;
  digits?: number;
  /** A further rule on the whole list (for instance: knots that can be inserted one after another). */
  refine?: (v: readonly number[]) => string | null;
  /**
   * Kept and written exactly as fractions where they are ones (knots: "1/3"); by default numbers
   * are decimals (control values: "2.6").
   */
  exact?: boolean;
}

/** A list of numbers (control values, knots to insert): "1.2,3,1/2". */
export function numbers(o: ListOptions): Codec<readonly number[]> {
  const [lo, hi] = typeof o.length === "number" ? [o.length, o.length] : o.length;
  const digits = o.digits ?? 3;
  const min = o.min ?? -MAX_MAGNITUDE;
  const max = o.max ?? MAX_MAGNITUDE;
  const howMany = lo === hi ? `${lo}` : `${lo} to ${hi}`;
  const write = (x: number) => (o.exact === true ? writeNumber(x, digits) : String(round(x, digits)));
  return textCodec({
    what: o.what,
    initial: o.initial,
    parse: (text) => (text === "" ? ok([]) : readList(text, ",", Math.min(hi, MAX_LIST))),
    format: (v) => v.map(write).join(","),
    check(v) {
      if (v.length < lo || v.length > hi) return no(`must have ${howMany} numbers; it has ${v.length}.`);
      if (!v.every((x) => typeof x === "number" && Number.isFinite(x))) return no("must hold numbers only.");
      // The values kept are the ones checked: a rounding may not carry one past a bound.
      const kept = v.map((x) => (o.exact === true ? keep(x, digits) : round(x, digits)));
      for (const x of kept) {
        const outside = o.open === true ? x <= min || x >= max : x < min || x > max;
        if (outside) {
          const range = `${o.open === true ? "strictly " : ""}between ${write(min)} and ${write(max)}`;
          return no(`must hold numbers ${range}; ${write(x)} is not.`);
        }
      }
      const problem = o.refine?.(kept) ?? null;
      return problem === null ? ok(kept) : no(problem);
    },
  });
}

export type XY = readonly [number, number];
export interface Box {
  x: readonly [number, number];
  y: readonly [number, number];
}

export interface PointsOptions {
  what: string;
  initial: readonly XY[];
  /** Exactly this many points, or a range of counts (default: as many as the initial ones). */
  count?: number | readonly [number, number];
  /** Points outside are moved to its edge, as a drag would (links too). */
  box: Box;
}

/** Plane points: "x,y;x,y", 3 decimals. */
export function points(o: PointsOptions): Codec<readonly XY[]> {
  const count = o.count ?? o.initial.length;
  const [lo, hi] = typeof count === "number" ? [count, count] : count;
  const howMany = lo === hi ? `${lo}` : `${lo} to ${hi}`;
  const clamp = (v: number, [a, b]: readonly [number, number]) => Math.min(b, Math.max(a, v));
  return textCodec({
    what: o.what,
    initial: o.initial,
    parse(text) {
      const pairs = text.split(";");
      if (pairs.length > Math.min(hi, MAX_LIST)) {
        return no(`has too many points (${pairs.length}); at most ${hi} are allowed.`);
      }
      const out: XY[] = [];
      for (const [i, pair] of pairs.entries()) {
        const xy = pair.split(",").map(readNumber);
        if (xy.length !== 2 || xy[0] === null || xy[1] === null) {
          return no(`cannot be read: point ${i + 1} ("${shorten(pair)}") is not a pair of numbers x,y.`);
        }
        out.push([xy[0]!, xy[1]!]);
      }
      return ok(out);
    },
    format: (v) => v.map((p) => `${round(p[0], 3)},${round(p[1], 3)}`).join(";"),
    check(v) {
      if (v.length < lo || v.length > hi) return no(`must have ${howMany} points; it has ${v.length}.`);
      if (v.some((p) => !Number.isFinite(p[0]) || !Number.isFinite(p[1]))) return no("must hold numbers only.");
      return ok(v.map((p): XY => [round(clamp(p[0], o.box.x), 3), round(clamp(p[1], o.box.y), 3)]));
    },
  });
}

/** A codec whose value may be absent (null, the default), as in "no plane points chosen yet". */
export function optional<T>(inner: Codec<T>): Codec<T | null> {
  return {
    what: inner.what,
    initial: null,
    keys: (name) => inner.keys(name),
    decode: (params, name) => inner.decode(params, name),
    encode: (value, name) => (value === null ? {} : inner.encode(value, name)),
    check: (value) => (value === null ? ok(null) : inner.check(value)),
    equal: (a, b) => (a === null || b === null ? a === b : inner.equal(a, b)),
  };
}

export interface KnotVector {
  readonly knots: readonly number[];
  readonly degree: number;
}

export interface KnotVectorOptions {
  what?: string;
  initial: KnotVector;
  /** Highest degree offered. */
  maxDegree?: number;
  /** Longest knot vector. */
  maxLength?: number;
  /** A further rule (for instance: only degree 3): a message, or null. */
  refine?: (v: KnotVector) => string | null;
}

/**
 * A knot vector with its degree, checked by the kernel's checkKnots. In a link it is two keys:
 * `knots=0,0,0,1/3,1,1,1&degree=3` (the degree key is `degree` for a codec named `knots`, else
 * `<name>-degree`).
 */
export function knotVector(o: KnotVectorOptions): Codec<KnotVector> {
  const what = o.what ?? "the knot vector";
  const maxDegree = o.maxDegree ?? 6;
  const maxLength = o.maxLength ?? MAX_LIST;
  const degreeKey = (name: string) => (name === "knots" ? "degree" : `${name}-degree`);
  const format = (v: KnotVector) => v.knots.map((k) => writeNumber(k)).join(",");
  const check = (v: KnotVector): Result<KnotVector> => {
    if (!Number.isInteger(v.degree) || v.degree < 1 || v.degree > maxDegree) {
      return no(`The degree must be a whole number from 1 to ${maxDegree}; it is ${String(v.degree)}.`);
    }
    if (v.knots.length > maxLength) return no(`That is ${v.knots.length} knots; at most ${maxLength} are allowed.`);
    const far = v.knots.findIndex((k) => !(Math.abs(k) <= MAX_MAGNITUDE));
    if (far >= 0) {
      return no(
        `Knots must lie between -${MAX_MAGNITUDE} and ${MAX_MAGNITUDE}; knot ${far + 1} is ${String(v.knots[far])}.`,
      );
    }
    const problems = checkKnots(v.knots, v.degree);
    if (problems.length > 0) return no(problems.map((p) => p.message).join(" "));
    const extra = o.refine?.(v) ?? null;
    return extra === null ? ok({ knots: [...v.knots], degree: v.degree }) : no(extra);
  };
  return {
    what,
    initial: o.initial,
    keys: (name) => [name, degreeKey(name)],
    decode(params, name) {
      const text = params.get(name);
      const degreeText = params.get(degreeKey(name));
      if (text === null && degreeText === null) return undefined;
      const refused = (m: string) => no<KnotVector>(`${capital(what)} in this link was refused: ${m}`);
      const degree = degreeText === null ? o.initial.degree : readNumber(degreeText);
      if (degree === null) return refused(`the degree "${shorten(degreeText ?? "")}" is not a number.`);
      if (text === null) return refused("the link gives a degree but no knots.");
      const list = readList(text, ",", maxLength);
      if (!list.ok) return refused(`it ${list.message}`);
      const checked = check({ knots: list.value, degree });
      return checked.ok ? checked : refused(checked.message);
    },
    encode: (value, name) => ({ [name]: format(value), [degreeKey(name)]: String(value.degree) }),
    check,
    equal: (a, b) => a.degree === b.degree && format(a) === format(b),
  };
}

const capital = (s: string) => s.charAt(0).toUpperCase() + s.slice(1);
const shorten = (s: string) => (s.length > 40 ? `${s.slice(0, 37)}…` : s);
