import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import type { Page } from "playwright-core";
import { describe, expect, inject, it } from "vitest";
import { deckUrl, onScreen, SHOTS, SLIDE, url, useBrowser } from "./harness.js";

const { open } = useBrowser();
const axeSource = readFileSync(createRequire(import.meta.url).resolve("axe-core/axe.min.js"), "utf8");
const KV = SLIDE["Knot Vector"];

const overview = (page: Page) => page.locator("dialog.overview");
const isOpen = (page: Page) => overview(page).evaluate((d) => (d as HTMLDialogElement).open);
const tile = (page: Page, n: number) => page.locator(`.overview-tile[data-slide="${n}"]`);
/** The slide of the tile that has the focus, or "filter", or null. */
const focused = (page: Page) =>
  page.evaluate(() => {
    const a = document.activeElement as HTMLElement | null;
    if (a?.id === "contents-filter") return "filter";
    return a?.closest(".overview-tile") ? Number(a.dataset.slide) : null;
  });
const marked = (page: Page) =>
  page.locator(".overview-tile.marked").evaluateAll((ts) => ts.map((t) => Number((t as HTMLElement).dataset.slide)));
const shownTitles = (page: Page) => page.locator(".overview-tile:not([hidden]) > button").allInnerTexts();
/** How many tiles a row of the grid holds, as laid out. */
const columns = (page: Page) =>
  page
    .locator(".overview-tile")
    .evaluateAll((ts) => ts.filter((t) => (t as HTMLElement).offsetTop === (ts[0] as HTMLElement).offsetTop).length);

/** The stage's box on the page and its scale (stage pixels to CSS pixels). */
async function stageBox(page: Page) {
  const box = (await page.locator(".stage").boundingBox())!;
  return { ...box, scale: box.width / 1280 };
}
/** A point given in stage pixels, on the page. */
async function at(page: Page, x: number, y: number): Promise<[number, number]> {
  const s = await stageBox(page);
  return [s.x + x * s.scale, s.y + y * s.scale];
}
/** Draws a stroke through points given in stage pixels. */
async function draw(page: Page, points: [number, number][]): Promise<void> {
  const [first, ...rest] = points;
  await page.mouse.move(...(await at(page, ...first!)));
  await page.mouse.down();
  for (const p of rest) await page.mouse.move(...(await at(page, ...p)), { steps: 6 });
  await page.mouse.up();
}
const strokes = (page: Page) =>
  page
    .locator(".ink .ink-strokes path")
    .evaluateAll((ps) => ps.map((p) => ({ d: p.getAttribute("d") ?? "", colour: p.getAttribute("stroke") })));
/** Where the laser dot is, in stage pixels, or null when it is not shown. */
const laserAt = (page: Page) =>
  page.locator(".ink .ink-laser").evaluate((g) => {
    if (g.getAttribute("display") === "none") return null;
    const m = /translate\(([-\d.]+) ([-\d.]+)\)/.exec(g.getAttribute("transform") ?? "");
    return m === null ? null : [Math.round(Number(m[1])), Math.round(Number(m[2]))];
  });
/** The centre of the i-th control point of the slide on screen, in stage pixels. */
async function handle(page: Page, i: number): Promise<[number, number]> {
  const s = await stageBox(page);
  const box = (await page.locator("section.slide:not([hidden]) circle.handle").nth(i).boundingBox())!;
  return [(box.x + box.width / 2 - s.x) / s.scale, (box.y + box.height / 2 - s.y) / s.scale];
}
/** The start of a stroke's path. */
const start = (d: string) => /^M([-\d.]+) ([-\d.]+)/.exec(d)!.slice(1, 3).map(Number);
/** The slide's control points (to check that the pen and laser do not move them). */
const handles = (page: Page) =>
  page
    .locator("section.slide:not([hidden]) circle.handle")
    .evaluateAll((cs) => cs.map((c) => `${c.getAttribute("cx")},${c.getAttribute("cy")}`));

describe("the overview (O or Esc)", () => {
  it("shows every slide as a live thumbnail, marks the one on screen, moves with arrows, goes with Enter", async () => {
    const { page, errors } = await open(url("Knot Vector", "/2?knots=0,0,0,1,1,1&degree=3"));
    await page.keyboard.press("o");
    await expect.poll(() => isOpen(page)).toBe(true);
    const total = await page.locator(".overview-tile").count();
    expect(total).toBe(Object.keys(SLIDE).length);

    // The slide on screen is marked by more than colour: a label, a thick frame, aria-current.
    expect(await page.locator(".overview-tile[data-current]").count()).toBe(1);
    expect(await tile(page, KV).locator("> button").getAttribute("aria-current")).toBe("page");
    expect(await tile(page, KV).evaluate((t) => getComputedStyle(t, "::before").content)).toMatch(/Now showing/);
    const frame = (n: number) =>
      tile(page, n)
        .locator(".overview-thumb")
        .evaluate((t) => parseFloat(getComputedStyle(t).borderTopWidth));
    expect(await frame(KV)).toBeGreaterThanOrEqual(3 * (await frame(1)));

    // Live thumbnails: the slide itself, with the edits made on it, at its last step; out of reach
    // of the focus and screen readers, the tile named by the title alone.
    const thumb = tile(page, KV).locator(".overview-thumb");
    await expect.poll(() => thumb.getAttribute("data-built")).toBe("true");
    expect(await thumb.locator("svg.figure").first().getAttribute("aria-label")).toMatch(/\[0, 0, 0, 1, 1, 1\]/);
    expect(await thumb.locator(".later").count()).toBe(0);
    expect(await thumb.getAttribute("aria-hidden")).toBe("true");
    expect(await thumb.evaluate((t) => (t as HTMLElement).inert)).toBe(true);
    expect(
      await thumb
        .locator("input")
        .first()
        .evaluate((input) => {
          (input as HTMLInputElement).focus();
          return document.activeElement === input;
        }),
    ).toBe(false);
    expect(await overview(page).getByRole("button", { name: "Knot Vector", exact: true }).count()).toBe(1);
    expect(await page.locator("section.slide").count()).toBeLessThan(total);
    await expect.poll(() => page.locator(".overview-thumb[data-built=true]").count()).toBeGreaterThanOrEqual(12);
    await page.waitForFunction(() => document.documentElement.dataset.animating !== "true");
    await page.screenshot({ path: `${SHOTS}/overview.png` });

    // The keys: the filter has the focus and the slide on screen is marked; arrows move the mark.
    expect(await focused(page)).toBe("filter");
    expect(await marked(page)).toEqual([KV]);
    const cols = await columns(page);
    expect(cols).toBeGreaterThan(1);
    await page.keyboard.press("ArrowRight");
    expect(await focused(page)).toBe(KV + 1);
    expect(await marked(page)).toEqual([KV + 1]);
    await page.keyboard.press("ArrowDown");
    expect(await focused(page)).toBe(KV + 1 + cols);
    await page.keyboard.press("ArrowUp");
    await page.keyboard.press("ArrowLeft");
    await page.keyboard.press("ArrowLeft");
    expect(await focused(page)).toBe(KV - 1);
    await page.keyboard.press("Home");
    expect(await focused(page)).toBe(1);
    await page.keyboard.press("ArrowLeft");
    expect(await focused(page)).toBe(1);
    await page.keyboard.press("End");
    expect(await focused(page)).toBe(total);
    for (let k = 0; k < 3; k++) await page.keyboard.press("ArrowLeft");
    await page.keyboard.press("Enter");
    await expect.poll(() => isOpen(page)).toBe(false);
    expect(await onScreen(page)).toMatchObject({ slide: total - 3, step: 0 });

    // Opened again, it marks the new slide, and Esc closes it.
    await page.keyboard.press("Escape");
    await expect.poll(() => isOpen(page)).toBe(true);
    expect(await marked(page)).toEqual([total - 3]);
    expect(await tile(page, total - 3).getAttribute("data-current")).not.toBeNull();
    expect(await tile(page, KV).getAttribute("data-current")).toBeNull();
    await page.keyboard.press("Escape");
    await expect.poll(() => isOpen(page)).toBe(false);
    expect(await onScreen(page)).toMatchObject({ slide: total - 3 });
    expect(errors).toEqual([]);
  });

  it("filters the tiles by title as one types (on a tile too), goes to the first match with Enter", async () => {
    const { page, errors } = await open(deckUrl("index.html#/1"));
    await page.keyboard.press("Escape");
    await expect.poll(() => isOpen(page)).toBe(true);
    await page.keyboard.type("knot ");
    expect(await shownTitles(page)).toEqual([
      "Knot Vector",
      "The Knot Insertion",
      "Exercise: Knot Insertion",
      "Basis Functions: any knot vector",
    ]);
    expect(await marked(page)).toEqual([KV]);
    // Left and Right edit the filter's text; Down moves to the tiles, and typing goes on in the filter.
    await page.keyboard.press("ArrowLeft");
    expect(await focused(page)).toBe("filter");
    await page.keyboard.press("ArrowDown");
    expect(await focused(page)).not.toBe("filter");
    await page.keyboard.press("End");
    await page.keyboard.type("v");
    expect(await focused(page)).toBe("filter");
    expect(await page.locator("#contents-filter").inputValue()).toBe("knot v");
    expect(await shownTitles(page)).toEqual(["Knot Vector", "Basis Functions: any knot vector"]);
    expect(await marked(page)).toEqual([KV]);
    await page.keyboard.press("Enter");
    await expect.poll(() => isOpen(page)).toBe(false);
    expect(await onScreen(page)).toMatchObject({ title: "Knot Vector", step: 0 });

    // A filter that matches nothing says so, and Enter goes nowhere.
    await page.locator(".nav-contents").click();
    await expect.poll(() => isOpen(page)).toBe(true);
    expect(await page.locator("#contents-filter").inputValue()).toBe("");
    await page.keyboard.type("zzz");
    expect(await shownTitles(page)).toEqual([]);
    expect(await page.locator(".overview-none").innerText()).toBe('No slide title contains "zzz".');
    await page.keyboard.press("Enter");
    expect(await isOpen(page)).toBe(true);
    // By number, and a click anywhere on a tile (its thumbnail too) goes there.
    const GA = SLIDE["Greville Abscissa"];
    await page.locator("#contents-filter").fill(String(GA));
    expect(await shownTitles(page)).toEqual(["Greville Abscissa"]);
    const picture = (await tile(page, GA).locator(".overview-thumb").boundingBox())!;
    await page.mouse.click(picture.x + picture.width / 2, picture.y + picture.height / 3);
    await expect.poll(() => isOpen(page)).toBe(false);
    expect(await onScreen(page)).toMatchObject({ title: "Greville Abscissa", slide: GA });
    expect(errors).toEqual([]);
  });

  it("heads the slides beyond the lecture with the part's name, a row of its own, hidden while filtering", async () => {
    const { page } = await open(deckUrl("index.html#/1"));
    await page.keyboard.press("Escape");
    await expect.poll(() => isOpen(page)).toBe(true);
    const head = page.locator(".overview-part");
    expect(await head.allInnerTexts()).toEqual(["Beyond the lecture"]);
    // Right before the first slide beyond the lecture, after Wrap-Up, across the whole grid.
    const next = await head.evaluate((h) => (h.nextElementSibling as HTMLElement).dataset.slide);
    expect(Number(next)).toBe(SLIDE["Wrap-Up"] + 1);
    const box = (await head.boundingBox())!;
    const row = await page.locator(".overview-tile").evaluateAll((ts) => {
      const first = ts.filter((t) => (t as HTMLElement).offsetTop === (ts[0] as HTMLElement).offsetTop);
      return { left: first[0]!.getBoundingClientRect().left, right: first.at(-1)!.getBoundingClientRect().right };
    });
    expect(box.x).toBeCloseTo(row.left, 0);
    expect(box.x + box.width).toBeCloseTo(row.right, 0);
    // Not in the titles a filter sees, and gone while one is typed.
    expect(await shownTitles(page)).not.toContain("Beyond the lecture");
    await page.keyboard.type("end");
    expect(await head.isVisible()).toBe(false);
  });
});

describe("the laser (L) and the pen (D)", () => {
  it("points with a red dot that follows the pointer over the slide and leaves no trace", async () => {
    const { page, errors } = await open(url("An Issue", "/4"));
    const before = await handles(page);
    const link = page.url();
    await page.keyboard.press("l");
    expect(await page.locator(".ink").getAttribute("class")).toMatch(/\blaser\b/);
    expect(await page.locator(".ink").evaluate((s) => getComputedStyle(s).cursor)).toBe("none");
    await page.mouse.move(...(await at(page, 300, 200)));
    await expect.poll(() => laserAt(page)).toEqual([300, 200]);
    const [hx, hy] = await handle(page, 1);
    await page.mouse.move(...(await at(page, 640, 400)), { steps: 8 });
    await expect.poll(() => laserAt(page)).toEqual([640, 400]);
    // Over a control point, pressed and dragged: the point stays, nothing is drawn.
    await draw(page, [
      [hx, hy],
      [hx + 80, hy + 40],
    ]);
    expect(await page.locator(".ink .ink-strokes *").count()).toBe(0);
    expect(await page.locator(".ink-laser > *").count()).toBe(3);
    expect(await handles(page)).toEqual(before);
    expect(page.url()).toBe(link);
    // Off the slide, the dot goes.
    const bar = (await page.locator("header.bar").boundingBox())!;
    await page.mouse.move(bar.x + 200, bar.y + bar.height / 2, { steps: 4 });
    await expect.poll(() => laserAt(page)).toBeNull();
    await page.mouse.move(...(await at(page, 500, 300)));
    await expect.poll(() => laserAt(page)).toEqual([500, 300]);
    await page.screenshot({ path: `${SHOTS}/laser.png` });
    // L again, or Esc, turns it off (Esc does not open the overview then).
    await page.keyboard.press("l");
    expect(await laserAt(page)).toBeNull();
    expect(await page.locator(".ink").evaluate((s) => getComputedStyle(s).pointerEvents)).toBe("none");
    await page.keyboard.press("l");
    expect(await page.locator(".ink").evaluate((s) => getComputedStyle(s).pointerEvents)).toBe("auto");
    await page.keyboard.press("Escape");
    expect(await page.locator(".ink").getAttribute("class")).not.toMatch(/\blaser\b/);
    expect(await isOpen(page)).toBe(false);
    // With the laser off, the slide has the pointer again: the point can be dragged.
    await draw(page, [
      [hx, hy],
      [hx + 40, hy - 30],
    ]);
    await expect.poll(() => handles(page)).not.toEqual(before);
    expect(errors).toEqual([]);
  });

  it("draws with the pen in the colour chosen, keeps the drawing per step, and clears it with C", async () => {
    const { page, errors } = await open(url("An Issue", "/1"));
    const before = await handles(page);
    await page.keyboard.press("d");
    const palette = page.locator(".ink-palette");
    expect(await palette.isVisible()).toBe(true);
    expect(await page.locator(".ink").evaluate((s) => getComputedStyle(s).cursor)).toBe("crosshair");
    expect(await palette.getByRole("button", { name: "Red" }).getAttribute("aria-pressed")).toBe("true");
    // The palette is reached with the keyboard: a focused colour is chosen with Enter.
    await palette.getByRole("button", { name: "Blue" }).focus();
    await page.keyboard.press("Enter");
    expect(await palette.getByRole("button", { name: "Blue" }).getAttribute("aria-pressed")).toBe("true");
    expect(await palette.getByRole("button", { name: "Red" }).getAttribute("aria-pressed")).toBe("false");
    const [hx, hy] = await handle(page, 0);
    await draw(page, [
      [hx, hy],
      [hx + 160, hy + 60],
      [hx + 260, hy - 40],
    ]);
    const drawn = await strokes(page);
    expect(drawn).toHaveLength(1);
    expect(drawn[0]!.colour).toBe("#1d4ed8");
    const [x0, y0] = start(drawn[0]!.d);
    expect(Math.abs(x0! - hx)).toBeLessThan(1.5);
    expect(Math.abs(y0! - hy)).toBeLessThan(1.5);
    expect(drawn[0]!.d.split("L").length).toBeGreaterThan(6);
    // The pen has the pointer: the control point under the stroke stayed where it was.
    expect(await handles(page)).toEqual(before);
    await page.locator(".ink-palette").getByRole("button", { name: "Green" }).click();
    await draw(page, [
      [200, 560],
      [520, 600],
    ]);
    expect((await strokes(page)).map((s) => s.colour)).toEqual(["#1d4ed8", "#047857"]);
    await page.screenshot({ path: `${SHOTS}/pen.png` });
    const both = await strokes(page);

    // Another step: its own (empty) drawing; back: the drawing returns.
    await page.keyboard.press("ArrowRight");
    expect(await onScreen(page)).toMatchObject({ slide: 2, step: 2 });
    expect(await strokes(page)).toEqual([]);
    await draw(page, [
      [700, 300],
      [760, 320],
    ]);
    expect(await strokes(page)).toHaveLength(1);
    await page.keyboard.press("ArrowLeft");
    expect(await strokes(page)).toEqual(both);
    await page.keyboard.press("ArrowLeft");
    expect(await strokes(page)).toEqual([]);
    await page.keyboard.press("ArrowRight");
    expect(await strokes(page)).toEqual(both);

    // C clears this step's drawing only, and it stays cleared.
    await page.keyboard.press("c");
    expect(await strokes(page)).toEqual([]);
    await expect.poll(() => page.locator(".announcer").innerText()).toBe("Drawing cleared.");
    await page.keyboard.press("ArrowRight");
    expect(await strokes(page)).toHaveLength(1);
    await page.keyboard.press("ArrowLeft");
    expect(await strokes(page)).toEqual([]);

    // D puts the pen away (the drawings stay), and Esc does too.
    await page.keyboard.press("ArrowRight");
    await page.keyboard.press("d");
    expect(await palette.isVisible()).toBe(false);
    expect(await page.locator(".ink").evaluate((s) => getComputedStyle(s).pointerEvents)).toBe("none");
    expect(await strokes(page)).toHaveLength(1);
    await page.keyboard.press("d");
    expect(await palette.isVisible()).toBe(true);
    await page.keyboard.press("Escape");
    expect(await palette.isVisible()).toBe(false);
    expect(await isOpen(page)).toBe(false);
    expect(errors).toEqual([]);
  });

  it("mirrors the pen and the laser to another window of the deck", async () => {
    const a = await open(url("An Issue", "/1"));
    const b = await a.page.context().newPage();
    const bErrors: string[] = [];
    b.on("pageerror", (e) => bErrors.push(String(e)));
    await b.goto(url("An Issue", "/1"));
    await b.waitForSelector("[data-ready=true]", { state: "attached" });

    await a.page.keyboard.press("d");
    await draw(a.page, [
      [300, 300],
      [500, 360],
      [640, 280],
    ]);
    const drawn = await strokes(a.page);
    expect(drawn).toHaveLength(1);
    await expect.poll(() => strokes(b)).toEqual(drawn);
    // Only the window that draws shows the palette.
    expect(await b.locator(".ink-palette").isVisible()).toBe(false);
    await b.screenshot({ path: `${SHOTS}/pen-mirrored.png` });

    // A window opened later gets the drawings made so far.
    const c = await a.page.context().newPage();
    await c.goto(url("An Issue", "/1"));
    await c.waitForSelector("[data-ready=true]", { state: "attached" });
    await expect.poll(() => strokes(c)).toEqual(drawn);
    await c.close();

    // Kept per step in the other window too.
    await b.keyboard.press("ArrowRight");
    await expect.poll(() => strokes(b)).toEqual([]);
    await b.keyboard.press("ArrowLeft");
    await expect.poll(() => strokes(b)).toEqual(drawn);
    await expect.poll(async () => (await onScreen(a.page)).step).toBe(1);

    // The laser, where it points and when it leaves.
    await a.page.keyboard.press("l");
    await a.page.mouse.move(...(await at(a.page, 420, 250)));
    await expect.poll(() => laserAt(b)).toEqual([420, 250]);
    await a.page.mouse.move(...(await at(a.page, 900, 500)), { steps: 5 });
    await expect.poll(() => laserAt(b)).toEqual([900, 500]);
    expect(await b.locator(".ink .ink-strokes path").count()).toBe(1);
    await a.page.keyboard.press("Escape");
    await expect.poll(() => laserAt(b)).toBeNull();

    // C in one window clears the other.
    await a.page.keyboard.press("c");
    await expect.poll(() => strokes(b)).toEqual([]);
    expect(a.errors).toEqual([]);
    expect(bErrors).toEqual([]);
  });
});

describe("the overview, the pen and the laser, for everyone", () => {
  /** axe-core's serious and critical violations inside `selector`. */
  async function axe(page: Page, selector: string): Promise<string[]> {
    return page.evaluate(async (sel) => {
      type Result = { violations: { id: string; impact: string | null; nodes: { target: string[] }[] }[] };
      const run = (window as unknown as { axe: { run(c: unknown, o: unknown): Promise<Result> } }).axe;
      const result = await run.run({ include: [[sel]] }, { resultTypes: ["violations"] });
      return result.violations
        .filter((v) => v.impact === "serious" || v.impact === "critical")
        .map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(" ")).join(", ")}`);
    }, selector);
  }

  it("has no serious or critical axe-core violation in the overview or the pen's palette", async () => {
    const { page } = await open(url("Knot Vector", "/2"));
    await page.addScriptTag({ content: axeSource });
    await page.keyboard.press("o");
    await expect.poll(() => page.locator(".overview-thumb[data-built=true]").count()).toBeGreaterThanOrEqual(12);
    expect(await axe(page, "dialog.overview")).toEqual([]);
    await page.keyboard.press("Escape");
    await page.keyboard.press("d");
    expect(await axe(page, ".ink-palette")).toEqual([]);
  });

  it("runs under the strict Content-Security-Policy with no violation", async () => {
    const { page, errors } = await open(`${inject("deckOrigin")}/csp/index.html#/2/1`);
    await page.evaluate(() => {
      const seen: string[] = [];
      (window as unknown as { violations: string[] }).violations = seen;
      document.addEventListener("securitypolicyviolation", (e) => seen.push(`${e.violatedDirective} ${e.blockedURI}`));
    });
    await page.keyboard.press("o");
    await expect.poll(() => page.locator(".overview-thumb[data-built=true]").count()).toBeGreaterThanOrEqual(12);
    await page.keyboard.press("Escape");
    await page.keyboard.press("d");
    await draw(page, [
      [300, 300],
      [500, 400],
    ]);
    expect(await strokes(page)).toHaveLength(1);
    await page.keyboard.press("l");
    await page.mouse.move(...(await at(page, 600, 300)));
    await expect.poll(() => laserAt(page)).toEqual([600, 300]);
    expect(await page.evaluate(() => (window as unknown as { violations: string[] }).violations)).toEqual([]);
    expect(errors).toEqual([]);
  });
});
