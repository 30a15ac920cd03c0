/**
 * Pieces the exercises' problems are made of: a random knot vector in the lecture's convention
 * (end multiplicity D, no knot more than D times), its link parameters and its TeX. Pure.
 */
import { writeNumber } from "../deck/codecs.js";
import { fractionTex } from "../figures/fraction.js";
import type { Random } from "./random.js";

export interface KnotProblem {
  readonly knots: readonly number[];
  readonly degree: number;
}

export interface KnotOptions {
  /** Degrees to draw from (default 1 to 3). */
  degrees?: readonly number[];
  /** How many distinct interior knots, from and to (default 1 to 3). */
  interior?: readonly [number, number];
  /** Interior knots are whole numbers (default), or also halves. */
  halves?: boolean;
  /** An interior knot of multiplicity at most this (default D; the lecture allows up to D). */
  maxMultiplicity?: (degree: number) => number;
}

/**
 * A knot vector of the lecture's form: D copies of 0, interior knots each repeated 1 to D times,
 * D copies of the right end (a whole number one or two past the last interior knot).
 */
export function randomKnots(random: Random, o: KnotOptions = {}): KnotProblem {
  const degree = random.pick(o.degrees ?? [1, 2, 3]);
  const [lo, hi] = o.interior ?? [1, 3];
  const count = random.int(lo, hi);
  const most = o.maxMultiplicity?.(degree) ?? degree;
  const interior: number[] = [];
  let at = 0;
  for (let i = 0; i < count; i++) {
    at += o.halves === true ? random.pick([0.5, 1, 1, 1.5]) : random.int(1, 2);
    interior.push(at);
  }
  const end = Math.ceil(at) + random.int(1, 2);
  const knots: number[] = Array.from({ length: degree }, () => 0);
  for (const k of interior) for (let r = random.int(1, most); r > 0; r--) knots.push(k);
  for (let i = 0; i < degree; i++) knots.push(end);
  return { knots, degree };
}

/** The link parameters of a knot vector, as the slides' knot codec reads them: knots=0,0,1,2,2&degree=2. */
export function knotParams(p: KnotProblem): Record<string, string> {
  return { knots: p.knots.map((k) => writeNumber(k)).join(","), degree: String(p.degree) };
}

/** [0,0,0,1,2,2,4,4,4] as TeX, fractions as fractions. */
export function knotsTex(knots: readonly number[]): string {
  return `[${knots.map(fractionTex).join(",")}]`;
}

/** "0, 2/3, 2" as TeX with the fractions set: 0, \tfrac{2}{3}, 2. */
export function listTex(values: readonly number[]): string {
  return values.map(fractionTex).join(", ");
}

/** A sum written out: 4 + 1 + 2. */
export function sumTex(terms: readonly number[]): string {
  return terms.map(fractionTex).join(" + ");
}
