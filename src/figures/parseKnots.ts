/**
 * Loose input from a person, normalized once at the boundary: "0 0 0 2 4 4 4", "[0,0,0,2,4,4,4]",
 * "0, 0, 0, 2, 4, 4, 4", with fractions such as 1/3 allowed. Pure.
 */
export type ParsedKnots = { ok: true; knots: number[] } | { ok: false; message: string };

export function parseKnotText(text: string): ParsedKnots {
  const trimmed = text.trim().replace(/^\[/, "").replace(/\]$/, "").trim();
  if (trimmed === "") return { ok: false, message: "Type the knots, for example 0 0 0 2 4 4 4." };
  if (/[[\]]/.test(trimmed)) return { ok: false, message: "Use one pair of brackets around the whole list, or none." };
  const entries = trimmed.split(/[\s,;]+/).filter((e) => e !== "");
  const knots: number[] = [];
  for (const [i, entry] of entries.entries()) {
    const value = readNumber(entry);
    if (value === null) return { ok: false, message: `Entry ${i + 1} ("${entry}") is not a number.` };
    knots.push(value);
  }
  if (knots.length > 200)
    return { ok: false, message: `That is ${knots.length} knots; this editor takes at most 200.` };
  return { ok: true, knots };
}

/** A number as a person types it: 2, -0.5, 1e-3 or a fraction such as 1/3. Null when it is none. */
export function readNumber(text: string): number | null {
  const entry = text.trim();
  const fraction = /^([+-]?\d+(?:\.\d+)?)\/(\d+(?:\.\d+)?)$/.exec(entry);
  if (fraction !== null) {
    const d = Number(fraction[2]);
    return d === 0 ? null : Number(fraction[1]) / d;
  }
  if (!/^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(entry)) return null;
  const v = Number(entry);
  return Number.isFinite(v) ? v : null;
}
