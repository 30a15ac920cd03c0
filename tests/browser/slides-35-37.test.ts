import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { formatFraction } from "../../src/figures/fraction.js";
import { decoupleSurface, evaluateSurface, surfaceDimension, type Surface } from "../../src/kernel/index.js";
import { SURFACE_KNOTS, SURFACE_NET, coordinate, surfaceOf } from "../../src/lecture/index.js";
import { slides } from "../../src/slides/index.js";
import { deckUrl, on, onScreen, useBrowser, visibleMarkup } from "./harness.js";

const { open } = useBrowser();

/** The address of a slide by its title, wherever the deck has it now. */
const at = (title: string, rest = "") => {
  const n = slides.findIndex((s) => s.title === title) + 1;
  expect(n, title).toBeGreaterThan(0);
  return deckUrl(`index.html#/${n}${rest}`);
};
const linked = (page: Page) => new URLSearchParams(page.url().split("?")[1] ?? "");
const readNet = (text: string) => text.split(";").map((p) => p.split(",").map(Number));
const surface: Surface = surfaceOf(SURFACE_NET);
const caption = (page: Page) => on(page, ".caption").allInnerTexts();
const point = (v: readonly number[]) => `(${v.map(coordinate).join(", ")})`;

/** How many quadrilaterals of the surface the figure draws. */
async function quadCount(page: Page): Promise<number> {
  return on(page, ".layer-surface .quad-fill").count();
}

describe("Tensor-Product Surfaces", () => {
  it("draws the bicubic surface over the net in a few hundred paths, its corners the net's corners", async () => {
    const { page, errors } = await open(at("Tensor-Product Surfaces", "/3"));
    expect(await on(page, "[aria-roledescription='draggable point']").count()).toBe(25);
    expect(await quadCount(page)).toBe(144);
    expect(await on(page, "svg.figure path").count()).toBeLessThan(400);
    const first = evaluateSurface(surface, 0, 0);
    const last = evaluateSurface(surface, 4, 4);
    expect(first).toEqual([...SURFACE_NET[0]!]);
    expect(await caption(page)).toContain(
      `S(0, 0) = ${point(first)} is p₁₁ and S(4, 4) = ${point(last)} is p₅₅. View turned −35°, tilted 35°.`,
    );
    expect(await on(page, ".point-label").allTextContents()).toEqual(["p₁₁", "p₅₅"]);
    expect(errors).toEqual([]);
  });

  it("shows the curves in u, then in v, before the surface", async () => {
    const { page } = await open(at("Tensor-Product Surfaces", "/1"));
    // One curve in u per isoline value of v: the knots 0, 2, 4 and the midpoints 1, 3.
    expect(await on(page, "path.iso-u").count()).toBe(5);
    expect(await on(page, "path.iso-v").count()).toBe(0);
    expect(await quadCount(page)).toBe(0);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, "path.iso-v").count()).toBe(5);
  });

  it("turns the view when the background is dragged or its arrow keys pressed, and keeps it in the link", async () => {
    const { page } = await open(at("Tensor-Product Surfaces", "/3"));
    const before = await on(page, ".quad-fill").first().getAttribute("d");
    const box = (await on(page, ".turn-surface").boundingBox())!;
    await page.mouse.move(box.x + 20, box.y + 20);
    await page.mouse.down();
    await page.mouse.move(box.x + 120, box.y + 20, { steps: 5 });
    await page.mouse.up();
    await expect.poll(() => linked(page).get("turn")).not.toBeNull();
    const turn = Number(linked(page).get("turn"));
    expect(turn).toBeGreaterThan(-35);
    expect(await on(page, ".quad-fill").first().getAttribute("d")).not.toBe(before);
    await on(page, ".turn-surface").focus();
    await page.keyboard.press("ArrowLeft");
    await expect.poll(() => Number(linked(page).get("turn"))).toBe(turn - 5);
    await page.keyboard.press("ArrowDown");
    await expect.poll(() => Number(linked(page).get("tilt"))).toBe(30);
    // Still on this slide: the arrow keys turned the view, not the slides.
    expect(page.url()).toContain(at("Tensor-Product Surfaces", "/3").split("#")[1]);
  });

  it("drags a point in the plane of the screen, and with Shift or Page Up in height only", async () => {
    const { page } = await open(at("Tensor-Product Surfaces", "/3"));
    const handle = on(page, "[aria-roledescription='draggable point']").nth(12);
    expect(await handle.getAttribute("aria-label")).toBe("p₃₃ at (2.00, 2.00, 3.00)");
    const box = (await handle.boundingBox())!;
    const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + 40, y, { steps: 4 });
    await page.mouse.up();
    await expect.poll(() => linked(page).get("net")).not.toBeNull();
    const moved = readNet(linked(page).get("net")!)[12]!;
    // A move to the right on screen: along the screen's right, which is level, so the height stays.
    expect(moved[2]).toBe(3);
    expect(moved[0]).not.toBe(2);
    const box2 = (await handle.boundingBox())!;
    const [x2, y2] = [box2.x + box2.width / 2, box2.y + box2.height / 2];
    await page.keyboard.down("Shift");
    await page.mouse.move(x2, y2);
    await page.mouse.down();
    await page.mouse.move(x2 + 30, y2 - 40, { steps: 4 });
    await page.mouse.up();
    await page.keyboard.up("Shift");
    await expect.poll(() => readNet(linked(page).get("net")!)[12]![2]).toBeGreaterThan(3);
    const lifted = readNet(linked(page).get("net")!)[12]!;
    expect(lifted.slice(0, 2)).toEqual(moved.slice(0, 2));
    await handle.focus();
    await page.keyboard.press("PageUp");
    await expect.poll(() => readNet(linked(page).get("net")!)[12]![2]).toBeGreaterThan(lifted[2]!);
    expect(readNet(linked(page).get("net")!)[12]!.slice(0, 2)).toEqual(moved.slice(0, 2));
  });

  it("opens a link with a net and a view as it was left, and refuses a bad net in words", async () => {
    const net = SURFACE_NET.map((p, k) => (k === 0 ? [p[0], p[1], 2] : p));
    const text = net.map((p) => p.join(",")).join(";");
    const { page } = await open(at("Tensor-Product Surfaces", `/3?net=${text}&turn=10&tilt=60`));
    expect(await on(page, "[aria-roledescription='draggable point']").first().getAttribute("aria-label")).toBe(
      "p₁₁ at (0.00, 0.00, 2.00)",
    );
    expect((await caption(page)).join(" ")).toContain("View turned 10°, tilted 60°.");
    await page.context().close();
    const bad = await open(at("Tensor-Product Surfaces", "/3?net=1,2;3"));
    await expect.poll(() => bad.page.locator(".toast").innerText()).toMatch(/The control net in this link/);
  });
});

describe("Surfaces: Curves of Curves", () => {
  it("evaluates each row at u, then the column of their points at v, to the surface's own value", async () => {
    const { page, errors } = await open(at("Surfaces: Curves of Curves", "/1"));
    expect(await on(page, "path.row-curve").count()).toBe(5);
    expect(await on(page, ".mark .row-value").count()).toBe(5);
    expect(await on(page, "path.column-curve").count()).toBe(0);
    expect((await caption(page)).join(" ")).toContain("Each of the 5 rows: 3 insertions of u = 6/5");
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, "path.column-curve").count()).toBe(1);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, ".mark .surface-value").count()).toBe(1);
    const value = evaluateSurface(surface, 1.2, 2.5);
    expect((await caption(page)).join(" ")).toContain(
      `3 insertions of v = 5/2: S(6/5, 5/2) = ${point(value)}, the same as evaluating the surface directly.`,
    );
    expect(errors).toEqual([]);
  });

  it("moves u with its slider, keeps it in the link and plays the steps again", async () => {
    const { page } = await open(at("Surfaces: Curves of Curves", "/3"));
    const slider = on(page, ".t-slider input").first();
    await slider.fill("2");
    await expect.poll(() => linked(page).get("u")).toBe("2");
    await page.waitForFunction(() => document.documentElement.dataset.animating !== "true");
    await expect
      .poll(async () => (await caption(page)).join(" "))
      .toContain(`S(2, 5/2) = ${point(evaluateSurface(surface, 2, 2.5))}`);
    expect(formatFraction(2.5)).toBe("5/2");
  });
});

describe("Surfaces: Decoupling and Dimension", () => {
  it("inserts in u, then in v, reads off the Bezier patches, and counts the dimension as a product", async () => {
    const { page, errors } = await open(at("Surfaces: Decoupling and Dimension", "/0"));
    const d = decoupleSurface(surface);
    expect(await on(page, "[aria-roledescription='draggable point']").count()).toBe(25);
    await page.keyboard.press("ArrowRight");
    // The net the kernel made: 5 rows of 7, not draggable; the new points hollow.
    await expect.poll(() => on(page, ".mark .net-point").count()).toBe(d.halfway.points.flat().length);
    expect(d.halfway.points.flat()).toHaveLength(35);
    expect(await on(page, "[aria-roledescription='draggable point']").count()).toBe(0);
    // In each row, p₁, p₂, p₄ and p₅ stay; the 3 points around the knot 2 are new.
    const original = new Set(SURFACE_NET.map((p) => p.join(",")));
    const made = d.halfway.points.flat().filter((p) => !original.has(p.join(",")));
    expect(made).toHaveLength(15);
    expect(await on(page, ".mark .net-point.new-point").count()).toBe(made.length);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, ".mark .net-point").count()).toBe(49);
    await page.keyboard.press("ArrowRight");
    expect(d.patches).toHaveLength(4);
    await expect.poll(() => on(page, ".quad.patch-odd").count()).toBe(72);
    expect(await on(page, "path.patch-boundary").count()).toBe(2);
    await page.keyboard.press("ArrowRight");
    const dims = surfaceDimension(SURFACE_KNOTS.knots, 3, SURFACE_KNOTS.knots, 3);
    expect(dims).toEqual({ u: 5, v: 5, total: 25 });
    await expect
      .poll(async () => (await caption(page)).join(" "))
      .toContain("dim = 5 · 5 = 25 for O in u and in v; the decoupled net has 7 · 7 = 49");
    const formulas = await on(page, "annotation").allTextContents();
    expect(formulas).toContain("\\dim = 5 \\cdot 5 = 25");
    expect(errors).toEqual([]);
  });
});

describe("the three surface slides, from links and by stepping", () => {
  const titles = ["Tensor-Product Surfaces", "Surfaces: Curves of Curves", "Surfaces: Decoupling and Dimension"];

  it("open every step from a deep link exactly as stepping there shows it, and tweens end as jumps do", async () => {
    for (const title of titles) {
      const n = slides.findIndex((s) => s.title === title) + 1;
      const steps = slides[n - 1]!.steps.length;
      const stepping = await open(at(title, "/0"));
      const moving = await open(at(title, "/0"), { motion: true });
      const linked = await open(at(title, "/0"));
      for (let step = 0; step <= steps; step++) {
        await linked.page.goto(at(title, `/${step}`));
        await linked.page.reload();
        await linked.page.waitForSelector("[data-ready=true]", { state: "attached" });
        expect(await onScreen(linked.page)).toEqual({ title, slide: n, step });
        expect(await visibleMarkup(linked.page), `${title} ${step}`).toBe(await visibleMarkup(stepping.page));
        if (step < steps) {
          await stepping.page.keyboard.press("ArrowRight");
          await moving.page.keyboard.press("ArrowRight");
        }
      }
      expect(await visibleMarkup(moving.page), `${title}, tweened`).toBe(await visibleMarkup(stepping.page));
      expect([...stepping.errors, ...moving.errors, ...linked.errors]).toEqual([]);
      for (const o of [stepping, moving, linked]) await o.page.context().close();
    }
  });
});
