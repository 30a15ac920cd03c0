/**
 * The exercises on knot insertion and evaluation, in the browser: the weights of an insertion and
 * the new points placed by dragging ("Exercise: Knot Insertion"), the number of insertions de Boor
 * makes and f(t) by de Boor ("Exercise: Evaluation"). Each is answered wrong (the verdict is the
 * exercise's own message for that answer), then right; the drag answer is given with the mouse and
 * with the arrow keys. Show me opens the lecture's slide at its step, with the problem's data.
 */
import type { Locator, Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { formatFraction } from "../../src/figures/fraction.js";
import type { XY } from "../../src/figures/xy.js";
import {
  deBoorValueExercise,
  insertionsNeededExercise,
  insertPointsExercise,
  insertWeightsExercise,
  problemFor,
  seeded,
  type AnyExercise,
} from "../../src/exercises/index.js";
import { B } from "../../src/lecture/index.js";
import { answer, checkPlaced, expected, panel, rightAnswer, verdict, wrongAnswer } from "./exercise-harness.js";
import { on, onScreen, readText, url, useBrowser } from "./harness.js";

const { open } = useBrowser();
/** The picture beside the exercise on screen. */
const side = (page: Page, selector: string) => on(page, `.exercise-side:not([hidden]) ${selector}`);

/** Answers wrong (perturbed), opens the hint, then answers right and opens the worked solution. */
async function wrongThenRight(page: Page, e: AnyExercise, seed: number, hint: RegExp): Promise<void> {
  const wrong = wrongAnswer(e, seed, seeded(seed, "browser"));
  const said = await answer(page, wrong);
  expect(said).toBe(expected(e, seed, wrong));
  expect(said).toMatch(/^✗ Not yet\. /);
  await panel(page).locator(".exercise-hint-button").click();
  expect(await readText(panel(page).locator(".exercise-hint"))).toMatch(hint);
  const right = rightAnswer(e, seed);
  expect(await answer(page, right)).toBe(expected(e, seed, right));
  expect(await verdict(page)).toMatch(/^✓ Right\. Yes/);
  await panel(page).locator(".exercise-solution-button").click();
  const last = e.solution(problemFor(e, seed)).at(-1)!;
  await expect.poll(() => on(page, ".exercise-worked:visible").count()).toBe(1);
  // The worked solution's last paragraph, as the reader sees it (its formulas as their TeX).
  expect(await readText(on(page, ".exercise-worked:visible p").last())).toBe(last.replace(/\$/g, "").trim());
}

/** The first seed whose problem passes the test. */
function seedWhere<P>(e: AnyExercise, ok: (p: P) => boolean): number {
  for (let seed = 1; seed < 500; seed++) if (ok(problemFor(e, seed) as P)) return seed;
  throw new Error(`no seed for ${e.id}`);
}

describe("Exercise: Knot Insertion", () => {
  it("asks the weights of inserting t into O, refuses wrong ones in words and takes the kernel's", async () => {
    const seed = 2;
    const { page, errors } = await open(url("Exercise: Knot Insertion", `?seed=${seed}`));
    const p = problemFor(insertWeightsExercise, seed);
    expect(await readText(panel(page).locator(".exercise-question"))).toContain("[0,0,0,2,4,4,4]");
    // The picture: O's knots and abscissae, and t marked over them.
    expect(await side(page, ".t-label").textContent()).toBe(`t = ${formatFraction(p.t)}`);
    expect(await side(page, ".knot-dot").count()).toBe(7);
    await wrongThenRight(page, insertWeightsExercise, seed, /^Hint: Each w_j places the new abscissa \\eta_j/);
    // The other side, a typical mistake, is named as such.
    const other = insertWeightsExercise
      .solve(p)
      .map((w) => formatFraction(1 - w.value))
      .join(" ");
    expect(await answer(page, other)).toMatch(/^✗ Not yet\. These are the weights of the other side, 1 − w\./);
    await panel(page).locator(".exercise-show-me").click();
    await expect.poll(async () => (await onScreen(page)).title).toBe("The Knot Insertion");
    expect((await onScreen(page)).step).toBe(3);
    expect(await on(page, ".insertion-formulas").innerText()).toContain(`Inserting ${formatFraction(p.t)} into`);
    expect(errors).toEqual([]);
  });

  it("takes the new points dragged with the mouse and moved with the arrow keys, and says what is wrong", async () => {
    const seed = 5;
    const { page, errors } = await open(url("Exercise: Knot Insertion", `/1?seed=${seed}`));
    const p = problemFor(insertPointsExercise, seed);
    const [t3, t4] = insertPointsExercise.solve(p).points as [XY, XY];
    const q = (k: number) => side(page, "[aria-roledescription='draggable point']").nth(k);
    expect(await side(page, ".handle.readonly").count()).toBe(5);

    // Not moved yet: the verdict says so.
    expect(await checkPlaced(page)).toBe(
      "✗ Not yet. q₃ has not moved yet: drag it (or focus it and use the arrow keys) where the insertion puts it.",
    );
    // q₃ dragged onto p₃, the corner that goes: the kernel's message for that place.
    const toScreen = await screenOf(page, p.points);
    await dragTo(page, q(0), toScreen(p.points[2]!));
    const onCorner = await placedOf(page);
    expect(await checkPlaced(page)).toBe(
      `✗ Not yet. ${insertPointsExercise.check(p, { points: onCorner, tolerance: 0.18 }).message}`,
    );
    expect(await verdict(page)).toMatch(/^✗ Not yet\. q₃ sits on p₃, but it is a true combination of p₂ and p₃/);
    // Start again: both back where they waited.
    await panel(page).locator(".exercise-restart").click();
    await expect.poll(() => q(0).getAttribute("aria-label")).toBe("q3 at (3.40, 0.35)");

    // q₃ with the mouse, q₄ with the arrow keys (Shift for the long way, then single steps).
    await dragTo(page, q(0), toScreen(t3));
    await q(1).focus();
    await arrowsTo(page, [4.6, 0.35], t4);
    const placed = await placedOf(page);
    expect(Math.hypot(placed[1]![0] - t4[0], placed[1]![1] - t4[1])).toBeLessThan(0.06);
    expect(await checkPlaced(page)).toBe(
      `✓ Right. ${insertPointsExercise.check(p, { points: [t3, t4], tolerance: 0 }).message}`,
    );
    expect(await panel(page).locator(".exercise-solved").isVisible()).toBe(true);

    await panel(page).locator(".exercise-show-me").click();
    await expect.poll(async () => (await onScreen(page)).title).toBe("Pictorially");
    expect((await onScreen(page)).step).toBe(4);
    const shown = await on(page, '[aria-roledescription="draggable point"]').evaluateAll((els) =>
      els.map((e) => e.getAttribute("aria-label")),
    );
    expect(shown).toEqual(p.points.map((pt, i) => `p${i + 1} at (${pt[0].toFixed(2)}, ${pt[1].toFixed(2)})`));
    expect(errors).toEqual([]);
  });
});

describe("Exercise: Evaluation", () => {
  it("asks how many insertions de Boor makes at a knot of B, and names the usual mistake", async () => {
    const seed = seedWhere<{ t: number }>(insertionsNeededExercise, ({ t }) => t === 1 || t === 2);
    const { page, errors } = await open(url("Exercise: Evaluation", `?seed=${seed}`));
    const p = problemFor(insertionsNeededExercise, seed);
    expect(await readText(panel(page).locator(".exercise-question"))).toContain(`t = ${formatFraction(p.t)}`);
    expect(await side(page, ".t-label").textContent()).toBe(`t = ${formatFraction(p.t)}`);
    expect(await side(page, ".knot-dot").count()).toBe(B.knots.length);
    expect(await answer(page, "3")).toBe(expected(insertionsNeededExercise, seed, "3"));
    expect(await verdict(page)).toMatch(/^✗ Not yet\. You have 3, as for a t that is not a knot\./);
    await wrongThenRight(page, insertionsNeededExercise, seed, /^Hint: De Boor inserts t until it occurs D times/);
    await panel(page).locator(".exercise-show-me").click();
    await expect.poll(async () => (await onScreen(page)).title).toBe("Evaluation");
    expect((await onScreen(page)).step).toBe(2);
    expect(await on(page, ".eval-why").innerText()).toMatch(new RegExp(`^t = ${formatFraction(p.t)} occurs`));
    expect(errors).toEqual([]);
  });

  it("asks f(t) by de Boor, refuses a wrong value in words, takes the kernel's; Show me opens the table", async () => {
    const seed = 17;
    const { page, errors } = await open(url("Exercise: Evaluation", `/1?seed=${seed}`));
    const p = problemFor(deBoorValueExercise, seed);
    // The picture: the control polygon and t, not the graph (it would give f(t) away).
    expect(await side(page, ".t-label").textContent()).toBe(`t = ${formatFraction(p.t)}`);
    expect(await side(page, ".layer-graph").getAttribute("class")).toContain("layer-hidden");
    expect(await answer(page, "2.9")).toMatch(/^✗ Not yet\. /);
    expect(await verdict(page)).toBe(expected(deBoorValueExercise, seed, "2.9"));
    await wrongThenRight(page, deBoorValueExercise, seed, /^Hint: Insert t until it occurs D = 3 times/);
    // Two decimals, correctly rounded, are right too.
    const two = deBoorValueExercise.solve(p).value.toFixed(2);
    expect(await answer(page, two)).toMatch(/^✓ Right\. /);
    await panel(page).locator(".exercise-show-me").click();
    await expect.poll(async () => (await onScreen(page)).title).toBe("de Boor's Triangular Table");
    expect((await onScreen(page)).step).toBe(4);
    expect(await on(page, ".de-boor-how").innerText()).toContain(`f(${formatFraction(p.t)}) =`);
    expect(errors).toEqual([]);
  });
});

/** The map from the plane to the screen, from where the figure draws the points of P (their circles). */
async function screenOf(page: Page, points: readonly XY[]): Promise<(q: XY) => { x: number; y: number }> {
  const centres = await side(page, ".handle.readonly").evaluateAll((els) =>
    els.map((e) => {
      const r = e.getBoundingClientRect();
      return [r.x + r.width / 2, r.y + r.height / 2] as const;
    }),
  );
  // x from the two points furthest apart in x, y from the two furthest apart in y.
  const pair = (c: 0 | 1) => {
    const order = points.map((_, i) => i).sort((a, b) => points[a]![c] - points[b]![c]);
    return [order[0]!, order[order.length - 1]!] as const;
  };
  const fit = (c: 0 | 1) => {
    const [a, b] = pair(c);
    const scale = (centres[b]![c] - centres[a]![c]) / (points[b]![c] - points[a]![c]);
    return (v: number) => centres[a]![c] + (v - points[a]![c]) * scale;
  };
  const [fx, fy] = [fit(0), fit(1)];
  return (q) => ({ x: fx(q[0]), y: fy(q[1]) });
}

/** Drags a point with the mouse from its centre to a place on the screen. */
async function dragTo(page: Page, point: Locator, to: { x: number; y: number }): Promise<void> {
  const box = (await point.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 8 });
  await page.mouse.up();
}

/** Moves the focused point from `from` to about `to` with the arrow keys: 1% of the box a press, 10% with Shift. */
async function arrowsTo(page: Page, from: XY, to: XY): Promise<void> {
  const steps = [
    { d: to[0] - from[0], small: 0.08, keys: ["ArrowRight", "ArrowLeft"] },
    { d: to[1] - from[1], small: 0.04, keys: ["ArrowUp", "ArrowDown"] },
  ];
  for (const { d, small, keys } of steps) {
    const key = d >= 0 ? keys[0]! : keys[1]!;
    const big = Math.floor(Math.abs(d) / (10 * small));
    const rest = Math.round((Math.abs(d) - big * 10 * small) / small);
    for (let i = 0; i < big; i++) await page.keyboard.press(`Shift+${key}`);
    for (let i = 0; i < rest; i++) await page.keyboard.press(key);
  }
}

/** Where the points to drag are now, read from their names ("q3 at (2.75, 3.25)"). */
async function placedOf(page: Page): Promise<XY[]> {
  const labels = await side(page, "[aria-roledescription='draggable point']").evaluateAll((els) =>
    els.map((e) => e.getAttribute("aria-label") ?? ""),
  );
  return labels.map((l): XY => {
    const m = /\((-?[\d.]+), (-?[\d.]+)\)/.exec(l)!;
    return [Number(m[1]), Number(m[2])];
  });
}
