/**
 * What a student does on an exercise slide, for the browser tests: type an answer and press Check,
 * read the verdict, open the hint. The right answer is the kernel's, computed here from the same
 * seed (the exercise's own `solve` and `write`), never a stored value.
 */
import type { Page } from "playwright-core";
import { expect } from "vitest";
import { problemFor, type AnyExercise } from "../../src/exercises/index.js";
import { on } from "./harness.js";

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
