/**
 * The exercises on locality, basis functions and decoupling, in the browser: which control points
 * act at t, a basis function's value and its support ("Exercise: Basis Functions", one per step),
 * and the Bézier points of one piece ("Exercise: Decoupling"). Each is answered wrong (the verdict
 * is the exercise's own message for that answer), then right; Show me opens the lecture's slide,
 * and that slide shows the same answer for the problem's own data.
 */
import { describe, expect, it } from "vitest";
import {
  basisSupportExercise,
  basisValueExercise,
  bezierPointsExercise,
  controlPointsExercise,
  problemFor,
} from "../../src/exercises/index.js";
import { knotsTex } from "../../src/exercises/problems.js";
import { formatFraction } from "../../src/figures/fraction.js";
import { answer, expected, followShowMe, panel, side, wrongThenRight } from "./exercise-harness.js";
import { on, readText, url, useBrowser } from "./harness.js";

const { open } = useBrowser();
/** A number in subscript digits, as the slides write the index of a point (p₄). */
const sub = (n: number) => [...String(n)].map((d) => "₀₁₂₃₄₅₆₇₈₉"[Number(d)]).join("");

describe("the exercises on locality, basis functions and decoupling", () => {
  it("which points act at t: off a knot and on one; Properties shows the same points at that t", async () => {
    const e = controlPointsExercise;
    // Seed 1: t = 3/4, between the knots; seed 3: t = 1, a knot.
    for (const seed of [1, 3]) {
      const { page, errors } = await open(url("Exercise: Basis Functions", `?seed=${seed}`));
      const p = problemFor(e, seed);
      expect(await readText(panel(page).locator(".exercise-question"))).toBe(`1. ${e.question(p).replace(/\$/g, "")}`);
      // The picture: the knots and t, no span and no point marked.
      expect(await side(page).locator("svg.figure .t-label").textContent()).toBe(`t = ${formatFraction(p.t)}`);
      expect(await side(page).locator("svg.figure .active-span, svg.figure .handle").count()).toBe(0);
      await wrongThenRight(page, e, seed);
      const right = e.solve(p);
      if (seed === 3) {
        // The rule's D + 1 points, one of which is 0 at the knot.
        expect(await answer(page, "2 3 4 5")).toBe(expected(e, seed, "2 3 4 5"));
        expect(await answer(page, "2 3 4 5")).toMatch(/But t = 1 is a knot, and a basis function/);
      } else {
        expect(await answer(page, "2 3 4 5")).toMatch(
          /^✗ Not yet\. You have p₂ to p₅: 4 points, as many as act, but one too far/,
        );
      }
      expect(await answer(page, "p2 x")).toBe('Entry 2 ("x") is not a number.');
      await followShowMe(page, e, seed);
      expect(await on(page, ".caption").first().innerText()).toMatch(
        new RegExp(
          `^At t = ${formatFraction(p.t)} the points ` +
            `p${sub(right[0]!)} to p${sub(right[right.length - 1]!)} play a role`,
        ),
      );
      expect(errors).toEqual([]);
    }
  });

  it("a basis function's value at t: the neighbour's value is named; Show me opens these knots' basis", async () => {
    const e = basisValueExercise;
    const seed = 3; // f₁ of [0,0,1,1,2,2] at 1/2
    const { page, errors } = await open(url("Exercise: Basis Functions", `/1?seed=${seed}`));
    const p = problemFor(e, seed);
    expect(await readText(panel(page).locator(".exercise-question"))).toContain(knotsTex(p.knots));
    expect(await side(page).locator("svg.figure .t-label").textContent()).toBe(`t = ${formatFraction(p.t)}`);
    // No basis function drawn: the picture would give the value away.
    expect(await side(page).locator("svg.figure .basis").count()).toBe(0);
    await wrongThenRight(page, e, seed);
    expect(await answer(page, "1/4")).toBe(expected(e, seed, "1/4"));
    expect(await answer(page, "1/4")).toMatch(/that is f₀\(1\/2\), the basis function before f₁/);
    await panel(page).locator(".exercise-hint-button").click();
    expect(await readText(panel(page).locator(".exercise-hint"))).toMatch(
      /^Hint: f_\{1\} is the spline of the control values 1 in place 2/,
    );
    await panel(page).locator(".exercise-solution-button").click();
    expect(await readText(on(page, ".exercise-worked:visible"))).toContain(`So f_{1}(\\tfrac{1}{2}) = \\tfrac{1}{2}.`);
    await followShowMe(page, e, seed);
    expect(await on(page, ".knot-text").inputValue()).toBe(`[${p.knots.join(", ")}]`);
    expect(errors).toEqual([]);
  });

  it("a basis function's support: the neighbour's support is named; the basis slide shades the same", async () => {
    const e = basisSupportExercise;
    const seed = 2; // f₆ of [0,0,2,3,3,5,6,6], D = 2: [5, 6]
    const { page, errors } = await open(url("Exercise: Basis Functions", `/2?seed=${seed}`));
    const p = problemFor(e, seed);
    expect(await readText(panel(page).locator(".exercise-question"))).toContain(knotsTex(p.knots));
    await wrongThenRight(page, e, seed);
    const [a, b] = e.solve(p) as [number, number];
    expect(await answer(page, "6 5")).toBe(
      "✗ Not yet. Those are the two ends, the wrong way round: give the left end first.",
    );
    expect(await answer(page, "5")).toBe("That is 1 number; give two, the left end and the right end, such as 1/2 3.");
    await followShowMe(page, e, seed);
    expect(await on(page, ".knot-text").inputValue()).toBe(`[${p.knots.join(", ")}]`);
    // Pointing at f_i on the slide says its support: the kernel's, the exercise's answer.
    await on(page, `path[aria-label="basis function f${p.i}"]`).focus();
    await expect
      .poll(() => on(page, ".caption", { hasText: "is positive on" }).innerText())
      .toBe(`f${"₀₁₂₃₄₅₆₇₈₉"[p.i]} is positive on (${formatFraction(a)}, ${formatFraction(b)}) and zero elsewhere.`);
    expect(errors).toEqual([]);
  });

  it("the Bézier points of a piece: the spline's own points are refused in words; Show me shows them", async () => {
    const e = bezierPointsExercise;
    const seed = 2; // [0,0,1,3,3], D = 2, the piece on [0, 1]
    const { page, errors } = await open(url("Exercise: Decoupling", `?seed=${seed}`));
    const p = problemFor(e, seed);
    expect(await page.locator("section.slide:not([hidden])").getAttribute("data-exercise")).toBe("bezier-points");
    expect(await readText(panel(page).locator(".exercise-question"))).toContain(knotsTex(p.knots));
    // The picture: the spline, its points named, the piece drawn thick with its two ends ringed.
    const figure = side(page).locator("svg.figure");
    expect(await figure.locator(".exercise-piece").count()).toBe(1);
    expect(await figure.locator(".exercise-piece-end").count()).toBe(2);
    expect(await figure.locator(".point-label").allTextContents()).toEqual(["p₁", "p₂", "p₃", "p₄"]);
    await wrongThenRight(page, e, seed);
    expect(await answer(page, "0.9 2.9 1.4")).toBe(
      "✗ Not yet. Those are the heights of p₁ to p₃, the spline's own points on [0, 1]. Decoupling first " +
        "inserts 1 once more, until it occurs D = 2 times, and that moves the points near the ends.",
    );
    await panel(page).locator(".exercise-solution-button").click();
    expect(await readText(on(page, ".exercise-worked:visible"))).toContain("heights 0.9, 2.9, 2.4.");
    await followShowMe(page, e, seed);
    expect(await on(page, ".knot-text").inputValue()).toBe(`[${p.knots.join(", ")}]`);
    expect(await on(page, ".decouple-status").innerText()).toBe("2 Bézier pieces of degree 2, on [0, 1], [1, 3].");
    expect(errors).toEqual([]);
  });
});
