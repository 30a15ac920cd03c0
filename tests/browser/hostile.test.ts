import { describe, expect, it } from "vitest";
import { deckShape, deckUrl, useBrowser } from "./harness.js";

const { open } = useBrowser();

const huge = "1e308";
const many = (n: number, text: string, sep = ",") => Array.from({ length: n }, () => text).join(sep);
/** Link edits a careless or hostile reader might send, for every key the slides read. */
const HOSTILE = [
  `p=${many(7, `${huge},${huge}`, ";")}`,
  `p=${many(7, "NaN,1", ";")}`,
  `p=${many(4000, "1,1", ";")}`,
  `v=${many(7, huge)}`,
  `v=${many(7, "-Infinity")}`,
  `t=${huge}`,
  "t=5e-324",
  "t=abc",
  `n=${huge}`,
  "n=2.5",
  `d=${huge}`,
  `free=${many(3, huge)}`,
  `plane=${many(5, `${huge},-${huge}`, ";")}`,
  `ins=${many(4000, "1/3")}`,
  "knots=-1e308,-1e308,-1e308,1e308,1e308,1e308&degree=3",
  "knots=0,0,0,5e-324,5e-324,5e-324&degree=3",
  "knots=0,0,0,1,1,1&degree=1e9",
  "degree=1e9",
  `knots=${many(5000, "0")}&degree=3`,
  "moved=maybe",
  "%E0%A4%A=1",
  // The surfaces: the net of heights, the view, the two parameters.
  `net=${many(25, huge)}`,
  `net=${many(25, "NaN")}`,
  `net=${many(4000, "1")}`,
  `turn=${huge}&tilt=-${huge}`,
  "turn=abc&tilt=1e9",
  `u=${huge}&v=NaN`,
  "u=5e-324&v=-5e-324",
];

describe("hostile links", () => {
  it("never draw a NaN or an infinity, print no console error, and say what they refused", async () => {
    const { page, errors } = await open(deckUrl("index.html#/1"));
    const shape = await deckShape(page);
    const painted = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => setTimeout(r))));
    const bad: string[] = [];
    for (const [i, slide] of shape.entries()) {
      for (const step of [0, slide.steps]) {
        for (const query of HOSTILE) {
          await page.evaluate((h) => (location.hash = h), `#/${i + 1}/${step}?${query}`);
          await painted();
          const found = await page.evaluate(() =>
            [...document.querySelectorAll("section.slide:not([hidden]) svg *")]
              .flatMap((el) => [...el.attributes].map((a) => `${el.tagName} ${a.name}="${a.value}"`))
              .filter((a) => /NaN|Infinity/.test(a)),
          );
          if (found.length > 0) bad.push(`slide ${i + 1}/${step} ?${query.slice(0, 40)}: ${found[0]!.slice(0, 120)}`);
        }
      }
    }
    expect(bad).toEqual([]);
    expect(errors).toEqual([]);
    // Each refusal says what it refused and what is allowed, and the slide keeps what it showed.
    const say = async (hash: string) => {
      await page.evaluate((h) => (location.hash = h), hash.replace(/\?.*/, ""));
      await painted();
      await page.evaluate((h) => (location.hash = h), hash);
      await painted();
      return page.locator(".toast").innerText();
    };
    const knots = shape.findIndex((s) => s.title === "Knot Vector") + 1;
    expect(await say(`#/${knots}?knots=-1e308,-1e308,-1e308,1e308,1e308,1e308&degree=3`)).toMatch(
      new RegExp(
        String.raw`^The knot vector in this link was refused: ` +
          String.raw`Knots must lie between -1000000 and 1000000; knot 1 is -1e\+308\. The slide keeps`,
      ),
    );
    expect(await say(`#/${knots}?knots=${many(5000, "0")}&degree=3`)).toMatch(/too long to be read|at most 200/);
    const insertion = shape.findIndex((s) => s.title === "The Knot Insertion") + 1;
    expect(await say(`#/${insertion}?t=${huge}`)).toBe(
      'The knot to insert in this link ("1e308") must be a number from 0 to 4. The slide keeps what it showed.',
    );
  });
});
