/**
 * Screenshots of chosen slides and steps, to look at while working on a slide:
 *   npx tsx tests/tools/shoot.ts OUT_DIR 17/0 17/3 "18/2?p=..." [--phone] [--motion] [--theme=dark] [--zoom=1.5]
 * It builds the single-file deck into OUT_DIR (once per call) and saves OUT_DIR/<slide>-<step>.png,
 * at 1280x720 (or 390x844 with --phone); with --theme=dark (light, contrast, system) in that theme
 * (the address's ?theme=), with --zoom the back-row zoom (as the reader's + keys leave it, kept
 * in localStorage): <slide>-<step>-dark.png. On an exercise slide, --answer=TEXT types TEXT into the answer
 * field and presses Check, and --help then opens the hint and the worked solution (<slide>-<step>-answered.png).
 * Prints console errors it saw.
 */
import { resolve } from "node:path";
import { chromium } from "playwright-core";
import { launchChromium } from "../browser/setup.js";
import { formatStored, STORAGE_KEY } from "../../src/deck/view.js";
import { buildSingleFile } from "./singleFile.js";

const [out, ...rest] = process.argv.slice(2);
if (out === undefined) throw new Error("usage: shoot.ts OUT_DIR SLIDE/STEP ... [--phone]");
const phone = rest.includes("--phone");
const motion = rest.includes("--motion");
const theme = rest.find((a) => a.startsWith("--theme="))?.slice("--theme=".length) ?? null;
const zoom = rest.find((a) => a.startsWith("--zoom="))?.slice("--zoom=".length) ?? null;
const answer = rest.find((a) => a.startsWith("--answer="))?.slice("--answer=".length) ?? null;
const help = rest.includes("--help");
const targets = rest.filter((a) => !a.startsWith("--"));
const single = await buildSingleFile(out);
const { browser } = await launchChromium((o) => chromium.launch(o));
try {
  const context = await browser.newContext({
    viewport: phone ? { width: 390, height: 844 } : { width: 1280, height: 720 },
    reducedMotion: motion ? "no-preference" : "reduce",
  });
  if (zoom !== null) {
    const stored = formatStored({ theme: "system", zoom: Number(zoom) });
    await context.addInitScript(([k, v]) => localStorage.setItem(k, v), [STORAGE_KEY, stored] as const);
  }
  const page = await context.newPage();
  page.on("console", (m) => {
    if (m.type() === "error") console.log(`console error: ${m.text()}`);
  });
  page.on("pageerror", (e) => console.log(`page error: ${String(e)}`));
  for (const t of targets) {
    const query = theme === null ? "" : `?theme=${theme}`;
    await page.goto(`file://${single}${query}#/${t}`);
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    await page.waitForFunction(() => document.documentElement.dataset.animating !== "true");
    if (answer !== null) {
      const panel = page.locator("section.slide:not([hidden]) .exercise:not([hidden])");
      await panel.locator("input").fill(answer);
      await panel.locator(".exercise-check").click();
      await panel.locator(".exercise-verdict:not(:empty)").waitFor();
      if (help) {
        await panel.locator(".exercise-hint-button").click();
        await panel.locator(".exercise-solution-button").click();
      }
    }
    const done = answer === null ? "" : "-answered";
    const looks = `${theme === null ? "" : `-${theme}`}${zoom === null ? "" : `-zoom${zoom}`}`;
    const suffix = `${phone ? "-phone" : ""}${looks}${done}`;
    const file = resolve(out, `${t.replace(/[/?&=,;]/g, "-").slice(0, 60)}${suffix}.png`);
    await page.screenshot({ path: file });
    console.log(file);
  }
} finally {
  await browser.close();
}
