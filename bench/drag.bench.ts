/**
 * npm run bench, second part: the script time per pointer move while a point of a 1000-point
 * spline drawn at full resolution is dragged in Chromium (target: a median under 4 ms, a quarter
 * of a 60 Hz frame). It measures the move handler in the page (performance.now() around it) and,
 * from Chromium's own counters, all script time per move: with the deck's redraw of only what
 * changed (the kernel recomputing only the Bezier pieces on the moved point's support), then for
 * comparison with only what changed redrawn but every piece of a spline checked and computed anew
 * on each move (as before withPoint), and with a full redraw.
 */
import { resolve } from "node:path";
import { createServer } from "vite";
import { chromium } from "playwright-core";
import { launchChromium } from "../tests/browser/setup.js";

const MOVES = 300;

const median = (xs: number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)]!;
};
/** The mean as well: Chromium rounds performance.now() to 0.1 ms, and the mean of 300 moves sees below that. */
const mean = (xs: number[]) => xs.reduce((a, b) => a + b, 0) / xs.length;
const quantile = (xs: number[], q: number) => [...xs].sort((a, b) => a - b)[Math.floor(q * (xs.length - 1))]!;

async function main(): Promise<void> {
  const server = await createServer({
    root: resolve(import.meta.dirname, ".."),
    logLevel: "warn",
    server: { port: 0, host: "127.0.0.1" },
  });
  await server.listen();
  const address = server.httpServer!.address();
  const port = typeof address === "object" && address !== null ? address.port : 0;
  const { browser } = await launchChromium((options) => chromium.launch(options));
  console.log(
    `\nDragging one point of a 1000-point cubic spline in Chromium ${browser.version()}, ${MOVES} pointer moves.`,
  );
  for (const mode of ["changed", "rebuild", "full"] as const) {
    const page = await browser.newPage({ viewport: { width: 1240, height: 560 } });
    await page.goto(`http://127.0.0.1:${port}/bench/drag.html?mode=${mode}`);
    await page.waitForSelector("body[data-ready=true]");
    const samples = await page.evaluate(() => (window as unknown as { __samples: number }).__samples);
    const handle = page.locator("circle.handle").nth(500);
    const box = (await handle.boundingBox())!;
    const cdp = await page.context().newCDPSession(page);
    await cdp.send("Performance.enable");
    const script = async () =>
      ((await cdp.send("Performance.getMetrics")).metrics.find((m) => m.name === "ScriptDuration")?.value ?? 0) * 1000;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    // Warm-up moves, not counted.
    for (let k = 0; k < 30; k++) await page.mouse.move(box.x + 2, box.y + 2 + (k % 20));
    await page.evaluate(() => ((window as unknown as { __dragTimes: number[] }).__dragTimes.length = 0));
    const before = await script();
    for (let k = 0; k < MOVES; k++) await page.mouse.move(box.x + 2 + (k % 7), box.y + 2 - 40 * Math.sin(k / 15));
    const after = await script();
    await page.mouse.up();
    const times = await page.evaluate(() => (window as unknown as { __dragTimes: number[] }).__dragTimes);
    const label = {
      changed: "deck figures (redraw what changed)",
      rebuild: "what changed, all pieces rebuilt",
      full: "full redraw on every move",
    }[mode];
    console.log(
      `  ${label.padEnd(36)} handler median ${median(times).toFixed(2)} ms (mean ${mean(times).toFixed(2)}), ` +
        `90th percentile ${quantile(times, 0.9).toFixed(2)} ms; ` +
        `all script ${((after - before) / MOVES).toFixed(2)} ms per move ` +
        `(${times.length} moves, ${samples.toLocaleString("en")} path commands)`,
    );
    await page.close();
  }
  await browser.close();
  await server.close();
}

main().catch((e: unknown) => {
  console.error(e);
  process.exit(1);
});
