import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { fixed } from "../../src/figures/fraction.js";
import { deBoorTable, subdivide, type DeBoorCell, type Spline } from "../../src/kernel/index.js";
import { B, B_VALUES, functionSpline } from "../../src/lecture/index.js";
import { drag, on, SHOTS, SLIDE, url, useBrowser } from "./harness.js";

const { open } = useBrowser();
const SUB = "₀₁₂₃₄₅₆₇₈₉";
const SUP = "⁰¹²³⁴⁵⁶⁷⁸⁹";
const sub = (n: number) => [...String(n)].map((d) => SUB[Number(d)]).join("");
const sup = (n: number) => [...String(n)].map((d) => SUP[Number(d)]).join("");

describe("de Boor's Triangular Table", () => {
  const spline = functionSpline(B, B_VALUES);
  const name = (c: DeBoorCell) => `p${sub(c.index + 1)}${c.column === 0 ? "" : sup(c.column)}`;
  /** The filled cells of the table, column by column, as the kernel's table writes them. */
  const expected = (t: number, columns: number) =>
    deBoorTable(spline, t)
      .columns.slice(0, columns)
      .map((col) => col.map((c) => `${name(c)} = ${fixed(c.point[0]!)}`));
  /** The table on screen, column by column (cells with text only). */
  const seen = (page: Page) =>
    on(page, ".de-boor-table td.cell").evaluateAll((tds) => {
      const cols: string[][] = [];
      for (const td of tds as HTMLTableCellElement[]) {
        const [r] = (td.dataset.cell ?? "").split(":").map(Number);
        if (td.textContent === "") continue;
        (cols[r!] ??= []).push(td.textContent ?? "");
      }
      return cols;
    });

  it("fills one column per insertion of t = 3, the values of the insertions, and f(3) at the tip", async () => {
    const { page, errors } = await open(url("de Boor's Triangular Table", "/0"));
    // The page it builds on, named by its title and linked (a slide's number drifts as slides come in).
    expect(await on(page, "p a").allInnerTexts()).toEqual(["Evaluation"]);
    expect(await on(page, "p a").getAttribute("href")).toBe(`#/${SLIDE.Evaluation}`);
    expect(await on(page, ".de-boor-table th").allTextContents()).toEqual([
      "points",
      "insertion 1",
      "insertion 2",
      "insertion 3",
    ]);
    expect(await seen(page)).toEqual(expected(3, 1));
    expect(await seen(page)).toEqual([["p₄ = 2.900", "p₅ = 1.000", "p₆ = 2.600", "p₇ = 1.400"]]);
    for (let r = 1; r <= 3; r++) {
      await page.keyboard.press("ArrowRight");
      await expect.poll(() => seen(page)).toEqual(expected(3, r + 1));
      // The points of the figure: one per filled cell.
      expect(await on(page, "g.cell-point").count()).toBe(expected(3, r + 1).flat().length);
    }
    await page.keyboard.press("ArrowRight");
    const value = fixed(deBoorTable(spline, 3).value[0]!);
    await expect
      .poll(() => on(page, ".de-boor-how").innerText())
      .toBe(
        `The last column is one point: f(3) = p₇³ = ${value}; evaluating f directly gives ${value}: exactly the same.`,
      );
    expect(await on(page, "td.cell.tip").innerText()).toBe(`p₇³ = ${value}`);
    expect(await on(page, "g.cell-point.value").count()).toBe(1);
    await page.screenshot({ path: `${SHOTS}/de-boor-table.png` });
    expect(errors).toEqual([]);
  });

  it("lights a cell's point when the cell is pointed at or focused, and the cell when its point is", async () => {
    const { page, errors } = await open(url("de Boor's Triangular Table", "/3"));
    const cell = on(page, 'td[data-cell="1:0"]');
    await cell.hover();
    expect(await on(page, "g.cell-point.lit circle.cell-dot").getAttribute("aria-label")).toBe("p₅¹ = 1.633, over 7/3");
    expect(await on(page, ".de-boor-how").innerText()).toBe("p₅¹ = 1/3·p₄ + 2/3·p₅ = 1.633, over 7/3.");
    // Its parents p₄ and p₅ marked in the table and on the figure, with the edge between them through the point.
    expect(await on(page, "td.cell.parent").allTextContents()).toEqual(["p₄ = 2.900", "p₅ = 1.000"]);
    expect(await on(page, "g.cell-point.parent").count()).toBe(2);
    const edge = await on(page, "line.parent-edge").evaluate((l) =>
      ["x1", "y1", "x2", "y2"].map((a) => Number(l.getAttribute(a))),
    );
    const dot = await on(page, "g.cell-point.lit circle.cell-dot").evaluate((c) =>
      ["cx", "cy"].map((a) => Number(c.getAttribute(a))),
    );
    const cross = (edge[2]! - edge[0]!) * (dot[1]! - edge[1]!) - (edge[3]! - edge[1]!) * (dot[0]! - edge[0]!);
    expect(Math.abs(cross) / Math.hypot(edge[2]! - edge[0]!, edge[3]! - edge[1]!)).toBeLessThan(0.05);
    await page.screenshot({ path: `${SHOTS}/de-boor-lit.png` });
    // The other way: the point of p₆² lights its cell.
    await on(page, 'g.cell-point circle.cell-dot[aria-label^="p₆²"]').hover();
    expect(await on(page, "td.cell.lit").innerText()).toBe("p₆² = 1.717");
    expect(await on(page, "td.cell.lit").getAttribute("data-cell")).toBe("2:0");
    // By keyboard: a cell focused lights its point.
    await on(page, 'td[data-cell="0:3"]').focus();
    expect(await on(page, "g.cell-point.lit circle.cell-dot").getAttribute("aria-label")).toBe("p₇ = 1.400, over 4");
    expect(await on(page, "g.cell-point.lit text").textContent()).toBe("p₇");
    // A control point has no parents; leaving it lights nothing.
    expect(await on(page, "line.parent-edge").count()).toBe(0);
    await on(page, 'td[data-cell="0:3"]').blur();
    expect(await on(page, ".lit").count()).toBe(0);
    expect(errors).toEqual([]);
  });

  it("keeps t in the link: at the double knot 2 one insertion, two columns, and the steps after say so", async () => {
    const { page, errors } = await open(url("de Boor's Triangular Table", "/2?t=2"));
    expect(await on(page, ".de-boor-table th").allTextContents()).toEqual(["points", "insertion 1"]);
    expect(await seen(page)).toEqual(expected(2, 2));
    expect(await on(page, ".de-boor-how").innerText()).toBe(
      "No second insertion: t now occurs 3 times, so the table has 2 columns.",
    );
    await page.keyboard.press("ArrowRight");
    await page.keyboard.press("ArrowRight");
    await expect
      .poll(() => on(page, ".de-boor-how").innerText())
      .toMatch(/^The last column is one point: f\(2\) = p₅¹/);
    // At an end, the table is one cell: f(0) = p₁.
    await page.evaluate((h) => (location.hash = h), `#/${SLIDE["de Boor's Triangular Table"]}/0?t=0`);
    await expect.poll(() => seen(page)).toEqual([["p₁ = 0.400"]]);
    expect(errors).toEqual([]);
  });

  it("moves t with the keys on its marker, builds the table again, and puts t in the link", async () => {
    const { page, errors } = await open(url("de Boor's Triangular Table", "/1"));
    await on(page, ".parameter-handle").focus();
    await page.keyboard.press("Shift+ArrowLeft");
    await expect.poll(() => page.url()).toMatch(/\?t=/);
    const [num, den = "1"] = /[?&]t=([\d./]+)/.exec(page.url())![1]!.split("/");
    const t = Number(num) / Number(den);
    expect(t).toBe(2.6);
    expect(t).toBeLessThan(3);
    // The steps play again from the first: the table shows what they reach, for the new t.
    const step = Number(await page.locator(".deck").getAttribute("data-step"));
    await expect
      .poll(() => seen(page))
      .toEqual(expected(t, Math.min(step, deBoorTable(spline, t).columns.length - 1) + 1));
    expect(errors).toEqual([]);
  });
});

/** The lecture's ends and evenly spaced knots for n points of degree D. */
const uniform = (D: number, n: number): number[] => [
  ...Array<number>(D).fill(0),
  ...Array.from({ length: n - D - 1 }, (_, i) => i + 1),
  ...Array<number>(D).fill(n - D),
];
const POINTS = [
  [0.4, 0.6],
  [1.2, 3.2],
  [3.0, 3.6],
  [4.0, 1.0],
  [5.4, 0.8],
  [6.4, 3.2],
  [7.6, 2.0],
];
/** The rows of a slide's table of levels. */
const levelRows = (page: Page) =>
  on(page, ".levels-table tbody tr").evaluateAll((trs) =>
    trs.map((tr) => [...tr.querySelectorAll("td")].map((td) => td.textContent ?? "")),
  );
const readPoints = (text: string) => text.split(";").map((p) => p.split(",").map(Number));

describe("Subdivision: Corner Cutting", () => {
  const levels = (points: number[][]) =>
    subdivide({ degree: 2, knots: uniform(2, points.length), points } satisfies Spline, 3);
  const rows = (points: number[][], upTo: number) =>
    levels(points)
      .slice(0, upTo + 1)
      .map((l, i, all) => [
        String(l.level),
        String(l.spline.points.length),
        String(l.spline.points.length - 2),
        l.distance.distance.toFixed(4),
        i === 0 ? "" : (l.distance.distance / all[i - 1]!.distance.distance).toFixed(3),
      ]);

  it("adds one level per step: 7, 12, 22, 42 points, the spans doubling and the distance quartering", async () => {
    const { page, errors } = await open(url("Subdivision: Corner Cutting", "/0"));
    expect(await levelRows(page)).toEqual(rows(POINTS, 0));
    for (let k = 1; k <= 3; k++) {
      await page.keyboard.press("ArrowRight");
      await expect.poll(() => levelRows(page)).toEqual(rows(POINTS, k));
      // The points of the level: the corner cuts of the level before.
      expect(await on(page, "g.cut-point").count()).toBe(levels(POINTS)[k]!.spline.points.length);
    }
    expect((await levelRows(page)).slice(1).map((r) => r[4])).toEqual(["0.250", "0.250", "0.250"]);
    expect(await on(page, ".subdivision-status").innerText()).toBe(
      `Level 3: 42 points, ${levels(POINTS)[3]!.spline.knots.length} knots; the polygon is ` +
        `${levels(POINTS)[3]!.distance.distance.toFixed(4)} from the curve.`,
    );
    expect(errors).toEqual([]);
  });

  it("shows level 1 as the insertion of every midpoint: the same points as the corner cutting", async () => {
    const { page, errors } = await open(url("Subdivision: Corner Cutting", "/4"));
    expect(await on(page, ".subdivision-same").innerText()).toMatch(
      new RegExp(
        "^Insert the middle of every span, 1/2, 3/2, 5/2, 7/2, 9/2, one after the other, as in The Knot " +
          "Insertion: the 12 new control points and the 12 points of the corner cutting are " +
          "(exactly the same|the same to 1[4-6] digits)\\.$",
      ),
    );
    // The page it names is a link to that page, by its title (a number would drift as slides come in).
    expect(await on(page, ".subdivision-same a").getAttribute("href")).toBe(`#/${SLIDE["The Knot Insertion"]}`);
    // On the figure: a ring (an inserted point) round each cut point.
    const centres = (selector: string) =>
      on(page, selector).evaluateAll((els) =>
        els.map((e) => [Number(e.getAttribute("cx")), Number(e.getAttribute("cy"))]),
      );
    const cuts = await centres("g.cut-point:not(.inserted) circle");
    const rings = await centres("g.cut-point.inserted circle");
    expect(rings).toHaveLength(12);
    rings.forEach((r, i) => {
      expect(r[0]).toBeCloseTo(cuts[i]![0]!, 1);
      expect(r[1]).toBeCloseTo(cuts[i]![1]!, 1);
    });
    await page.screenshot({ path: `${SHOTS}/chaikin.png` });
    expect(errors).toEqual([]);
  });

  it("follows a dragged control point at every level, and keeps the points in the link", async () => {
    const { page, errors } = await open(url("Subdivision: Corner Cutting", "/2"));
    await drag(page, '[aria-label^="p3 at"]', 0, 30, 50);
    await expect.poll(() => page.url()).toMatch(/\?p=/);
    const p = readPoints(decodeURIComponent(/[?&]p=([^&]+)/.exec(page.url())![1]!));
    expect(p).toHaveLength(7);
    expect(p[2]).not.toEqual(POINTS[2]);
    await expect.poll(() => levelRows(page)).toEqual(rows(p, 2));
    expect(errors).toEqual([]);
  });
});

describe("Subdivision: Lane and Riesenfeld", () => {
  const levels = (D: number) => subdivide({ degree: D, knots: uniform(D, 7), points: POINTS }, 3);

  it("refines a cubic level by level; the rule's points are the inserted ones but 2(D - 1) at each end", async () => {
    const { page, errors } = await open(url("Subdivision: Lane and Riesenfeld", "/3"));
    const l = levels(3);
    expect((await levelRows(page)).map((r) => r.slice(0, 3))).toEqual(
      l.map((x) => [String(x.level), String(x.spline.points.length), x.distance.distance.toFixed(4)]),
    );
    expect((await levelRows(page)).map((r) => r.length)).toEqual([4, 4, 4, 4]);
    expect(await on(page, "g.cut-point.inserted").count()).toBe(0);
    await page.keyboard.press("ArrowRight");
    await expect
      .poll(async () => (await levelRows(page)).map((r) => r[4]))
      .toEqual(["", "3 of 11", "11 of 19", "27 of 35"]);
    expect(await on(page, ".subdivision-same").innerText()).toMatch(
      new RegExp(
        "Lane and Riesenfeld's 27 points of level 3 and the inserted ones are " +
          "(exactly the same|the same to 1[3-6] digits); the first and last 4 differ",
      ),
    );
    expect(await on(page, "g.cut-point.inserted").count()).toBe(35);
    expect(await on(page, ".subdivision-same a").innerText()).toBe("The Knot Insertion");
    await on(page, ".subdivision-same a").click();
    await expect.poll(() => on(page, "h2").innerText()).toBe("The Knot Insertion");
    expect(errors).toEqual([]);
  });

  it("takes the degree from its radio buttons and the link: at D = 2, Chaikin's 12 points, 8 by the rule", async () => {
    const { page, errors } = await open(url("Subdivision: Lane and Riesenfeld", "/4"));
    await on(page, 'input[type=radio][value="2"]').check();
    await expect.poll(() => page.url()).toMatch(/\?d=2$/);
    const l = levels(2);
    await expect
      .poll(async () => (await levelRows(page)).map((r) => r[1]))
      .toEqual(l.map((x) => String(x.spline.points.length)));
    expect((await levelRows(page)).map((r) => r[4])).toEqual(["", "8 of 12", "18 of 22", "38 of 42"]);
    await page.context().close();
    const again = await open(url("Subdivision: Lane and Riesenfeld", "/1?d=4"));
    expect(await on(again.page, 'input[type=radio][value="4"]').isChecked()).toBe(true);
    expect(await on(again.page, ".subdivision-status").innerText()).toMatch(
      /^Level 1: 10 points, 4 rounds of averaging/,
    );
    expect([...errors, ...again.errors]).toEqual([]);
  });
});
