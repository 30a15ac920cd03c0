/**
 * npm run bench, third part: the deck in Chromium as on a five-year-old classroom laptop, the CPU
 * slowed 4 times through the DevTools protocol (and, for comparison, at full speed), with each
 * figure printed beside its target (issue 11). Three cold runs (a fresh browser context each):
 *   - slide change: from the key press to the first painted frame of the next slide, first visit
 *     and revisit, every slide;
 *   - step change: from the key press to the first painted frame of the next step, and the frames a
 *     step's tween drops (at 60 Hz), every slide with steps;
 *   - dragging: script time per pointer move (Chromium's own ScriptDuration), every slide with a
 *     point to drag;
 *   - first load of #/1 over a slow connection (150 ms round trip, 1.6 Mbit/s), served gzipped as
 *     a web server would: first paint, text painted, the slide painted, the deck ready, and the
 *     JavaScript it loaded for it (gzip).
 * Before each key press the page has had idle time, as a lecturer talks before the next key.
 *   npx tsx bench/deck.bench.ts [--rates 4,1] [--runs 3] [--slides 1-28] [--parts slides,drag,load]
 *     [--verbose: the first load's requests, and every slide's drag]
 * No figure here is an assertion: the bench prints, the reader compares.
 */
import { createServer } from "node:http";
import { readFile, stat } from "node:fs/promises";
import { mkdtempSync } from "node:fs";
import { tmpdir } from "node:os";
import { extname, join, normalize, resolve } from "node:path";
import { gzipSync } from "node:zlib";
import { build } from "vite";
import { chromium, type Browser, type Page } from "playwright-core";
import { launchChromium } from "../tests/browser/setup.js";

const args = process.argv.slice(2);
const option = (name: string, fallback: string): string => {
  const i = args.indexOf(name);
  return i < 0 ? fallback : args[i + 1]!;
};
const RATES = option("--rates", "4,1").split(",").map(Number);
const RUNS = Number(option("--runs", "3"));
const [FIRST, LAST] = option("--slides", "1-99").split("-").map(Number) as [number, number];
/** What to measure: slides (changes and steps), drag, load; all by default. */
const PARTS = new Set(option("--parts", "slides,drag,load").split(","));
/** --verbose: the first load's requests, in order, with their times. */
const VERBOSE = args.includes("--verbose");

const root = resolve(import.meta.dirname, "..");
const out = mkdtempSync(join(tmpdir(), "deck-bench-"));

const quantile = (xs: readonly number[], q: number): number => {
  if (xs.length === 0) return NaN;
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.ceil(q * s.length) - 1)]!;
};
const median = (xs: readonly number[]) => quantile(xs, 0.5);
const ms = (v: number) => (Number.isFinite(v) ? `${v.toFixed(0)} ms` : "-");

const TYPES: Record<string, string> = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript",
  ".css": "text/css",
  ".svg": "image/svg+xml",
  ".woff2": "font/woff2",
};

/** The built deck on a loopback port; text gzipped, as a web server sends it (fonts are compressed already). */
async function serve(dir: string): Promise<{ origin: string; close(): void }> {
  const server = createServer((req, res) => {
    void (async () => {
      try {
        let file = normalize(join(dir, decodeURIComponent(new URL(req.url ?? "/", "http://x").pathname)));
        if (!file.startsWith(dir)) throw new Error("outside");
        if ((await stat(file)).isDirectory()) file = join(file, "index.html");
        const type = TYPES[extname(file)] ?? "application/octet-stream";
        const body = await readFile(file);
        if (/gzip/.test(String(req.headers["accept-encoding"])) && !type.startsWith("font/")) {
          res.writeHead(200, { "content-type": type, "content-encoding": "gzip" });
          res.end(gzipSync(body));
        } else {
          res.writeHead(200, { "content-type": type });
          res.end(body);
        }
      } catch {
        res.writeHead(404).end();
      }
    })();
  });
  await new Promise<void>((ok) => server.listen(0, "127.0.0.1", ok));
  const address = server.address();
  if (address === null || typeof address === "string") throw new Error("no port");
  return { origin: `http://127.0.0.1:${address.port}`, close: () => server.close() };
}

/**
 * In the page: for every key press, the time from the press to the first frame painted after the
 * deck shows a new slide or step (the rAF that sees the change, then a message task after it is
 * painted); and the frames of the tween that follows, while the deck says it is animating.
 */
function instrument(): void {
  interface Mark {
    key: string;
    ms: number;
    frames: number;
    tweenMs: number;
  }
  const w = window as unknown as { __marks: Mark[] };
  w.__marks = [];
  const deck = () => document.querySelector<HTMLElement>(".deck")!;
  const where = () => `${deck().dataset.slide}/${deck().dataset.step}`;
  addEventListener(
    "keydown",
    (e) => {
      const t0 = e.timeStamp;
      const before = where();
      const mark: Mark = { key: e.key, ms: NaN, frames: 0, tweenMs: 0 };
      const seen = () => {
        if (where() === before) {
          if (performance.now() - t0 < 5000) requestAnimationFrame(seen);
          return;
        }
        const channel = new MessageChannel();
        channel.port1.onmessage = () => {
          mark.ms = performance.now() - t0;
          w.__marks.push(mark);
          // The tween: frames while the deck animates.
          const start = performance.now();
          const frame = () => {
            if (document.documentElement.dataset.animating === "true" && performance.now() - start < 5000) {
              mark.frames++;
              requestAnimationFrame(frame);
            } else mark.tweenMs = performance.now() - start;
          };
          requestAnimationFrame(frame);
        };
        channel.port2.postMessage(null);
      };
      requestAnimationFrame(seen);
    },
    { capture: true },
  );
}

/**
 * Waits until nothing moves, two frames are painted, and the page has had idle time (as a lecturer
 * talks before the next key: what the deck does in idle time, it has done).
 */
async function settle(page: Page): Promise<void> {
  await page.waitForFunction(() => document.documentElement.dataset.animating !== "true", null, { timeout: 20_000 });
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  // Twice: work the deck does in idle time may ask for more (a slide built, then drawn).
  for (let i = 0; i < 2; i++)
    await page.evaluate(
      () =>
        new Promise((done) =>
          typeof requestIdleCallback === "function"
            ? requestIdleCallback(done, { timeout: 2000 })
            : setTimeout(done, 50),
        ),
    );
}

async function goTo(page: Page, slide: number, step: number | "last"): Promise<void> {
  const k = step === "last" ? await stepsOf(page, slide) : step;
  await page.evaluate(([s, k]) => (location.hash = `#/${s}/${k}`), [slide, k] as const);
  await page.waitForFunction((s) => document.querySelector(".deck")?.getAttribute("data-slide") === String(s), slide);
  await settle(page);
}

/** How many steps a slide has, from the contents. */
const stepsOf = async (page: Page, slide: number): Promise<number> =>
  Number(
    await page
      .locator(".contents-list > li > button")
      .nth(slide - 1)
      .getAttribute("data-steps"),
  );

async function press(page: Page, key: string): Promise<{ ms: number; frames: number; tweenMs: number }> {
  const count = await page.evaluate(() => (window as unknown as { __marks: unknown[] }).__marks.length);
  await page.keyboard.press(key);
  await page.waitForFunction((n) => (window as unknown as { __marks: unknown[] }).__marks.length > n, count, {
    timeout: 20_000,
  });
  await settle(page);
  return page.evaluate(
    (n) => (window as unknown as { __marks: { ms: number; frames: number; tweenMs: number }[] }).__marks[n]!,
    count,
  );
}

interface Run {
  first: Map<number, number>;
  revisit: Map<number, number>;
  step: Map<number, number>;
  dropped: Map<number, number>;
  drag: Map<number, number>;
}

async function throttled(browser: Browser, rate: number, motion: boolean) {
  const context = await browser.newContext({
    viewport: { width: 1280, height: 720 },
    reducedMotion: motion ? "no-preference" : "reduce",
  });
  const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  await cdp.send("Emulation.setCPUThrottlingRate", { rate });
  // tsx names inner functions with a helper (__name) that the page lacks: the page gets one.
  await page.addInitScript({ content: "window.__name = (f) => f;" });
  await page.addInitScript(instrument);
  return { context, page, cdp };
}

async function oneRun(browser: Browser, origin: string, rate: number): Promise<Run> {
  const run: Run = { first: new Map(), revisit: new Map(), step: new Map(), dropped: new Map(), drag: new Map() };
  // Slides, first visits and revisits, with motion as in a lecture.
  if (PARTS.has("slides")) {
    const { context, page } = await throttled(browser, rate, true);
    await page.goto(`${origin}/index.html#/${FIRST}`);
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    const total = await page.locator(".contents-list > li.overview-tile").count();
    for (let s = FIRST; s < Math.min(LAST, total); s++) {
      await goTo(page, s, "last");
      run.first.set(s + 1, (await press(page, "ArrowRight")).ms);
      await press(page, "ArrowLeft");
      run.revisit.set(s + 1, (await press(page, "ArrowRight")).ms);
    }
    // Steps: from step 0 of each slide to step 1, and that step's tween.
    for (let s = FIRST; s <= Math.min(LAST, total); s++) {
      if ((await stepsOf(page, s)) === 0) continue;
      await goTo(page, s, 0);
      const m = await press(page, "ArrowRight");
      run.step.set(s, m.ms);
      if (m.tweenMs > 50) run.dropped.set(s, Math.max(0, 1 - m.frames / Math.round(m.tweenMs / (1000 / 60))));
    }
    await context.close();
  }
  // Dragging: the first point one can drag on each slide, 30 moves, script time per move.
  if (PARTS.has("drag")) {
    const { context, page, cdp } = await throttled(browser, rate, false);
    await cdp.send("Performance.enable");
    await page.goto(`${origin}/index.html#/${FIRST}`);
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    const total = await page.locator(".contents-list > li.overview-tile").count();
    const script = async () =>
      (await cdp.send("Performance.getMetrics")).metrics.find((m) => m.name === "ScriptDuration")!.value * 1000;
    for (let s = FIRST; s <= Math.min(LAST, total); s++) {
      await goTo(page, s, "last");
      const handle = page.locator("section.slide:not([hidden]) [data-drag]:not(.handle-hit)").first();
      if ((await handle.count()) === 0 || !(await handle.isVisible())) continue;
      const box = (await handle.boundingBox())!;
      const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
      await page.mouse.move(x, y);
      await page.mouse.down();
      await page.mouse.move(x + 4, y + 4);
      const before = await script();
      const MOVES = 30;
      for (let i = 1; i <= MOVES; i++) await page.mouse.move(x + 4 + (i % 10), y + 4 + ((i * 3) % 7));
      run.drag.set(s, ((await script()) - before) / MOVES);
      await page.mouse.up();
      await settle(page);
    }
    await context.close();
  }
  return run;
}

interface Load {
  firstPaint: number;
  textPainted: number;
  /** The title slide's own title painted (PerformanceElementTiming of its h2, `elementtiming="slide-1"`). */
  titlePainted: number;
  /** The first frame painted once the deck says it is ready: the slide itself. */
  slidePainted: number;
  ready: number;
  jsGzip: number;
}

/** The first load of #/1 over a slow connection, at the given CPU rate. */
async function firstLoad(browser: Browser, origin: string, rate: number): Promise<Load> {
  const { context, page, cdp } = await throttled(browser, rate, true);
  await cdp.send("Network.enable");
  await cdp.send("Network.emulateNetworkConditions", {
    offline: false,
    latency: 150,
    downloadThroughput: 1_600_000 / 8,
    uploadThroughput: 750_000 / 8,
  });
  await page.addInitScript(() => {
    const w = window as unknown as { __ready: number; __slidePainted: number; __titlePainted: number };
    // The first paint of the title slide's title, whichever element showed it (the page's or the deck's).
    w.__titlePainted = NaN;
    new PerformanceObserver((list) => {
      for (const e of list.getEntries() as (PerformanceEntry & { identifier: string; renderTime: number })[])
        if (e.identifier === "slide-1" && !(e.renderTime >= w.__titlePainted)) w.__titlePainted = e.renderTime;
    }).observe({ type: "element", buffered: true });
    new MutationObserver((_m, o) => {
      if (document.querySelector("[data-ready=true]") !== null) {
        w.__ready = performance.now();
        o.disconnect();
        // The frame that shows the slide: after the next animation frame, once it is painted.
        requestAnimationFrame(() => {
          const channel = new MessageChannel();
          channel.port1.onmessage = () => (w.__slidePainted = performance.now());
          channel.port2.postMessage(null);
        });
      }
    }).observe(document, { subtree: true, attributes: true, attributeFilter: ["data-ready"] });
  });
  await page.goto(`${origin}/index.html#/1`, { waitUntil: "load", timeout: 120_000 });
  await page.waitForSelector("[data-ready=true]", { state: "attached", timeout: 120_000 });
  await page.evaluate(() => new Promise((done) => setTimeout(done, 300)));
  const t = await page.evaluate(() => {
    const paint = (name: string) => performance.getEntriesByName(name)[0]?.startTime ?? NaN;
    const {
      __ready: ready,
      __slidePainted: slidePainted,
      __titlePainted: titlePainted,
    } = window as unknown as {
      __ready: number;
      __slidePainted: number;
      __titlePainted: number;
    };
    const scripts = performance
      .getEntriesByType("resource")
      .filter((r) => r.name.endsWith(".js") && r.startTime <= ready)
      .map((r) => new URL(r.name).pathname);
    const timeline = performance
      .getEntriesByType("resource")
      .map((r) => `${r.startTime.toFixed(0)}-${(r as PerformanceResourceTiming).responseEnd.toFixed(0)} ms ${r.name}`);
    return {
      firstPaint: paint("first-paint"),
      textPainted: paint("first-contentful-paint"),
      titlePainted,
      ready,
      slidePainted,
      scripts,
      timeline,
    };
  });
  if (VERBOSE) console.log([`ready ${t.ready.toFixed(0)} ms; requests:`, ...t.timeline].join("\n  "));
  let jsGzip = 0;
  for (const path of t.scripts) jsGzip += gzipSync(await readFile(join(out, path))).length;
  // Scripts inline in the page count too.
  const html = await readFile(join(out, "index.html"), "utf8");
  for (const m of html.matchAll(/<script[^>]*>([\s\S]*?)<\/script>/g)) jsGzip += gzipSync(m[1]!).length;
  await context.close();
  return {
    firstPaint: t.firstPaint,
    textPainted: t.textPainted,
    titlePainted: t.titlePainted,
    slidePainted: t.slidePainted,
    ready: t.ready,
    jsGzip: jsGzip / 1024,
  };
}

async function main(): Promise<void> {
  await build({
    root,
    logLevel: "warn",
    configFile: resolve(root, "vite.config.ts"),
    build: { outDir: out, emptyOutDir: true },
  });
  const server = await serve(out);
  const { browser } = await launchChromium((o) => chromium.launch(o));
  try {
    console.log(`\nThe deck in Chromium ${browser.version()}, 1280x720, ${RUNS} cold runs per CPU rate.`);
    for (const rate of RATES) {
      const runs: Run[] = [];
      for (let r = 0; r < RUNS; r++) runs.push(await oneRun(browser, server.origin, rate));
      // Per slide, the median of the runs; then over the slides, p90 and the worst.
      const per = (key: keyof Run) => {
        const slides = new Set(runs.flatMap((r) => [...r[key].keys()]));
        return new Map([...slides].map((s) => [s, median(runs.flatMap((r) => r[key].get(s) ?? []))]));
      };
      const first = per("first");
      const revisit = per("revisit");
      const step = per("step");
      const dropped = per("dropped");
      const drag = per("drag");
      const worst = (m: Map<number, number>, n = 3, percent = false) =>
        [...m.entries()]
          .sort((a, b) => b[1] - a[1])
          .slice(0, n)
          .map(([s, v]) => `${s}: ${percent ? `${(v * 100).toFixed(0)} %` : v.toFixed(1)}`)
          .join(", ");
      const p90 = (m: Map<number, number>) => quantile([...m.values()], 0.9);
      // The first load: each figure the median of the runs.
      const loads: Load[] = [];
      for (let r = 0; PARTS.has("load") && r < RUNS; r++) loads.push(await firstLoad(browser, server.origin, rate));
      const load = {
        firstPaint: median(loads.map((l) => l.firstPaint)),
        textAfter: median(loads.map((l) => l.textPainted - l.firstPaint)),
        titleAfter: median(loads.map((l) => l.titlePainted - l.firstPaint)),
        slideAfter: median(loads.map((l) => l.slidePainted - l.firstPaint)),
        ready: median(loads.map((l) => l.ready)),
        jsGzip: median(loads.map((l) => l.jsGzip)),
      };
      const rows: [string, string, string][] = [
        ["slide change, first visit: p90", ms(p90(first)), "<= 100 ms"],
        ["  median / worst (slide: ms)", `${ms(median([...first.values()]))} / ${worst(first)}`, ""],
        ["slide change, revisit: p90", ms(p90(revisit)), ""],
        ["first visit p90 / revisit p90", (p90(first) / p90(revisit)).toFixed(2), "<= 1.3"],
        ["step change: p90", ms(p90(step)), "<= 60 ms"],
        ["  worst (slide: ms)", worst(step), ""],
        [
          "tween frames dropped: worst slides",
          dropped.size === 0 ? "-" : worst(dropped, 4, true),
          "<= 5 % on every slide",
        ],
        ["drag, script per move: worst slides (ms)", drag.size === 0 ? "-" : worst(drag, 4), "<= 4 ms on every slide"],
        ...(VERBOSE
          ? ([
              ["  every slide (ms)", worst(drag, 99), ""],
              [
                "  first visit / revisit (slide: ms)",
                [...first.entries()]
                  .sort((a, b) => b[1] - (revisit.get(b[0]) ?? 0) - (a[1] - (revisit.get(a[0]) ?? 0)))
                  .slice(0, 8)
                  .map(([s, v]) => `${s}: ${v.toFixed(0)}/${(revisit.get(s) ?? NaN).toFixed(0)}`)
                  .join(", "),
                "",
              ],
            ] as [string, string, string][])
          : []),
        ["first load (slow network): first paint", ms(load.firstPaint), ""],
        ["  text painted after first paint", ms(load.textAfter), ""],
        ["  the title slide's text painted after first paint", ms(load.titleAfter), "<= 300 ms"],
        ["  the slide painted after first paint", ms(load.slideAfter), ""],
        ["  ready (interactive)", ms(load.ready), "<= 1500 ms"],
        ["  JavaScript for the first slide", `${load.jsGzip.toFixed(0)} KB gzip`, "<= 80 KB"],
      ];
      console.log(`\nCPU slowed ${rate}x:`);
      const w0 = Math.max(...rows.map((r) => r[0].length));
      const w1 = Math.max(...rows.map((r) => r[1].length));
      for (const [a, b, c] of rows) console.log(`  ${a.padEnd(w0)}  ${b.padEnd(w1)}  ${c === "" ? "" : `target ${c}`}`);
    }
  } finally {
    await browser.close();
    server.close();
  }
}

await main();
