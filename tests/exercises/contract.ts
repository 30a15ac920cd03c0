/**
 * What every exercise promises, checked over many seeds with fast-check: the problem is the same
 * for the same seed; the kernel's answer is accepted, also as the student would type it; a
 * perturbed answer is refused with words; the question, hint, solution and link are words a
 * student reads (no "NaN", no "undefined", no float noise); the link names a slide of the deck at one of its
 * steps (tests/browser/exercises.test.ts follows every link and sees the slide take its data).
 */
import fc from "fast-check";
import { expect, it } from "vitest";
import { problemFor, seeded, type AnyExercise } from "../../src/exercises/index.js";
import { slides } from "../../src/slides/index.js";

const NOT_FOR_STUDENTS = /NaN|undefined|Infinity|\[object|e-1\d|\d\.\d{7,}|the kernel/;

export function exerciseContract(e: AnyExercise, runs = 200): void {
  const seeds = fc.integer({ min: 1, max: 99999 });

  it(`${e.id}: the same seed gives the same problem, and different seeds different problems`, () => {
    fc.assert(
      fc.property(seeds, (seed) => {
        expect(JSON.stringify(problemFor(e, seed))).toBe(JSON.stringify(problemFor(e, seed)));
      }),
      { numRuns: 50 },
    );
    const distinct = new Set(Array.from({ length: 40 }, (_, i) => JSON.stringify(problemFor(e, i + 1))));
    expect(distinct.size).toBeGreaterThan(10);
  });

  it(`${e.id}: the kernel's answer is accepted, also as a student types it`, () => {
    fc.assert(
      fc.property(seeds, (seed) => {
        const p: unknown = problemFor(e, seed);
        const right: unknown = e.solve(p);
        const verdict = e.check(p, right);
        expect(verdict.correct, `${JSON.stringify(p)}: ${verdict.message}`).toBe(true);
        if (e.answer.type === "typed") {
          const typed = e.answer.read(e.answer.write(right));
          expect(typed.ok, e.answer.write(right)).toBe(true);
          if (typed.ok) expect(e.check(p, typed.value).correct).toBe(true);
        }
      }),
      { numRuns: runs },
    );
  });

  it(`${e.id}: a perturbed answer is refused, and the refusal says why`, () => {
    fc.assert(
      fc.property(seeds, fc.integer({ min: 1, max: 1e6 }), (seed, salt) => {
        const p: unknown = problemFor(e, seed);
        const wrong: unknown = e.perturb(p, e.solve(p), seeded(salt, "perturb"));
        const verdict = e.check(p, wrong);
        expect(verdict.correct, `${JSON.stringify(p)} ${JSON.stringify(wrong)}`).toBe(false);
        expect(verdict.message.length).toBeGreaterThan(20);
        expect(verdict.message).not.toMatch(NOT_FOR_STUDENTS);
      }),
      { numRuns: runs },
    );
  });

  it(`${e.id}: the question, hint and worked solution read as words, and Show me names a slide of the deck`, () => {
    const titles = new Map(slides.map((s) => [s.title, s]));
    fc.assert(
      fc.property(seeds, (seed) => {
        const p: unknown = problemFor(e, seed);
        for (const text of [e.question(p), e.hint(p), ...e.solution(p)]) {
          expect(text).not.toMatch(NOT_FOR_STUDENTS);
          expect(text.length).toBeGreaterThan(10);
        }
        const target = e.showMe(p);
        const slide = titles.get(target.title);
        expect(slide, target.title).toBeDefined();
        expect(target.step).toBeGreaterThanOrEqual(0);
        expect(target.step).toBeLessThanOrEqual(slide!.steps.length);
      }),
      { numRuns: 30 },
    );
  });
}
