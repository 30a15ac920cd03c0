import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { dimensionExercise, EXERCISES, problemFor, seeded } from "../../src/exercises/index.js";
import { knotsTex } from "../../src/exercises/problems.js";
import { slides } from "../../src/slides/index.js";
import { answer, panel, rightAnswer, wrongAnswer } from "./exercise-harness.js";
import { deckUrl, on, onScreen, readText, SLIDE, url, useBrowser } from "./harness.js";

const { open } = useBrowser();
const EX = SLIDE["Exercise: Dimension"];
const toast = (page: Page) => page.locator(".toast").innerText();
const seedOf = (page: Page) => new URLSearchParams(page.url().split("?")[1] ?? "").get("seed");

describe("an exercise slide", () => {
  it("asks the seed's problem, refuses a wrong answer in words, and accepts the kernel's", async () => {
    const { page, errors } = await open(url("Exercise: Dimension", "?seed=17"));
    const p = problemFor(dimensionExercise, 17);
    expect(await readText(panel(page).locator(".exercise-question"))).toContain(knotsTex(p.knots));
    // The slide asks more questions, one per step: the head says which one, and the seed.
    expect(await on(page, ".exercise-head").innerText()).toMatch(/^Question 1 of \d+ · Problem 17$/);
    expect(await on(page, "section[data-exercise]").count()).toBe(0);
    expect(await page.locator(`#slide-${EX}`).getAttribute("data-exercise")).toBe(slides[EX - 1]!.exercise!.join(" "));
    // Nothing to help with before an answer: the hint and the solution are offered after one.
    await expect.poll(() => panel(page).locator(".exercise-help").isVisible()).toBe(false);

    const wrong = wrongAnswer(dimensionExercise, 17, seeded(1, "test"));
    expect(await answer(page, wrong)).toBe(`✗ Not yet. ${dimensionExercise.check(p, Number(wrong)).message}`);
    await panel(page).locator(".exercise-hint-button").click();
    expect(await readText(panel(page).locator(".exercise-hint"))).toMatch(/^Hint: Each piece is a polynomial/);
    expect(await answer(page, "seven")).toBe('"seven" is not a whole number.');
    const right = rightAnswer(dimensionExercise, 17);
    expect(await answer(page, right)).toBe(`✓ Right. Yes: ${p.knots.length} − ${p.degree} + 1 = ${right}.`);
    expect(await panel(page).locator(".exercise-solved").innerText()).toBe("✓ Solved before (on this device)");
    await panel(page).locator(".exercise-solution-button").click();
    expect(await readText(on(page, ".exercise-worked:visible"))).toContain(`= ${right}`);
    expect(errors).toEqual([]);
  });

  it("keeps what is solved across a reload, and Clear my progress forgets it", async () => {
    const { page } = await open(url("Exercise: Dimension", "?seed=5"));
    await answer(page, rightAnswer(dimensionExercise, 5));
    await page.reload();
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    await expect.poll(() => panel(page).locator(".exercise-solved").isVisible()).toBe(true);
    // The contents say it too.
    await page.keyboard.press("o");
    const tile = page.locator(`.overview-tile[data-slide="${EX}"]`);
    const asked = slides[EX - 1]!.exercise!.length;
    await expect
      .poll(() => tile.locator(".exercise-progress").innerText())
      .toBe(`${asked === 1 ? "✓ " : ""}1 of ${asked} solved`);
    await page.keyboard.press("Escape");
    // Two clicks: the first asks, the second clears.
    await on(page, ".exercise-clear").click();
    await expect.poll(() => on(page, ".exercise-clear").innerText()).toBe("Click again to clear");
    expect(await panel(page).locator(".exercise-solved").isVisible()).toBe(true);
    await on(page, ".exercise-clear").click();
    await expect.poll(() => panel(page).locator(".exercise-solved").isVisible()).toBe(false);
    await page.reload();
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    expect(await panel(page).locator(".exercise-solved").isVisible()).toBe(false);
  });

  it("works where the browser keeps nothing (a sandboxed frame, a private window): it only forgets", async () => {
    const { page, errors } = await open(deckUrl("index.html"), {
      ready: "body",
    });
    await page.addInitScript(() => {
      Object.defineProperty(window, "localStorage", {
        get() {
          throw new DOMException("The operation is insecure.", "SecurityError");
        },
      });
    });
    await page.goto(url("Exercise: Dimension", "?seed=9"));
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    expect(await answer(page, rightAnswer(dimensionExercise, 9))).toMatch(/^✓ Right\./);
    expect(await panel(page).locator(".exercise-solved").isVisible()).toBe(true);
    expect(errors).toEqual([]);
  });

  it("draws another problem on New problem, with its seed in the link; a bad seed in a link is refused", async () => {
    const { page } = await open(url("Exercise: Dimension", "?seed=17"));
    const before = await readText(panel(page).locator(".exercise-question"));
    await on(page, ".exercise-new").click();
    await expect.poll(() => seedOf(page)).not.toBe("17");
    const seed = Number(seedOf(page));
    const p = problemFor(dimensionExercise, seed);
    await expect.poll(() => readText(panel(page).locator(".exercise-question"))).toContain(knotsTex(p.knots));
    expect(await readText(panel(page).locator(".exercise-question"))).not.toBe(before);
    await page.evaluate((h) => (location.hash = h), `#/${EX}?seed=abc`);
    await expect
      .poll(() => toast(page))
      .toBe('The problem number (seed) in this link ("abc") is not a number. The slide keeps what it showed.');
    // The deck writes the address back after the paint.
    await expect.poll(() => seedOf(page)).toBe(String(seed));
  });

  it("Show me opens the lecture's slide that constructs the answer, with the problem's own data", async () => {
    const { page } = await open(url("Exercise: Dimension", "?seed=23"));
    await answer(page, "1");
    const p = problemFor(dimensionExercise, 23);
    const target = dimensionExercise.showMe(p);
    await panel(page).locator(".exercise-show-me").click();
    await expect.poll(async () => (await onScreen(page)).title).toBe(target.title);
    expect((await onScreen(page)).step).toBe(target.step);
    expect(await on(page, ".knot-text").inputValue()).toBe(`[${p.knots.join(", ")}]`);
  });

  it("every exercise's Show me, for several seeds, opens a slide that takes the problem's data", async () => {
    const { page, errors } = await open(deckUrl("index.html"));
    for (const slide of slides.filter((s) => s.exercise !== undefined)) {
      for (const id of slide.exercise!) {
        const e = EXERCISES.find((x) => x.id === id)!;
        for (const seed of [1, 2, 3, 17, 99]) {
          const target = e.showMe(problemFor(e, seed));
          const query = new URLSearchParams({ ...target.params }).toString();
          const hash = `#/${SLIDE[target.title as keyof typeof SLIDE]}/${target.step}?${query}`;
          await page.evaluate((h) => (location.hash = h), hash);
          await expect.poll(async () => (await onScreen(page)).title).toBe(target.title);
          expect(await page.locator(".toast:visible").count(), `${id} ${seed} ${hash}`).toBe(0);
        }
      }
    }
    expect(errors).toEqual([]);
  });

  it("prints the problems with ?print, and each with its worked solution with ?print=solutions&seed=", async () => {
    const { page } = await open(deckUrl("index.html?print=solutions&seed=17"));
    const count = slides.filter((s) => s.exercise !== undefined).reduce((n, s) => n + s.steps.length + 1, 0);
    expect(Number(await page.locator("#print").getAttribute("data-pages"))).toBe(count);
    // The first page: the slide's first question (the others are on the pages of its steps).
    const first = page.locator(".print-page").first().locator(".exercise:not([hidden]), .exercise-side:not([hidden])");
    const p = problemFor(dimensionExercise, 17);
    expect(await readText(first.locator(".exercise-question"))).toContain(knotsTex(p.knots));
    expect(await readText(first.locator(".exercise-worked"))).toContain(`= ${dimensionExercise.solve(p)}`);
    expect(await first.locator(".exercise-print-answer").isVisible()).toBe(true);
    const problems = await open(deckUrl("index.html?print"));
    const sheet = problems.page
      .locator(".print-page", { hasText: "Exercise: Dimension" })
      .first()
      .locator(".exercise:not([hidden]), .exercise-side:not([hidden])");
    expect(await sheet.locator(".exercise-worked").isVisible()).toBe(false);
    expect(await sheet.locator(".exercise-print-answer").innerText()).toBe("dim V(β) = ____________");
  });

  it("prints every worked solution whole, on its page, for several seeds", async () => {
    for (const seed of [1, 5, 17, 100, 2024]) {
      const { page } = await open(deckUrl(`index.html?print=solutions&seed=${seed}`));
      // Each page's question and solution end inside the page (1280 × 720), above its footer.
      const cut = await page.evaluate(() =>
        [...document.querySelectorAll<HTMLElement>(".print-page")].flatMap((pageEl, i) => {
          const bottom = pageEl.getBoundingClientRect().bottom - 30;
          const parts = [...pageEl.querySelectorAll<HTMLElement>(".exercise-worked p, .exercise-question p")].filter(
            (el) => el.offsetParent !== null,
          );
          return parts.filter((el) => el.getBoundingClientRect().bottom > bottom).map(() => i + 1);
        }),
      );
      expect(cut, `seed ${seed}: pages with a cut solution`).toEqual([]);
      await page.context().close();
    }
  });
});
