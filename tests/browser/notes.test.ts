import { describe, expect, it } from "vitest";
import { noteParagraphs } from "../../src/deck/print.js";
import { slides } from "../../src/slides/index.js";
import { deckShape, deckUrl, SHOTS, useBrowser } from "./harness.js";

const { open } = useBrowser();

/** What one printed notes page holds, read from the page. */
interface NotesPage {
  title: string;
  heading: string;
  built: boolean;
  later: number;
  steps: string[];
  paragraphs: number;
  text: string;
  formulas: number;
  texErrors: number;
  fontSize: number;
  clipped: boolean;
  overlap: boolean;
  inside: boolean;
}

describe("?print=notes", () => {
  it("prints one page per slide: the slide at its last step and its notes, readable and unclipped", async () => {
    const shape = await (async () => {
      const { page } = await open(deckUrl("index.html"));
      const s = await deckShape(page);
      await page.context().close();
      return s;
    })();
    expect(shape.map((s) => s.title)).toEqual(slides.map((s) => s.title));

    const { page, errors } = await open(deckUrl("index.html?print=notes"));
    await page.evaluate(() => document.fonts.ready.then(() => true));
    expect(Number(await page.locator("#print").getAttribute("data-pages"))).toBe(slides.length);
    expect(await page.locator(".print-page").count()).toBe(slides.length);

    const pages = await page.locator(".notes-page").evaluateAll((sections) =>
      sections.map((section): NotesPage => {
        const box = (sel: string) => section.querySelector(sel)!.getBoundingClientRect();
        const [frame, column, whole] = [
          box(".notes-slide-frame"),
          box(".notes-column"),
          section.getBoundingClientRect(),
        ];
        const text = section.querySelector<HTMLElement>(".notes-text")!;
        const within = (r: DOMRect) =>
          r.left >= whole.left - 0.5 &&
          r.right <= whole.right + 0.5 &&
          r.top >= whole.top - 0.5 &&
          r.bottom <= whole.bottom + 0.5;
        return {
          title: section.querySelector(".notes-slide .slide-title")?.textContent ?? "",
          heading: section.querySelector(".notes-heading")?.textContent ?? "",
          built: (section.querySelector(".notes-slide .slide-body")?.childElementCount ?? 0) > 0,
          later: section.querySelectorAll(".notes-slide .later").length,
          steps: [...section.querySelectorAll("ol.notes-steps li")].map((li) => li.textContent ?? ""),
          paragraphs: text.querySelectorAll(":scope > p").length,
          text: text.innerText,
          formulas: text.querySelectorAll(".katex").length,
          texErrors: text.querySelectorAll(".katex-error").length,
          fontSize: parseFloat(getComputedStyle(text).fontSize),
          clipped: text.scrollHeight > text.clientHeight + 1,
          overlap: frame.right > column.left && column.right > frame.left,
          inside: within(frame) && within(column),
        };
      }),
    );
    expect(pages).toHaveLength(slides.length);
    pages.forEach((p, i) => {
      const slide = slides[i]!;
      const where = `page ${i + 1}, ${slide.title}`;
      expect(p.title, where).toBe(slide.title);
      expect(p.heading, where).toBe(`Notes: ${slide.title}`);
      expect(p.built, `${where}: the slide is drawn`).toBe(true);
      expect(p.later, `${where}: everything of its last step is shown`).toBe(0);
      expect(p.steps, where).toEqual(slide.steps);
      expect(p.paragraphs, where).toBe(noteParagraphs(slide.notes).length);
      expect(p.text, where).toContain("?");
      expect(p.text.split(/\s+/).filter((w) => /\w/.test(w)).length, where).toBeGreaterThanOrEqual(60);
      expect(p.formulas, `${where}: every $...$ typeset`).toBe(slide.notes.split("$").length >> 1);
      expect(p.texErrors, where).toBe(0);
      expect(p.fontSize, `${where}: type large enough to read`).toBeGreaterThanOrEqual(12.5);
      expect(p.clipped, `${where}: the notes fit their column`).toBe(false);
      expect(p.overlap, `${where}: slide and notes side by side`).toBe(false);
      expect(p.inside, `${where}: slide and notes on the page`).toBe(true);
    });

    // Each page is a 1280x720 page when printed.
    const size = await page.locator(".notes-page").first().boundingBox();
    expect([size?.width, size?.height]).toEqual([1280, 720]);
    for (const n of [1, 6, 19, 26]) {
      await page
        .locator(".notes-page")
        .nth(n - 1)
        .screenshot({ path: `${SHOTS}/notes-page-${n}.png` });
    }
    await page.emulateMedia({ media: "print" });
    const pdf = await page.pdf({ width: "1280px", height: "720px", printBackground: true, preferCSSPageSize: true });
    expect((pdf.toString("latin1").match(/\/Type\s*\/Page[^s]/g) ?? []).length).toBe(slides.length);
    expect(errors).toEqual([]);
  });

  it("leaves ?print as it was: every step of every slide, without notes", async () => {
    const { page, errors } = await open(deckUrl("index.html?print"));
    const expected = slides.reduce((n, s) => n + s.steps.length + 1, 0);
    expect(await page.locator(".print-page").count()).toBe(expected);
    expect(await page.locator(".notes-page, .notes-text").count()).toBe(0);
    expect(errors).toEqual([]);
  });
});
