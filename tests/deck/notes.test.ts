import katex from "katex";
import { describe, expect, it } from "vitest";
import { noteParagraphs } from "../../src/deck/print.js";
import { slides } from "../../src/slides/index.js";

/** The words of a text: the runs between spaces that hold a letter or a digit. */
const words = (text: string) => text.split(/\s+/).filter((w) => /[\p{L}\p{N}]/u.test(w));

describe("the speaker notes", () => {
  it("are written for every slide, each its own", () => {
    // The lecture's 28 pages come first, each section followed by its exercises; the parts beyond it after.
    const beyond = slides.findIndex((s) => s.part !== undefined);
    expect(
      slides.slice(0, beyond === -1 ? slides.length : beyond).filter((s) => s.exercise === undefined),
    ).toHaveLength(28);
    const seen = new Set(slides.map((s) => s.notes));
    expect(seen.size).toBe(slides.length);
  });

  for (const [i, slide] of slides.entries()) {
    describe(`slide ${i + 1}, ${slide.title}`, () => {
      it("has 60 to 200 words of notes, in paragraphs, with a question to ask the room", () => {
        const count = words(slide.notes).length;
        expect(count, `${count} words`).toBeGreaterThanOrEqual(60);
        expect(count, `${count} words`).toBeLessThanOrEqual(200);
        expect(slide.notes).toContain("?");
        expect(noteParagraphs(slide.notes).length).toBeGreaterThanOrEqual(2);
      });

      it("names every step as the slide names it", () => {
        const text = noteParagraphs(slide.notes).join(" ");
        const missing = slide.steps.filter((name) => !text.includes(name));
        expect(missing).toEqual([]);
      });

      it("has TeX that KaTeX reads without an error, and no stray $", () => {
        for (const p of noteParagraphs(slide.notes)) {
          expect(p.split("$").length % 2, `an unpaired $ in: ${p}`).toBe(1);
          for (const m of p.matchAll(/\$([^$]+)\$/g)) {
            expect(() => katex.renderToString(m[1]!, { throwOnError: true, strict: "error" }), m[1]).not.toThrow();
          }
        }
      });
    });
  }
});

describe("noteParagraphs", () => {
  it("splits notes at blank lines and makes line breaks and indents single spaces", () => {
    expect(noteParagraphs("\n    One line\n    and the next.\n\n    Two?\n  \n\n Three.\n")).toEqual([
      "One line and the next.",
      "Two?",
      "Three.",
    ]);
    expect(noteParagraphs("   ")).toEqual([]);
  });
});
