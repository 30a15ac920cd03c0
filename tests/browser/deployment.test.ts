import { describe, expect, inject, it } from "vitest";
import { deckShape, SLIDE, useBrowser } from "./harness.js";

const { open } = useBrowser();
const origin = () => inject("deckOrigin");

describe("deployed under a strict Content-Security-Policy", () => {
  it("shows every slide at its last step, formulas and fonts included, with no violation", async () => {
    const { page, errors } = await open(`${origin()}/csp/index.html#/1`);
    await page.evaluate(() => {
      const seen: string[] = [];
      (window as unknown as { violations: string[] }).violations = seen;
      document.addEventListener("securitypolicyviolation", (e) => seen.push(`${e.violatedDirective} ${e.blockedURI}`));
    });
    const shape = await deckShape(page);
    for (const [i, slide] of shape.entries()) {
      await page.evaluate(([s, k]) => (location.hash = `#/${s}/${k}`), [i + 1, slide.steps]);
      await expect.poll(() => page.locator(".deck").getAttribute("data-slide")).toBe(String(i + 1));
    }
    await page.evaluate(() => document.fonts.ready);
    const violations = await page.evaluate(() => (window as unknown as { violations: string[] }).violations);
    expect(violations).toEqual([]);
    expect(await page.evaluate(() => document.fonts.check("24px KaTeX_Main"))).toBe(true);
    // A formula is laid out by KaTeX's stylesheet (its struts have height) and set in its font.
    await page.evaluate((s) => (location.hash = `#/${s}/1`), SLIDE["The Knot Insertion"]);
    const formula = page.locator("section.slide:not([hidden]) .katex-html").first();
    expect((await formula.boundingBox())!.height).toBeGreaterThan(10);
    expect(errors).toEqual([]);
  });
});

describe("embedded in an iframe sandboxed without allow-same-origin", () => {
  it("runs as the single-file build", async () => {
    const { page, errors } = await open(`${inject("hostOrigin")}/embed-example.html`, { ready: "#log" });
    await page.evaluate((src) => {
      const frame = document.createElement("iframe");
      frame.id = "sandboxed";
      frame.setAttribute("sandbox", "allow-scripts");
      frame.style.cssText = "width: 960px; height: 560px";
      frame.src = src;
      document.body.prepend(frame);
    }, `${origin()}/single/index.html?embed#/8/2`);
    const inside = page.frameLocator("#sandboxed");
    await expect.poll(() => inside.locator("section.slide:not([hidden]) h2").innerText()).toBe("Knot Vector");
    await inside.locator("section.slide:not([hidden]) h2").click();
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => inside.locator(".deck").getAttribute("data-step")).toBe("3");
    expect(errors).toEqual([]);
  });
});
