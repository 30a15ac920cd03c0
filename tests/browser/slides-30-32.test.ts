import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { formatFraction } from "../../src/figures/fraction.js";
import type { XY } from "../../src/figures/xy.js";
import {
  clampEnds,
  derivativeAt,
  evaluate,
  periodicSpline,
  splineDomain,
  type Spline,
} from "../../src/kernel/index.js";
import { END_DEGREE as D, END_POINTS, endKnots } from "../../src/lecture/index.js";
import { drag, on, settledAddress, SLIDE, url, useBrowser } from "./harness.js";

const { open } = useBrowser();

const SUB = "₀₁₂₃₄₅₆₇₈₉";
const sub = (n: number) => [...String(n)].map((d) => SUB[Number(d)]).join("");
const pair = (p: readonly number[]) => `(${p[0]!.toFixed(2)}, ${p[1]!.toFixed(2)})`;
const caption = (page: Page) => on(page, ".column-figure .caption").innerText();
const linked = (page: Page) => new URLSearchParams(page.url().split("?")[1] ?? "");
const readPoints = (text: string): XY[] =>
  text.split(";").map((p): XY => [Number(p.split(",")[0]), Number(p.split(",")[1])]);
const toast = (page: Page) => page.locator(".toast").innerText();

/** The draggable points' centres on screen, in pixels. */
const handles = (page: Page) =>
  on(page, '[aria-roledescription="draggable point"]').evaluateAll((els) =>
    els.map((e): [number, number] => [Number(e.getAttribute("cx")), Number(e.getAttribute("cy"))]),
  );
/** The centre of the one value point a layer shows (the start of the curve, the seam). */
const valuePoint = (page: Page, group: string) =>
  on(page, `g.${group} circle`).evaluate((e): [number, number] => [
    Number(e.getAttribute("cx")),
    Number(e.getAttribute("cy")),
  ]);
const apart = (a: readonly number[], b: readonly number[]) => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!);

/** The control points the link keeps (or the slides' own). */
const pointsOf = (page: Page): XY[] => {
  const p = linked(page).get("p");
  return p === null ? [...END_POINTS] : readPoints(p);
};

describe("End Conditions: Clamped", () => {
  const clamped = (p: readonly XY[]): Spline => ({ degree: D, knots: endKnots(D, D), points: p });

  it("starts the curve at p₁ and ends it at p₇, as the kernel evaluates it", async () => {
    const { page, errors } = await open(url("End Conditions: Clamped", "/1"));
    expect(await on(page, ".end-knot").count()).toBe(2);
    expect(await on(page, ".end-knot .knot-dot").count()).toBe(2 * D);
    expect(await on(page, "g.curve-end").count()).toBe(0);
    await page.keyboard.press("ArrowRight");
    const s = clamped(END_POINTS);
    await expect
      .poll(() => caption(page))
      .toBe(
        `f(0) = ${pair(evaluate(s, 0))} = p₁ and f(4) = ${pair(evaluate(s, 4))} = p₇: ` +
          "at t = 0 the basis functions are 1, 0, 0, 0, 0, 0, 0.",
      );
    const [p1, , , , , , p7] = await handles(page);
    const ends = await on(page, "g.curve-end circle").evaluateAll((els) =>
      els.map((e) => [Number(e.getAttribute("cx")), Number(e.getAttribute("cy"))]),
    );
    expect(apart(ends[0]!, p1!)).toBeLessThan(0.02);
    expect(apart(ends[1]!, p7!)).toBeLessThan(0.02);
    expect(await on(page, ".point-label").allTextContents()).toEqual([
      "p₁ = f(0)",
      "p₂",
      "p₃",
      "p₄",
      "p₅",
      "p₆",
      "p₇ = f(4)",
    ]);
    expect(errors).toEqual([]);
  });

  it("draws each end's tangent along its leg, f′(0) = 3 (p₂ − p₁), also after p₂ is dragged", async () => {
    const { page, errors } = await open(url("End Conditions: Clamped", "/3"));
    const check = async () => {
      const p = pointsOf(page);
      const s = clamped(p);
      expect(await caption(page)).toBe(
        `f′(0) = ${pair(derivativeAt(s, 0, 1))} = 3 (p₂ − p₁), and f′(4) = ${pair(derivativeAt(s, 4, 1))} = ` +
          "3 (p₇ − p₆): each end's tangent is along its leg of the polygon (dashed).",
      );
      const h = await handles(page);
      const lines = await on(page, "line.end-tangent").evaluateAll((els) =>
        els.map((e) => ["x1", "y1", "x2", "y2"].map((a) => Number(e.getAttribute(a)))),
      );
      expect(lines).toHaveLength(2);
      // On screen: each dashed line starts at an end point and points along its leg (cross product 0).
      for (const [[x1, y1, x2, y2], [a, b]] of [
        [lines[0]!, [h[0]!, h[1]!]],
        [lines[1]!, [h[6]!, h[5]!]],
      ] as const) {
        expect(apart([x1!, y1!], a)).toBeLessThan(0.02);
        const u = [x2! - x1!, y2! - y1!];
        const v = [b[0] - a[0], b[1] - a[1]];
        expect(
          Math.abs(u[0]! * v[1]! - u[1]! * v[0]!) / (Math.hypot(u[0]!, u[1]!) * Math.hypot(v[0]!, v[1]!)),
        ).toBeLessThan(0.01);
        // Past the neighbour: the line is a third longer than the leg.
        expect(Math.hypot(u[0]!, u[1]!)).toBeGreaterThan(Math.hypot(v[0]!, v[1]!));
      }
    };
    await check();
    await drag(page, '[aria-label^="p2 at"]', 0, 30, -40);
    await expect.poll(() => linked(page).get("p")).not.toBeNull();
    const p = pointsOf(page);
    expect(p[1]).not.toEqual(END_POINTS[1]);
    expect(p.filter((_, i) => i !== 1)).toEqual(END_POINTS.filter((_, i) => i !== 1));
    await check();
    expect(errors).toEqual([]);
  });
});

describe("End Conditions: Floating", () => {
  /** f(0) as the slide writes it: the kernel's weights of the general form, then the point. */
  const start = (knots: number[], p: readonly XY[]) => {
    const w = p.map(
      (_, i) => clampEnds({ degree: D, knots, points: p.map((_q, j) => [j === i ? 1 : 0]) }).spline.points[0]![0]!,
    );
    const mix = w
      .flatMap((v, i) => (v > 1e-12 ? [`${v === 1 ? "" : `${formatFraction(v)} `}p${sub(i + 1)}`] : []))
      .join(" + ");
    return { mix, point: clampEnds({ degree: D, knots, points: p }).spline.points[0]! };
  };

  it("shades the domain [b_D, b_(m−D+1)] and starts the curve at ⅙ p₁ + ⅔ p₂ + ⅙ p₃, off p₁", async () => {
    const { page, errors } = await open(url("End Conditions: Floating", "/1"));
    const knots = endKnots(1, 1);
    const dom = splineDomain(knots, D, { ends: "at-most-D" });
    // The domain is the next step's: not given away before it.
    expect(await caption(page)).toBe("9 knots, 7 control points (m − D + 1 = 9 − 3 + 1).");
    expect(await on(page, ".domain-band").isVisible()).toBe(false);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, ".domain-label").textContent()).toBe("domain [b₃, b₇] = [0, 4]");
    expect(await caption(page)).toBe(
      `9 knots, 7 control points (m − D + 1 = 9 − 3 + 1); the curve lives on [b₃, b₇] = [${dom.from}, ${dom.to}].`,
    );
    expect(await on(page, ".domain-band").isVisible()).toBe(true);
    expect(await on(page, ".knot-dot").count()).toBe(knots.length);
    await page.keyboard.press("ArrowRight");
    const s = start(knots, END_POINTS);
    expect(s.mix).toBe("1/6 p₁ + 2/3 p₂ + 1/6 p₃");
    await expect
      .poll(() => caption(page))
      .toBe(
        `b = [${knots.join(",")}]: the start 0 occurs once, and f(0) = ${s.mix} = ${pair(s.point)}, ` +
          `${apart(s.point, END_POINTS[0]!).toFixed(2)} from p₁.`,
      );
    const h = await handles(page);
    expect(apart(await valuePoint(page, "curve-start"), h[0]!)).toBeGreaterThan(20);
    expect(await on(page, "g.curve-start text").textContent()).toBe("f(0)");
    expect(errors).toEqual([]);
  });

  it("moves the knots before b_D onto it step by step: f(0) goes to the first leg, then onto p₁", async () => {
    const { page, errors } = await open(url("End Conditions: Floating", "/4"));
    const twice = start(endKnots(2, 1), END_POINTS);
    expect(twice.mix).toBe("1/2 p₁ + 1/2 p₂");
    expect(await caption(page)).toBe(
      `b = [-1,0,0,1,2,3,4,5,6]: the start 0 occurs twice, and f(0) = ${twice.mix} = ${pair(twice.point)}, ` +
        `${apart(twice.point, END_POINTS[0]!).toFixed(2)} from p₁.`,
    );
    expect(await on(page, ".knot-stacks g.knot", { hasText: /^0$/ }).locator("circle").count()).toBe(2);
    await page.keyboard.press("ArrowRight");
    await expect
      .poll(() => caption(page))
      .toBe(
        "b = [0,0,0,1,2,3,4,5,6]: the start 0 occurs 3 times, and f(0) = p₁ = (2.40, 0.50): " +
          "the curve starts at p₁, clamped as in the lecture; its other end still floats.",
      );
    const h = await handles(page);
    expect(apart(await valuePoint(page, "curve-start"), h[0]!)).toBeLessThan(0.02);
    expect(await on(page, ".knot-stacks g.knot", { hasText: /^0$/ }).locator("circle").count()).toBe(3);
    expect(errors).toEqual([]);
  });

  it("drags the start knot's multiplicity from 1 to D: the start slides onto p₁, and the link keeps it", async () => {
    const { page, errors } = await open(url("End Conditions: Floating", "/3"));
    const p1 = (await handles(page))[0]!;
    const slider = on(page, ".t-slider input");
    const distances: number[] = [];
    // The link writes a multiplicity as the deck writes numbers: exact fractions where they are.
    for (const [x, written] of [
      ["1", "1"],
      ["1.5", "3/2"],
      ["2", "2"],
      ["2.5", "5/2"],
      ["3", "3"],
    ] as const) {
      await slider.fill(x);
      await expect.poll(() => linked(page).get("mult")).toBe(written);
      distances.push(apart(await valuePoint(page, "curve-start"), p1));
    }
    // Nearer p₁ at every value, and on it at D.
    for (let i = 1; i < distances.length; i++) expect(distances[i]!).toBeLessThan(distances[i - 1]!);
    expect(distances.at(-1)!).toBeLessThan(0.02);
    expect(await caption(page)).toMatch(/^b = \[0,0,0,1,2,3,4,5,6\]: the start 0 occurs 3 times/);
    // Between two whole multiplicities the knot on its way is drawn but not written (it would sit on 0's label).
    await slider.fill("2.5");
    await expect.poll(() => caption(page)).toMatch(/^b = \[-1\/2,0,0,1,2,3,4,5,6\]/);
    expect(await on(page, ".knot-stacks text.knot-value").allTextContents()).not.toContain("-1/2");
    // The link opens it as it was left.
    const fresh = await open(await settledAddress(page));
    expect(await fresh.page.locator("section.slide:not([hidden]) .t-slider output").innerText()).toBe("5/2");
    expect(errors).toEqual([]);
  });

  it("animates the step: the curve's start slides, frame by frame, onto p₁", async () => {
    const { page, errors } = await open(url("End Conditions: Floating", "/4"), { motion: true });
    const p1 = (await handles(page))[0]!;
    await page.evaluate(() => {
      const w = window as unknown as { seen: number[][] };
      w.seen = [];
      const t0 = performance.now();
      const tick = () => {
        const c = document.querySelector("section.slide:not([hidden]) g.curve-start circle");
        if (c !== null) w.seen.push([Number(c.getAttribute("cx")), Number(c.getAttribute("cy"))]);
        if (performance.now() - t0 < 5000) requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    });
    await page.keyboard.press("ArrowRight");
    expect(await page.evaluate(() => document.documentElement.dataset.animating)).toBe("true");
    await page.waitForFunction(() => document.documentElement.dataset.animating !== "true");
    const seen = await page.evaluate(() => (window as unknown as { seen: number[][] }).seen);
    const distances = seen.map((q) => apart(q, p1));
    // Several frames in between, each nearer p₁ than the last, ending on it.
    expect(new Set(distances.map((d) => d.toFixed(1))).size).toBeGreaterThan(3);
    for (let i = 1; i < distances.length; i++) expect(distances[i]!).toBeLessThanOrEqual(distances[i - 1]! + 1e-6);
    expect(apart(await valuePoint(page, "curve-start"), p1)).toBeLessThan(0.02);
    expect(errors).toEqual([]);
  });
});

describe("End Conditions: Closed", () => {
  const rows = (page: Page) =>
    on(page, ".seam-table tr").evaluateAll((trs) =>
      trs.slice(1).map((tr) => [...tr.children].map((c) => c.textContent ?? "")),
    );
  /** The table the slide must show: the kernel's derivatives at both sides of the seam. */
  const expected = (p: readonly XY[]) => {
    const { spline, domain } = periodicSpline(p, D);
    const c = clampEnds(spline).spline;
    return ["f", "f′", "f″", "f‴"].map((name, r) => {
      const a = derivativeAt(c, domain.from, r);
      const b = derivativeAt(c, domain.to, r);
      return [name, pair(a), pair(b), r < D ? "equal" : "differ"];
    });
  };

  it("repeats p₁, p₂, p₃ after p₇, closes the curve, and shows f, f′, f″ equal at the seam, f‴ not", async () => {
    const { page, errors } = await open(url("End Conditions: Closed", "/0"));
    expect(await on(page, "line.wrap-edge").count()).toBe(0);
    expect(await caption(page)).toBe(
      "On uniform knots [-2,-1,0,1,2,3,4,5,6] the curve floats: it has two ends, and a gap between them.",
    );
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, "line.wrap-edge").count()).toBe(1);
    expect(await on(page, ".point-label").allTextContents()).toEqual([
      "p₁ = p₈",
      "p₂ = p₉",
      "p₃ = p₁₀",
      "p₄",
      "p₅",
      "p₆",
      "p₇",
    ]);
    expect(await caption(page)).toBe(
      "The polygon p₁, p₂, p₃, p₄, p₅, p₆, p₇, p₁, p₂, p₃: 10 points, the first 3 repeated.",
    );
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, ".domain-label").textContent()).toBe("domain [b₃, b₁₀] = [0, 7]");
    expect(await on(page, ".knot-dot").count()).toBe(12);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => rows(page)).toEqual(expected(END_POINTS));
    const seam = expected(END_POINTS)[0]![1];
    expect(await caption(page)).toBe(
      `At the seam f(0) = f(7) = ${seam}; the derivatives of orders 0 to 2 agree: C², and f‴ jumps, as at every knot.`,
    );
    expect(await on(page, "g.seam-point text").textContent()).toBe("f(0) = f(7)");
    expect(errors).toEqual([]);
  });

  it("moves p₁'s repeat with it: the new leg follows, and the seam stays C²", async () => {
    const { page, errors } = await open(url("End Conditions: Closed", "/3"));
    await drag(page, '[aria-label^="p1 at"]', 0, -40, -30);
    await expect.poll(() => linked(page).get("p")).not.toBeNull();
    const p = pointsOf(page);
    expect(p[0]).not.toEqual(END_POINTS[0]);
    await expect.poll(() => rows(page)).toEqual(expected(p));
    const h = await handles(page);
    const leg = await on(page, "line.wrap-edge").evaluate((e) => ["x2", "y2"].map((a) => Number(e.getAttribute(a))));
    expect(apart(leg, h[0]!)).toBeLessThan(0.02);
    // The link keeps the points: opened again, the same table.
    const again = await open(url("End Conditions: Closed", `/3?p=${linked(page).get("p")}`));
    expect(await rows(again.page)).toEqual(expected(p));
    expect(errors).toEqual([]);
  });

  it("refuses a link with too few points, keeping what it shows", async () => {
    const { page } = await open(url("End Conditions: Closed", "/3"));
    const before = await rows(page);
    await page.evaluate((n) => (location.hash = `#/${n}/3?p=1,1;2,3`), SLIDE["End Conditions: Closed"]);
    await expect.poll(() => toast(page)).toMatch(/must have 7 points; it has 2\. The slide keeps what it showed\./);
    expect(await rows(page)).toEqual(before);
  });
});
