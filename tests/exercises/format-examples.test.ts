/**
 * The line under an answer field ("Answer with the two ends, such as 1/2 3.") shows what an answer
 * looks like. Its example must never be the answer: a student who copies it must not be told
 * "Right". Over many seeds, for every exercise with a typed answer, no run of the numbers in the
 * format line is the answer's list of numbers.
 */
import { describe, expect, it } from "vitest";
import { EXERCISES, problemFor } from "../../src/exercises/index.js";
import { readNumber } from "../../src/figures/parseKnots.js";

const SEEDS = 5000;

/** The numbers of a text, in order: "such as 1/2 3" gives [0.5, 3]; "C5" gives [5]; "p₂" (a subscript) none. */
function numbersOf(text: string): number[] {
  return [...text.matchAll(/-?\d+(?:\.\d+)?(?:\/\d+)?/g)].map((m) => readNumber(m[0])!);
}

const near = (x: number, y: number) => Math.abs(x - y) <= 1e-9 * Math.max(1, Math.abs(y));

/** Whether `list` occurs in `within` as a run of consecutive entries. */
function containsRun(within: readonly number[], list: readonly number[]): boolean {
  if (list.length === 0) return false;
  for (let i = 0; i + list.length <= within.length; i++) {
    if (list.every((v, k) => near(within[i + k]!, v))) return true;
  }
  return false;
}

describe("the example in an answer's format line is never the answer", () => {
  it("reads numbers as a student sees them", () => {
    expect(numbersOf("the start and the end, such as [1/2, 7/2]")).toEqual([0.5, 3.5]);
    expect(numbersOf("a whole number k (5 or C5 both mean C⁵)")).toEqual([5, 5]);
    expect(containsRun([1, 5], [1, 5])).toBe(true);
    expect(containsRun([0.5, 5, 4.5, 6], [5, 4.5])).toBe(true);
    expect(containsRun([0.5, 5], [5, 0.5])).toBe(false);
  });

  for (const e of EXERCISES) {
    if (e.answer.type !== "typed") continue;
    const field = e.answer;
    it(`${e.id}: "${field.format}" does not contain the answer of any of ${SEEDS} problems`, () => {
      const shown = numbersOf(field.format);
      for (let seed = 1; seed <= SEEDS; seed++) {
        const p: unknown = problemFor(e, seed);
        const written = field.write(e.solve(p));
        const answer = numbersOf(written);
        expect(answer.length, written).toBeGreaterThan(0);
        expect(containsRun(shown, answer), `seed ${seed}: the answer ${written}`).toBe(false);
      }
    });
  }

  it("would have caught the old line of the End Conditions exercise, whose example was Problem 1's answer", () => {
    const floating = EXERCISES.find((e) => e.id === "floating-domain")!;
    if (floating.answer.type !== "typed") throw new Error("typed");
    const answer = numbersOf(floating.answer.write(floating.solve(problemFor(floating, 1))));
    expect(containsRun(numbersOf("the start and the end: [1, 5]"), answer)).toBe(true);
  });
});
