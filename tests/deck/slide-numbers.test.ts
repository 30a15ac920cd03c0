/**
 * No slide names another by its number ("slide 17", "slides 25 to 27"): the numbers shift whenever a slide comes
 * in before it (the exercise slides did). A slide names another by its title, as a link (`linkTo(title)`).
 * Read from the sources, where every text a slide shows, tells a screen reader or puts in its notes is written,
 * whatever step or state builds it.
 */
import { readdirSync, readFileSync } from "node:fs";
import { join, relative, resolve } from "node:path";
import { describe, expect, it } from "vitest";
import { slides } from "../../src/slides/index.js";

const ROOT = resolve(import.meta.dirname, "../..");
/** Where the slides' words are written: the slides, the exercises they pose, the lecture's data and words. */
const FOLDERS = ["src/slides", "src/exercises", "src/lecture"];

/** "slide 17", "Slides 25 to 27", "slide 8's": a slide by its number. */
const NUMBERED = /\bslides?\s+\d+/i;

/** Every .ts file under a folder. */
function sources(folder: string): string[] {
  return readdirSync(folder, { withFileTypes: true }).flatMap((e) =>
    e.isDirectory() ? sources(join(folder, e.name)) : e.name.endsWith(".ts") ? [join(folder, e.name)] : [],
  );
}

/** Each line of `text` that names a slide by its number, as "where:line: text". */
function numbered(where: string, text: string): string[] {
  return text.split("\n").flatMap((line, i) => (NUMBERED.test(line) ? [`${where}:${i + 1}: ${line.trim()}`] : []));
}

describe("slides name each other by title, never by number", () => {
  it("no slide's source says 'slide <number>'", () => {
    const found = FOLDERS.flatMap((folder) =>
      sources(resolve(ROOT, folder)).flatMap((file) => numbered(relative(ROOT, file), readFileSync(file, "utf8"))),
    );
    expect(found).toEqual([]);
  });

  it("no slide's title, steps or notes say it", () => {
    const found = slides.flatMap((s, i) =>
      numbered(`slide ${i + 1} (${s.title})`, [s.title, ...s.steps, s.notes].join("\n")),
    );
    expect(found).toEqual([]);
  });

  it("finds what it looks for", () => {
    expect(numbered("x", "with the knot insertion of slide 17: the same")).toHaveLength(1);
    expect(numbered("x", "Decoupling (Slides 25 to 27) in two directions")).toHaveLength(1);
    expect(numbered("x", 'the page "The Knot Insertion"; a slide of its own; 17 slides; pages: "17"')).toEqual([]);
  });
});
