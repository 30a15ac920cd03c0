import { describe, expect, it } from "vitest";
import { deckUrl, drag, on, SLIDE, useBrowser } from "./harness.js";

const { open } = useBrowser();

describe("Piece-wise Polynomials and its picture", () => {
  it("keeps f and f′ continuous at α₂ while the control values are dragged; f″ jumps", async () => {
    const { page, errors } = await open(deckUrl(`index.html#/${SLIDE["Piece-wise Polynomials: the picture"]}/4`));
    const rows = async () => (await on(page, ".limits tbody tr").allInnerTexts()).map((r) => r.split("\t").pop());
    expect(await rows()).toEqual(["equal", "equal", "jumps by -25.200"]);
    expect(await on(page, ".caption").first().innerText()).toBe(
      "So f is C¹ at α₂ and no more: its knot appears 2 times (defect 2), leaving C¹.",
    );
    await drag(page, "circle.handle", 2, 0, -50);
    const after = await rows();
    expect(after.slice(0, 2)).toEqual(["equal", "equal"]);
    expect(after[2]).not.toBe("jumps by -25.200");
    await expect.poll(() => page.url()).toMatch(/\?v=/);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("colours each of the three pieces and follows a dragged value", async () => {
    const { page } = await open(deckUrl(`index.html#/${SLIDE["Piece-wise Polynomials"]}/2`));
    expect(await on(page, "path.piece").count()).toBe(3);
    const strokes = await on(page, "path.piece").evaluateAll((ps) => ps.map((p) => p.getAttribute("stroke")));
    expect(new Set(strokes).size).toBe(3);
    const before = await on(page, "path.piece").nth(1).getAttribute("d");
    await drag(page, "circle.handle", 3, 0, 40);
    expect(await on(page, "path.piece").nth(1).getAttribute("d")).not.toBe(before);
    await page.context().close();
  });
});

describe("Defect", () => {
  const n = SLIDE.Defect;
  it("forces derivatives 0 to D − d to agree, for each defect d chosen", async () => {
    const { page, errors } = await open(deckUrl(`index.html#/${n}/3`));
    const forced = () => on(page, ".limits tbody tr.forced").count();
    expect(await forced()).toBe(3);
    for (const [d, count] of [
      [0, 4],
      [2, 2],
      [3, 1],
    ] as const) {
      await on(page, `.defect-controls input[value="${d}"]`).check();
      expect(await forced()).toBe(count);
      const rows = await on(page, ".limits tbody tr.forced").allInnerTexts();
      for (const r of rows) {
        const [, left, right] = r.split("\t");
        expect(left).toBe(right);
      }
    }
    await expect.poll(() => page.url()).toMatch(/\?d=3$/);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("lets the free coefficients of p₂ be dragged while the forced ones follow p₁", async () => {
    const { page } = await open(deckUrl(`index.html#/${n}/4`));
    const cells = async () => (await on(page, ".limits tbody tr").allInnerTexts()).map((r) => r.split("\t"));
    const before = await cells();
    await drag(page, "circle.handle", 4, 0, -60);
    const after = await cells();
    expect(after.slice(0, 3)).toEqual(before.slice(0, 3));
    expect(after[3]![2]).not.toBe(before[3]![2]);
    expect(after[3]![1]).toBe(before[3]![1]);
    // A point of p₁ does not move.
    const fixed = await on(page, "circle.handle").nth(1).getAttribute("cy");
    await drag(page, "circle.handle", 1, 0, 50);
    expect(await on(page, "circle.handle").nth(1).getAttribute("cy")).toBe(fixed);
    await page.context().close();
  });

  it("shows p₁ = p₂ for the answer, and refuses a defect in a link that is not 0 to 3", async () => {
    const answer = await open(deckUrl(`index.html#/${n}/2`));
    expect(await on(answer.page, "path.piece").count()).toBe(1);
    expect(await on(answer.page, "svg.figure").getAttribute("aria-label")).toBe(
      "Defect 0 at α₂ = 1: p₁ and p₂ are one cubic on [0, 2].",
    );
    await answer.page.context().close();
    const bad = await open(deckUrl(`index.html#/${n}/3?d=7`));
    expect(await bad.page.locator(".toast").innerText()).toMatch(
      /The defect in this link \("7"\) must be 0, 1, 2 or 3/,
    );
    expect(await on(bad.page, ".defect-controls input:checked").getAttribute("value")).toBe("1");
    await bad.page.context().close();
  });
});

describe("Free Dimensions", () => {
  it("counts D + 1 + d₂ + … from the kernel, and replays the count for a new knot vector", async () => {
    const { page, errors } = await open(deckUrl(`index.html#/${SLIDE["Free Dimensions"]}/3`));
    const sum = on(page, ".count-sum");
    expect(await sum.innerText()).toBe("Here: 4 + 1 + 2 = 7, which is m − D + 1 = 9 − 3 + 1 = 7.");
    expect(await on(page, "g.piece-box text.total").allTextContents()).toEqual(["= 4", "= 5", "= 7"]);
    await on(page, ".knot-text").fill("0 0 1 1 2 3 3 4 4");
    await on(page, ".knot-degree").fill("2");
    expect(await sum.innerText()).toBe("Here: 3 + 2 + 1 + 2 = 8, which is m − D + 1 = 9 − 2 + 1 = 8.");
    await on(page, ".knot-text").fill("0 0 1 1 1 2 2");
    expect(await on(page, ".knot-message").innerText()).toMatch(
      /^Knot 3 \(1\) occurs 3 times; a degree-2 knot vector allows at most 2\./,
    );
    expect(await sum.innerText()).toBe("Here: 3 + 2 + 1 + 2 = 8, which is m − D + 1 = 9 − 2 + 1 = 8.");
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
