import { readFileSync } from "node:fs";
import { pathToFileURL } from "node:url";
import type { Page } from "playwright-core";
import { describe, expect, inject, it } from "vitest";
import { B, O } from "../../src/lecture/index.js";
import { slides } from "../../src/slides/index.js";
import { deckShape, deckUrl, onScreen, SHOTS, SLIDE, useBrowser } from "./harness.js";

const KV = SLIDE["Knot Vector"];

const { open } = useBrowser();

describe("embedding in a course page on another origin", () => {
  const example = () => `${inject("hostOrigin")}/embed-example.html?deck=${encodeURIComponent(deckUrl("index.html"))}`;

  it("loads the whole deck and one slide, and drives the deck through postMessage", async () => {
    // Tall enough that Chromium paints both iframes (it skips painting iframes out of view).
    const { page, errors } = await open(example(), { ready: "#log", viewport: { width: 1280, height: 1600 } });
    const log = page.locator("#log");
    await expect
      .poll(() => log.innerText())
      .toMatch(/deck: \{"type":"bspline-deck","event":"ready","slide":1,"step":0,"slideCount":\d+/);
    await expect
      .poll(() => log.innerText())
      .toMatch(new RegExp(`single: \\{"type":"bspline-deck","event":"ready","slide":${KV},`));
    const deck = page.frameLocator("#deck");
    expect(await deck.locator(".bar").isVisible()).toBe(false);
    await page.locator("#slide").fill("2");
    await page.locator("#step").fill("3");
    await page.locator("#go").click();
    await expect.poll(() => log.innerText()).toMatch(/"event":"slidechange","slide":2,"step":3/);
    await expect.poll(() => page.locator("#where").innerText()).toMatch(/^slide 2 of \d+, step 3 of 4: An Issue$/);
    await page.locator("[data-call=next]").click();
    await expect.poll(() => log.innerText()).toMatch(/"event":"stepchange","slide":2,"step":4/);
    expect(await deck.locator("section.slide:not([hidden]) h2").innerText()).toBe("An Issue");
    await page.screenshot({ path: `${SHOTS}/embed-example.png`, fullPage: true });
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("answers only the methods on its allowlist", async () => {
    const { page } = await open(example(), { ready: "#log" });
    await expect.poll(() => page.locator("#log").innerText()).toMatch(/"event":"ready"/);
    const reply = await page.evaluate(async (origin) => {
      const frame = (document.getElementById("deck") as HTMLIFrameElement).contentWindow!;
      const answer = (id: number) =>
        new Promise<unknown>((resolve) =>
          window.addEventListener("message", function on(e) {
            if ((e.data as { id?: number } | null)?.id === id) {
              window.removeEventListener("message", on);
              resolve(e.data);
            }
          }),
        );
      const bad = answer(101);
      frame.postMessage({ type: "bspline-deck", method: "eval", args: ["alert(1)"], id: 101 }, origin);
      const good = answer(102);
      frame.postMessage({ type: "bspline-deck", method: "position", id: 102 }, origin);
      return [await bad, await good];
    }, inject("deckOrigin"));
    expect(reply[0]).toEqual({
      type: "bspline-deck",
      id: 101,
      error: 'Unknown method "eval"; the deck accepts goTo, step, next, previous, position.',
    });
    expect(reply[1]).toMatchObject({
      type: "bspline-deck",
      id: 102,
      result: { slide: 1, step: 0, title: "B-Splines" },
    });
    await page.context().close();
  });

  it("answers hostile messages with an error and never throws", async () => {
    const { page, errors } = await open(example(), { ready: "#log" });
    await expect.poll(() => page.locator("#log").innerText()).toMatch(/"event":"ready"/);
    const replies = await page.evaluate(async (origin) => {
      const frame = (document.getElementById("deck") as HTMLIFrameElement).contentWindow!;
      const circular: Record<string, unknown> = {};
      circular.self = circular;
      const messages = [
        { type: "bspline-deck", method: 10n, id: 1 },
        { type: "bspline-deck", method: circular, id: 2 },
        { type: "bspline-deck", method: "goTo", args: [circular], id: 3 },
        { type: "bspline-deck", method: "goTo", args: [1e308], id: 4 },
        { type: "bspline-deck", method: "step", args: [-1], id: 5 },
      ];
      const got: unknown[] = [];
      const all = new Promise<void>((resolve) =>
        window.addEventListener("message", (e) => {
          if (typeof (e.data as { id?: unknown } | null)?.id === "number") got.push(e.data);
          if (got.length === messages.length) resolve();
        }),
      );
      for (const m of messages) frame.postMessage(m, origin);
      await all;
      return got.map((r) => (r as { error?: string }).error ?? "no error");
    }, inject("deckOrigin"));
    const slideCount = Number(/"slideCount":(\d+)/.exec(await page.locator("#log").innerText())![1]);
    expect(replies).toEqual([
      "Unknown method 10n; the deck accepts goTo, step, next, previous, position.",
      "Unknown method an object; the deck accepts goTo, step, next, previous, position.",
      "Arguments must be whole numbers: goTo(slide, step), step(k).",
      `goTo needs a slide number from 1 to ${slideCount}.`,
      "step needs a step number from 0 to 0.",
    ]);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("talks only to the origins a deployer names with ?origins=", async () => {
    const deck = encodeURIComponent(deckUrl("index.html?origins=https://course.example"));
    const { page } = await open(`${inject("hostOrigin")}/embed-example.html?deck=${deck}`, { ready: "#log" });
    const inside = page.frameLocator("#deck");
    await inside.locator(".deck[data-ready=true]").waitFor({ state: "attached" });
    await page.evaluate((origin) => {
      const frame = (document.getElementById("deck") as HTMLIFrameElement).contentWindow!;
      frame.postMessage({ type: "bspline-deck", method: "goTo", args: [2, 0], id: 7 }, origin);
    }, inject("deckOrigin"));
    // A key pressed after the message: had the deck obeyed it, this would be slide 2, step 1.
    await inside.locator("section.slide:not([hidden]) h2").click();
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => inside.locator(".deck").getAttribute("data-slide")).toBe("2");
    expect(await inside.locator(".deck").getAttribute("data-step")).toBe("0");
    // Nothing reached this page: neither iframe's ready event, nor a reply.
    expect(await page.locator("#log").innerText()).toBe("");
    await page.context().close();
  });

  it("the example page takes only an http(s) deck address", async () => {
    const { page, errors } = await open(
      `${inject("hostOrigin")}/embed-example.html?deck=javascript:alert(document.domain)`,
      {
        ready: "#log",
      },
    );
    await expect.poll(() => page.locator("#refused").innerText()).toMatch(/must be an http or https address/);
    expect(await page.locator("#deck").getAttribute("src")).toMatch(/^\.\/index\.html\?embed$/);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("takes keys only while the iframe has focus", async () => {
    const { page } = await open(example(), { ready: "#log" });
    await expect.poll(() => page.locator("#log").innerText()).toMatch(/deck: .*"event":"ready"/);
    await page.keyboard.press("ArrowRight");
    expect(await page.frameLocator("#deck").locator(".deck").getAttribute("data-slide")).toBe("1");
    await page.frameLocator("#deck").locator("section.slide:not([hidden]) h2").click();
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => page.frameLocator("#deck").locator(".deck").getAttribute("data-slide")).toBe("2");
    // The iframe has allowfullscreen, so F works inside it.
    await page.keyboard.press("f");
    const frame = page.frames().find((f) => f.url().includes("embed") && !f.url().includes("only"))!;
    await expect.poll(() => frame.evaluate(() => document.fullscreenElement !== null)).toBe(true);
    await page.keyboard.press("f");
    await expect.poll(() => frame.evaluate(() => document.fullscreenElement !== null)).toBe(false);
    await page.context().close();
  });

  it("shows one slide alone with ?embed&only=N, with its steps and nothing else", async () => {
    const { page } = await open(deckUrl("index.html?embed&only=2"));
    expect(await onScreen(page)).toMatchObject({ slide: 2, step: 0, title: "An Issue" });
    for (let k = 0; k < 8; k++) await page.keyboard.press("ArrowRight");
    expect(await onScreen(page)).toMatchObject({ slide: 2, step: 4 });
    await page.keyboard.press("Home");
    expect(await onScreen(page)).toMatchObject({ slide: 2, step: 0 });
    await page.keyboard.press("ArrowLeft");
    expect(await onScreen(page)).toMatchObject({ slide: 2, step: 0 });
    await page.evaluate(() => (location.hash = "#/1"));
    await expect.poll(() => page.locator(".toast").innerText()).toBe("This page shows slide 2 only.");
    expect(await onScreen(page)).toMatchObject({ slide: 2 });
    await page.context().close();
  });
});

/** The controls the printed pages show in print media, by page: there should be none. */
const printedControls = (page: Page) =>
  page
    .locator(".print-page")
    .evaluateAll((pages) =>
      pages.flatMap((p) =>
        [...p.querySelectorAll<HTMLElement>("button, input, select, textarea")]
          .filter((el) => el.checkVisibility({ visibilityProperty: true }))
          .map((el) => `${p.getAttribute("aria-label")}: ${el.outerHTML.slice(0, 80)}`),
      ),
    );

/** A string as a regular expression that matches it literally. */
const escape = (s: string) => s.replace(/[.*+?^${}()|[\]\\]/g, "\\$&");

/** The number of pages of a PDF. */
const pdfPages = (pdf: Buffer) => (pdf.toString("latin1").match(/\/Type\s*\/Page[^s]/g) ?? []).length;

describe("printing", () => {
  it("?print lays out one page per slide and one per step of an animated slide", async () => {
    const shape = await (async () => {
      const { page } = await open(deckUrl("index.html"));
      const s = await deckShape(page);
      await page.context().close();
      return s;
    })();
    const expected = shape.reduce((n, s) => n + s.steps + 1, 0);
    const { page, errors } = await open(deckUrl("index.html?print"));
    expect(Number(await page.locator("#print").getAttribute("data-pages"))).toBe(expected);
    expect(await page.locator(".print-page").count()).toBe(expected);
    const footers = await page.locator(".print-footer").allInnerTexts();
    expect(footers[1]).toBe(`2 / ${shape.length} · step 0 of 4`);
    expect(footers[2]).toBe(`2 / ${shape.length} · step 1 of 4: Option 1: one Bézier curve`);
    await page.emulateMedia({ media: "print" });
    expect(await printedControls(page)).toEqual([]);
    const pdf = await page.pdf({ width: "1280px", height: "720px", printBackground: true, preferCSSPageSize: true });
    expect(pdfPages(pdf)).toBe(expected);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("?print=slides prints one page per slide at its last step, its fields as text and no control", async () => {
    const { page, errors } = await open(deckUrl("index.html?print=slides"));
    // An exercise slide prints each of its questions (one per step); every other slide its last step.
    const count = slides.reduce((n, s) => n + (s.exercise === undefined ? 1 : s.steps.length + 1), 0);
    expect(Number(await page.locator("#print").getAttribute("data-pages"))).toBe(count);
    const pages = page.locator(".print-page");
    expect(await pages.count()).toBe(count);
    const read = await pages.evaluateAll((sections) =>
      sections.map((s) => ({
        title: s.querySelector(".slide-title")?.textContent ?? "",
        later: s.querySelectorAll(".later").length,
        footer: s.querySelector(".print-footer")?.textContent ?? "",
      })),
    );
    const printed = slides.flatMap((s, i) =>
      s.exercise === undefined
        ? [{ i, step: s.steps.length }]
        : Array.from({ length: s.steps.length + 1 }, (_, step) => ({ i, step })),
    );
    read.forEach((p, j) => {
      const { i, step } = printed[j]!;
      const spec = slides[i]!;
      const last = spec.steps.length;
      expect(p.title).toBe(spec.title);
      expect(p.later, `${spec.title}: everything of its last step is shown`).toBe(0);
      const where =
        spec.exercise !== undefined
          ? last > 0
            ? ` · question ${step + 1} of ${last + 1}`
            : ""
          : last > 0
            ? ` · its last step, ${last} of ${last}`
            : "";
      expect(p.footer).toBe(`${i + 1} / ${slides.length}${where}`);
    });
    // A knot field prints its knot vector and degree as text; a slider its value; a choice the one chosen.
    const page_ = (title: string) => pages.nth(printed.findIndex((e) => slides[e.i]!.title === title));
    const knots = (k: { knots: readonly number[] }) => `[${k.knots.join(", ")}]`;
    expect(await page_("Knot Vector").locator(".knot-editor").innerText()).toMatch(
      new RegExp(`^Knot vector\\s+${escape(knots(O))}\\s+degree D\\s+= ${O.degree}\\s*$`),
    );
    expect(await page_("Free Dimensions").locator(".print-value").first().innerText()).toBe(knots(B));
    expect(await page_("Greville Abscissa").locator(".t-slider").innerText()).toMatch(/^degree n\s+=\s+3$/);
    expect(await page_("The de Casteljau procedure").locator(".t-slider").innerText()).toMatch(/^t\s+=\s+2\/5$/);
    expect(await page_("Defect").locator(".defect-controls").innerText()).toMatch(/^defect d at α₂ =\s+\d$/);
    // The insert field holds nothing: it is left out, label and all.
    expect(await page_("Pictorially, a larger example").locator(".insert-field").innerText()).toBe("");
    await page.emulateMedia({ media: "print" });
    expect(await printedControls(page)).toEqual([]);
    const pdf = await page.pdf({ width: "1280px", height: "720px", printBackground: true, preferCSSPageSize: true });
    expect(pdfPages(pdf)).toBe(count);
    for (const title of ["Knot Vector", "Defect", "Greville Abscissa"]) {
      await page_(title).screenshot({ path: `${SHOTS}/print-slides-${SLIDE[title as keyof typeof SLIDE]}.png` });
    }
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("prints every slide and step from the browser's own print too, not just the one on screen", async () => {
    const { page } = await open(deckUrl("index.html#/2/1"));
    await page.emulateMedia({ media: "print" });
    const pdf = await page.pdf({ width: "1280px", height: "720px", printBackground: true, preferCSSPageSize: true });
    expect(pdfPages(pdf)).toBe(Number(await page.locator("#print").getAttribute("data-pages")));
    // The deck's bar, step controls and Reset stay off the paper.
    expect(await printedControls(page)).toEqual([]);
    expect(await page.locator("#app").isVisible()).toBe(false);
    await page.context().close();
  });

  it("prints the slide on screen, not a blank page, when the printed deck's code has not arrived yet", async () => {
    const { page } = await open(deckUrl("index.html#/2/1"), { ready: "[data-ready=true]" });
    // Opened, and printed at once on a slow network: the printed deck's own code never comes.
    await page.route(/\/print-[^/]*\.js$/, (route) => route.abort());
    await page.reload();
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    await page.emulateMedia({ media: "print" });
    await page.pdf({ width: "1280px", height: "720px" });
    expect(await page.locator("#print").getAttribute("data-ready")).toBeNull();
    expect(await page.locator("section.slide:not([hidden]) h2").isVisible()).toBe(true);
    expect(await page.locator("section.slide:not([hidden]) h2").innerText()).toBe("An Issue");
    await page.context().close();
  });

  it("prints each step arrived, not fading in, for a reader who lets the slides move", async () => {
    const { page } = await open(deckUrl("index.html#/2/1"), { motion: true });
    await page.emulateMedia({ media: "print" });
    await page.pdf({ width: "1280px", height: "720px" });
    // What a step shows first (.current) is as solid on paper as all before it: Chrome prints an
    // animation as it begins, and the arrival starts faded.
    const newest = await page
      .locator("#print .current")
      .evaluateAll((els) => els.map((e) => `${getComputedStyle(e).animationName} ${getComputedStyle(e).opacity}`));
    expect(newest.length).toBeGreaterThan(50);
    expect(new Set(newest)).toEqual(new Set(["none 1"]));
    // So is the slide on screen, which prints where the printed deck is not there yet.
    const onScreen = page.locator("#app section.slide:not([hidden]) .current");
    expect(await onScreen.count()).toBeGreaterThan(0);
    expect(new Set(await onScreen.evaluateAll((els) => els.map((e) => getComputedStyle(e).animationName)))).toEqual(
      new Set(["none"]),
    );
    await page.context().close();
  });
});

describe("the single HTML file", () => {
  it("works opened straight from disk, with its fonts inlined and no request elsewhere", async () => {
    const file = inject("singleFile");
    const html = readFileSync(file, "utf8");
    expect(html).not.toMatch(/<script[^>]+src=/);
    expect(html).not.toMatch(/<link[^>]+stylesheet/);
    expect(html).toMatch(/data:font\/woff2;base64/);
    const { page, errors } = await open(`${pathToFileURL(file).href}#/${KV}/4`);
    // Every request of a fresh load, from the first one on.
    const requests: string[] = [];
    page.on("request", (r) => requests.push(r.url()));
    await page.reload();
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    expect(requests.length).toBeGreaterThan(0);
    expect(await onScreen(page)).toMatchObject({ title: "Knot Vector", step: 4 });
    expect(await page.evaluate(async () => (await document.fonts.ready, document.fonts.check("20px KaTeX_Main")))).toBe(
      true,
    );
    await page.keyboard.press("ArrowLeft");
    expect(await onScreen(page)).toMatchObject({ step: 3 });
    expect(requests.filter((u) => !u.startsWith("file:") && !u.startsWith("data:"))).toEqual([]);
    await page.screenshot({ path: `${SHOTS}/single-file.png` });
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
