import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { basis, deCasteljau, derivativeAt, evaluateMany } from "../../src/kernel/index.js";
import { xy, type XY } from "../../src/figures/xy.js";
import { bezierSpline } from "../../src/lecture/index.js";
import { drag, on, SHOTS, url, useBrowser } from "./harness.js";

const { open } = useBrowser();

const POINT = '[aria-roledescription="draggable point"]';

/** The draggable points of the visible slide, by their accessible names. */
const points = (page: Page) => on(page, POINT);
const labels = (page: Page) => points(page).evaluateAll((els) => els.map((e) => e.getAttribute("aria-label") ?? ""));
/** The coordinates a point's name gives: "... at (1.80, 0.40)". */
const fromLabel = (label: string): XY => {
  const m = /at \((-?[\d.]+), (-?[\d.]+)\)$/.exec(label);
  if (m === null) throw new Error(`no coordinates in "${label}"`);
  return [Number(m[1]), Number(m[2])];
};
/** The link's parameters (after "?" in the hash). */
const linkParams = (page: Page) => new URLSearchParams(new URL(page.url()).hash.split("?")[1] ?? "");
/** The control points the link keeps, "x,y;x,y". */
const linkPoints = (page: Page): XY[] =>
  (linkParams(page).get("p") ?? "").split(";").map((pair) => xy(pair.split(",").map(Number)));
const writePoints = (ps: readonly XY[]) => ps.map((p) => p.join(",")).join(";");
/** How many pixels on screen one unit of the visible figure's viewBox is. */
const pixelsPerUnit = (page: Page) =>
  on(page, "svg.figure")
    .first()
    .evaluate((svg) => (svg as SVGSVGElement).getScreenCTM()!.a);
/** The deck writes the address after the frame that shows a change: two frames on, it has. */
const settled = (page: Page) =>
  page.evaluate(
    () =>
      new Promise((done) => {
        const frame = (then: () => void) => requestAnimationFrame(() => setTimeout(then, 0));
        frame(() => frame(() => done(null)));
      }),
  );
const toast = (page: Page) => page.locator(".toast");
const reset = (page: Page) => on(page, "button.slide-reset");
/**
 * The texts of the visible figure's labels of `selector` that a curve of `curves` runs through:
 * each curve sampled every 2 px on screen, against each label's box.
 */
const labelsOnCurves = (page: Page, selector: string, curves: string) =>
  on(page, "svg.figure")
    .first()
    .evaluate(
      (svg, [labels, paths]) => {
        const points = [...svg.querySelectorAll<SVGPathElement>(paths!)].flatMap((p) => {
          const m = p.getScreenCTM()!;
          const length = p.getTotalLength();
          return Array.from({ length: Math.ceil(length / 2) + 1 }, (_, i) => {
            const q = p.getPointAtLength(Math.min(length, 2 * i));
            return new DOMPoint(q.x, q.y).matrixTransform(m);
          });
        });
        return [...svg.querySelectorAll(labels!)]
          .filter((t) => {
            const b = t.getBoundingClientRect();
            return points.some((q) => q.x >= b.left && q.x <= b.right && q.y >= b.top && q.y <= b.bottom);
          })
          .map((t) => t.textContent);
      },
      [selector, curves],
    );

describe("B-Splines (the title)", () => {
  it("moves a point with the pointer, the curve with it, and keeps the move in the link", async () => {
    const { page, errors } = await open(url("B-Splines"));
    const before = (await labels(page)).map(fromLabel);
    expect(before).toHaveLength(7);
    expect(before[3]).toEqual([4, 3.3]);
    expect(await reset(page).isDisabled()).toBe(true);
    const curve = on(page, "path.curve").first();
    const d = await curve.getAttribute("d");
    await drag(page, POINT, 3, 40, 60);
    // The figure is 1000 units wide for x in [0, 8] (980 units) and y in [0, 4] (270 units).
    const s = await pixelsPerUnit(page);
    const expected: XY = [4 + (40 / s) * (8 / 980), 3.3 - (60 / s) * (4 / 270)];
    await settled(page);
    const moved = linkPoints(page);
    expect(moved[3]![0]).toBeCloseTo(expected[0], 2);
    expect(moved[3]![1]).toBeCloseTo(expected[1], 2);
    expect(moved.filter((_, i) => i !== 3)).toEqual(before.filter((_, i) => i !== 3));
    expect((await labels(page))[3]).toBe(`control point 4 at (${moved[3]![0].toFixed(2)}, ${moved[3]![1].toFixed(2)})`);
    expect(await curve.getAttribute("d")).not.toBe(d);
    await expect.poll(() => reset(page).isEnabled()).toBe(true);
    // The link opens the same curve in a fresh page.
    const fresh = await open(page.url());
    expect(await on(fresh.page, "path.curve").first().getAttribute("d")).toBe(await curve.getAttribute("d"));
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("moves a focused point with the arrow keys, Shift for big moves, without leaving the slide", async () => {
    const { page } = await open(url("B-Splines"));
    const handle = points(page).nth(0);
    await handle.focus();
    expect(await handle.getAttribute("aria-label")).toBe("control point 1 at (0.40, 1.20)");
    await page.keyboard.press("ArrowRight");
    // 1% of the 8 units of x: 0.4 + 0.08.
    await expect.poll(() => handle.getAttribute("aria-label")).toBe("control point 1 at (0.48, 1.20)");
    await page.keyboard.press("ArrowUp");
    // 1% of the 4 units of y: 1.2 + 0.04, which the name says too.
    await expect.poll(() => handle.getAttribute("aria-label")).toBe("control point 1 at (0.48, 1.24)");
    await page.keyboard.press("ArrowDown");
    await page.keyboard.press("Shift+ArrowUp");
    // 10% of the 4 units of y: 1.2 + 0.4.
    await expect.poll(() => handle.getAttribute("aria-label")).toBe("control point 1 at (0.48, 1.60)");
    await expect.poll(() => linkParams(page).get("p")).toBe("0.48,1.6;1.2,3.6;2.6,0.6;4,3.3;5.4,0.9;6.8,3.4;7.6,1.6");
    await expect.poll(() => page.locator(".deck").getAttribute("data-slide")).toBe("1");
    await page.context().close();
  });

  it("opens its points from a link, refuses a link it cannot read in words, and resets", async () => {
    const good = "0.4,1.2;1.2,3.6;2.6,0.6;4,1;5.4,0.9;6.8,3.4;9,5";
    const { page } = await open(url("B-Splines", `?p=${good}`));
    const all = await labels(page);
    expect(all[3]).toBe("control point 4 at (4.00, 1.00)");
    // A point outside the figure is put on its edge, as a drag would.
    expect(all[6]).toBe("control point 7 at (8.00, 4.00)");
    await expect.poll(() => linkParams(page).get("p")).toBe(good.replace("9,5", "8,4"));
    await page.evaluate(() => (location.hash = "#/1?p=0,0;1,1"));
    await expect
      .poll(() => toast(page).innerText())
      .toBe(
        'The control polygon in this link ("0,0;1,1") must have 7 points; it has 2. The slide keeps what it showed.',
      );
    expect(await labels(page)).toEqual(all);
    await expect.poll(() => linkParams(page).get("p")).toBe(good.replace("9,5", "8,4"));
    await reset(page).click();
    expect((await labels(page))[3]).toBe("control point 4 at (4.00, 3.30)");
    await expect.poll(() => page.url()).toMatch(/#\/1$/);
    await expect.poll(() => reset(page).isDisabled()).toBe(true);
    await page.context().close();
  });
});

/** k control points at the origin: de Casteljau's count depends only on how many there are. */
const zeros = (k: number): XY[] => Array.from({ length: k }, (): XY => [0, 0]);

/** The caption under An Issue's figure for k control points, with the kernel's count. */
function costCaption(k: number): string {
  const c = deCasteljau(
    Array.from({ length: k }, (): XY => [0, 0]),
    0.5,
  ).interpolations;
  return (
    `${k} control points, degree n = ${k - 1}: de Casteljau takes n(n+1)/2 = ${c} interpolations per point, ` +
    `${(c * 201).toLocaleString("en")} for the 201 points drawn.`
  );
}

/** What An Issue says when point `which` moved the curve of `before` to that of `after`. */
function pullCaption(before: readonly XY[], after: readonly XY[], which: number): string {
  const ts = Array.from({ length: 201 }, (_, i) => i / 200);
  const a = evaluateMany(bezierSpline(before), ts);
  const b = evaluateMany(bezierSpline(after), ts);
  const changed = ts.filter((_, i) => Math.hypot(a[2 * i]! - b[2 * i]!, a[2 * i + 1]! - b[2 * i + 1]!) > 1e-12);
  const spline = bezierSpline(after);
  const reach = ts.filter((t) => basis(spline.knots, spline.degree, t)[which]! > 0).length;
  const still = 201 - changed.length;
  return (
    `Control point ${which + 1} pulls on ${reach} of the 201 points drawn (its basis function is positive there): ` +
    `${changed.length} moved${still === 0 ? "" : `, ${still} stayed the same to 12 decimal places`}. ` +
    "Dashed: the curve before."
  );
}

describe("An Issue", () => {
  const caption = (page: Page) => on(page, ".caption").first();
  const pull = (page: Page) => on(page, ".caption").nth(1);
  const refusal = (page: Page) => on(page, ".figure-tools [role=status]");

  it("counts de Casteljau's interpolations as points are added and removed, within 3 to 24", async () => {
    const { page, errors } = await open(url("An Issue", "/2"));
    expect(await caption(page).innerText()).toBe(costCaption(11));
    expect(costCaption(11)).toMatch(/= 55 interpolations per point, 11,055 for/);
    await on(page, "button", { hasText: "Add point" }).click();
    await expect.poll(() => caption(page).innerText()).toBe(costCaption(12));
    for (let k = 11; k >= 3; k--) {
      await on(page, "button", { hasText: "Remove point" }).click();
      await expect.poll(() => caption(page).innerText()).toBe(costCaption(k));
    }
    expect(await points(page).count()).toBe(3);
    await expect.poll(() => linkPoints(page)).toHaveLength(3);
    const link = page.url();
    await on(page, "button", { hasText: "Remove point" }).click();
    await expect.poll(() => refusal(page).innerText()).toBe("The control polygon must have 3 to 24 points; it has 2.");
    expect(await points(page).count()).toBe(3);
    expect(page.url()).toBe(link);
    await reset(page).click();
    await expect.poll(() => caption(page).innerText()).toBe(costCaption(11));
    expect(await refusal(page).innerText()).toBe("");
    await expect.poll(() => page.url()).toMatch(/#\/2\/2$/);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("draws the cost chart's bars as tall as de Casteljau's count for 2 to 24 points, this one marked", async () => {
    const { page } = await open(url("An Issue", "/3"));
    const bars = on(page, "rect.cost-bar");
    await expect.poll(() => bars.count()).toBe(23);
    const heights = await bars.evaluateAll((rs) => rs.map((r) => r.getBoundingClientRect().height));
    const counts = Array.from({ length: 23 }, (_, i) => ((i + 2) * (i + 1)) / 2);
    heights.forEach((h, i) => expect(h / heights[22]!).toBeCloseTo(counts[i]! / counts[22]!, 2));
    expect(await on(page, "rect.cost-bar.current").count()).toBe(1);
    expect(await bars.nth(9).getAttribute("class")).toContain("current");
    expect(await on(page, "text.chart-tick").allTextContents()).toEqual(["2", "13", "24"]);
    await page.context().close();
  });

  it("marks this curve's bar with its count, not its colour alone, over it and clear of the other bars", async () => {
    const { page } = await open(url("An Issue", "/3"));
    const count = on(page, "text.chart-current");
    /** The count's box against the bars: over its own bar, and the bars its box touches. */
    const place = () =>
      count.evaluate((t) => {
        const b = t.getBoundingClientRect();
        const bars = [...(t as SVGTextElement).ownerSVGElement!.querySelectorAll("rect.cost-bar")];
        const own = bars.find((r) => r.classList.contains("current"))!.getBoundingClientRect();
        return {
          over: b.bottom <= own.top + 0.5 && b.right > own.left && b.left < own.right,
          touched: bars.filter((r) => {
            const q = r.getBoundingClientRect();
            return q.height > 0 && q.left < b.right && b.left < q.right && q.top < b.bottom && b.top < q.bottom;
          }).length,
        };
      });
    await expect.poll(() => count.allTextContents()).toEqual([String(deCasteljau(zeros(11), 0.5).interpolations)]);
    expect(await place()).toEqual({ over: true, touched: 0 });
    // With 24 points, the tallest bar's count stays in the chart, over it.
    const many = Array.from({ length: 24 }, (_, i): XY => [Math.round((0.2 + 0.3 * i) * 1000) / 1000, i % 2 ? 3 : 1]);
    await page.evaluate((p) => (location.hash = `#/2/3?p=${p}`), writePoints(many));
    await expect.poll(() => count.allTextContents()).toEqual(["276"]);
    expect(await place()).toEqual({ over: true, touched: 0 });
    const inChart = await count.evaluate((t) => {
      const b = t.getBoundingClientRect();
      const svg = (t as SVGTextElement).ownerSVGElement!.getBoundingClientRect();
      return b.top >= svg.top && b.right <= svg.right;
    });
    expect(inChart).toBe(true);
    await page.context().close();
  });

  it("names the point that pulls on the figure, clear of the curves and the other points", async () => {
    const { page } = await open(url("An Issue", "/4"));
    const figure = on(page, ".column-figure svg.figure");
    const named = on(page, ".column-figure text.point-label");
    /** What the name's box touches: the curve now, the curve before, other points than its own. */
    const touches = () =>
      figure.evaluate((svg) => {
        const label = svg.querySelector("text.point-label")!.getBoundingClientRect();
        const inBox = (x: number, y: number) =>
          x >= label.left && x <= label.right && y >= label.top && y <= label.bottom;
        const out: string[] = [];
        for (const p of svg.querySelectorAll<SVGPathElement>("path.curve, path.ghost-curve")) {
          const m = p.getScreenCTM()!;
          const length = p.getTotalLength();
          for (let s = 0; s <= length; s += 2) {
            const q = new DOMPoint(p.getPointAtLength(s).x, p.getPointAtLength(s).y).matrixTransform(m);
            if (inBox(q.x, q.y)) {
              out.push(p.getAttribute("class")!);
              break;
            }
          }
        }
        // Its own point is the one it names (the 6th), beside it.
        for (const c of [...svg.querySelectorAll("circle.handle")].filter((_, i) => i !== 5)) {
          const r = c.getBoundingClientRect();
          if (r.left < label.right && label.left < r.right && r.top < label.bottom && label.top < r.bottom)
            out.push(c.getAttribute("aria-label")!);
        }
        return out;
      });
    expect(await named.allTextContents()).toEqual(["point 6"]);
    expect(await pull(page).innerText()).toMatch(/^Control point 6 pulls/);
    expect(await touches()).toEqual([]);
    // de Casteljau's construction has stepped aside: nothing of it next to the point.
    expect(await on(page, ".column-figure circle.value").count()).toBe(0);
    // The name follows the point the reader moves.
    await drag(page, POINT, 2, 10, -80);
    await expect.poll(() => named.allTextContents()).toEqual(["point 3"]);
    expect(await pull(page).innerText()).toMatch(/^Control point 3 pulls/);
    // Before the last step no point is named.
    await page.evaluate(() => (location.hash = "#/2/3"));
    await expect.poll(() => named.count()).toBe(0);
    await page.context().close();
  });

  it("adds a point where the figure is clicked, and refuses a 25th", async () => {
    const { page } = await open(url("An Issue"));
    const box = (await on(page, ".column-figure svg.figure").boundingBox())!;
    await page.mouse.click(box.x + box.width * 0.95, box.y + box.height * 0.95);
    await expect.poll(() => points(page).count()).toBe(12);
    await expect.poll(() => linkPoints(page)).toHaveLength(12);
    const added = linkPoints(page)[11]!;
    expect(added[0]).toBeGreaterThan(7.5);
    expect(added[1]).toBeLessThan(0.3);
    expect((await labels(page))[11]).toBe(`control point 12 of 12 at (${added[0].toFixed(2)}, ${added[1].toFixed(2)})`);
    const many = Array.from({ length: 24 }, (_, i): XY => [Math.round((0.2 + 0.3 * i) * 1000) / 1000, i % 2 ? 3 : 1]);
    await page.evaluate((p) => (location.hash = `#/2/2?p=${p}`), writePoints(many));
    await expect.poll(() => caption(page).innerText()).toBe(costCaption(24));
    await on(page, "button", { hasText: "Add point" }).click();
    await expect.poll(() => refusal(page).innerText()).toBe("The control polygon must have 3 to 24 points; it has 25.");
    await page.mouse.click(box.x + box.width * 0.95, box.y + box.height * 0.95);
    expect(await points(page).count()).toBe(24);
    expect(linkPoints(page)).toEqual(many);
    await page.context().close();
  });

  it("shows that one moved point pulls on the whole curve, and a drag on the points as they are", async () => {
    const { page } = await open(url("An Issue", "/3"));
    const lecture = (await labels(page)).map(fromLabel);
    await page.keyboard.press("ArrowRight");
    // The last step moves the middle point (the 6th of 11) itself, until the reader moves one.
    await expect.poll(async () => (await labels(page)).map(fromLabel)).not.toEqual(lecture);
    const shown = (await labels(page)).map(fromLabel);
    expect(shown.filter((_, i) => i !== 5)).toEqual(lecture.filter((_, i) => i !== 5));
    expect(await pull(page).innerText()).toBe(pullCaption(lecture, shown, 5));
    expect(pullCaption(lecture, shown, 5)).toMatch(
      /^Control point 6 pulls on 199 of the 201 points drawn .*: 199 moved, 2 stayed the same to 12 decimal places\./,
    );
    await drag(page, POINT, 2, 10, -80);
    await settled(page);
    expect(linkParams(page).get("moved")).toBe("1");
    const after = linkPoints(page);
    // The drag moved point 3 of what was shown; the others stay where they were shown.
    expect(after.filter((_, i) => i !== 2)).toEqual(shown.filter((_, i) => i !== 2));
    expect(after[2]![1]).toBeGreaterThan(shown[2]![1] + 0.5);
    await expect.poll(() => pull(page).innerText()).toBe(pullCaption(shown, after, 2));
    await page.screenshot({ path: `${SHOTS}/an-issue-dragged.png` });
    await page.context().close();
  });

  it("opens its points from a link, with or without the reader's move, and refuses what it cannot read", async () => {
    const five: XY[] = [
      [1, 1],
      [2, 3],
      [3, 1],
      [4, 3],
      [5, 1],
    ];
    const { page, errors } = await open(url("An Issue", `/4?p=${writePoints(five)}`));
    expect(await caption(page).innerText()).toBe(costCaption(5));
    // Without moved=1 the last step shows its own move of the middle point: 1 up by 2.2, across the curve.
    const shown = (await labels(page)).map(fromLabel);
    expect(shown).toEqual(five.map((p, i): XY => (i === 2 ? [3, 3.2] : p)));
    expect(await pull(page).innerText()).toBe(pullCaption(five, shown, 2));
    const edited = `#/2/4?p=${writePoints(five)}&moved=1`;
    await page.evaluate((h) => (location.hash = h), edited);
    await expect.poll(async () => (await labels(page)).map(fromLabel)).toEqual(five);
    expect(await pull(page).innerText()).toBe(
      "Drag any control point: the dashed curve will keep where the curve was.",
    );
    await page.evaluate((p) => (location.hash = `#/2/4?p=${p}&moved=yes`), writePoints(five));
    await expect
      .poll(() => toast(page).innerText())
      .toBe('The value of "moved" in this link ("yes") must be 1 or 0. The slide keeps what it showed.');
    expect((await labels(page)).map(fromLabel)).toEqual(five);
    await page.evaluate(() => (location.hash = "#/2/4?p=1,1;2,x;3,1&moved=1"));
    await expect
      .poll(() => toast(page).innerText())
      .toBe(
        'The control polygon in this link ("1,1;2,x;3,1") cannot be read: ' +
          'point 2 ("2,x") is not a pair of numbers x,y. ' +
          "The slide keeps what it showed.",
      );
    expect((await labels(page)).map(fromLabel)).toEqual(five);
    await expect.poll(() => new URL(page.url()).hash).toBe(edited);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

/** The tangents at junction j (1 or 2) of Option 2's three cubic pieces, from the kernel. */
function tangents(ps: readonly XY[], j: number): { left: XY; right: XY } {
  const piece = (i: number) => bezierSpline(ps.slice(3 * i, 3 * i + 4));
  return { left: xy(derivativeAt(piece(j - 1), 1, 1)), right: xy(derivativeAt(piece(j), 0, 1)) };
}
const fmt = (v: XY) => `(${v.map((x) => (Math.abs(x) < 5e-3 ? "0" : x.toFixed(2))).join(", ")})`;

describe("Option 2", () => {
  const status = (page: Page) => on(page, ".junction-status li");
  const verdicts = (page: Page) => status(page).evaluateAll((li) => li.map((l) => l.getAttribute("data-continuity")));
  const refusal = (page: Page) => on(page, ".figure-tools [role=status]");

  it("says which continuity holds at each junction; a drag breaks C¹, the buttons restore it", async () => {
    const { page, errors } = await open(url("Option 2", "/3"));
    expect(await verdicts(page)).toEqual(["C1", "C0"]);
    expect(await status(page).allInnerTexts()).toEqual([
      "At p₂: C¹: the tangents agree (2.40, -3.60) and (2.40, -3.60)",
      "At p₃: only C⁰: the tangents point different ways (2.40, 3.00) and (1.80, 5.40)",
    ]);
    expect(await on(page, "line.tangent").count()).toBe(4);
    const names = await labels(page);
    expect(names.filter((n) => n.startsWith("junction point"))).toHaveLength(4);
    expect(names[3]).toBe("junction point p2 at (2.80, 2.20)");
    await drag(page, POINT, 4, 30, -40);
    await settled(page);
    const dragged = linkPoints(page);
    const at2 = tangents(dragged, 1);
    await expect
      .poll(() => status(page).first().innerText())
      .toBe(`At p₂: only C⁰: the tangents point different ways ${fmt(at2.left)} and ${fmt(at2.right)}`);
    await on(page, "button", { hasText: "Make C¹ at p₃" }).click();
    await on(page, "button", { hasText: "Make C¹ at p₂" }).click();
    await expect.poll(() => verdicts(page)).toEqual(["C1", "C1"]);
    // Each button mirrors the point before the junction through it (a link keeps 3 decimals).
    const mirror = (j: number) => (c: 0 | 1) => Number((2 * dragged[3 * j]![c] - dragged[3 * j - 1]![c]).toFixed(3));
    const made = dragged.map((p, i): XY => (i === 4 || i === 7 ? [mirror((i - 1) / 3)(0), mirror((i - 1) / 3)(1)] : p));
    await expect.poll(() => linkPoints(page)).toEqual(made);
    const { left, right } = tangents(made, 2);
    expect(await status(page).nth(1).innerText()).toBe(`At p₃: C¹: the tangents agree ${fmt(left)} and ${fmt(right)}`);
    await page.screenshot({ path: `${SHOTS}/option-2-made-c1.png` });
    await reset(page).click();
    await expect.poll(() => verdicts(page)).toEqual(["C1", "C0"]);
    await expect.poll(() => page.url()).toMatch(/#\/3\/3$/);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("opens its points from a link: neighbours collinear but not in proportion are only G¹", async () => {
    const lecture: XY[] = [
      [0.4, 0.8],
      [1.0, 3.0],
      [2.0, 3.4],
      [2.8, 2.2],
      [3.6, 1.0],
      [4.6, 0.6],
      [5.4, 1.6],
      [6.0, 3.4],
      [7.0, 3.2],
      [7.6, 1.2],
    ];
    const g1 = lecture.map((p, i): XY => (i === 4 ? [3.2, 1.6] : p));
    const { page, errors } = await open(url("Option 2", `/3?p=${writePoints(g1)}`));
    expect(await verdicts(page)).toEqual(["G1", "C0"]);
    const { left, right } = tangents(g1, 1);
    expect(await status(page).first().innerText()).toBe(
      `At p₂: only C⁰: the tangents are collinear but not in proportion (G¹) ${fmt(left)} and ${fmt(right)}`,
    );
    expect(fmt(right)).toBe("(1.20, -1.80)");
    expect((await labels(page))[4]).toBe("control point 5 at (3.20, 1.60)");
    // A link it cannot read leaves the slide as it was, and says why.
    await page.evaluate(() => (location.hash = "#/3/3?p=1,2;3"));
    await expect
      .poll(() => toast(page).innerText())
      .toBe(
        'The control polygon in this link ("1,2;3") cannot be read: point 2 ("3") is not a pair of numbers x,y. ' +
          "The slide keeps what it showed.",
      );
    expect(await verdicts(page)).toEqual(["G1", "C0"]);
    await page.evaluate((p) => (location.hash = `#/3/3?p=${p}`), writePoints(g1.slice(0, 9)));
    await expect.poll(() => toast(page).innerText()).toMatch(/\("0\.4,0\.8;.*"\) must have 10 points; it has 9\./);
    expect((await labels(page)).map(fromLabel)).toEqual(g1);
    await expect.poll(() => linkPoints(page)).toEqual(g1);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("draws each tangent dashed like its curve, and two equal tangents side by side, both seen", async () => {
    const { page } = await open(url("Option 2", "/2"));
    const dashOf = await on(page, "path.curve").evaluateAll((ps) =>
      Object.fromEntries(
        ps.map((p) => [/piece-(\d)/.exec(p.getAttribute("class")!)![1]!, getComputedStyle(p).strokeDasharray]),
      ),
    );
    // The three curves differ by dash pattern, not by colour alone.
    expect(new Set(Object.values(dashOf)).size).toBe(3);
    const lines = await on(page, "line.tangent").evaluateAll((ls) =>
      ls.map((l) => {
        const m = (l as SVGLineElement).getScreenCTM()!;
        const at = (x: string, y: string) => {
          const q = new DOMPoint(Number(l.getAttribute(x)), Number(l.getAttribute(y))).matrixTransform(m);
          return { x: q.x, y: q.y };
        };
        const style = getComputedStyle(l);
        return {
          curve: String(Number(l.getAttribute("data-piece")) - 1),
          dash: style.strokeDasharray,
          width: parseFloat(style.strokeWidth) * m.a,
          from: at("x1", "y1"),
          to: at("x2", "y2"),
        };
      }),
    );
    // At p₂ the end tangent of C₁ and the start tangent of C₂, at p₃ those of C₂ and C₃.
    expect(lines.map((l) => l.curve)).toEqual(["0", "1", "1", "2"]);
    for (const l of lines) expect(l.dash).toBe(dashOf[l.curve]);
    // At p₂ they agree (C¹): the second runs beside the first, apart by more than a line's width.
    const [a, b] = [lines[0]!, lines[1]!];
    const along = [a.to.x - a.from.x, a.to.y - a.from.y];
    const apart =
      Math.abs(along[0]! * (b.from.y - a.from.y) - along[1]! * (b.from.x - a.from.x)) /
      Math.hypot(along[0]!, along[1]!);
    expect(apart).toBeGreaterThan(1.5 * a.width);
    await page.context().close();
  });

  it("names the junctions p₁ to p₄ and the curves C₁ to C₃ on the figure, as the text does, off them", async () => {
    const { page } = await open(url("Option 2", "/3"));
    expect(await on(page, "text.point-label").allTextContents()).toEqual(["p₁", "p₂", "p₃", "p₄"]);
    expect(await on(page, "text.bezier-name").allTextContents()).toEqual(["C₁", "C₂", "C₃"]);
    expect(await labelsOnCurves(page, "text.point-label, text.bezier-name", "path.curve")).toEqual([]);
    // They follow a drag: p₂ moved far up keeps its name beside it, and C₂'s name leaves its curve alone.
    await drag(page, POINT, 3, 0, -120);
    await settled(page);
    expect(await labelsOnCurves(page, "text.point-label, text.bezier-name", "path.curve")).toEqual([]);
    await page.context().close();
  });

  it("refuses to make C¹ when the mirrored point would leave the figure, and says so beside the buttons", async () => {
    const far: XY[] = [
      [0.4, 0.8],
      [1.0, 3.0],
      [2.0, 3.4],
      [2.8, 2.2],
      [3.6, 1.0],
      [2.0, 0.6],
      [5.4, 1.6],
      [6.0, 3.4],
      [7.0, 3.2],
      [7.6, 1.2],
    ];
    const { page } = await open(url("Option 2", `/3?p=${writePoints(far)}`));
    await on(page, "button", { hasText: "Make C¹ at p₃" }).click();
    // The mirror of (2, 0.6) through p₃ = (5.4, 1.6) is (8.8, 2.6): right of x = 8.
    await expect
      .poll(() => refusal(page).innerText())
      .toBe(
        "The mirror of the point before p₃ falls outside the figure, at (8.80, 2.60): " +
          "drag that point closer to p₃ first.",
      );
    expect(await verdicts(page)).toEqual(["C1", "C0"]);
    expect(linkPoints(page)).toEqual(far);
    await on(page, "button", { hasText: "Make C¹ at p₂" }).click();
    await expect.poll(() => refusal(page).innerText()).toBe("");
    await page.context().close();
  });
});
