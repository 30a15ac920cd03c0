/**
 * The exercises on knot vectors, in the browser: the knot vector of a described space and the
 * continuity at a breakpoint (questions 2 and 3 of "Exercise: Dimension"), and Gr(β) ("Exercise:
 * Greville Abscissae"). Each is answered wrong (the verdict is the exercise's own message for
 * that answer), then right; Show me opens the lecture's slide with the problem's own knots.
 */
import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import {
  continuityExercise,
  grevilleExercise,
  knotVectorExercise,
  problemFor,
  type AnyExercise,
} from "../../src/exercises/index.js";
import { knotsTex } from "../../src/exercises/problems.js";
import { answer, expected, followShowMe, panel, wrongThenRight } from "./exercise-harness.js";
import { on, readText, url, useBrowser } from "./harness.js";

const { open } = useBrowser();

/** Follows Show me and checks that the slide shows the exercise's knot vector at its step. */
async function followShowMeKnots(page: Page, e: AnyExercise, seed: number, knots: readonly number[]): Promise<void> {
  await followShowMe(page, e, seed);
  expect(await on(page, ".knot-text").inputValue()).toBe(`[${knots.map(String).join(", ")}]`);
}

describe("the exercises on knot vectors", () => {
  it("the knot vector of a space: a wrong vector is refused with what differs, the right one taken", async () => {
    for (const seed of [17, 4]) {
      const { page, errors } = await open(url("Exercise: Dimension", `/1?seed=${seed}`));
      const e = knotVectorExercise;
      const p = problemFor(e, seed);
      expect(await readText(panel(page).locator(".exercise-question"))).toBe(`2. ${e.question(p).replace(/\$/g, "")}`);
      // The picture shows the interval and the continuities, not the knots' multiplicities (the answer).
      const figure = on(page, ".exercise-side:not([hidden]) svg.figure");
      expect(await figure.locator(".knot-dot").count()).toBe(0);
      expect((await figure.locator(".knot-defect").allTextContents()).filter((c) => c !== "")).toEqual(
        p.breaks.map((b) => `C${"⁰¹²³⁴⁵⁶⁷⁸⁹"[b.continuity]}`),
      );
      await wrongThenRight(page, e, seed);
      // The books' convention: each end D + 1 times.
      const right = e.solve(p);
      const books = [right[0]!, ...right, right[right.length - 1]!].join(" ");
      expect(await answer(page, books)).toBe(
        `✗ Not yet. Your vector has ${right[0]} ${["", "", "", "three times", "four times"][p.degree + 1]} at the ` +
          `start: in the lecture each end occurs D = ${p.degree} times, not D + 1.`,
      );
      expect(await answer(page, "0 0 x")).toBe('Entry 3 ("x") is not a number.');
      await followShowMeKnots(page, e, seed, right);
      expect(errors).toEqual([]);
    }
  });

  it("the continuity at a breakpoint: the multiplicity refused in words, the right k taken (also as Ck)", async () => {
    // Seed 1: the knot 1 occurs once in a cubic's knot vector, so C² there.
    const seed = 1;
    const { page, errors } = await open(url("Exercise: Dimension", `/2?seed=${seed}`));
    const e = continuityExercise;
    const p = problemFor(e, seed);
    expect(await readText(panel(page).locator(".exercise-question"))).toContain(knotsTex(p.knots));
    // The breakpoint asked about is marked on the knots.
    const side = on(page, ".exercise-side:not([hidden])");
    expect(await side.locator("svg.figure text", { hasText: "Cᵏ?" }).count()).toBe(1);
    await wrongThenRight(page, e, seed);
    const k = e.solve(p);
    const d = p.knots.filter((x) => x === p.at).length;
    expect(d).not.toBe(k);
    expect(await answer(page, String(d))).toBe(
      `✗ Not yet. You have ${d}: that is how often ${p.at} occurs, its multiplicity (the defect d). The ` +
        `continuity is what the defect leaves of the degree D = ${p.degree}.`,
    );
    expect(await answer(page, `C${k}`)).toBe(expected(e, seed, String(k)));
    expect(await answer(page, "smooth")).toBe('"smooth" is not a continuity: type the k of Cᵏ, such as 5 or C5.');
    await panel(page).locator(".exercise-hint-button").click();
    expect(await readText(panel(page).locator(".exercise-hint"))).toMatch(/^Hint: Count how often/);
    await followShowMeKnots(page, e, seed, p.knots);
    expect(errors).toEqual([]);
  });

  it("Gr(β): averages of D + 1 knots are refused, the kernel's abscissae taken as fractions or decimals", async () => {
    const seed = 17;
    const { page, errors } = await open(url("Exercise: Greville Abscissae", `?seed=${seed}`));
    const e = grevilleExercise;
    const p = problemFor(e, seed);
    expect(await page.locator("section.slide:not([hidden])").getAttribute("data-exercise")).toBe("greville");
    expect(await readText(panel(page).locator(".exercise-question"))).toContain(knotsTex(p.knots));
    // No Greville marks on the picture: they are the answer.
    expect(await on(page, ".exercise-side svg.figure .greville").count()).toBe(0);
    await wrongThenRight(page, e, seed);
    // Windows of D + 1 knots: one abscissa too few, and the count said.
    const wide = Array.from(
      { length: p.knots.length - p.degree },
      (_, i) => p.knots.slice(i, i + p.degree + 1).reduce((s, k) => s + k, 0) / (p.degree + 1),
    );
    const said = await answer(page, wide.map((v) => v.toFixed(3)).join(" "));
    expect(said).toBe(
      `✗ Not yet. You have averaged D + 1 = ${p.degree + 1} knots at a time; each ξ averages D = ${p.degree}. ` +
        `There must be m − D + 1 = ${p.knots.length} − ${p.degree} + 1 = ${p.knots.length - p.degree + 1} of them, ` +
        `one per window of ${p.degree} consecutive knots.`,
    );
    const decimals = e.solve(p).map((t: { value: number }) => t.value.toFixed(2));
    expect(await answer(page, decimals.join(", "))).toMatch(/^✓ Right\./);
    await on(page, ".exercise-solution-button").click();
    expect(await readText(on(page, ".exercise-worked:visible"))).toContain(`Gr(\\beta) = \\{`);
    await followShowMeKnots(page, e, seed, p.knots);
    expect(errors).toEqual([]);
  });
});
