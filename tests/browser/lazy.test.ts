/**
 * What loads when (issue 11): the title slide comes with the page alone, KaTeX and the other slides'
 * code after its first paint; a slide reached before its code or KaTeX is there is built and
 * typeset in place, and the deck says it is ready only once what is on screen is complete.
 */
import { pathToFileURL } from "node:url";
import { describe, expect, inject, it } from "vitest";
import type { Page } from "playwright-core";
import { slides } from "../../src/slides/index.js";
import { deckUrl, on, readText, SLIDE, url, useBrowser } from "./harness.js";

const { open } = useBrowser();

/** Formulas on the visible slide: typeset (KaTeX's markup) and still waiting for KaTeX. */
async function formulas(page: Page): Promise<{ typeset: number; waiting: number }> {
  return { typeset: await on(page, ".katex").count(), waiting: await on(page, ".tex-pending").count() };
}

/** In the page: the moment the deck first says it is ready, and what it had asked for by then. */
function recordReady(): void {
  const w = window as unknown as { __readyAt?: number };
  new MutationObserver((_m, o) => {
    if (document.querySelector("#app[data-ready=true]") === null) return;
    w.__readyAt = performance.now();
    o.disconnect();
  }).observe(document, { subtree: true, attributes: true, attributeFilter: ["data-ready"] });
}

const loadedBeforeReady = (page: Page): Promise<string[]> =>
  page.evaluate(() => {
    const at = (window as unknown as { __readyAt: number }).__readyAt;
    return performance
      .getEntriesByType("resource")
      .filter((r) => r.startTime <= at)
      .map((r) => new URL(r.name).pathname.replace(/.*\//, ""));
  });

describe("loading what a slide needs, when it needs it", () => {
  it("shows the title slide with no KaTeX and no other slide's code, loads them after its first paint", async () => {
    const { page, errors } = await open(deckUrl("index.html?probe#/1"), { ready: "body" });
    await page.addInitScript(recordReady);
    await page.goto(url("B-Splines"));
    await page.waitForSelector("#app[data-ready=true]", { state: "attached" });
    await page.waitForFunction(() => (window as unknown as { __readyAt?: number }).__readyAt !== undefined);
    const before = await loadedBeforeReady(page);
    // The page's own script and stylesheet, and the body font: no formula engine, no other slide (and the
    // script that runs before the first paint: vite.config.ts, firstPaint).
    expect(before.filter((f) => f.endsWith(".js") && !f.startsWith("first-paint-"))).toHaveLength(1);
    expect(before.filter((f) => /katex/i.test(f) && !/^KaTeX_Main-/.test(f))).toEqual([]);
    const src = await page.evaluate(() => document.querySelector<HTMLScriptElement>("script[type=module]")!.src);
    const code = await page.evaluate((s) => fetch(s).then((r) => r.text()), src);
    // What that script holds: the title slide (its notes), not KaTeX, not the other slides.
    const opening = (s: { notes: string }) => s.notes.trim().slice(0, 30);
    expect(code).toContain(opening(slides[0]!));
    expect(code).not.toContain("KaTeX parse error");
    expect(
      slides
        .slice(1)
        .filter((s) => code.includes(opening(s)))
        .map((s) => s.title),
    ).toEqual([]);
    expect(await on(page, "svg.figure").count()).toBeGreaterThan(0);
    // After the first paint, the rest arrives unasked; the next slide then shows typeset at once.
    await page.waitForSelector("#app[data-preloaded=true]", { state: "attached" });
    const after = await page.evaluate(() =>
      performance.getEntriesByType("resource").map((r) => new URL(r.name).pathname.replace(/.*\//, "")),
    );
    expect(after.some((f) => /^katexModule-.*\.js$/.test(f))).toBe(true);
    await page.keyboard.press("ArrowRight");
    expect(await page.locator("#app").getAttribute("data-ready")).toBe("true");
    expect(await formulas(page)).toMatchObject({ waiting: 0 });
    expect((await formulas(page)).typeset).toBeGreaterThan(0);
    expect(errors).toEqual([]);
  });

  it("builds and typesets a slide reached before its code and KaTeX are there, and says ready only then", async () => {
    const { page, errors } = await open(deckUrl("index.html?probe#/1"), { ready: "body" });
    // Hold every script but the page's own (and the one before its first paint) until the test lets them through.
    const entry = await page.evaluate(() => document.querySelector<HTMLScriptElement>("script[type=module]")!.src);
    let release!: () => void;
    const released = new Promise<void>((r) => (release = r));
    await page.route(/\/assets\/.+\.(js|css)$/, async (route) => {
      const held =
        route.request().url() !== entry && !/\/(index-[^/]*\.css|first-paint-[^/]*\.js)$/.test(route.request().url());
      if (held) await released;
      await route.continue();
    });
    await page.goto(url("B-Splines"));
    await page.waitForSelector("#app[data-ready=true]", { state: "attached" });
    await page.keyboard.press("ArrowRight");
    await page.waitForFunction(() => document.querySelector("#app")?.getAttribute("data-slide") === "2");
    // The slide's title is there at once; its body waits, and the deck says it is not ready.
    expect(await on(page, "h2").innerText()).toBe("An Issue");
    expect(await page.locator("#app").getAttribute("data-ready")).toBe("false");
    expect(await on(page, "svg.figure").count()).toBe(0);
    release();
    await page.waitForSelector("#app[data-ready=true]", { state: "attached" });
    expect(await on(page, "svg.figure").count()).toBeGreaterThan(0);
    const f = await formulas(page);
    expect(f.waiting).toBe(0);
    expect(f.typeset).toBeGreaterThan(0);
    // Its steps work as on a slide built at once.
    await page.keyboard.press("ArrowRight");
    expect(await page.locator("#app").getAttribute("data-step")).toBe("1");
    expect(errors).toEqual([]);
  });

  it("opens a deep link to a slide with formulas typeset when it says ready", async () => {
    const { page, errors } = await open(url("The Knot Insertion", "/1"), { ready: "#app[data-ready=true]" });
    const f = await formulas(page);
    expect(f.waiting).toBe(0);
    expect(f.typeset).toBeGreaterThan(3);
    expect(await readText(on(page, ".formulas").first())).toContain("A = [");
    expect(errors).toEqual([]);
  });

  it("prints every formula typeset, on the slides and in the notes", async () => {
    for (const form of ["", "=notes"]) {
      const { page, errors } = await open(deckUrl(`index.html?print${form}`));
      expect(await page.locator("#print .tex-pending").count()).toBe(0);
      expect(await page.locator("#print .katex").count()).toBeGreaterThan(100);
      expect(errors).toEqual([]);
      await page.context().close();
    }
  });

  it("typesets the formulas of the single HTML file, opened from disk", async () => {
    const file = pathToFileURL(inject("singleFile")).href;
    const { page, errors } = await open(`${file}#/${SLIDE["The Knot Insertion"]}/1`, {
      ready: "#app[data-ready=true]",
    });
    expect((await formulas(page)).waiting).toBe(0);
    expect((await formulas(page)).typeset).toBeGreaterThan(3);
    expect(errors).toEqual([]);
  });
});
