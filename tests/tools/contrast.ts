/**
 * The contrast of every visible mark and text on chosen slides and steps, in each theme:
 *   npx tsx tests/tools/contrast.ts OUT_DIR 2/4 10/3 17/4 [--themes=light,dark,contrast] [--all]
 * (a theme prefers-contrast or prefers-dark: none chosen, the system asks for it). It builds the
 * single-file deck into OUT_DIR and prints, per theme and step, the lowest contrast
 * of a mark and of a text with what has it (--all: every step of every slide).
 */
import { chromium } from "playwright-core";
import { launchChromium } from "../browser/setup.js";
import { DECOR, contrastProbe, type Seen } from "../browser/contrast.js";
import { buildSingleFile } from "./singleFile.js";

const [out, ...rest] = process.argv.slice(2);
if (out === undefined) throw new Error("usage: contrast.ts OUT_DIR SLIDE/STEP ... [--themes=light,dark] [--all]");
const themes = (rest.find((a) => a.startsWith("--themes="))?.slice(9) ?? "light,dark,contrast").split(",");
const single = await buildSingleFile(out);
const { browser } = await launchChromium((o) => chromium.launch(o));
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 764 }, reducedMotion: "reduce" });
  // tsx keeps function names with a helper the page does not have.
  await page.addInitScript({ content: "globalThis.__name = (f) => f;" });
  const file = `file://${single}`;
  let targets = rest.filter((a) => !a.startsWith("--"));
  if (rest.includes("--all")) {
    await page.goto(`${file}#/1`);
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    const shape = await page.$$eval(".contents-list > li > button, .overview-tile button", (bs) =>
      bs.map((b) => Number((b as HTMLElement).dataset.steps ?? 0)),
    );
    targets = shape.flatMap((steps, i) => Array.from({ length: steps + 1 }, (_, k) => `${i + 1}/${k}`));
  }
  for (const theme of themes) {
    // prefers-contrast / prefers-dark: no theme chosen, the system asks for more contrast or a dark scheme.
    await page.emulateMedia({
      contrast: theme === "prefers-contrast" ? "more" : null,
      colorScheme: theme === "prefers-dark" ? "dark" : null,
    });
    const query = theme.startsWith("prefers-") ? "" : `?theme=${theme}`;
    let marks = Infinity;
    let text = Infinity;
    for (const t of targets) {
      await page.goto(`${file}${query}#/${t}`);
      await page.waitForSelector("[data-ready=true]", { state: "attached" });
      await page.waitForFunction(() => document.documentElement.dataset.animating !== "true");
      const seen: Seen[] = await page.evaluate(contrastProbe, {
        scopes: ["section.slide:not([hidden])", ".bar"],
        decor: DECOR,
      });
      const low = (k: Seen["kind"]) =>
        seen.filter((s) => s.kind === k).sort((a, b) => a.ratio - b.ratio)[0] ?? { ratio: Infinity, what: "-" };
      const [m, x] = [low("mark"), low("text")];
      marks = Math.min(marks, m.ratio);
      text = Math.min(text, x.ratio);
      const bad = seen.filter((s) => s.ratio < (s.kind === "mark" ? 3 : 4.5));
      console.log(
        `${theme} ${t}: marks ${m.ratio} (${m.what}), text ${x.ratio} (${x.what})` +
          (bad.length > 0 ? `\n   below: ${[...new Set(bad.map((b) => `${b.what} ${b.ratio}`))].join("; ")}` : ""),
      );
    }
    console.log(`== ${theme}: lowest mark ${marks}, lowest text ${text}`);
  }
} finally {
  await browser.close();
}
