import { mkdirSync } from "node:fs";
import { resolve } from "node:path";
import {
  chromium,
  firefox,
  type Browser,
  type BrowserContext,
  type BrowserContextOptions,
  type Page,
} from "playwright-core";
import { afterAll, afterEach, beforeAll, inject } from "vitest";

/** Where the tests save screenshots of what they saw (not committed: look at them). */
export const SHOTS = resolve(process.env.TEST_OUT ?? resolve(import.meta.dirname, "../.."), "test-results/screenshots");
mkdirSync(SHOTS, { recursive: true });

export const deckUrl = (path = ""): string => `${inject("deckOrigin")}${inject("subPath")}${path}`;

/**
 * Whether the tests run in Chromium (the default) or in the Firefox of FIREFOX_PATH. A test that asks
 * Chromium itself, through its DevTools protocol, runs in Chromium only: it.skipIf(!inChromium()).
 * Asked when called, not on import: the tools in tests/tools import this file outside Vitest.
 */
export const inChromium = (): boolean => inject("browserName") === "chromium";

export interface Opened {
  page: Page;
  /** Console errors and uncaught exceptions seen so far. */
  errors: string[];
}

let browser: Browser;

/**
 * Connects this test file to the shared browser (Chromium, or the Firefox of FIREFOX_PATH). Each
 * `open` makes a browser context of its own; every context a test opened is closed after it, passed
 * or failed (closing one in the test too is harmless).
 */
export function useBrowser(): {
  open: (url: string, options?: BrowserContextOptions & { motion?: boolean; ready?: string }) => Promise<Opened>;
} {
  const contexts = new Set<BrowserContext>();
  beforeAll(async () => {
    browser = await (inChromium() ? chromium : firefox).connect(inject("wsEndpoint"));
  });
  afterEach(async () => {
    const closing = [...contexts];
    contexts.clear();
    await Promise.all(closing.map((c) => c.close()));
  });
  afterAll(async () => {
    await browser?.close();
  });
  return {
    async open(url, options = {}) {
      const { motion = false, ready = "[data-ready=true]", ...contextOptions } = options;
      const context = await browser.newContext({
        viewport: { width: 1280, height: 764 },
        reducedMotion: motion ? "no-preference" : "reduce",
        ...contextOptions,
      });
      contexts.add(context);
      context.on("close", () => contexts.delete(context));
      const page = await context.newPage();
      if (!inChromium()) followLinksInPlace(page);
      const errors: string[] = [];
      page.on("console", (m) => {
        if (m.type() === "error") errors.push(m.text());
      });
      page.on("pageerror", (e) => errors.push(String(e)));
      await page.goto(url);
      await page.waitForSelector(ready, { state: "attached" });
      // The deck loads the other slides and KaTeX after its first paint (data-preloaded): a test waits
      // for them as a reader who looks at the first slide for a moment would (lazy.test.ts does not).
      if (options.ready === undefined)
        await page.waitForFunction(() => document.querySelector("#app.deck:not([data-preloaded=true])") === null);
      return { page, errors };
    },
  };
}

/** The slide on screen: its title, and the step the deck says it is at. */
export async function onScreen(page: Page): Promise<{ title: string; slide: number; step: number }> {
  const title = await page.locator("section.slide:not([hidden]) h2").innerText();
  const slide = Number(await page.locator(".deck").getAttribute("data-slide"));
  const step = Number(await page.locator(".deck").getAttribute("data-step"));
  return { title, slide, step };
}

/** The deck's slide titles and step counts, read from the contents and each slide's controls. */
export async function deckShape(page: Page): Promise<{ title: string; steps: number }[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll<HTMLButtonElement>(".contents-list > li > button")].map((b) => ({
      title: b.textContent ?? "",
      steps: Number(b.dataset.steps),
    })),
  );
}

/**
 * The visible slide as canonical text: each element with its attributes sorted and numbers rounded
 * to 0.1, so that two ways of reaching one state can be compared.
 */
export async function visibleMarkup(page: Page): Promise<string> {
  await page.waitForFunction(() => document.documentElement.dataset.animating !== "true");
  return page.evaluate(() => {
    // Numbers rounded; the serial numbers in the ids of form fields (which slide was built first) dropped.
    const round = (s: string) =>
      s
        .replace(/-?\d+\.\d+/g, (m) => String(Math.round(Number(m) * 10) / 10))
        .replace(/\b(knots|defect|insert)-\d+/g, "$1-N");
    const walk = (n: Node): string => {
      if (n.nodeType === Node.TEXT_NODE) return round(n.textContent ?? "");
      if (!(n instanceof Element)) return "";
      const attrs = [...n.attributes]
        .filter((a) => a.name !== "style" || n.closest("svg") === null)
        .filter((a) => !(a.name === "class" && a.value.split(/\s+/).every((c) => c === "" || c === "current")))
        .map(
          (a) =>
            `${a.name}="${round(
              a.name === "class"
                ? a.value
                    .split(/\s+/)
                    .filter((c) => c !== "current")
                    .sort()
                    .join(" ")
                : a.value,
            )}"`,
        )
        .sort()
        .join(" ");
      const tag = n.tagName.toLowerCase();
      return `<${tag} ${attrs}>${[...n.childNodes].map(walk).join("")}</${tag}>`;
    };
    return walk(document.querySelector("section.slide:not([hidden])")!);
  });
}

/**
 * The deck's slides by title, in order: SLIDE["Knot Vector"] is where the tests expect it (checked against the
 * contents in navigation.test.ts). Exercise slides sit between the lecture's, so the numbers are counted here.
 */
const TITLES = [
  "B-Splines",
  "An Issue",
  "Option 2",
  "Piece-wise Polynomials",
  "Piece-wise Polynomials: the picture",
  "Defect",
  "Free Dimensions",
  "Knot Vector",
  "Interpretation: A Small Example",
  "Pictorially, a larger example",
  "Interpretation: More Examples",
  "Exercise: Dimension",
  "Greville Abscissa",
  "Re-Cap",
  "The de Casteljau procedure",
  "The General Case",
  "The Control Polygon",
  "Exercise: Greville Abscissae",
  "The Knot Insertion",
  "Pictorially",
  "Exercise: Knot Insertion",
  "Evaluation",
  "The Bézier Case",
  "A Simple general Case",
  "Exercise: Evaluation",
  "Properties",
  "Basis Functions",
  "Basis Functions: any knot vector",
  "Exercise: Basis Functions",
  "Decoupling",
  "Decoupling: the insertions",
  "Decoupling: the Bézier pieces",
  "Exercise: Decoupling",
  "Wrap-Up",
  "de Boor's Triangular Table",
  "End Conditions: Clamped",
  "End Conditions: Floating",
  "End Conditions: Closed",
  "Exercise: End Conditions",
  "Subdivision: Corner Cutting",
  "Subdivision: Lane and Riesenfeld",
  "Exercise: Subdivision",
  "Tensor-Product Surfaces",
  "Surfaces: Curves of Curves",
  "Surfaces: Decoupling and Dimension",
  "Exercise: Surfaces",
] as const;
export const SLIDE = Object.fromEntries(TITLES.map((t, i) => [t, i + 1])) as {
  readonly [T in (typeof TITLES)[number]]: number;
};

/** The text a reader sees, with each formula written as its TeX (KaTeX keeps it in an annotation). */
export async function readText(locator: import("playwright-core").Locator): Promise<string> {
  return locator.evaluate((el) => {
    const copy = el.cloneNode(true) as HTMLElement;
    copy.querySelectorAll(".katex").forEach((k) => k.replaceWith(k.querySelector("annotation")?.textContent ?? ""));
    return (copy.textContent ?? "").replace(/\s+/g, " ").trim();
  });
}

/** Elements of the visible slide. */
export const on = (page: Page, selector: string, options?: { hasText?: string | RegExp }) =>
  // :is(), so that every selector of a list ("a, b") is looked for in the visible slide only.
  page.locator(`section.slide:not([hidden]) :is(${selector})`, options);

/** The deck's address of a slide by its title, with a step and edits after it ("/3?t=1"). */
export const url = (title: keyof typeof SLIDE, rest = ""): string => deckUrl(`index.html#/${SLIDE[title]}${rest}`);

/** Drags the i-th element matching `selector` on the visible slide by (dx, dy) pixels. */
export async function drag(page: Page, selector: string, i: number, dx: number, dy: number): Promise<void> {
  const box = (await on(page, selector).nth(i).boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + dx, box.y + box.height / 2 + dy, { steps: 4 });
  await page.mouse.up();
  await settledAddress(page);
}

/**
 * Waits until the address stops changing: the deck writes it after the paint, and during a drag at
 * most every 200 ms, so right after a gesture it may still show an earlier move (it says when a
 * write waits; then two frames with no change).
 */
export async function settledAddress(page: Page): Promise<string> {
  await page.waitForFunction(() => document.documentElement.dataset.address !== "pending");
  for (;;) {
    const was = page.url();
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    if (page.url() === was) return was;
  }
}

/**
 * Shows slide `slide` (1-based) at step `step` through the address, as a link would, and waits
 * until the deck says it is there and nothing is moving.
 */
export async function showStep(page: Page, slide: number, step: number): Promise<void> {
  await page.evaluate(([s, k]) => (location.hash = `#/${s}/${k}`), [slide, step]);
  await page.waitForFunction(
    ([s, k]) =>
      document.querySelector(".deck")?.getAttribute("data-slide") === String(s) &&
      document.querySelector(".deck")?.getAttribute("data-step") === String(k) &&
      document.documentElement.dataset.animating !== "true",
    [slide, step],
  );
  // And until that is painted: a figure shown for the first time learns its size (its --u, from a
  // ResizeObserver) in the frame that paints it, not before.
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
}

/**
 * In Firefox, Playwright's page.goto to an address that differs from the page's only after its "#"
 * never returns (it waits for a load that a jump within the page does not make). A link followed
 * on the same page is such a jump: there it is followed as the address bar would, and the test
 * waits for what it expects to see, as it does in Chromium.
 */
function followLinksInPlace(page: Page): void {
  const goto = page.goto.bind(page);
  page.goto = async (target, options) => {
    const here = new URL(page.url());
    const there = new URL(target, here);
    if (here.href.split("#")[0] !== there.href.split("#")[0] || there.hash === "") return goto(target, options);
    await page.evaluate((href) => (location.href = href), there.href);
    return null;
  };
}
