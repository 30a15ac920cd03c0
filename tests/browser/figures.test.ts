import { describe, expect, it } from "vitest";
import { deckUrl, onScreen, SHOTS, SLIDE, useBrowser } from "./harness.js";

const KV = SLIDE["Knot Vector"];

const { open } = useBrowser();

describe("the knot-vector editor", () => {
  it("refuses bad input with a message in plain words and keeps the last valid figure", async () => {
    const { page, errors } = await open(deckUrl(`index.html#/${KV}/3`));
    const figure = page.locator("section.slide:not([hidden]) .column-figure svg.figure");
    const before = await figure.getAttribute("aria-label");
    expect(before).toMatch(/\[0, 0, 0, 2, 4, 4, 4\], degree 3, length 7: .* 5 control points/);
    const text = page.locator("section.slide:not([hidden]) .knot-text");
    await text.fill("0 0 0 2 4 4");
    const message = page.locator("section.slide:not([hidden]) .knot-message");
    expect(await message.innerText()).toBe(
      "The last knot (4) occurs twice; a degree-3 knot vector ends with it exactly 3 times. The figures still show [0, 0, 0, 2, 4, 4, 4], degree 3.",
    );
    expect(await text.getAttribute("aria-invalid")).toBe("true");
    expect(await figure.getAttribute("aria-label")).toBe(before);
    await text.fill("0 0 0 two 4 4 4");
    expect(await message.innerText()).toMatch(/^Entry 4 \("two"\) is not a number\./);
    await text.fill("[0,0,0,3,1,4,4,4]");
    expect(await message.innerText()).toMatch(/Knot 5 \(1\) is smaller than knot 4 \(3\); knots must never decrease\./);
    expect(await figure.getAttribute("aria-label")).toBe(before);
    await page.screenshot({ path: `${SHOTS}/knot-editor-refused.png` });
    // Keys typed into the field do not drive the deck.
    await text.press("ArrowLeft");
    await text.press("n");
    expect(await onScreen(page)).toMatchObject({ slide: KV, step: 3 });
    // A valid vector redraws, and the link carries it.
    await text.fill("0, 0, 0, 1, 2, 2, 4, 4, 4");
    expect(await message.innerText()).toBe("");
    expect(await figure.getAttribute("aria-label")).toMatch(/length 9: .* 7 control points/);
    expect(await page.locator("section.slide:not([hidden]) .meaning").innerText()).toMatch(
      /m − D \+ 1 = 9 − 3 \+ 1 = 7/,
    );
    await expect
      .poll(() => decodeURIComponent(page.url()))
      .toMatch(new RegExp(`#/${KV}/3\\?knots=0,0,0,1,2,2,4,4,4&degree=3$`));
    await page.reload();
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    expect(
      await page.locator("section.slide:not([hidden]) .column-figure svg.figure").getAttribute("aria-label"),
    ).toMatch(/length 9/);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("shows the checker's verdict on the lecture's printed example D", async () => {
    const { page } = await open(deckUrl(`index.html#/${KV}/4`));
    await page.locator("section.slide:not([hidden]) .knot-example", { hasText: "D (as printed)" }).click();
    expect(await page.locator("section.slide:not([hidden]) .knot-message").innerText()).toMatch(
      /^The last knot \(4\) occurs twice/,
    );
    expect(await page.locator("section.slide:not([hidden]) .examples-table").innerText()).toMatch(
      /D\s+\[0,0,0,1,2,2,3,4,4\]\s+9\s+The last knot \(4\) occurs twice/,
    );
    await page.locator("section.slide:not([hidden]) .knot-example", { hasText: /^B$/ }).click();
    const meaning = await page
      .locator("section.slide:not([hidden]) .meaning dd")
      .nth(3)
      .evaluate((el) =>
        el.querySelector(".katex-mathml")
          ? [...el.childNodes]
              .map((n) =>
                n instanceof Element ? (n.querySelector("annotation")?.textContent ?? n.textContent) : n.textContent,
              )
              .join("")
          : el.textContent,
      );
    expect(meaning).toBe("1: defect 1, so C^{2}; 2: defect 2, so C^{1}");
    await page.context().close();
  });

  it("refuses a knot vector in a link with a message, and shows the lecture's own", async () => {
    const { page } = await open(deckUrl(`index.html#/${KV}/0?knots=0,0,1,1&degree=3`));
    expect(await page.locator(".toast").innerText()).toMatch(
      /The knot vector in this link was refused: The first knot \(0\) occurs twice/,
    );
    expect(
      await page.locator("section.slide:not([hidden]) .column-figure svg.figure").getAttribute("aria-label"),
    ).toMatch(/\[0, 0, 0, 2, 4, 4, 4\]/);
    await page.context().close();
  });
});

describe("dragging control points", () => {
  it("moves a point with the pointer, and the curve with it, on the title slide", async () => {
    const { page, errors } = await open(deckUrl("index.html#/1"));
    const handle = page.locator("section.slide:not([hidden]) circle.handle").nth(3);
    const curve = page.locator("section.slide:not([hidden]) path.curve").first();
    const before = await curve.getAttribute("d");
    const box = (await handle.boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + 40, box.y + 60, { steps: 5 });
    await page.mouse.up();
    expect(await curve.getAttribute("d")).not.toBe(before);
    expect(await handle.getAttribute("aria-label")).not.toBe("control point 4 at (4.0, 3.3)");
    await expect.poll(() => page.url()).toMatch(/#\/1\?p=/);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("moves a focused point with the arrow keys, Shift for big moves, without leaving the slide", async () => {
    const { page } = await open(deckUrl("index.html#/1"));
    const handle = page.locator("section.slide:not([hidden]) circle.handle").nth(0);
    await handle.focus();
    expect(await handle.getAttribute("aria-label")).toBe("control point 1 at (0.4, 1.2)");
    await page.keyboard.press("ArrowRight");
    expect(await handle.getAttribute("aria-label")).toBe("control point 1 at (0.5, 1.2)");
    await page.keyboard.press("Shift+ArrowUp");
    expect(await handle.getAttribute("aria-label")).toBe("control point 1 at (0.5, 1.6)");
    expect(await onScreen(page)).toMatchObject({ slide: 1 });
    await page.context().close();
  });

  it("counts de Casteljau's interpolations on An Issue as points are added", async () => {
    const { page } = await open(deckUrl("index.html#/2/2"));
    const caption = page.locator("section.slide:not([hidden]) .caption").first();
    expect(await caption.innerText()).toBe(
      "11 control points, degree n = 10: de Casteljau takes n(n+1)/2 = 55 interpolations per point, 11,055 for the 201 points drawn.",
    );
    await page.locator("section.slide:not([hidden]) button", { hasText: "Add point" }).click();
    expect(await caption.innerText()).toMatch(/^12 control points, degree n = 11: .* = 66 interpolations/);
    await page.locator("section.slide:not([hidden]) button", { hasText: "Remove point" }).click();
    await page.locator("section.slide:not([hidden]) button", { hasText: "Remove point" }).click();
    expect(await caption.innerText()).toMatch(/^10 control points, degree n = 9: .* = 45 interpolations/);
    expect(await page.locator("section.slide:not([hidden]) circle.handle").count()).toBe(10);
    await page.locator("section.slide:not([hidden]) button", { hasText: "Reset" }).click();
    expect(await caption.innerText()).toMatch(/= 55 interpolations/);
    await page.context().close();
  });

  it("shows on An Issue that dragging one point moves the whole curve", async () => {
    const { page } = await open(deckUrl("index.html#/2/4"));
    const pull = page.locator("section.slide:not([hidden]) .caption").nth(1);
    expect(await pull.innerText()).toMatch(
      /^Control point 6 pulls on 199 of the 201 points drawn \(its basis function is positive there\); 199 moved by more than 10⁻¹²\./,
    );
    const handle = page.locator("section.slide:not([hidden]) circle.handle").nth(2);
    const box = (await handle.boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + 10, box.y - 80, { steps: 4 });
    await page.mouse.up();
    expect(await pull.innerText()).toMatch(
      /^Control point 3 pulls on 199 of the 201 points drawn .*; 1\d\d moved by more than 10⁻¹²\./,
    );
    await page.screenshot({ path: `${SHOTS}/an-issue-dragged.png` });
    await page.context().close();
  });
});
