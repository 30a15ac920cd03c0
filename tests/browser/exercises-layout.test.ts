/**
 * How the exercise slides look when they are used: the worked solution beside a picture that
 * stays whole (on the stage it never scrolls the picture out of sight), and the pictures' names
 * clear of the marks next to them (the Greville triangles, the axes of the corner-cutting plane).
 */
import { describe, expect, it } from "vitest";
import type { Page } from "playwright-core";
import { EXERCISES, seeded } from "../../src/exercises/index.js";
import { slides } from "../../src/slides/index.js";
import { checkPlaced, panel, side, wrongAnswer } from "./exercise-harness.js";
import { deckUrl, SHOTS, useBrowser } from "./harness.js";

const { open } = useBrowser();

/** Every exercise slide and step, with its exercise: "Exercise: Decoupling" step 0 asks bezier-points. */
const ASKED = slides.flatMap((s, i) =>
  (s.exercise ?? []).map((id, step) => ({
    slide: i + 1,
    title: s.title,
    step,
    e: EXERCISES.find((x) => x.id === id)!,
  })),
);

interface Box {
  top: number;
  bottom: number;
  left: number;
  right: number;
}

/** The boxes, in screen px, of what `selector` finds in the exercise side on screen. */
const boxes = (page: Page, selector: string): Promise<Box[]> =>
  side(page)
    .locator(selector)
    .evaluateAll((els) =>
      els.map((el) => {
        const b = el.getBoundingClientRect();
        return { top: b.top, bottom: b.bottom, left: b.left, right: b.right };
      }),
    );

/** The gap between two boxes in px: negative where they overlap, 0 where they touch. */
function gap(a: Box, b: Box): number {
  const dx = Math.max(a.left - b.right, b.left - a.right);
  const dy = Math.max(a.top - b.bottom, b.top - a.bottom);
  return Math.max(dx, dy);
}

describe("the exercise slides, in use", () => {
  it("asks every exercise on an exercise slide", () => {
    expect(ASKED.map((a) => a.e.id).sort()).toEqual(EXERCISES.map((e) => e.id).sort());
  });

  for (const { slide, title, step, e } of ASKED) {
    it(`${title}, ${e.name}: on the stage and on a phone, the worked solution is under the whole picture`, async () => {
      for (const phone of [false, true]) {
        for (const seed of [1, 5]) {
          const where = `${title} (${slide}/${step}), problem ${seed}${phone ? ", phone" : ""}`;
          const { page, errors } = await open(deckUrl(`index.html#/${slide}/${step}?seed=${seed}`), {
            viewport: phone ? { width: 390, height: 844 } : { width: 1280, height: 720 },
            hasTouch: phone,
          });
          if (e.answer.type === "typed") {
            await panel(page)
              .locator("input")
              .fill(wrongAnswer(e, seed, seeded(seed, "layout")));
            await panel(page).locator(".exercise-check").click();
            await panel(page).locator(".exercise-verdict:not(:empty)").waitFor();
          } else await checkPlaced(page);
          await panel(page).locator(".exercise-solution-button").click();
          const worked = side(page).locator(".exercise-worked");
          await worked.waitFor();
          const [figure] = await boxes(page, ".exercise-figure");
          const [solution] = await boxes(page, ".exercise-worked");
          const [heading] = await boxes(page, ".exercise-worked h3");
          // What the reader sees of the picture: the column it scrolls in on the stage, the screen on a phone.
          const view: Box = phone
            ? { top: 0, bottom: 844, left: 0, right: 390 }
            : await page
                .locator("section.slide:not([hidden]) .column-figure")
                .evaluate((el) => el.getBoundingClientRect().toJSON() as Box);
          if (!phone) {
            expect(figure!.top, `${where}: the top of the picture is cut off`).toBeGreaterThanOrEqual(view.top - 1);
            expect(figure!.bottom, `${where}: the picture runs out of its column`).toBeLessThanOrEqual(view.bottom + 1);
            // The solution starts in sight, under the picture; a long one scrolls in its own box.
            expect(solution!.top, where).toBeGreaterThanOrEqual(figure!.bottom - 1);
            expect(solution!.bottom, where).toBeLessThanOrEqual(view.bottom + 1);
          }
          expect(heading!.top, `${where}: the worked solution is out of sight`).toBeGreaterThanOrEqual(view.top - 1);
          expect(heading!.bottom, `${where}: the worked solution is out of sight`).toBeLessThanOrEqual(view.bottom + 1);
          if (seed === 1)
            await page.screenshot({ path: `${SHOTS}/exercise-solution-${slide}-${step}${phone ? "-phone" : ""}.png` });
          expect(errors).toEqual([]);
          await page.context().close();
        }
      }
    });
  }

  it("the names of the Greville abscissae sit under their triangles, clear of them", async () => {
    const at = ASKED.find((a) => a.e.id === "insert-weights")!;
    for (const phone of [false, true]) {
      const { page } = await open(deckUrl(`index.html#/${at.slide}/${at.step}`), {
        viewport: phone ? { width: 390, height: 844 } : { width: 1280, height: 720 },
      });
      const triangles = await boxes(page, ".exercise-figure .greville path");
      const names = await boxes(page, ".exercise-figure .greville text");
      expect(triangles.length).toBeGreaterThan(2);
      expect(names.length).toBe(triangles.length);
      for (const [i, name] of names.entries()) {
        expect(name.top - triangles[i]!.bottom, `ξ${i + 1}${phone ? ", phone" : ""}`).toBeGreaterThanOrEqual(2);
        for (const triangle of triangles) expect(gap(name, triangle)).toBeGreaterThanOrEqual(2);
      }
    }
  });

  it("the names of the corner-cutting points keep clear of the axes and their numbers", async () => {
    const at = ASKED.find((a) => a.e.id === "subdivision")!;
    for (const phone of [false, true]) {
      for (const seed of [1, 2, 3, 4, 5, 6, 7, 8, 17]) {
        const { page } = await open(deckUrl(`index.html#/${at.slide}/${at.step}?seed=${seed}`), {
          viewport: phone ? { width: 390, height: 844 } : { width: 1280, height: 720 },
        });
        const names = await boxes(page, ".exercise-figure .point-label");
        const axes = await boxes(page, ".exercise-figure .axes :is(line, text)");
        expect(names.length).toBe(7);
        for (const [i, name] of names.entries()) {
          for (const mark of axes) {
            expect(gap(name, mark), `p${i + 1}, problem ${seed}${phone ? ", phone" : ""}`).toBeGreaterThanOrEqual(2);
          }
        }
        await page.context().close();
      }
    }
  });
});
