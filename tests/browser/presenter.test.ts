/**
 * The presenter view and the two screens, in Chromium: two pages of one browser context (the
 * audience's window on the projector, the presenter's on the laptop), which follow each other
 * over a BroadcastChannel.
 */
import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { slides } from "../../src/slides/index.js";
import { deckUrl, drag, on, onScreen, readText, SHOTS, SLIDE, useBrowser, type Opened } from "./harness.js";

const { open } = useBrowser();
const axeSource = readFileSync(createRequire(import.meta.url).resolve("axe-core/axe.min.js"), "utf8");

const POINT = '[aria-roledescription="draggable point"]';
const READY = ".deck[data-ready=true]";

/** The names of the visible slide's points, which say where each is: "... at (1.80, 0.40)". */
const points = (page: Page) => on(page, POINT).evaluateAll((els) => els.map((e) => e.getAttribute("aria-label")));
const where = async (page: Page) => {
  const { slide, step } = await onScreen(page);
  return `${slide}/${step}`;
};
const hashOf = (page: Page) => new URL(page.url()).hash;

/** The audience's window at `hash`, then the presenter's opened beside it (or at `presenterHash`). */
async function twoWindows(hash: string, presenterHash = hash): Promise<{ audience: Opened; presenter: Opened }> {
  const audience = await open(deckUrl(`index.html${hash}`));
  const page = await audience.page.context().newPage();
  const errors: string[] = [];
  page.on("console", (m) => {
    if (m.type() === "error") errors.push(m.text());
  });
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(deckUrl(`index.html?presenter${presenterHash}`));
  await page.waitForSelector(READY, { state: "attached" });
  return { audience, presenter: { page, errors } };
}

/** What the next-step preview shows: its slide and step. */
const preview = (page: Page) =>
  page
    .locator(".presenter-next-stage")
    .evaluate((d) => `${(d as HTMLElement).dataset.slide}/${(d as HTMLElement).dataset.step}`);

describe("the presenter view and the audience's window", () => {
  it("moves the audience with the presenter's keys, a clicker's included, and with a drag and its link", async () => {
    const issue = SLIDE["An Issue"];
    const { audience, presenter } = await twoWindows(`#/${issue}/3`);
    const [a, p] = [audience.page, presenter.page];
    expect(await where(p)).toBe(`${issue}/3`);
    for (const [key, expected] of [
      ["PageDown", `${issue}/4`],
      ["PageUp", `${issue}/3`],
      ["ArrowRight", `${issue}/4`],
      ["Space", `${issue + 1}/0`],
      ["ArrowLeft", `${issue}/4`],
    ] as const) {
      await p.keyboard.press(key);
      expect(await where(p)).toBe(expected);
      await expect.poll(() => where(a)).toBe(expected);
    }
    await expect.poll(() => hashOf(a)).toBe(`#/${issue}/4`);
    // A point dragged on the presenter's slide moves on the audience's, and both links keep it.
    const before = await points(a);
    await drag(p, POINT, 2, 30, -50);
    await expect.poll(() => hashOf(p)).toMatch(/\?p=.*&moved=1$/);
    const moved = await points(p);
    expect(moved).not.toEqual(before);
    await expect.poll(() => points(a)).toEqual(moved);
    await expect.poll(() => hashOf(a)).toBe(hashOf(p));
    expect(audience.errors).toEqual([]);
    expect(presenter.errors).toEqual([]);
  });

  it("moves the presenter with the audience's keys and drags, and shows the next step with the edits", async () => {
    const issue = SLIDE["An Issue"];
    const { audience, presenter } = await twoWindows(`#/${issue}/3`);
    const [a, p] = [audience.page, presenter.page];
    await expect.poll(() => preview(p)).toBe(`${issue}/4`);
    await expect.poll(() => p.locator("#presenter-next-title").innerText()).toMatch(/^Next: step 4 of \d+, /);
    await a.keyboard.press("ArrowRight");
    await expect.poll(() => where(p)).toBe(`${issue}/4`);
    // At a slide's last step the next is the next slide.
    await expect.poll(() => preview(p)).toBe(`${issue + 1}/0`);
    await expect
      .poll(() => p.locator("#presenter-next-title").innerText())
      .toBe(`Next: slide ${issue + 1}, ${slides[issue]!.title}`);
    await a.keyboard.press("ArrowLeft");
    await expect.poll(() => where(p)).toBe(`${issue}/3`);
    await drag(a, POINT, 1, -40, 40);
    await expect.poll(() => hashOf(a)).toMatch(/\?p=.*&moved=1$/);
    const moved = await points(a);
    await expect.poll(() => points(p)).toEqual(moved);
    await expect.poll(() => hashOf(p)).toBe(hashOf(a));
    // The preview shows the next step of the edited slide: the same points.
    await expect.poll(() => preview(p)).toBe(`${issue}/4`);
    await expect
      .poll(() =>
        p
          .locator(`.presenter-next-stage .slide:not([hidden]) ${POINT}`)
          .evaluateAll((els) => els.map((e) => e.getAttribute("aria-label"))),
      )
      .toEqual(moved);
    // The preview never takes the keys: they still move the deck.
    await p.keyboard.press("PageDown");
    await expect.poll(() => where(a)).toBe(`${issue}/4`);
    expect(await p.evaluate(() => document.activeElement?.closest(".presenter-next") ?? null)).toBe(null);
    await p.screenshot({ path: `${SHOTS}/presenter-view.png` });
    expect(audience.errors).toEqual([]);
    expect(presenter.errors).toEqual([]);
  });

  it("joins where the audience is when opened later, with ?presenter alone", async () => {
    const kv = SLIDE["Knot Vector"];
    const { audience, presenter } = await twoWindows(`#/${kv}/2`, "");
    await expect.poll(() => where(presenter.page)).toBe(`${kv}/2`);
    await expect.poll(() => hashOf(presenter.page)).toBe(`#/${kv}/2`);
    expect(await where(audience.page)).toBe(`${kv}/2`);
  });

  it("shows every slide's notes, paragraph by paragraph, with their formulas", async () => {
    const { audience, presenter } = await twoWindows("#/1");
    const p = presenter.page;
    for (const [i, slide] of slides.entries()) {
      if (i > 0) await p.keyboard.press("PageDown");
      // Stepping through the slide: the notes are the slide's own at every step.
      for (let step = 0; step <= slide.steps.length; step++) {
        if (step > 0) await p.keyboard.press("PageDown");
        expect(await where(p)).toBe(`${i + 1}/${step}`);
        expect(await p.locator("#presenter-notes-title").innerText()).toBe(`Notes: slide ${i + 1}, ${slide.title}`);
      }
      const expected = slide.notes
        .split(/\n\s*\n/)
        .map((par) =>
          par
            .replace(/\$([^$]+)\$/g, "$1")
            .replace(/\s+/g, " ")
            .trim(),
        )
        .filter((par) => par !== "");
      expect(expected.length, `slide ${i + 1} has notes`).toBeGreaterThan(0);
      const shown = await p.locator(".presenter-notes-text p").all();
      expect(await Promise.all(shown.map((par) => readText(par)))).toEqual(expected);
      if (slide.notes.includes("$")) expect(await p.locator(".presenter-notes-text .katex").count()).toBeGreaterThan(0);
    }
    await expect.poll(() => where(audience.page)).toBe(`${slides.length}/${slides.at(-1)!.steps.length}`);
    expect(await p.locator("#presenter-next-title").innerText()).toBe("Next: nothing, this is the end");
    expect(await p.locator(".presenter-end").isVisible()).toBe(true);
    expect(presenter.errors).toEqual([]);
  });

  it("times the lecture: elapsed time with pause and reset, and the clock", async () => {
    const { page, errors } = await open(deckUrl("index.html?presenter#/3"));
    const clock = page.context().clock;
    await clock.install({ time: new Date(2025, 2, 4, 10, 14, 0) });
    await page.reload();
    await page.waitForSelector(READY, { state: "attached" });
    // The fake clock stands still from here: time passes only as the test says.
    await clock.pauseAt(new Date(2025, 2, 4, 10, 15, 0));
    const elapsed = page.locator(".presenter-elapsed");
    const seconds = async () => {
      const parts = (await elapsed.innerText()).split(":").map(Number);
      return parts.reduce((total, n) => total * 60 + n, 0);
    };
    await expect.poll(() => page.locator(".presenter-clock").innerText()).toMatch(/^10:15/);
    const start = await seconds();
    await clock.runFor(65_000);
    await expect.poll(seconds).toBe(start + 65);
    await expect.poll(() => page.locator(".presenter-clock").innerText()).toMatch(/^10:16/);
    const pause = page.locator(".presenter-pause");
    await pause.click();
    expect(await pause.getAttribute("aria-pressed")).toBe("true");
    expect(await pause.innerText()).toBe("Resume");
    await clock.runFor(30_000);
    expect(await seconds()).toBe(start + 65);
    await pause.click();
    expect(await pause.innerText()).toBe("Pause");
    await clock.runFor(10_000);
    await expect.poll(seconds).toBe(start + 75);
    await page.locator(".presenter-reset").click();
    expect(await elapsed.innerText()).toBe("0:00");
    await clock.runFor(3_000);
    await expect.poll(() => elapsed.innerText()).toBe("0:03");
    // An hour on, hours are shown.
    await clock.fastForward(3_600_000);
    await expect.poll(() => elapsed.innerText()).toBe("1:00:03");
    expect(errors).toEqual([]);
  });

  it("blacks both screens with B or . and whitens them with W; any key or a click brings the slide back", async () => {
    const { audience, presenter } = await twoWindows("#/4/1");
    const [a, p] = [audience.page, presenter.page];
    /** What covers the middle of the audience's screen: the blackout, or the slide. */
    const covered = (page: Page) =>
      page.evaluate(() => {
        const el = document.elementFromPoint(innerWidth / 2, innerHeight / 2);
        return el?.closest(".blackout") instanceof HTMLElement
          ? el.closest<HTMLElement>(".blackout")!.dataset.mode
          : null;
      });
    await p.keyboard.press("b");
    await expect.poll(() => covered(a)).toBe("black");
    expect(await a.evaluate(() => getComputedStyle(document.querySelector(".blackout")!).backgroundColor)).toBe(
      "rgb(0, 0, 0)",
    );
    await expect.poll(() => p.locator(".presenter-blank").innerText()).toMatch(/black/);
    expect(await p.locator(".presenter-current .blackout").isVisible()).toBe(true);
    await a.screenshot({ path: `${SHOTS}/presenter-blackout-audience.png` });
    await p.screenshot({ path: `${SHOTS}/presenter-blackout-presenter.png` });
    // A key on the audience's window brings the slide back in both, and does nothing else.
    await a.keyboard.press("ArrowRight");
    await expect.poll(() => covered(a)).toBe(null);
    await expect.poll(() => p.locator(".presenter-current .blackout").isVisible()).toBe(false);
    expect(await where(a)).toBe("4/1");
    expect(await where(p)).toBe("4/1");
    // W on the audience's window: white on both; a click on the presenter's slide brings it back.
    await a.keyboard.press("w");
    await expect.poll(() => covered(a)).toBe("white");
    await expect.poll(() => p.locator(".presenter-current .blackout").getAttribute("data-mode")).toBe("white");
    await p.locator(".presenter-current .blackout").click();
    await expect.poll(() => covered(a)).toBe(null);
    // A clicker's "blank" key (.) and then its "next" (Page Down): back, and no step taken.
    await p.keyboard.press(".");
    await expect.poll(() => covered(a)).toBe("black");
    await p.keyboard.press("PageDown");
    await expect.poll(() => covered(a)).toBe(null);
    expect(await p.locator(".presenter-current .blackout").isVisible()).toBe(false);
    expect(await where(p)).toBe("4/1");
    // Then the next Page Down steps, on both.
    await p.keyboard.press("PageDown");
    await expect.poll(() => where(a)).toBe("4/2");
    expect(audience.errors).toEqual([]);
    expect(presenter.errors).toEqual([]);
  });

  it("has no serious or critical axe-core violation in the presenter view, blank or not", async () => {
    const { page } = await open(deckUrl(`index.html?presenter#/${SLIDE["An Issue"]}/3`));
    await page.addScriptTag({ content: axeSource });
    const violations = () =>
      page.evaluate(async () => {
        type Found = { violations: { id: string; impact: string | null; nodes: { target: string[] }[] }[] };
        const axe = (window as unknown as { axe: { run(c: unknown, o: unknown): Promise<Found> } }).axe;
        const result = await axe.run(document, { resultTypes: ["violations"] });
        return result.violations
          .filter((v) => v.impact === "serious" || v.impact === "critical")
          .map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(" ")).join(", ")}`);
      });
    expect(await violations()).toEqual([]);
    await page.keyboard.press("b");
    await page.locator(".presenter-current .blackout").waitFor();
    expect(await violations()).toEqual([]);
  });

  it("opens the presenter view with S where the deck is, once; says so when pop-ups are blocked", async () => {
    const kv = SLIDE["Knot Vector"];
    const { page, errors } = await open(deckUrl(`index.html#/${kv}/1`));
    const context = page.context();
    const [popup] = await Promise.all([context.waitForEvent("page"), page.keyboard.press("s")]);
    await popup.waitForURL(/\?presenter#\/\d+\/1$/);
    await popup.waitForSelector(READY, { state: "attached" });
    expect(await where(popup)).toBe(`${kv}/1`);
    expect(await popup.title()).toMatch(/^Presenter view/);
    expect(await popup.locator(".presenter-notes-text p").count()).toBeGreaterThan(0);
    // S again brings the same window forward: the two follow each other, and no third opens.
    await page.keyboard.press("s");
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => where(popup)).toBe(`${kv}/2`);
    expect(context.pages()).toHaveLength(2);
    // In the presenter's window, S says what it is.
    await popup.keyboard.press("s");
    await expect.poll(() => popup.locator(".toast").innerText()).toMatch(/presenter view/);
    // A browser that blocks the pop-up: the toast says so, with the address to open.
    await popup.close();
    await page.evaluate(() => (window.open = () => null));
    await page.keyboard.press("s");
    const toast = page.locator(".toast");
    await expect.poll(() => toast.innerText()).toMatch(/blocked the presenter window/);
    expect(await toast.innerText()).toContain(deckUrl(`index.html?presenter#/${kv}/2`));
    expect(errors).toEqual([]);
  });
});
