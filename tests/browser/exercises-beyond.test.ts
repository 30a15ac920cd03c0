/**
 * The exercises beyond the lecture, in the browser: the domain of a floating knot vector
 * ("Exercise: End Conditions"), one round of corner cutting ("Exercise: Subdivision") and the
 * dimension of a tensor-product space ("Exercise: Surfaces"). Each is answered wrong (the verdict
 * is the exercise's own message for that answer), then right; Show me opens the lecture's slide at
 * its step, with the problem's data where that slide takes it.
 */
import { describe, expect, it } from "vitest";
import { splineDomain } from "../../src/kernel/index.js";
import {
  floatingDomainExercise,
  problemFor,
  subdivisionExercise,
  surfaceDimensionExercise,
} from "../../src/exercises/index.js";
import { knotsTex } from "../../src/exercises/problems.js";
import { answer, expected, followShowMe, panel, side, wrongThenRight } from "./exercise-harness.js";
import { on, readText, url, useBrowser } from "./harness.js";

const { open } = useBrowser();

describe("the exercises beyond the lecture", () => {
  it("a floating domain: the first and last knot refused in words, [b_D, b_(m−D+1)] taken", async () => {
    // 2: a cubic whose start occurs twice; 3: a quadratic.
    for (const seed of [2, 3]) {
      const { page, errors } = await open(url("Exercise: End Conditions", `?seed=${seed}`));
      const e = floatingDomainExercise;
      const p = problemFor(e, seed);
      expect(await page.locator("section.slide:not([hidden])").getAttribute("data-exercise")).toBe("floating-domain");
      expect(await readText(panel(page).locator(".exercise-question"))).toContain(knotsTex(p.knots));
      // The picture: every knot a dot, and no domain shaded (that is the answer).
      expect(await side(page).locator(".knot-dot").count()).toBe(p.knots.length);
      expect(await side(page).locator(".domain-band").count()).toBe(0);
      await wrongThenRight(page, e, seed);
      const [first, last] = [p.knots[0]!, p.knots[p.knots.length - 1]!];
      const domain = splineDomain(p.knots, p.degree, { ends: "at-most-D" });
      expect(await answer(page, `[${first}, ${last}]`)).toBe(expected(e, seed, `${first} ${last}`));
      // From the first knot to the last, as in the lecture: where the start is clamped, only the end is wrong.
      expect(await answer(page, `${first} ${last}`)).toMatch(
        first === domain.from
          ? /^✗ Not yet\. Your start, -?\d+, is right\. Your end, -?\d+, is the last knot;/
          : /^✗ Not yet\. You have \[.*\], the first and the last knot, as in the lecture,/,
      );
      expect(await answer(page, "0")).toBe(
        "That is one number; the domain is an interval: give its two ends, the start first.",
      );
      await followShowMe(page, e, seed);
      // The floating slide at "The domain": a cubic's knots there start as often as the problem's did.
      const shown = p.degree === 3 ? domain.multiplicity[0] : 1;
      expect(await on(page, '.knot[aria-label^="knot 0,"]').getAttribute("aria-label")).toBe(
        `knot 0, multiplicity ${shown}`,
      );
      expect(await on(page, ".domain-band").isVisible()).toBe(true);
      expect(errors).toEqual([]);
    }
  });

  it("corner cutting: the middle of an inner leg and Chaikin's end cuts refused, the right points taken", async () => {
    // 17: the inner leg p₅p₆; 1: the end leg p₁p₂.
    for (const seed of [17, 1]) {
      const { page, errors } = await open(url("Exercise: Subdivision", `?seed=${seed}`));
      const e = subdivisionExercise;
      const p = problemFor(e, seed);
      const [a, b] = [p.points[p.leg]!, p.points[p.leg + 1]!];
      expect(await readText(panel(page).locator(".exercise-question"))).toContain(`= (${a[0]}, ${a[1]})`);
      // The polygon and the leg asked about; no cut point (that is the answer).
      expect(await side(page).locator("circle.handle").count()).toBe(7);
      expect(await side(page).locator(".exercise-leg").count()).toBe(1);
      expect(await side(page).locator(".cut-point").count()).toBe(0);
      await wrongThenRight(page, e, seed);
      const mid = `${(a[0] + b[0]) / 2} ${(a[1] + b[1]) / 2}`;
      const quarters = [0.25, 0.75]
        .map((u) => `(${(1 - u) * a[0] + u * b[0]}, ${(1 - u) * a[1] + u * b[1]})`)
        .join(" ");
      if (p.leg === 0 || p.leg === 5) {
        expect(await answer(page, quarters)).toMatch(/^✗ Not yet\. You cut the end leg at 1\/4 and 3\/4, as Chaikin/);
      } else {
        expect(await answer(page, mid)).toMatch(/^✗ Not yet\. You have the middle of the leg, where only the end legs/);
      }
      expect(await answer(page, "1 2 3")).toBe("That is 3 numbers: give each point as two, its x and its y.");
      await panel(page).locator(".exercise-solution-button").click();
      expect(await readText(side(page).locator(".exercise-worked"))).toContain("corner cutting is knot insertion");
      await followShowMe(page, e, seed);
      // Corner Cutting at level 1, on this problem's polygon.
      const labels = await on(page, "circle.handle").evaluateAll((els) =>
        els.map((el) => el.getAttribute("aria-label")),
      );
      expect(labels).toEqual(p.points.map((q, i) => `p${i + 1} at (${q[0].toFixed(2)}, ${q[1].toFixed(2)})`));
      expect(await on(page, ".cut-point").count()).toBeGreaterThan(0);
      expect(errors).toEqual([]);
    }
  });

  it("the dimension of a tensor-product space: the sum refused in words, the product taken", async () => {
    const seed = 17;
    const { page, errors } = await open(url("Exercise: Surfaces", `?seed=${seed}`));
    const e = surfaceDimensionExercise;
    const p = problemFor(e, seed);
    const question = await readText(panel(page).locator(".exercise-question"));
    expect(question).toContain(knotsTex(p.u.knots));
    expect(question).toContain(knotsTex(p.v.knots));
    // Two knot axes, in u and in v.
    expect(await side(page).locator("svg.figure").count()).toBe(2);
    expect(await side(page).locator(".knot-dot").count()).toBe(p.u.knots.length + p.v.knots.length);
    await wrongThenRight(page, e, seed);
    const [nu, nv] = [p.u.knots.length - p.u.degree + 1, p.v.knots.length - p.v.degree + 1];
    expect(await answer(page, String(nu + nv))).toBe(
      `✗ Not yet. You have ${nu + nv} = ${nu} + ${nv}, the sum of the two curve dimensions. But each pair of a ` +
        "function in u and one in v gives its own basis function Nᵢ(u) Mⱼ(v): the dimensions multiply.",
    );
    expect(await answer(page, `${nu} · ${nv}`)).toBe(`"${nu} · ${nv}" is not a whole number.`);
    await panel(page).locator(".exercise-hint-button").click();
    expect(await readText(panel(page).locator(".exercise-hint"))).toMatch(/^Hint: A basis function of the surface/);
    await followShowMe(page, e, seed);
    expect(await readText(on(page, "li", { hasText: "The dimension count" }).last())).toContain("\\dim = 5 \\cdot 5");
    expect(errors).toEqual([]);
  });
});
