import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import { describe, expect, it } from "vitest";
import { deckShape, deckUrl, settledAddress, showStep, useBrowser } from "./harness.js";

const { open } = useBrowser();
const axeSource = readFileSync(createRequire(import.meta.url).resolve("axe-core/axe.min.js"), "utf8");

interface Violation {
  id: string;
  impact: string | null;
  help: string;
  nodes: { target: string[] }[];
}

describe("accessibility", () => {
  it("has no serious or critical axe-core violation on any slide or step", async () => {
    const { page } = await open(deckUrl("index.html"));
    const shape = await deckShape(page);
    await page.addScriptTag({ content: axeSource });
    const found: string[] = [];
    for (const [i, slide] of shape.entries()) {
      for (let step = 0; step <= slide.steps; step++) {
        await page.evaluate(([s, k]) => (location.hash = `#/${s}/${k}`), [i + 1, step]);
        await page.waitForFunction(
          ([s, k]) =>
            document.querySelector(".deck")?.getAttribute("data-slide") === String(s) &&
            document.querySelector(".deck")?.getAttribute("data-step") === String(k),
          [i + 1, step],
        );
        const violations = await page.evaluate(async () => {
          const axe = (
            window as unknown as { axe: { run(c: unknown, o: unknown): Promise<{ violations: Violation[] }> } }
          ).axe;
          // The slide on screen and the deck's bar (hidden slides are out of reach of everyone).
          const result = await axe.run(
            { include: [["section.slide:not([hidden])"], [".bar"]] },
            { resultTypes: ["violations"] },
          );
          return result.violations.map((v) => ({
            id: v.id,
            impact: v.impact,
            help: v.help,
            nodes: v.nodes.map((n) => ({ target: n.target })),
          }));
        });
        for (const v of violations) {
          if (v.impact === "serious" || v.impact === "critical")
            found.push(
              `slide ${i + 1} step ${step}: ${v.id} (${v.impact}) ${v.help}: ` +
                v.nodes.map((n) => n.target.join(" ")).join(", "),
            );
        }
      }
    }
    expect(found).toEqual([]);
    await page.context().close();
  }, 300_000);

  it("has no serious or critical axe-core violation in the dark and contrast themes at each last step", async () => {
    const found: string[] = [];
    for (const theme of ["dark", "contrast"]) {
      const { page } = await open(deckUrl(`index.html?theme=${theme}`));
      expect(await page.evaluate(() => document.documentElement.dataset.theme)).toBe(theme);
      const shape = await deckShape(page);
      await page.addScriptTag({ content: axeSource });
      for (const [i, slide] of shape.entries()) {
        await page.evaluate(([s, k]) => (location.hash = `#/${s}/${k}`), [i + 1, slide.steps]);
        await page.waitForFunction(
          ([s, k]) =>
            document.querySelector(".deck")?.getAttribute("data-slide") === String(s) &&
            document.querySelector(".deck")?.getAttribute("data-step") === String(k),
          [i + 1, slide.steps],
        );
        const violations = await page.evaluate(async () => {
          const axe = (
            window as unknown as { axe: { run(c: unknown, o: unknown): Promise<{ violations: Violation[] }> } }
          ).axe;
          const result = await axe.run(
            { include: [["section.slide:not([hidden])"], [".bar"]] },
            { resultTypes: ["violations"] },
          );
          return result.violations.map((v) => ({
            id: v.id,
            impact: v.impact,
            help: v.help,
            nodes: v.nodes.map((n) => ({ target: n.target })),
          }));
        });
        for (const v of violations) {
          if (v.impact === "serious" || v.impact === "critical")
            found.push(
              `${theme}, slide ${i + 1} step ${slide.steps}: ${v.id} (${v.impact}) ${v.help}: ` +
                v.nodes.map((n) => n.target.join(" ")).join(", "),
            );
        }
      }
      await page.context().close();
    }
    expect(found).toEqual([]);
  }, 300_000);

  it("announces the slide change once, names every figure by what it shows, focuses the new title", async () => {
    const { page } = await open(deckUrl("index.html#/1"));
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => page.locator(".announcer").innerText()).toMatch(/^Slide 2 of \d+: An Issue$/);
    expect(await page.evaluate(() => document.activeElement?.textContent)).toBe("An Issue");
    const labels = await page
      .locator("section.slide:not([hidden]) svg.figure")
      .evaluateAll((svgs) => svgs.map((s) => s.getAttribute("aria-label") ?? ""));
    expect(labels.length).toBeGreaterThan(0);
    for (const label of labels) expect(label.length).toBeGreaterThan(20);
    // A step within the slide announces nothing new, even a few frames later.
    await page.keyboard.press("ArrowRight");
    await page.waitForTimeout(150);
    expect(await page.locator(".announcer").innerText()).toMatch(/^Slide 2 of \d+: An Issue$/);
    await page.context().close();
  });

  it("says where a point went after every arrow key that moves it, on every slide", async () => {
    const { page, errors } = await open(deckUrl("index.html#/1"));
    const shape = await deckShape(page);
    const silent: string[] = [];
    let tried = 0;
    const controls = "section.slide:not([hidden]) :is(circle[data-drag][aria-label], [role=slider])";
    const painted = () =>
      page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    for (const [i, slide] of shape.entries()) {
      await showStep(page, i + 1, slide.steps);
      const count = await page.locator(controls).count();
      // The first three points of each figure-bearing slide (a surface has 25: three say enough).
      for (let c = 0; c < Math.min(count, 3); c++) {
        for (const [key, back] of [
          ["ArrowUp", "ArrowDown"],
          ["ArrowRight", "ArrowLeft"],
        ] as const) {
          const control = (await page.locator(controls).nth(c).elementHandle())!;
          await control.focus();
          // Read by the element itself: a key that turns the page leaves it hidden, not gone.
          const read = () =>
            control.evaluate((e) => ({
              name: `${e.getAttribute("aria-label")} ${e.getAttribute("aria-valuetext") ?? ""}`,
              box: JSON.stringify(e.getBoundingClientRect()),
              // Where the deck is (the address follows it a little later).
              at: ["data-slide", "data-step"].map((a) => document.querySelector(".deck")?.getAttribute(a)).join("/"),
            }));
          const before = await read();
          await page.keyboard.press(key);
          await painted();
          const after = await read();
          // A key a point cannot use turns the page: that is not a move.
          if (after.at !== before.at) {
            // Back, once the address has caught up (a link to where it already is goes nowhere).
            await settledAddress(page);
            await showStep(page, i + 1, slide.steps);
            continue;
          }
          if (after.box === before.box) continue;
          tried++;
          if (after.name === before.name) silent.push(`slide ${i + 1}, ${key}: "${before.name.trim()}"`);
          await control.focus();
          await page.keyboard.press(back);
          await painted();
        }
      }
    }
    expect(tried).toBeGreaterThan(100);
    expect(silent).toEqual([]);
    expect(errors).toEqual([]);
    await page.context().close();
  }, 120_000);
});
