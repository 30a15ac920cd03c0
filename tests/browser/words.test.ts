/**
 * Words for students: what the deck shows, and what it tells a screen reader, says what a number
 * means ("exactly the same", "the same to 15 digits"), never how a program writes it (1.1e-15,
 * 0.000000000000, NaN, Infinity, "differ by at most 0", "the kernel's"); and Bézier has its accent.
 */
import { describe, expect, it } from "vitest";
import { slides } from "../../src/slides/index.js";
import { deckShape, deckUrl, showStep, useBrowser } from "./harness.js";

const { open } = useBrowser();

/** What must not be read on a slide, with what is wrong with it. */
const PROBLEMS: readonly [string, RegExp][] = [
  ["a power of ten as a program writes it", /(?<![\p{L}_])\d+(?:\.\d+)?e[-+−]?\d+/iu],
  ["NaN", /\bNaN\b/],
  ["Infinity", /\binfinity\b/i],
  ["differ by at most", /differ by at most/i],
  ["more decimals than anyone reads", /\d\.\d{7,}/],
  ["the kernel", /\bkernel/i],
  ["undefined or null", /\b(?:undefined|null)\b|\[object /],
  ["Bezier without its accent", /Bezier/],
];

/** Each problem found in `text`, where it was found. */
const problems = (where: string, text: string): string[] =>
  PROBLEMS.filter(([, re]) => re.test(text)).map(([what, re]) => `${where}: ${what}: "${cut(text, re)}"`);

/** The text around the first match of re. */
function cut(text: string, re: RegExp): string {
  const i = text.search(re);
  return text.slice(Math.max(0, i - 40), i + 40).replace(/\s+/g, " ");
}

describe("words for students", () => {
  it("no slide, at its first or last step, shows or tells a screen reader a program's words", async () => {
    const { page, errors } = await open(deckUrl("index.html#/1"));
    const shape = await deckShape(page);
    expect(shape.map((s) => s.title)).toEqual(slides.map((s) => s.title));
    const found: string[] = [];
    for (const [i, slide] of shape.entries()) {
      for (const step of new Set([0, slide.steps])) {
        await showStep(page, i + 1, step);
        const texts = await page.evaluate(() => {
          const section = document.querySelector<HTMLElement>("section.slide:not([hidden])")!;
          // What is on screen (innerText leaves out what is hidden), and what a screen reader is told.
          const told = [...section.querySelectorAll("*")].flatMap((el) =>
            ["aria-label", "aria-valuetext", "aria-description", "title", "alt"]
              .map((a) => el.getAttribute(a))
              .filter((v): v is string => v !== null && el.closest("[aria-hidden=true]") === null),
          );
          const svgText = [...section.querySelectorAll("svg title, svg desc")].map((e) => e.textContent ?? "");
          return { seen: section.innerText, told: [...told, ...svgText].join("\n") };
        });
        found.push(...problems(`slide ${i + 1} step ${step}, seen`, texts.seen));
        found.push(...problems(`slide ${i + 1} step ${step}, told`, texts.told));
      }
    }
    // The deck's own words: the bar, the keys, the contents.
    const chrome = await page.evaluate(() =>
      [".bar", ".help-dialog", ".contents-dialog .overview-head", ".contents-list"]
        .map((s) => document.querySelector(s)?.textContent ?? "")
        .join("\n"),
    );
    found.push(...problems("the deck's bar and dialogs", chrome));
    // The speaker notes, printed and shown in the presenter view.
    slides.forEach((s, i) => found.push(...problems(`slide ${i + 1}'s notes`, s.notes)));
    expect(found).toEqual([]);
    expect(errors).toEqual([]);
  });

  it("finds what it looks for", () => {
    expect(problems("x", "They differ by at most 1.1e-15.")).toHaveLength(2);
    expect(problems("x", "the curve is unchanged (0.000000000000)")).toHaveLength(1);
    expect(problems("x", "f(t) is NaN; the kernel's Bezier curve")).toHaveLength(3);
    expect(problems("x", "the same to 15 digits, exactly the same, 1/3, Bézier, 2.5, step 1e")).toEqual([]);
  });
});
