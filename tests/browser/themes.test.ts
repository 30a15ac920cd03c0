/**
 * The themes (light, dark, high contrast, the system's; forced colours) and the back-row zoom, in
 * Chromium: the contrast of every colour and of everything visible on a few representative
 * slides, measured from computed colours (contrast.ts); the key, the bar's View dialog, the
 * address's ?theme=, what is kept across slides, reloads and windows.
 */
import { writeFileSync } from "node:fs";
import { resolve } from "node:path";
import type { Page } from "playwright-core";
import { describe, expect, inject, it } from "vitest";
import { contrastProbe, DECOR, seenOnScreen, summary, variableProbe, type Seen } from "./contrast.js";
import { deckShape, deckUrl, on, onScreen, SHOTS, SLIDE, url, useBrowser } from "./harness.js";

const { open } = useBrowser();

const THEMES = ["light", "dark", "contrast"] as const;
/** The colours of marks (at least 3:1 against --bg) and of text (at least 4.5:1). */
const MARK_COLOURS = [
  "c-blue",
  "c-orange",
  "c-green",
  "c-purple",
  "c-sky",
  "c-vermillion",
  "c-yellow",
  "c-fixed",
  "line",
];
const TEXT_COLOURS = ["fg", "muted", "accent", "t-green", "t-vermillion", "t-purple", "error"];
/** Every colour themes.css sets, to compare a theme chosen with the same theme followed from the system. */
const ALL_COLOURS = [...MARK_COLOURS, ...TEXT_COLOURS, "bg", "bar-bg", "bar-fg", "field-bg", "field-fg", "toast-bg"];
const REPRESENTATIVE = [
  "An Issue",
  "Pictorially, a larger example",
  "The Knot Insertion",
  "Pictorially",
  "Basis Functions",
  "Decoupling",
] as const;

const theme = (page: Page) => page.evaluate(() => document.documentElement.dataset.theme ?? null);
const variable = (page: Page, name: string) =>
  page.evaluate((n) => getComputedStyle(document.documentElement).getPropertyValue(n).trim(), `--${name}`);
/** The value of every colour of ALL_COLOURS on the root element. */
const colours = async (page: Page): Promise<Record<string, string>> =>
  Object.fromEntries(await Promise.all(ALL_COLOURS.map(async (n) => [n, await variable(page, n)] as const)));
const background = (page: Page) => page.evaluate(() => getComputedStyle(document.documentElement).backgroundColor);
const go = async (page: Page, slide: number, step: number) => {
  await page.evaluate((h) => (location.hash = h), `#/${slide}/${step}`);
  await page.waitForFunction(
    ([s, k]) => {
      const deck = document.querySelector<HTMLElement>(".deck");
      return deck?.dataset.slide === String(s) && deck.dataset.step === String(k);
    },
    [slide, step],
  );
  await page.waitForFunction(() => document.documentElement.dataset.animating !== "true");
};
const below = (seen: readonly Seen[]) =>
  seen
    .filter((s) => s.ratio < (s.kind === "mark" ? 3 : 4.5))
    .map((s) => `${s.what}: ${s.ratio} (${s.colour} on ${s.background})`);

describe("the themes' colours", () => {
  it("give every figure colour 3:1 and every text colour 4.5:1 against the background, in each theme", async () => {
    for (const t of THEMES) {
      const { page } = await open(deckUrl(`index.html?theme=${t}#/1`));
      expect(await theme(page)).toBe(t);
      const vars = await page.evaluate(variableProbe, [...MARK_COLOURS, ...TEXT_COLOURS]);
      const low = vars.filter((v) => v.ratio < (MARK_COLOURS.includes(v.name) ? 3 : 4.5));
      expect(low, t).toEqual([]);
      await page.context().close();
    }
  });

  it("has 3:1 for every visible mark and 4.5:1 for every visible text on the representative slides", async () => {
    const figures: Record<string, { marks: number; text: number; probes: number }> = {};
    const failures: string[] = [];
    for (const t of THEMES) {
      const { page } = await open(deckUrl(`index.html?theme=${t}#/1`));
      const shape = await deckShape(page);
      let all: Seen[] = [];
      let probes = 0;
      for (const title of REPRESENTATIVE) {
        const n = SLIDE[title];
        for (let step = 0; step <= shape[n - 1]!.steps; step++) {
          await go(page, n, step);
          const seen = await seenOnScreen(page);
          probes++;
          all = all.concat(seen);
          failures.push(...[...new Set(below(seen))].map((b) => `${t} ${n}/${step} ${b}`));
        }
      }
      expect(all.filter((s) => s.kind === "mark").length).toBeGreaterThan(100);
      figures[t] = { ...summary(all), probes };
      await page.context().close();
    }
    // The figures for the record (the lead's note): the lowest contrast of a mark and of a text, per theme.
    writeFileSync(resolve(SHOTS, "../contrast-themes.json"), JSON.stringify({ figures, failures }, null, 2));
    expect(failures).toEqual([]);
  }, 240_000);

  it("keeps the bar, the dialogs, the fields and a message readable in each theme", async () => {
    for (const t of THEMES) {
      const { page } = await open(deckUrl(`index.html?theme=${t}#/99`));
      // #/99 is no slide: the message says so.
      await expect.poll(() => page.locator(".toast").isVisible()).toBe(true);
      const seen: Seen[] = await page.evaluate(contrastProbe, { scopes: [".bar", ".toast"], decor: DECOR });
      await page.keyboard.press("?");
      await expect.poll(() => page.locator(".help-dialog").isVisible()).toBe(true);
      seen.push(...(await page.evaluate(contrastProbe, { scopes: [".help-dialog"], decor: DECOR })));
      await page.keyboard.press("Escape");
      await page.locator(".nav-view").click();
      await expect.poll(() => page.locator(".view-dialog").isVisible()).toBe(true);
      seen.push(...(await page.evaluate(contrastProbe, { scopes: [".view-dialog"], decor: DECOR })));
      await page.screenshot({ path: resolve(SHOTS, `view-dialog-${t}.png`) });
      await page.keyboard.press("Escape");
      await page.keyboard.press("g");
      await page.locator("#goto-number").fill("12");
      seen.push(...(await page.evaluate(contrastProbe, { scopes: [".goto-dialog"], decor: DECOR })));
      expect(seen.filter((s) => s.what.includes("toast") || s.what.startsWith('"There is no slide')).length).toBe(1);
      expect(seen.some((s) => s.what.startsWith('"Follow the system'))).toBe(true);
      expect(seen.some((s) => s.what.startsWith("field (input#goto-number"))).toBe(true);
      expect(below(seen), t).toEqual([]);
      await page.context().close();
    }
  });
});

describe("choosing a theme", () => {
  it("switches with T and with the bar's View dialog, and keeps the choice across slides and a reload", async () => {
    const { page, errors } = await open(url("The Knot Insertion"));
    expect(await theme(page)).toBe(null);
    const light = await background(page);
    await page.keyboard.press("t");
    expect(await theme(page)).toBe("dark");
    await expect.poll(() => page.locator(".announcer").innerText()).toBe("Theme: Dark.");
    const dark = await background(page);
    expect(dark).not.toBe(light);
    await page.keyboard.press("T");
    expect(await theme(page)).toBe("contrast");
    await page.keyboard.press("t");
    expect(await theme(page)).toBe("light");

    const button = page.locator(".bar .nav-view");
    expect(await button.getAttribute("aria-haspopup")).toBe("dialog");
    await button.click();
    const dialog = page.locator(".view-dialog");
    await expect.poll(() => dialog.isVisible()).toBe(true);
    expect(await dialog.getByRole("radio", { name: "Light" }).isChecked()).toBe(true);
    await dialog.getByRole("radio", { name: "Dark" }).check();
    expect(await theme(page)).toBe("dark");
    expect(await background(page)).toBe(dark);
    await dialog.getByRole("radio", { name: "High contrast" }).check();
    expect(await theme(page)).toBe("contrast");
    await dialog.getByRole("button", { name: "Close" }).click();
    await expect.poll(() => dialog.isVisible()).toBe(false);

    await page.keyboard.press("ArrowRight");
    await page.keyboard.press("PageDown");
    await page.keyboard.press("PageDown");
    await page.keyboard.press("PageDown");
    await page.keyboard.press("PageDown");
    await page.keyboard.press("PageDown");
    await expect.poll(async () => (await onScreen(page)).slide).toBe(SLIDE["The Knot Insertion"] + 1);
    expect(await theme(page)).toBe("contrast");
    await page.reload();
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    expect(await theme(page)).toBe("contrast");
    expect(await variable(page, "bg")).toBe("#fff");

    // Following the system again: no theme of the page's own.
    await page.locator(".bar .nav-view").click();
    await page.locator(".view-dialog").getByRole("radio", { name: "Follow the system" }).check();
    expect(await theme(page)).toBe(null);
    await page.reload();
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    expect(await theme(page)).toBe(null);
    expect(await background(page)).toBe(light);
    expect(errors).toEqual([]);
  });

  it("takes ?theme= from the address without keeping it, and says what a wrong one should be", async () => {
    const { page } = await open(deckUrl("index.html?theme=dark#/2"));
    expect(await theme(page)).toBe("dark");
    expect(await page.evaluate(() => localStorage.length)).toBe(0);
    await page.goto(deckUrl("index.html#/2"));
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    expect(await theme(page)).toBe(null);
    await page.goto(deckUrl("index.html?theme=purple#/2"));
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    expect(await theme(page)).toBe(null);
    await expect
      .poll(() => page.locator(".toast").innerText())
      .toBe('"theme=purple" is no theme: the deck has light, dark, contrast, system.');
  });

  it("follows the system's dark scheme and wish for more contrast when no theme is chosen", async () => {
    const chosen: Record<string, Record<string, string>> = {};
    for (const t of ["dark", "contrast"] as const) {
      const { page } = await open(deckUrl(`index.html?theme=${t}#/${SLIDE["The Knot Insertion"]}`));
      chosen[t] = await colours(page);
      await page.context().close();
    }
    const { page } = await open(deckUrl(`index.html#/${SLIDE["The Knot Insertion"]}`), { colorScheme: "dark" });
    expect(await theme(page)).toBe(null);
    expect(await background(page)).toBe("rgb(21, 23, 28)");
    expect(await colours(page)).toEqual(chosen.dark);
    // T goes on from what is on screen: dark, so high contrast.
    await page.keyboard.press("t");
    expect(await theme(page)).toBe("contrast");
    await page.context().close();

    const more = await open(deckUrl(`index.html#/${SLIDE["The Knot Insertion"]}`), { contrast: "more" });
    expect(await theme(more.page)).toBe(null);
    expect(await colours(more.page)).toEqual(chosen.contrast);
  });

  it("shows the theme chosen in the presenter's window in the audience's too", async () => {
    const audience = await open(deckUrl(`index.html#/${SLIDE["The Knot Insertion"]}`));
    const presenter = await audience.page.context().newPage();
    await presenter.goto(deckUrl(`index.html?presenter#/${SLIDE["The Knot Insertion"]}`));
    await presenter.waitForSelector(".deck[data-ready=true]", { state: "attached" });
    await presenter.keyboard.press("t");
    expect(await theme(presenter)).toBe("dark");
    await expect.poll(() => theme(audience.page)).toBe("dark");
    await audience.page.keyboard.press("+");
    await expect.poll(() => variable(presenter, "zoom")).toBe("1.25");
  });
});

describe("where a theme does not apply", () => {
  it("prints in the light theme, whatever the theme on screen or the system's", async () => {
    const { page } = await open(deckUrl(`index.html?theme=dark#/${SLIDE["The Knot Insertion"]}`), {
      colorScheme: "dark",
    });
    const dark = await background(page);
    await page.emulateMedia({ media: "print" });
    expect(await background(page)).toBe("rgb(253, 252, 248)");
    await page.emulateMedia({ media: "screen" });
    expect(await background(page)).toBe(dark);
    // The print page, opened on screen, is light too.
    await page.goto(deckUrl("index.html?print=slides"));
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    expect(await background(page)).toBe("rgb(253, 252, 248)");
    expect(
      await page
        .locator(".print-page")
        .first()
        .evaluate((p) => getComputedStyle(p).backgroundColor),
    ).toBe("rgb(253, 252, 248)");
  });

  it("takes ?theme= in an iframe sandboxed without storage, and T works there for the visit", async () => {
    const { page, errors } = await open(`${inject("hostOrigin")}/embed-example.html`, { ready: "#log" });
    await page.evaluate(
      (src) => {
        const frame = document.createElement("iframe");
        frame.id = "sandboxed";
        frame.setAttribute("sandbox", "allow-scripts");
        frame.style.cssText = "width: 960px; height: 560px";
        frame.src = src;
        document.body.prepend(frame);
      },
      `${inject("deckOrigin")}/single/index.html?embed&theme=dark#/17`,
    );
    const inside = page.frameLocator("#sandboxed");
    const html = inside.locator("html");
    await expect.poll(() => html.getAttribute("data-theme")).toBe("dark");
    await inside.locator("section.slide:not([hidden]) h2").click();
    await page.keyboard.press("t");
    await expect.poll(() => html.getAttribute("data-theme")).toBe("contrast");
    await page.keyboard.press("+");
    await expect.poll(() => html.evaluate((h) => h.style.getPropertyValue("--zoom"))).toBe("1.25");
    expect(errors).toEqual([]);
  });
});

describe("the back-row zoom", () => {
  /** The rendered size of the first tick label of the figure on screen: its font size times the figure's scale. */
  const labelSize = (page: Page) =>
    on(page, "svg.figure .axes text")
      .first()
      .evaluate((t) => parseFloat(getComputedStyle(t).fontSize) * (t as SVGGraphicsElement).getScreenCTM()!.a);
  /** The rendered width of the curve's stroke: its stroke-width times the figure's scale. */
  const strokeWidth = (page: Page) =>
    on(page, "svg.figure path.piece")
      .first()
      .evaluate((p) => parseFloat(getComputedStyle(p).strokeWidth) * (p as SVGGraphicsElement).getScreenCTM()!.a);

  it("enlarges the figures' labels and lines by steps with + and shrinks them with -, across slides", async () => {
    const { page, errors } = await open(url("The Knot Insertion"));
    const [h1, w1] = [await labelSize(page), await strokeWidth(page)];
    expect(h1).toBeGreaterThan(5);
    await page.keyboard.press("+");
    await expect.poll(() => page.locator(".announcer").innerText()).toBe("Figure labels 1.25 ×.");
    expect((await labelSize(page)) / h1).toBeCloseTo(1.25, 1);
    expect((await strokeWidth(page)) / w1).toBeCloseTo(1.25, 2);
    await page.keyboard.press("=");
    expect((await labelSize(page)) / h1).toBeCloseTo(1.5, 1);
    for (let i = 0; i < 4; i++) await page.keyboard.press("+");
    expect((await labelSize(page)) / h1).toBeCloseTo(2, 1);
    await expect.poll(() => page.locator(".announcer").innerText()).toBe("Figure labels are at their largest, 2 ×.");
    await page.keyboard.press("-");
    expect((await labelSize(page)) / h1).toBeCloseTo(1.75, 1);

    // Kept on the next slide, and after a reload.
    await page.keyboard.press("End");
    await page.keyboard.press("Home");
    expect(await variable(page, "zoom")).toBe("1.75");
    await page.evaluate((h) => (location.hash = h), `#/${SLIDE["The Knot Insertion"]}`);
    await page.reload();
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    expect((await labelSize(page)) / h1).toBeCloseTo(1.75, 1);

    // The View dialog says the factor and changes it too; it never goes below 1.
    await page.locator(".bar .nav-view").click();
    const dialog = page.locator(".view-dialog");
    expect(await dialog.locator(".view-factor").innerText()).toBe("1.75 ×");
    const smaller = dialog.getByRole("button", { name: "Smaller" });
    for (let i = 0; i < 3; i++) await smaller.click();
    expect(await dialog.locator(".view-factor").innerText()).toBe("1 ×");
    expect(await smaller.getAttribute("aria-disabled")).toBe("true");
    await smaller.click({ force: true });
    expect(await dialog.locator(".view-factor").innerText()).toBe("1 ×");
    await dialog.getByRole("button", { name: "Larger" }).click();
    expect(await dialog.locator(".view-factor").innerText()).toBe("1.25 ×");
    await page.keyboard.press("Escape");
    expect((await labelSize(page)) / h1).toBeCloseTo(1.25, 1);
    expect(errors).toEqual([]);
  });
});

describe("forced colours (Windows high contrast)", () => {
  it("keeps \"t = 3\", the axes' labels, the curve and the points visible in the system's colours", async () => {
    for (const colorScheme of ["dark", "light"] as const) {
      const { page } = await open(url("Evaluation"), { forcedColors: "active", colorScheme });
      const label = on(page, "svg.figure text", { hasText: /^t = 3$/ });
      expect(await label.count()).toBe(1);
      const seen = await seenOnScreen(page, ["section.slide:not([hidden])"]);
      const t3 = seen.find((s) => s.what.startsWith('"t = 3" (text'));
      expect(t3, colorScheme).toBeDefined();
      expect(t3!.colour).not.toBe(t3!.background);
      expect(below(seen), colorScheme).toEqual([]);
      expect(seen.filter((s) => s.what.includes("path.piece")).length).toBeGreaterThan(0);
      await page.context().close();
    }
  });
});
