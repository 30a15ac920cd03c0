/**
 * The title slide painted with the page (issue 11): the built page comes with the title slide's words in it, where
 * the deck puts them, before any script; the deck takes over without moving them; nothing of the title slide shows
 * where the address names another slide or page; the first paint has the theme the deck will use. "Before the
 * deck" is the page with the deck's own script held back (as on a slow network, but for as long as the test looks).
 */
import type { BrowserContextOptions, Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { formatStored, STORAGE_KEY } from "../../src/deck/view.js";
import { slides } from "../../src/slides/index.js";
import { deckUrl, onScreen, SHOTS, SLIDE, url, useBrowser } from "./harness.js";

const { open } = useBrowser();

const TITLE = slides[0]!.title;
type Boxes = Record<"title" | "author" | "hint", number[]>;

/** Where the title slide's title, author and key hint are, in `within`, once the body font is there. */
async function boxes(page: Page, within: string): Promise<Boxes> {
  return page.evaluate(async (within) => {
    await document.fonts.load("40px KaTeX_Main");
    const box = (selector: string) => {
      const r = document.querySelector(`${within} ${selector}`)!.getBoundingClientRect();
      return [r.x, r.y, r.width, r.height];
    };
    return { title: box(".slide-title"), author: box(".author"), hint: box(".hint") };
  }, within);
}

const DECK = "section.slide:not([hidden])";

function expectSameBoxes(seen: Boxes, deck: Boxes, keys: readonly (keyof Boxes)[] = ["title", "author", "hint"]): void {
  for (const key of keys)
    seen[key].forEach((v, i) =>
      expect(Math.abs(v - deck[key][i]!), `${key} [x, y, w, h][${i}]`).toBeLessThanOrEqual(1),
    );
}

/** The deck at `address`, ready: where its title slide's words are. */
async function deckBoxes(address: string, options: BrowserContextOptions): Promise<Boxes> {
  const { page } = await open(address, options);
  const seen = await boxes(page, DECK);
  await page.context().close();
  return seen;
}

/** The page at `address` with the deck's script held back until release(): what its first paint shows. */
async function held(
  address: string,
  options: BrowserContextOptions = {},
  before?: (page: Page) => Promise<void>,
): Promise<{ page: Page; errors: string[]; release: () => Promise<void> }> {
  const html = await (await fetch(deckUrl("index.html"))).text();
  const entry = /<script type="module"[^>]*src="\.\/([^"]+)"/.exec(html)![1]!;
  const { page, errors } = await open("about:blank", { ...options, ready: "html" });
  await before?.(page);
  let release!: () => void;
  const released = new Promise<void>((r) => (release = r));
  await page.route(`**/${entry}`, async (route) => {
    await released;
    await route.continue().catch(() => undefined);
  });
  // The page's load waits for its script: only the start of the load is awaited, then the body parsed (#print
  // comes after #app).
  await page.goto(address, { waitUntil: "commit" });
  await page.waitForSelector("#print", { state: "attached" });
  // The first paint waits for the page's stylesheet: so does what the test looks at.
  await page.waitForFunction(() =>
    [...document.querySelectorAll<HTMLLinkElement>("link[rel=stylesheet]")].every((l) => l.sheet !== null),
  );
  return {
    page,
    errors,
    release: async () => {
      release();
      await page.waitForSelector("[data-ready=true]", { state: "attached" });
    },
  };
}

describe("the title slide painted with the page", () => {
  for (const viewport of [
    { width: 1280, height: 720 },
    { width: 390, height: 844 },
    { width: 1000, height: 900 },
  ]) {
    const size = `${viewport.width}x${viewport.height}`;
    it(`shows the title slide's words without a script, where the deck puts them, no key hint (${size})`, async () => {
      const { page } = await open(deckUrl("index.html"), { viewport, javaScriptEnabled: false, ready: "#print" });
      await expect.poll(() => page.getByRole("heading", { name: TITLE, exact: true }).isVisible()).toBe(true);
      expect(await page.getByText("Milind Sohoni").isVisible()).toBe(true);
      // No key works without a script: no hint of the keys, only the notice that asks for JavaScript.
      const hint = page.locator(".first-paint .hint");
      expect([await hint.count(), await hint.isVisible()]).toEqual([1, false]);
      const notice = page.locator("noscript");
      expect([await notice.isVisible(), await notice.textContent()]).toEqual([
        true,
        expect.stringMatching(/turn it on/),
      ]);
      const seen = await boxes(page, ".first-paint");
      await page.screenshot({ path: `${SHOTS}/first-paint-no-script-${size}.png` });
      expectSameBoxes(seen, await deckBoxes(deckUrl("index.html#/1"), { viewport }), ["title", "author"]);
    });
  }

  for (const [name, address, viewport] of [
    ["a window", "index.html#/1", { width: 1280, height: 720 }],
    ["a phone", "index.html", { width: 390, height: 844 }],
    ["an embed", "index.html?embed", { width: 960, height: 560 }],
  ] as const) {
    it(`is taken over by the deck without moving, in ${name}`, async () => {
      const { page, errors, release } = await held(deckUrl(address), { viewport });
      expect(await page.getByText("Milind Sohoni").isVisible()).toBe(true);
      const seen = await boxes(page, ".first-paint");
      await page.screenshot({ path: `${SHOTS}/first-paint-held-${viewport.width}x${viewport.height}.png` });
      await release();
      expectSameBoxes(seen, await boxes(page, DECK));
      // The deck's slide replaced the page's words: one title for a screen reader, the deck's.
      expect(await page.locator(".first-paint").count()).toBe(0);
      expect(await page.getByRole("heading", { name: TITLE, exact: true }).count()).toBe(1);
      expect(await page.getByText("Milind Sohoni").count()).toBe(1);
      expect(errors).toEqual([]);
    });
  }

  it("shows nothing of the title slide where the address names another slide or page", async () => {
    for (const [address, bar] of [
      [url("Knot Vector", "/2"), true],
      [deckUrl(`index.html?only=${SLIDE["Option 2"]}`), true],
      [deckUrl("index.html?only=3"), true],
      [deckUrl(`index.html?embed#/${SLIDE["Knot Vector"]}`), false],
      [deckUrl("index.html?print"), false],
      [deckUrl("index.html?presenter"), false],
    ] as const) {
      const { page, release } = await held(address);
      expect(await page.getByText("Milind Sohoni").isVisible(), address).toBe(false);
      expect(await page.getByRole("heading").count(), address).toBe(0);
      expect(await page.locator(".first-paint .bar").isVisible(), address).toBe(bar);
      if (address === url("Knot Vector", "/2")) {
        await release();
        expect(await onScreen(page)).toMatchObject({ title: "Knot Vector", step: 2 });
      }
      await page.context().close();
    }
  });

  it("shows the title slide where ?only= or the hash names no slide, as the deck then does", async () => {
    const past = slides.length + 1;
    for (const address of [
      `index.html?only=${past}#/1`,
      "index.html?only=abc",
      "index.html?only=0",
      "index.html?only=",
      `index.html#/${past}`,
    ]) {
      const { page, errors, release } = await held(deckUrl(address));
      expect(await page.getByRole("heading", { name: TITLE, exact: true }).isVisible(), address).toBe(true);
      expect(await page.getByText("Milind Sohoni").isVisible(), address).toBe(true);
      await release();
      expect(await onScreen(page), address).toMatchObject({ title: TITLE, slide: 1 });
      expect(await page.getByText(/names no slide|There is no slide/).isVisible(), address).toBe(true);
      expect(errors, address).toEqual([]);
      await page.context().close();
    }
  });

  it("is painted in the theme the deck will use: the stored one, or the address's", async () => {
    const stored = formatStored({ theme: "dark", zoom: 1 });
    const remember = (page: Page) =>
      page.addInitScript(([k, v]) => localStorage.setItem(k, v), [STORAGE_KEY, stored] as const);
    for (const [address, theme] of [
      ["index.html", "dark"],
      ["index.html?theme=high-contrast", "contrast"],
    ] as const) {
      const { page, release } = await held(deckUrl(address), {}, remember);
      const colours = () =>
        page.evaluate(() => ({
          theme: document.documentElement.dataset.theme,
          page: getComputedStyle(document.documentElement).backgroundColor,
          title: getComputedStyle(document.querySelector(".slide-title")!).color,
        }));
      const first = await colours();
      expect(first.theme).toBe(theme);
      await release();
      expect(await colours()).toEqual(first);
      await page.context().close();
    }
  });
});
