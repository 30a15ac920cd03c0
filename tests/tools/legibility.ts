/**
 * Before and after numbers for legibility: builds the single-file deck, runs the probe
 * (tests/browser/legibility.ts) on every slide and step, at 1280x720 (the stage at scale 1) and on
 * a 390x844 phone, and prints per size a summary and the worst items:
 *   npx tsx tests/tools/legibility.ts [OUT_DIR] [--json FILE] [--slides 4,12,23]
 * OUT_DIR (default: legibility in the system's temporary folder) holds the build; --json writes every report too.
 */
import { writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { chromium } from "playwright-core";
import { showStep } from "../browser/harness.js";
import { launchChromium } from "../browser/setup.js";
import { measure, type Report, type Role } from "../browser/legibility.js";
import { buildSingleFile } from "./singleFile.js";

const args = process.argv.slice(2);
const flag = (name: string): string | undefined => {
  const i = args.indexOf(name);
  return i < 0 ? undefined : args[i + 1];
};
const given = args.find((a, i) => !a.startsWith("--") && !args[i - 1]?.startsWith("--"));
const out = resolve(given ?? join(tmpdir(), "legibility"));
const jsonFile = flag("--json");
const only = flag("--slides")
  ?.split(",")
  .map((s) => Number(s));

const SIZES = [
  // A 1280x720 window (the bar takes 34 px: the stage at 0.953), as the issue measures it.
  { name: "1280x720", viewport: { width: 1280, height: 720 }, hasTouch: false },
  { name: "390x844", viewport: { width: 390, height: 844 }, hasTouch: true },
] as const;

const single = await buildSingleFile(out);

/** Goes to a slide and step by the address, and waits for the deck to be there and painted. */
const goTo = showStep;

const median = (xs: number[]): number => {
  if (xs.length === 0) return NaN;
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 === 1 ? s[m]! : (s[m - 1]! + s[m]!) / 2;
};
const fmt = (v: number, d = 1) => (Number.isFinite(v) ? v.toFixed(d) : "-");

const { browser } = await launchChromium((o) => chromium.launch(o));
const all: Record<string, Report[]> = {};
try {
  for (const size of SIZES) {
    const context = await browser.newContext({
      viewport: size.viewport,
      hasTouch: size.hasTouch,
      reducedMotion: "reduce",
    });
    const page = await context.newPage();
    page.on("pageerror", (e) => console.log(`page error: ${String(e)}`));
    await page.goto(`file://${single}#/1`);
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    const shape = await page.evaluate(() =>
      [...document.querySelectorAll<HTMLButtonElement>(".contents-list > li > button")].map((b) =>
        Number(b.dataset.steps),
      ),
    );
    const reports: Report[] = [];
    for (const [i, steps] of shape.entries()) {
      if (only !== undefined && !only.includes(i + 1)) continue;
      for (let step = 0; step <= steps; step++) {
        await goTo(page, i + 1, step);
        reports.push(await measure(page));
      }
    }
    all[size.name] = reports;
    await context.close();
    summarise(size.name, reports, size.name === "390x844");
  }
} finally {
  await browser.close();
}
if (jsonFile !== undefined) writeFileSync(jsonFile, JSON.stringify(all, null, 1));

function summarise(name: string, reports: Report[], phone: boolean): void {
  const where = (r: Report) => `${r.slide}/${r.step}`;
  const runs = reports.flatMap((r) => r.runs.map((run) => ({ ...run, at: where(r) })));
  const slideRuns = runs.filter((r) => r.where === "slide");
  const px = (role: Role) => slideRuns.filter((r) => r.role === role).map((r) => r.px);
  const roles: Role[] = ["title", "body", "secondary", "label", "script", "control"];
  const minLabelPerStep = reports
    .map((r) => Math.min(...r.runs.filter((x) => x.role === "label").map((x) => x.px)))
    .filter(Number.isFinite);
  const controls = reports.flatMap((r) => r.controls.map((c) => ({ ...c, at: where(r) })));
  const small = controls.filter((c) => Math.min(c.width, c.height) < 44);
  const marks = reports.flatMap((r) => r.marks.map((m) => ({ ...m, at: where(r) })));
  const meaning = marks.filter((m) => !m.decorative);
  const lowMarks = meaning.filter((m) => m.contrast < 3);
  const lowText = runs.filter((r) => r.contrast !== null && r.contrast < 4.5 && r.disabled !== true);
  const overlaps = reports.flatMap((r) => r.overlaps.map((o) => ({ ...o, at: where(r) })));
  const onCurve = reports.flatMap((r) => r.onCurve.map((o) => ({ ...o, at: where(r) })));
  const clipped = reports.flatMap((r) => r.clipped.map((o) => ({ ...o, at: where(r) })));
  const words = reports.flatMap((r) => r.words.map((o) => ({ ...o, at: where(r) })));
  const ms = reports.map((r) => r.ms);

  console.log(`\n=== ${name}: ${reports.length} steps, stage scale ${reports[0]?.stageScale ?? "-"}`);
  console.log(`median body px: ${fmt(median(px("body")))}`);
  console.log(`minimum px per role (slide): ${roles.map((r) => `${r} ${fmt(Math.min(...px(r)))}`).join(", ")}`);
  console.log(`median of the per-step minimum label px: ${fmt(median(minLabelPerStep))}`);
  console.log(`controls under 44 px (either side): ${small.length} of ${controls.length}`);
  console.log(
    `overlapping text pairs: ${overlaps.length}; labels on a curve: ${onCurve.length}; clipped: ${clipped.length}`,
  );
  const minMark = Math.min(...meaning.map((m) => m.contrast));
  const minText = Math.min(...runs.flatMap((r) => (r.contrast === null || r.disabled === true ? [] : [r.contrast])));
  console.log(
    `marks under 3:1: ${lowMarks.length} of ${meaning.length} (minimum ${fmt(minMark, 2)}); ` +
      `text runs under 4.5:1: ${lowText.length} (minimum ${fmt(minText, 2)}, disabled controls left out)`,
  );
  const decorative = marks.filter((m) => m.decorative).map((m) => m.contrast);
  console.log(`decorative marks (grids, guides): ${decorative.length}, minimum ${fmt(Math.min(...decorative), 2)}:1`);
  console.log(`words: ${words.length}; probe ms: median ${fmt(median(ms))}, max ${fmt(Math.max(...ms))}`);

  // The worst items: each measured against its floor, the furthest below it first; one line for an
  // item seen on several steps, and for the controls of one kind and size in one place (the points of a figure).
  const floors: Record<Role, number> = phone
    ? { title: 16, body: 16, secondary: 14, label: 12, script: 12, control: 0 }
    : { title: 24, body: 24, secondary: 20, label: 16, script: 16, control: 0 };
  const items: { badness: number; at: string; line: string; name?: string }[] = [];
  for (const r of slideRuns)
    if (r.px < floors[r.role])
      items.push({
        badness: 1 - r.px / floors[r.role],
        at: r.at,
        line: `${r.role} ${fmt(r.px)}px "${r.text}"${r.formula !== undefined ? ` in ${r.formula}` : ""} (${r.path})`,
      });
  if (phone)
    for (const c of small)
      items.push({
        badness: 1 - Math.min(c.width, c.height) / 44,
        at: c.at,
        line: `control ${fmt(c.width)}x${fmt(c.height)} (${c.path})`,
        name: c.name,
      });
  for (const m of lowMarks)
    items.push({ badness: 1 - m.contrast / 3, at: m.at, line: `mark ${fmt(m.contrast, 2)}:1 ${m.colour} (${m.path})` });
  for (const r of lowText)
    items.push({
      badness: 1 - r.contrast! / 4.5,
      at: r.at,
      line: `text ${fmt(r.contrast!, 2)}:1 "${r.text}" (${r.path})`,
    });
  const grouped = new Map<string, { badness: number; at: string[]; line: string; names: string[] }>();
  for (const it of items) {
    const g = grouped.get(it.line) ?? { badness: it.badness, at: [], line: it.line, names: [] };
    g.badness = Math.max(g.badness, it.badness);
    if (!g.at.includes(it.at)) g.at.push(it.at);
    if (it.name !== undefined && !g.names.includes(it.name)) g.names.push(it.name);
    grouped.set(it.line, g);
  }
  const worst = [...grouped.values()].sort((a, b) => b.badness - a.badness);
  console.log(`15 worst (of ${worst.length} distinct items under their floor):`);
  for (const it of worst.slice(0, 15)) {
    const at = it.at.length > 3 ? `${it.at.slice(0, 3).join(" ")} +${it.at.length - 3}` : it.at.join(" ");
    const names =
      it.names.length === 0 ? "" : ` "${it.names[0]}"${it.names.length > 1 ? ` and ${it.names.length - 1} more` : ""}`;
    console.log(`  [${at}] ${it.line}${names}`);
  }
  const show = <T>(title: string, xs: T[], line: (x: T) => string) => {
    if (xs.length === 0) return;
    console.log(`${title} (${xs.length}, first 8):`);
    for (const x of xs.slice(0, 8)) console.log(`  ${line(x)}`);
  };
  show("overlaps", overlaps, (o) => `${o.at} "${o.a}" / "${o.b}" ${o.width}x${o.height} (${o.pathA} | ${o.pathB})`);
  show("labels on a curve", onCurve, (o) => `${o.at} "${o.text}" on ${o.curve} (${o.path})`);
  show("clipped", clipped, (o) => `${o.at} "${o.what}" by ${o.by}px (${o.path})`);
  show("words", words, (o) => `${o.at} ${o.problem}: "${o.text}" (${o.path})`);
}
