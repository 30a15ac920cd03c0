/**
 * What a student does on an exercise slide, for the browser tests: type an answer and press Check,
 * read the verdict, open the hint. The right answer is the kernel's, computed here from the same
 * seed (the exercise's own `solve` and `write`), never a stored value.
 */
import type { Page } from "playwright-core";
import { expect } from "vitest";
import { problemFor, seeded, type AnyExercise } from "../../src/exercises/index.js";
import { on, onScreen } from "./harness.js";

/** The exercise on screen: its panel (question, answer, verdict) and its side (picture, hint, worked solution). */
export const panel = (page: Page) => on(page, ":is(.exercise, .exercise-side):not([hidden])");

/** The verdict line under the answer. */
export const verdict = (page: Page) => on(page, ".exercise:not([hidden]) .exercise-verdict").innerText();

/** Types `text` into the answer field of the exercise on screen and presses Check; returns the verdict. */
export async function answer(page: Page, text: string): Promise<string> {
  // Typing clears the last verdict, so the one read after Check is this answer's.
  await panel(page).locator("input").fill(text);
  await expect.poll(() => verdict(page)).toBe("");
  await panel(page).locator(".exercise-check").click();
  await expect.poll(() => verdict(page)).not.toBe("");
  return verdict(page);
}

/** Presses Check (a drag answer) and returns the verdict. */
export async function checkPlaced(page: Page): Promise<string> {
  await panel(page).locator(".exercise-check").click();
  await expect.poll(() => verdict(page)).not.toBe("");
  return verdict(page);
}

/** The kernel's answer to exercise e for a seed, as a student would type it. */
export function rightAnswer(e: AnyExercise, seed: number): string {
  const p: unknown = problemFor(e, seed);
  if (e.answer.type !== "typed") throw new Error(`${e.id} is answered by dragging`);
  return e.answer.write(e.solve(p));
}

/** A wrong answer near the kernel's, as a student would type it. */
export function wrongAnswer(e: AnyExercise, seed: number, random: Parameters<AnyExercise["perturb"]>[2]): string {
  const p: unknown = problemFor(e, seed);
  if (e.answer.type !== "typed") throw new Error(`${e.id} is answered by dragging`);
  return e.answer.write(e.perturb(p, e.solve(p), random));
}

/** The picture, hint and worked solution beside the exercise on screen. */
export const side = (page: Page) => on(page, ".exercise-side:not([hidden])");

/** The verdict the exercise gives to `text` typed for seed's problem (the kernel's words, with ✓ or ✗). */
export function expected(e: AnyExercise, seed: number, text: string): string {
  if (e.answer.type !== "typed") throw new Error("typed");
  const read = e.answer.read(text);
  if (!read.ok) return read.message;
  const v = e.check(problemFor(e, seed), read.value);
  return `${v.correct ? "✓ Right." : "✗ Not yet."} ${v.message}`;
}

/** Answers wrong (perturbed) and then right, reading each verdict; returns the wrong verdict. */
export async function wrongThenRight(page: Page, e: AnyExercise, seed: number): Promise<string> {
  const wrong = wrongAnswer(e, seed, seeded(seed, "browser"));
  const said = await answer(page, wrong);
  expect(said).toBe(expected(e, seed, wrong));
  expect(said).toMatch(/^✗ Not yet\. /);
  expect(await panel(page).locator(".exercise-help").isVisible()).toBe(true);
  const right = rightAnswer(e, seed);
  expect(await answer(page, right)).toBe(expected(e, seed, right));
  expect(await answer(page, right)).toMatch(/^✓ Right\. Yes: /);
  expect(await panel(page).locator(".exercise-solved").innerText()).toBe("✓ Solved before (on this device)");
  return said;
}

/** Follows Show me: the lecture's slide, at the exercise's step. */
export async function followShowMe(page: Page, e: AnyExercise, seed: number): Promise<void> {
  const target = e.showMe(problemFor(e, seed));
  await panel(page).locator(".exercise-show-me").click();
  await expect.poll(async () => (await onScreen(page)).title).toBe(target.title);
  expect((await onScreen(page)).step).toBe(target.step);
}
