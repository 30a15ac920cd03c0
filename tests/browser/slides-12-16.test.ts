import { describe, expect, it } from "vitest";
import { drag, on, readText, url, useBrowser } from "./harness.js";

const { open } = useBrowser();

describe("Greville Abscissa and the de Casteljau procedure", () => {
  it("puts ξᵢ = i/n under the Bernstein polynomials of the chosen degree", async () => {
    const { page, errors } = await open(url("Greville Abscissa", "/3"));
    expect(await on(page, "path.basis").count()).toBe(4);
    await on(page, ".t-slider input").fill("4");
    expect(await on(page, "path.basis").count()).toBe(5);
    expect(await on(page, ".caption").first().innerText()).toMatch(/are \{0, 1\/4, 1\/2, 3\/4, 1\}: exactly i\/n/);
    await expect.poll(() => page.url()).toMatch(/\?n=4$/);
    expect(errors).toEqual([]);
    await page.context().close();
    const bad = await open(url("Greville Abscissa", "/1?n=9"));
    expect(await bad.page.locator(".toast").innerText()).toMatch(/must be a whole number from 1 to 6/);
    await bad.page.context().close();
  });

  it("builds de Casteljau's levels from the kernel and ends in f(t) after n(n+1)/2 interpolations", async () => {
    const { page } = await open(url("The de Casteljau procedure", "/3"));
    expect(await on(page, ".eval-status").innerText()).toBe(
      "Level 3: one point, f(2/5) = (2.820, 2.702), after 6 interpolations.",
    );
    expect(await on(page, "g.level").count()).toBe(3);
    await on(page, ".t-slider input").fill("0.5");
    expect(await on(page, ".eval-status").innerText()).toMatch(/^Level 3: one point, f\(1\/2\) = /);
    await page.goto(url("The de Casteljau procedure", "/1?t=5"));
    await expect.poll(() => page.locator(".toast").innerText()).toMatch(/must be a number from 0 to 1/);
    // The refused parameter leaves the address; what is on screen stays.
    await expect.poll(() => page.url()).toMatch(/#\/14\/1\?t=0.5$/);
    await page.context().close();
  });

  it("shows, on Re-Cap, which control point belongs to a basis function pointed at", async () => {
    const { page } = await open(url("Re-Cap"));
    await on(page, "path.basis").nth(2).dispatchEvent("mouseenter");
    expect(await on(page, "circle.handle.focus").count()).toBe(1);
    expect(await on(page, "circle.handle").nth(2).getAttribute("class")).toMatch(/focus/);
    await page.context().close();
  });
});

describe("The General Case and The Control Polygon", () => {
  it("drops each average of D knots onto the line, and reads a typed knot vector", async () => {
    const { page, errors } = await open(url("The General Case", "/3"));
    expect(await on(page, "g.window").count()).toBe(5);
    expect(await readText(on(page, "p").filter({ hasText: "Thus" }))).toBe(
      "Thus Gr = \\{0, \\tfrac{2}{3}, 2, \\tfrac{10}{3}, 4\\}.",
    );
    await on(page, ".knot-example", { hasText: /^S$/ }).click();
    expect(await on(page, "g.window").count()).toBe(4);
    expect(await on(page, ".xi-label").allTextContents()).toEqual(["ξ₁=0", "ξ₂=1/3", "ξ₃=2/3", "ξ₄=1"]);
    await on(page, ".knot-text").fill("0 0 0 1 1");
    expect(await on(page, ".knot-message").innerText()).toMatch(/^The last knot \(1\) occurs twice/);
    expect(await on(page, "g.window").count()).toBe(4);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("drags control values over Gr, and the same points as a plane curve", async () => {
    const { page } = await open(url("The Control Polygon", "/3"));
    const label = () => on(page, ".column-figure svg.figure").first().getAttribute("aria-label");
    const before = await label();
    await drag(page, "circle.handle", 2, 0, -50);
    expect(await label()).not.toBe(before);
    await on(page, "button", { hasText: "Plane curve / function" }).click();
    const plane = on(page, ".column-figure svg.figure").nth(1);
    expect(await plane.isVisible()).toBe(true);
    await drag(page, "circle.handle:visible", 1, 40, 0);
    expect(await plane.getAttribute("aria-label")).toMatch(
      /^The same knot vector O with 5 control points in the plane/,
    );
    await expect.poll(() => page.url()).toMatch(/plane=/);
    await page.context().close();
  });
});
