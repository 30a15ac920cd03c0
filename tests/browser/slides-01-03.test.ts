import { describe, expect, it } from "vitest";
import { deckUrl, drag, on, onScreen, SHOTS, SLIDE, useBrowser } from "./harness.js";

const { open } = useBrowser();

describe("Option 2", () => {
  const n = SLIDE["Option 2"];
  it("says which continuity holds at each junction; dragging a neighbour breaks C¹, the button restores it", async () => {
    const { page, errors } = await open(deckUrl(`index.html#/${n}/3`));
    const status = on(page, ".junction-status li");
    expect(await status.evaluateAll((li) => li.map((l) => l.getAttribute("data-continuity")))).toEqual(["C1", "C0"]);
    expect(await status.first().innerText()).toBe("At p2: C¹: the tangents agree (2.40, -3.60) and (2.40, -3.60)");
    expect(await on(page, "line.tangent").count()).toBe(4);
    await drag(page, "circle.handle", 4, 30, -40);
    expect(await status.first().getAttribute("data-continuity")).toBe("C0");
    await expect.poll(() => page.url()).toMatch(/\?p=/);
    await on(page, "button").filter({ hasText: "Make C¹ at p3" }).click();
    await on(page, "button").filter({ hasText: "Make C¹ at p2" }).click();
    expect(await status.evaluateAll((li) => li.map((l) => l.getAttribute("data-continuity")))).toEqual(["C1", "C1"]);
    await page.screenshot({ path: `${SHOTS}/option-2-made-c1.png` });
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("refuses points in a link that it cannot read", async () => {
    const { page } = await open(deckUrl(`index.html#/${n}/3?p=1,2;3`));
    expect(await page.locator(".toast").innerText()).toMatch(/could not be read \(10 pairs x,y\)/);
    expect(await on(page, ".junction-status li").first().getAttribute("data-continuity")).toBe("C1");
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
