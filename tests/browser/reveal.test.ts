import type { Page } from "playwright-core";
import { describe, expect, inject, it } from "vitest";
import { slides } from "../../src/slides/index.js";
import { deckUrl, SLIDE, useBrowser } from "./harness.js";

const { open } = useBrowser();
const host = () => `${inject("hostOrigin")}/reveal-example.html?deck=${encodeURIComponent(deckUrl("index.html"))}`;

/** The reveal.js messages the host page has received, parsed. */
async function received(
  page: Page,
): Promise<{ eventName: string; state: Record<string, number>; [k: string]: unknown }[]> {
  const text = await page.locator("#log").innerText();
  return text
    .split("\n")
    .filter((l) => l.trim() !== "")
    .map((l) => JSON.parse(l) as { eventName: string; state: Record<string, number> });
}
const last = async (page: Page) => (await received(page)).at(-1);
/** Posts a message in reveal.js's format (a JSON string) to the deck, as a reveal host does. */
const post = (page: Page, method: string, args: unknown[] = []) =>
  page.evaluate(
    ([m, a]) =>
      (document.getElementById("deck") as HTMLIFrameElement).contentWindow!.postMessage(
        JSON.stringify({ method: m, args: a }),
        "*",
      ),
    [method, args] as const,
  );

describe("a host written for reveal.js", () => {
  it("drives the deck with reveal's messages and hears reveal's events, in reveal's shape", async () => {
    const { page, errors } = await open(host(), { ready: "#log", viewport: { width: 1280, height: 1200 } });
    const deck = page.frameLocator("#deck");
    await expect.poll(async () => (await last(page))?.eventName).toBe("ready");
    expect(await last(page)).toEqual({
      namespace: "reveal",
      eventName: "ready",
      state: { indexh: 0, indexv: 0, paused: false, overview: false },
      indexh: 0,
      indexv: 0,
    });
    // slide(h, v, f): the deck's slide h + 1 at step f + 1 (An Issue, slide 2, at step 1).
    await page.locator("#h").fill("1");
    await page.locator("#f").fill("0");
    await page.locator("#slide").click();
    await expect.poll(async () => (await last(page))?.eventName).toBe("callback");
    const events = await received(page);
    expect(events.at(-2)).toEqual({
      namespace: "reveal",
      eventName: "slidechanged",
      state: { indexh: 1, indexv: 0, indexf: 0, paused: false, overview: false },
      indexh: 1,
      indexv: 0,
    });
    expect(await deck.locator("section.slide:not([hidden]) h2").innerText()).toBe("An Issue");
    expect(await deck.locator(".deck").getAttribute("data-step")).toBe("1");
    // next: a step on is a fragment shown; prev: a fragment hidden.
    await page.locator("[data-method=next]").click();
    await expect.poll(async () => (await received(page)).some((m) => m.eventName === "fragmentshown")).toBe(true);
    expect((await received(page)).find((m) => m.eventName === "fragmentshown")!.state.indexf).toBe(1);
    await page.locator("[data-method=prev]").click();
    await expect.poll(async () => (await received(page)).some((m) => m.eventName === "fragmenthidden")).toBe(true);
    // The getters answer with reveal's callback.
    await page.locator("[data-method=getTotalSlides]").click();
    await expect
      .poll(async () => (await received(page)).find((m) => m.method === "getTotalSlides")?.result)
      .toBe(slides.length);
    await post(page, "slide", [SLIDE["Knot Vector"] - 1]);
    await page.locator("[data-method=getIndices]").click();
    await expect
      .poll(async () => (await received(page)).filter((m) => m.method === "getIndices").at(-1)?.result)
      .toEqual({ h: SLIDE["Knot Vector"] - 1, v: 0, f: -1 });
    expect(errors).toEqual([]);
  });

  it("sends no events unless asked, but answers getters; configure turns the events on", async () => {
    const { page } = await open(
      `${inject("hostOrigin")}/embed-example.html?deck=${encodeURIComponent(deckUrl("index.html"))}`,
      {
        ready: "#log",
      },
    );
    await expect.poll(() => page.locator("#log").innerText()).toMatch(/"event":"ready"/);
    const heard = await page.evaluate(async () => {
      const frame = (document.getElementById("deck") as HTMLIFrameElement).contentWindow!;
      const reveal: string[] = [];
      window.addEventListener("message", (e) => {
        if (typeof e.data === "string" && e.data.includes('"namespace":"reveal"')) reveal.push(e.data);
      });
      const until = (n: number) =>
        new Promise<void>((resolve) => {
          const check = () => (reveal.length >= n ? resolve() : requestAnimationFrame(check));
          check();
        });
      frame.postMessage(JSON.stringify({ method: "next" }), "*");
      frame.postMessage(JSON.stringify({ method: "getIndices" }), "*");
      await until(1);
      frame.postMessage(JSON.stringify({ method: "configure", args: [{ postMessageEvents: true }] }), "*");
      frame.postMessage(JSON.stringify({ method: "next" }), "*");
      await until(4);
      return reveal.map((r) => JSON.parse(r) as { eventName: string; method?: string });
    });
    // The first next (to slide 2) told nothing: events were off; the getter answered. Then configure, and the
    // next next (to step 1 of slide 2) is a fragment shown, then its callback.
    expect(heard.map((m) => m.method ?? m.eventName)).toEqual(["getIndices", "configure", "fragmentshown", "next"]);
  });
});
