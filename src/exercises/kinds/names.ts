/** How the exercises on locality, basis functions and decoupling name things in their messages. Pure. */
import { sub } from "../../figures/knotAxis.js";

/** p₃ (1-based, as the lecture numbers the control points). */
export const pName = (j: number): string => `p${sub(j)}`;

/** β₄ (1-based, as the lecture numbers the knots). */
export const betaName = (j: number): string => `β${sub(j)}`;

/** f₂ (0-based, as "Basis Functions" numbers the basis functions). */
export const fName = (i: number): string => `f${sub(i)}`;

/** "p₂ to p₅" for consecutive indices, "p₂, p₄ and p₅" otherwise (1-based, increasing). */
export function pList(indices: readonly number[]): string {
  if (indices.length === 0) return "no point";
  if (indices.length === 1) return pName(indices[0]!);
  const consecutive = indices.every((j, k) => k === 0 || j === indices[k - 1]! + 1);
  if (consecutive && indices.length > 2) return `${pName(indices[0]!)} to ${pName(indices[indices.length - 1]!)}`;
  return `${indices.slice(0, -1).map(pName).join(", ")} and ${pName(indices[indices.length - 1]!)}`;
}

/** The same in TeX: p_2, \dots, p_5 or p_2, p_4, p_5. */
export function pListTex(indices: readonly number[]): string {
  const consecutive = indices.every((j, k) => k === 0 || j === indices[k - 1]! + 1);
  if (consecutive && indices.length > 3) return `p_{${indices[0]}}, \\dots, p_{${indices[indices.length - 1]}}`;
  return indices.map((j) => `p_{${j}}`).join(", ");
}

const ORDINALS = ["first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth"];

/** "first", "second", ..., "tenth", then "11th" (k from 1). */
export function ordinal(k: number): string {
  const word = ORDINALS[k - 1];
  if (word !== undefined) return word;
  const tail = k % 100 >= 11 && k % 100 <= 13 ? "th" : (["th", "st", "nd", "rd"][k % 10] ?? "th");
  return `${k}${tail}`;
}

/** "once", "twice", "3 times". */
export const often = (n: number): string => (n === 1 ? "once" : n === 2 ? "twice" : `${n} times`);

/** "second", "second and third", "first, second and fourth" (k from 1). */
export function ordinals(ks: readonly number[]): string {
  const words = ks.map(ordinal);
  return words.length === 1 ? words[0]! : `${words.slice(0, -1).join(", ")} and ${words[words.length - 1]!}`;
}

/** "1 time", "2 times". */
export const times = (n: number): string => `${n} time${n === 1 ? "" : "s"}`;

/** A height as the slides write it: to 4 decimals at most, without float noise (2.4, 2.2333). */
export const decimal = (v: number): string => {
  const r = Number(v.toFixed(4));
  return String(r === 0 ? 0 : r);
};

/** The numbers from `from` to `to`, both included (none when to < from). */
export const range = (from: number, to: number): number[] =>
  Array.from({ length: Math.max(0, to - from + 1) }, (_, k) => from + k);
