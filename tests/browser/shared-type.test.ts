import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { inChromium, on, url, useBrowser } from "./harness.js";

const { open } = useBrowser();
const PHONE = { viewport: { width: 390, height: 844 }, hasTouch: true };

/** The fonts Chromium drew each matching element's own text with (its family name, and whether the page gave it). */
async function fontsOf(page: Page, selector: string): Promise<{ text: string; fonts: string[] }[]> {
  await page.evaluate(() => document.fonts.ready.then(() => true));
  const cdp = await page.context().newCDPSession(page);
  await cdp.send("DOM.enable");
  await cdp.send("CSS.enable");
  const { root } = await cdp.send("DOM.getDocument", { depth: -1 });
  const { nodeIds } = await cdp.send("DOM.querySelectorAll", {
    nodeId: root.nodeId,
    selector: `section.slide:not([hidden]) :is(${selector})`,
  });
  const found = [];
  for (const nodeId of nodeIds) {
    const { fonts } = await cdp.send("CSS.getPlatformFontsForNode", { nodeId });
    const { outerHTML } = await cdp.send("DOM.getOuterHTML", { nodeId });
    found.push({
      text: outerHTML.replace(/<[^>]*>/g, "").slice(0, 60),
      fonts: fonts.map((f) => `${f.familyName}${f.isCustomFont ? "" : " (the system's)"}`),
    });
  }
  await cdp.detach();
  return found;
}

describe("The knot vector's field", () => {
  const slides = [
    "Free Dimensions",
    "Knot Vector",
    "Interpretation: More Examples",
    "The General Case",
    "Basis Functions: any knot vector",
    "Decoupling",
    "Decoupling: the insertions",
    "Decoupling: the Bézier pieces",
  ] as const;
  for (const [size, options] of [
    ["the stage", {}],
    ["a phone", PHONE],
  ] as const) {
    it(`shows its whole knot vector, within its row, on ${size}`, async () => {
      for (const title of slides) {
        const { page, errors } = await open(url(title, "/0"), options);
        const fields = await on(page, ".knot-text").evaluateAll((inputs) =>
          (inputs as HTMLInputElement[]).map((input) => {
            const style = getComputedStyle(input);
            const context = document.createElement("canvas").getContext("2d")!;
            context.font = style.font;
            const inside = input.clientWidth - parseFloat(style.paddingLeft) - parseFloat(style.paddingRight);
            const box = input.getBoundingClientRect();
            const row = input.closest(".knot-editor")!.getBoundingClientRect();
            return {
              value: input.value,
              text: context.measureText(input.value).width,
              inside,
              right: box.right,
              rowRight: row.right,
            };
          }),
        );
        expect(fields.length, title).toBeGreaterThan(0);
        for (const f of fields) {
          expect(f.value, title).toMatch(/^\[.*\]$/);
          // The whole value in the field's box (scaled as the stage is: the box is measured as laid out).
          expect(f.text, `${title}: ${f.value}`).toBeLessThanOrEqual(f.inside);
          expect(f.right, `${title}: ${f.value}`).toBeLessThanOrEqual(f.rowRight + 0.5);
        }
        expect(errors).toEqual([]);
        await page.context().close();
      }
    });
  }
  it("grows with what is typed, and the degree keeps to its label", async () => {
    const { page } = await open(url("Knot Vector", "/0"));
    const width = () => on(page, ".knot-text").evaluate((i) => i.getBoundingClientRect().width);
    const before = await width();
    await on(page, ".knot-text").fill("0 0 0 1 1 2 2 3 3 4 4 4");
    expect(await width()).toBeGreaterThan(before);
    const [label, degree] = await on(page, ".knot-degree-field > *").evaluateAll((els) =>
      els.map((e) => e.getBoundingClientRect().toJSON() as DOMRect),
    );
    // On one line: the label just left of its field.
    expect(Math.abs(label!.y + label!.height / 2 - (degree!.y + degree!.height / 2))).toBeLessThan(4);
    expect(degree!.x).toBeGreaterThan(label!.right);
  });
});

describe("Wrap-Up's links on a phone", () => {
  it("stand in rows of their own, over no line of the text", async () => {
    const { page, errors } = await open(url("Wrap-Up"), PHONE);
    const { links, lines } = await page.evaluate(() => {
      const slide = document.querySelector("section.slide:not([hidden])")!;
      const rects = (r: DOMRectList | DOMRect[]) => [...r].map((b) => ({ top: b.top, bottom: b.bottom, x: b.x }));
      // Each line of the words around the links: every text node of the slide outside them.
      const lines: { top: number; bottom: number; x: number }[] = [];
      const walk = document.createTreeWalker(slide, NodeFilter.SHOW_TEXT);
      for (let n = walk.nextNode(); n !== null; n = walk.nextNode()) {
        if (n.parentElement?.closest(".wrap-links, .slide-title, .slide-reset") || n.textContent!.trim() === "")
          continue;
        const range = document.createRange();
        range.selectNodeContents(n);
        lines.push(...rects(range.getClientRects()));
      }
      const links = [...slide.querySelectorAll(".wrap-links a")].map(
        (a) => a.getBoundingClientRect().toJSON() as DOMRect,
      );
      return { links, lines };
    });
    expect(links).toHaveLength(11);
    for (const box of links) {
      expect(box.height).toBeGreaterThanOrEqual(44);
      const over = lines.filter((l) => l.bottom > box.top + 0.5 && l.top < box.bottom - 0.5);
      expect(over, `a link at y ${Math.round(box.top)}`).toEqual([]);
    }
    expect(errors).toEqual([]);
  });
});

describe("The body text's letters", () => {
  it.skipIf(!inChromium())("draws the é of Bézier in the deck's own fonts, as the rest of the word", async () => {
    const { page } = await open(url("Greville Abscissa"));
    const found = (await fontsOf(page, "p")).filter((p) => p.text.includes("Bézier"));
    expect(found.length).toBeGreaterThan(0);
    for (const p of found) {
      expect(
        p.fonts.filter((f) => f.endsWith("(the system's)")),
        p.text,
      ).toEqual([]);
      expect(p.fonts, p.text).toContain("Deck Text");
    }
  });
  it.skipIf(!inChromium())(
    "draws the primes of f′ and f″ in the deck's own font, in figure labels and tables",
    async () => {
      const { page } = await open(url("Piece-wise Polynomials: the picture", "/4"));
      const primed = (await fontsOf(page, "text.axis-name, th")).filter((e) => /[′″]/.test(e.text));
      expect(primed.map((e) => e.text)).toEqual(["f′", "f″", "f′", "f″"]);
      for (const e of primed) expect(e.fonts, e.text).toContain("Deck Text");
    },
  );
});
