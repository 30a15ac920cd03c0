/**
 * A student's typed answer, read at the boundary with the knot parser's rules (2, -0.5, 1/3;
 * lists separated by spaces, commas or semicolons, in brackets or braces or none) and compared
 * with the kernel's value: a fraction or a whole number must be exact, a decimal must be the
 * value correctly rounded to the decimals typed (at least two, unless the value has fewer). Pure.
 */
import { readNumber } from "../figures/parseKnots.js";
import { formatFraction } from "../figures/fraction.js";

/** A number as typed: its value, and how many decimals it was given with (null: exact, 2 or 1/3). */
export interface Typed {
  readonly value: number;
  readonly text: string;
  readonly decimals: number | null;
}

export type Read<T> = { ok: true; value: T } | { ok: false; message: string };

/** Longest list an answer may be (longer ones are refused before they are read). */
const MAX_ENTRIES = 60;

/** One number: "2", "-1/2", "0.667". */
export function readTyped(text: string): Read<Typed> {
  const entry = text.trim();
  if (entry === "") return { ok: false, message: "Type a number, for example 2, 1/3 or 0.25." };
  if (entry.length > 40) return { ok: false, message: "That is too long to be one number." };
  const value = readNumber(entry);
  if (value === null) return { ok: false, message: `"${entry}" is not a number: write it as 2, -1/2 or 0.75.` };
  const decimal = /\.(\d*)/.exec(entry);
  const exponent = /e/i.test(entry);
  const decimals = decimal === null || entry.includes("/") ? null : exponent ? 6 : decimal[1]!.length;
  return { ok: true, value: { value, text: entry, decimals: decimals === 0 ? null : decimals } };
}

/** A list of numbers: "0, 2/3, 2", "[0 0 1]", "{1; 2}". An empty list is refused. */
export function readTypedList(text: string, what = "numbers"): Read<Typed[]> {
  const trimmed = text
    .trim()
    .replace(/^[[{(]/, "")
    .replace(/[\]})]$/, "")
    .trim();
  if (trimmed === "") return { ok: false, message: `Type the ${what}, separated by commas or spaces.` };
  if (/[[\]{}()]/.test(trimmed))
    return { ok: false, message: "Use one pair of brackets around the whole list, or none." };
  const entries = trimmed.split(/[\s,;]+/).filter((e) => e !== "");
  if (entries.length > MAX_ENTRIES) return { ok: false, message: `That is ${entries.length} entries; far too many.` };
  const out: Typed[] = [];
  for (const [i, entry] of entries.entries()) {
    const one = readTyped(entry);
    if (!one.ok) return { ok: false, message: `Entry ${i + 1} ("${entry}") is not a number.` };
    out.push(one.value);
  }
  return { ok: true, value: out };
}

/** A whole number: "5". */
export function readWhole(text: string, what = "a whole number"): Read<number> {
  const entry = text.trim();
  if (!/^[+-]?\d{1,9}$/.test(entry)) {
    return { ok: false, message: entry === "" ? `Type ${what}.` : `"${shorten(entry)}" is not ${what}.` };
  }
  return { ok: true, value: Number(entry) };
}

/** How a typed number compares with the kernel's value. */
export type Match = "equal" | "coarse" | "different";

/**
 * "equal": the same number (a decimal rounded correctly to the decimals typed, at least two, or as
 * many as the value has); "coarse": right but rounded to too few decimals, or its digits cut off
 * instead of rounded; "different": wrong.
 */
export function compare(typed: Typed, exact: number): Match {
  const scale = Math.max(1, Math.abs(exact));
  if (Math.abs(typed.value - exact) <= 1e-9 * scale) return "equal";
  if (typed.decimals === null) return "different";
  const half = 0.5 * 10 ** -typed.decimals + 1e-12 * scale;
  const off = Math.abs(typed.value - exact);
  // The value's own digits, cut off rather than rounded (1.666 for 5/3): right, but not rounded.
  if (off > half) return off < 10 ** -typed.decimals && typed.decimals >= 2 ? "coarse" : "different";
  return typed.decimals >= 2 ? "equal" : "coarse";
}

/** The kernel's value as the student should write it: "2/3", "4", "0.1234". */
export const written = (v: number): string => formatFraction(v);

/**
 * "0.3 is 1/3 rounded to one decimal: give it as a fraction, or with two decimals or more."; for
 * digits cut off: "1.666 is 5/3 cut off after 3 decimals: round the last one (1.667), or give it as
 * a fraction."
 */
export function coarseMessage(typed: Typed, exact: number): string {
  const d = typed.decimals ?? 0;
  if (d >= 2) {
    return (
      `${typed.text === "" ? String(typed.value) : typed.text} is ${written(exact)} cut off after ${d} decimals: ` +
      `round the last one (${exact.toFixed(d)}), or give it as a fraction.`
    );
  }
  return (
    `${typed.text === "" ? String(typed.value) : typed.text} is ${written(exact)} rounded to ` +
    `${typed.decimals === 1 ? "one decimal" : `${typed.decimals} decimals`}: give it as a fraction, or with two ` +
    "decimals or more."
  );
}

function shorten(s: string): string {
  return s.length > 24 ? `${s.slice(0, 21)}...` : s;
}
