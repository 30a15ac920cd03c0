import { describe, expect, it } from "vitest";
import { on, onScreen, SLIDE, url, useBrowser } from "./harness.js";

const { open } = useBrowser();

describe("Basis functions", () => {
  it("draws the four basis functions of [0,0,1,2,2], and those of a typed knot vector summing to 1", async () => {
    const four = await open(url("Basis Functions", "/4"));
    expect(await on(four.page, "svg.figure").count()).toBe(4);
    await four.page.context().close();
    const { page, errors } = await open(url("Basis Functions: any knot vector", "/1"));
    await on(page, ".knot-example", { hasText: "[0,0,1,2,2]" }).click();
    expect(await on(page, "path.basis").count()).toBe(4);
    const label = (await on(page, "svg.figure").getAttribute("aria-label"))!;
    expect(label).toMatch(
      /^The 4 basis functions of \[0, 0, 1, 2, 2\], degree 2; their sum differs from 1 by at most /,
    );
    expect(Number(/at most (\S+)\.$/.exec(label)![1])).toBeLessThan(1e-12);
    await on(page, "path.basis").nth(1).dispatchEvent("mouseenter");
    expect(await on(page, ".caption").last().innerText()).toBe("f₁ is positive on (0, 2) and zero elsewhere.");
    await on(page, ".knot-text").fill("0 0 1 2");
    expect(await on(page, ".knot-message").innerText()).toMatch(/^The last knot \(2\) occurs once/);
    expect(await on(page, "path.basis").count()).toBe(4);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe("Decoupling", () => {
  it("inserts each knot up to multiplicity D, one insertion per step, until the polygon falls apart", async () => {
    const { page, errors } = await open(url("Decoupling: the insertions", "/1"));
    expect(await on(page, ".eval-status").innerText()).toBe(
      "Insertion 1 of 3: 1 now occurs 2 times; 8 control points.",
    );
    await page.keyboard.press("ArrowRight");
    await page.keyboard.press("ArrowRight");
    expect(await on(page, ".eval-status").innerText()).toBe(
      "Insertion 3 of 3: 2 now occurs 3 times; 10 control points.",
    );
    await page.keyboard.press("ArrowRight");
    await page.keyboard.press("ArrowRight");
    expect(await on(page, ".eval-status").innerText()).toBe(
      "Every interior knot has multiplicity 3: the polygon falls apart into 3 Bézier polygons of 4 points each.",
    );
    expect(await on(page, "g.bezier-piece").count()).toBe(3);
    await on(page, ".knot-example", { hasText: /^O$/ }).click();
    expect(await on(page, "g.bezier-piece").count()).toBe(2);
    await page.keyboard.press("Home");
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("pulls the pieces apart and checks each against de Casteljau", async () => {
    const { page } = await open(url("Decoupling: the Bézier pieces", "/3"));
    const detail = await on(page, ".caption").first().innerText();
    expect(detail).toMatch(
      /^Each piece, drawn by de Casteljau on its own 4 points, is the B-spline on its interval: they differ by at most (0|\d\.\de-1[4-7]) at 21 points per piece\.$/,
    );
    expect(await on(page, "path.piece-curve").count()).toBe(3);
    await on(page, ".knot-text").fill("0 0 0 1 2 3 3 3");
    expect(await on(page, "path.piece-curve").count()).toBe(3);
    await on(page, ".knot-text").fill("0 0 0 1 1 1 1 2 2 2");
    expect(await on(page, ".knot-message").innerText()).toMatch(/occurs 4 times/);
    await page.context().close();
  });

  it("links the Wrap-Up's items to where the deck goes further", async () => {
    const { page } = await open(url("Wrap-Up"));
    await on(page, "a", { hasText: "The Knot Insertion" }).click();
    expect(await onScreen(page)).toMatchObject({ title: "The Knot Insertion", slide: SLIDE["The Knot Insertion"] });
    await page.context().close();
  });
});
