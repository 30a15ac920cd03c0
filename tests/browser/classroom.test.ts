/**
 * Readable from the back row (issue 10): on every slide and step, at 1280x720 and on a phone held
 * upright, every text is large enough as rendered on screen, every control big enough for a finger
 * (phone), no text overlaps another, no figure label sits on a curve, nothing sticks out of the
 * stage, every mark and text stands out from its background, and no text says "NaN" or "1.1e-15".
 * The measuring is tests/browser/legibility.ts; the minima per slide go to
 * test-results/legibility-<size>.json (and the failures beside them) for the note.
 */
import { writeFileSync } from "node:fs";
import { resolve } from "node:path";
import { describe, expect, it } from "vitest";
import { deckShape, deckUrl, SHOTS, showStep, useBrowser } from "./harness.js";
import { measure, type Report, type Role } from "./legibility.js";

/** Rendered font sizes, screen px, per role (controls are held to their size instead). */
type Floors = Record<Exclude<Role, "control">, number>;
const DESKTOP_FLOORS: Floors = { title: 24, body: 24, secondary: 20, label: 16, script: 16 };
const PHONE_FLOORS: Floors = { title: 16, body: 16, secondary: 14, label: 12, script: 12 };
/** Width and height of what a finger hits, screen px (on the phone). */
const PHONE_CONTROL = 44;
/** WCAG contrast ratios against the background: marks that carry meaning, and text. */
const MARK_CONTRAST = 3;
const TEXT_CONTRAST = 4.5;
const THEMES = ["light", "dark", "contrast"] as const;

interface Size {
  name: "desktop" | "phone";
  viewport: { width: number; height: number };
  hasTouch: boolean;
  floors: Floors;
  /** The smallest control side; 0: not checked. */
  control: number;
}
const SIZES: readonly Size[] = [
  // A 1280x720 window, as the issue measures it: the bar takes 34 px, so the stage is shown at 0.953 (the
  // deck's type scale allows for that; the JSON has the stage's scale per step).
  { name: "desktop", viewport: { width: 1280, height: 720 }, hasTouch: false, floors: DESKTOP_FLOORS, control: 0 },
  {
    name: "phone",
    viewport: { width: 390, height: 844 },
    hasTouch: true,
    floors: PHONE_FLOORS,
    control: PHONE_CONTROL,
  },
];

const { open } = useBrowser();

/** What is wrong on one step: one line per problem, without the step (the caller adds it). */
function contrastProblems(r: Report): string[] {
  const out: string[] = [];
  for (const run of r.runs)
    if (run.contrast !== null && run.contrast < TEXT_CONTRAST && run.disabled !== true)
      out.push(`text contrast ${run.contrast}:1 < ${TEXT_CONTRAST} "${run.text}" (${run.path})`);
  for (const m of r.marks)
    if (!m.decorative && m.contrast < MARK_CONTRAST)
      out.push(`mark contrast ${m.contrast}:1 < ${MARK_CONTRAST} ${m.colour} on ${m.background} (${m.path})`);
  return out;
}

function problems(r: Report, size: Size): string[] {
  const out: string[] = [];
  for (const run of r.runs) {
    if (run.role === "control") continue;
    const floor = size.floors[run.role];
    if (run.px < floor)
      out.push(
        `${run.role} ${run.px}px < ${floor}: "${run.text}"${run.formula !== undefined ? ` in ${run.formula}` : ""} ` +
          `(${run.path})`,
      );
  }
  if (size.control > 0)
    for (const c of r.controls)
      if (c.width < size.control || c.height < size.control)
        out.push(`control ${c.width}x${c.height} < ${size.control}x${size.control}: "${c.name}" (${c.path})`);
  for (const o of r.overlaps)
    out.push(`text overlaps: "${o.a}" / "${o.b}" by ${o.width}x${o.height} (${o.pathA} | ${o.pathB})`);
  for (const o of r.onCurve) out.push(`label on a curve: "${o.text}" on ${o.curve} (${o.path})`);
  for (const c of r.clipped) out.push(`out of the stage by ${c.by}px: "${c.what}" (${c.path})`);
  for (const w of r.words) out.push(`words for students: ${w.problem} in "${w.text}" (${w.path})`);
  return [...out, ...contrastProblems(r)];
}

/** One line per problem, with every step it was seen on: "phone 2/0 2/1: control 7.1x7.1 ...". */
class Failures {
  private readonly seen = new Map<string, string[]>();
  add(prefix: string, at: string, lines: readonly string[]): void {
    for (const line of lines) {
      const key = `${prefix}${line}`;
      const steps = this.seen.get(key) ?? [];
      if (!steps.includes(at)) steps.push(at);
      this.seen.set(key, steps);
    }
  }
  list(): string[] {
    return [...this.seen].map(([line, steps]) => `[${steps.join(" ")}] ${line}`);
  }
}

/** The smallest of each measure on a step, for the note. */
function minima(r: Report) {
  const min = (xs: number[]) => (xs.length === 0 ? null : Math.min(...xs));
  const slideRuns = r.runs.filter((x) => x.where === "slide");
  const px = Object.fromEntries(
    (["title", "body", "secondary", "label", "script", "control"] as const).map((role) => [
      role,
      min(slideRuns.filter((x) => x.role === role).map((x) => x.px)),
    ]),
  );
  return {
    step: r.step,
    stageScale: r.stageScale,
    px,
    control: min(r.controls.map((c) => Math.min(c.width, c.height))),
    markContrast: min(r.marks.filter((m) => !m.decorative).map((m) => m.contrast)),
    decorativeContrast: min(r.marks.filter((m) => m.decorative).map((m) => m.contrast)),
    textContrast: min(r.runs.flatMap((x) => (x.contrast === null || x.disabled === true ? [] : [x.contrast]))),
    overlaps: r.overlaps.length,
    onCurve: r.onCurve.length,
    clipped: r.clipped.length,
    probeMs: r.ms,
  };
}

describe("readable from the back row", () => {
  for (const size of SIZES) {
    const { width, height } = size.viewport;
    it(`${size.name} (window ${width}x${height}): sizes, controls, overlaps, contrast, words`, async () => {
      const { page } = await open(deckUrl("index.html"), { viewport: size.viewport, hasTouch: size.hasTouch });
      const shape = await deckShape(page);
      const failures = new Failures();
      const perSlide: { slide: number; title: string; steps: ReturnType<typeof minima>[] }[] = [];
      for (const [i, slide] of shape.entries()) {
        const steps: ReturnType<typeof minima>[] = [];
        for (let step = 0; step <= slide.steps; step++) {
          await showStep(page, i + 1, step);
          const report = await measure(page);
          failures.add(`${size.name}: `, `${i + 1}/${step}`, problems(report, size));
          steps.push(minima(report));
        }
        perSlide.push({ slide: i + 1, title: slide.title, steps });
      }
      const list = failures.list();
      writeFileSync(
        resolve(SHOTS, `../legibility-${size.name}.json`),
        JSON.stringify({ viewport: size.viewport, floors: size.floors, slides: perSlide, failures: list }, null, 1),
      );
      expect(list).toEqual([]);
    }, 300_000);
  }

  for (const theme of THEMES) {
    it(`theme ${theme}: every mark and text stands out at each slide's last step`, async ({ skip }) => {
      const { page } = await open(deckUrl("index.html"));
      const bg = (t: string) =>
        page.evaluate((name) => {
          document.documentElement.dataset.theme = name;
          return getComputedStyle(document.documentElement).getPropertyValue("--bg").trim();
        }, t);
      const light = await bg("light");
      // A theme whose stylesheet is not there yet leaves the background as it is.
      if (theme !== "light" && (await bg(theme)) === light) skip(`no CSS for the theme ${theme} yet`);
      const shape = await deckShape(page);
      const failures = new Failures();
      for (const [i, slide] of shape.entries()) {
        await showStep(page, i + 1, slide.steps);
        const report = await measure(page, { parts: ["contrast"] });
        expect(report.theme).toBe(theme);
        failures.add(`${theme}: `, `${i + 1}/${slide.steps}`, contrastProblems(report));
      }
      expect(failures.list()).toEqual([]);
    }, 120_000);
  }
});
