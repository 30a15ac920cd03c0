import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { basis, checkKnots, decouple, support } from "../../src/kernel/index.js";
import { formatFraction } from "../../src/figures/fraction.js";
import { agreement, B, O, SMALL } from "../../src/lecture/index.js";
import { checkPieces, splineFor } from "../../src/lecture/decoupling.js";
import { on, onScreen, readText, SLIDE, url, useBrowser } from "./harness.js";

const { open } = useBrowser();

/** What the kernel says is wrong with a knot vector, as the slides and links repeat it. */
const refusal = (knots: number[], degree: number) =>
  checkKnots(knots, degree)
    .map((p) => p.message)
    .join(" ");

/** Follows a link inside the open page (as a reader pasting it would), without a reload. */
const follow = (page: Page, hash: string) => page.evaluate((h) => (location.hash = h), hash);

const figureLabel = (page: Page) => on(page, ".column-figure svg.figure").getAttribute("aria-label");

describe("Basis Functions", () => {
  it("shows the four unit polygons at step 0, then f₀ to f₃ of [0,0,1,2,2] one per step, with peaks", async () => {
    const { page, errors } = await open(url("Basis Functions"));
    const panels = on(page, ".basis-grid svg.figure");
    expect(await panels.count()).toBe(4);
    // Step 0: every panel stands, with its polygon (4 control values, one of them 1) and no function yet.
    expect(await on(page, ".basis-grid svg.figure:visible").count()).toBe(4);
    const graphs = () => on(page, ".basis-grid svg.figure .layer-graph:not(.layer-hidden) path.piece").count();
    expect(await graphs()).toBe(0);
    for (let i = 0; i < 4; i++) {
      const panel = panels.nth(i);
      expect(await panel.locator("circle.handle").count()).toBe(4);
      expect(await panel.getAttribute("aria-label")).toBe(
        `The control polygon of f${i}: 1 at ξ${"₀₁₂₃"[i]}, 0 at the other Greville abscissae of [0,0,1,2,2].`,
      );
      // The Greville abscissae are named under the axis: ξ₀ to ξ₃.
      expect(await panel.locator("text.xi-label").allTextContents()).toEqual(["ξ₀", "ξ₁", "ξ₂", "ξ₃"]);
    }
    expect(await on(page, ".basis-name").allInnerTexts()).toHaveLength(4);
    // Each step draws the function of one more polygon (its two pieces).
    for (let k = 1; k <= 4; k++) {
      await page.keyboard.press("ArrowRight");
      await expect.poll(graphs).toBe(2 * k);
    }
    for (let i = 0; i < 4; i++) {
      const peak = Math.max(...Array.from({ length: 21 }, (_, s) => basis(SMALL.knots, SMALL.degree, s / 10)[i]!));
      expect(await panels.nth(i).getAttribute("aria-label")).toBe(
        `The basis function f${i} of [0,0,1,2,2]: the function of the control polygon with 1 in place ${i + 1}; ` +
          `its peak is ${peak.toFixed(2)}.`,
      );
    }
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("draws the four panels large: side by side across the slide, each at least 250 px wide", async () => {
    const { page, errors } = await open(url("Basis Functions", "/4"));
    const boxes = await on(page, ".basis-grid svg.figure").evaluateAll((svgs) =>
      svgs.map((s) => s.getBoundingClientRect().toJSON() as DOMRect),
    );
    for (const b of boxes) expect(b.width).toBeGreaterThan(250);
    // In one row, left to right, in the order of the list of polygons.
    for (let i = 1; i < 4; i++) {
      expect(boxes[i]!.left).toBeGreaterThan(boxes[i - 1]!.right);
      expect(Math.abs(boxes[i]!.top - boxes[0]!.top)).toBeLessThan(1);
    }
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

/** The sum of the basis functions of a knot vector against 1, at the 201 points the graph draws. */
function sumAgreement(knots: readonly number[], degree: number): string {
  const [a, b] = [knots[0]!, knots[knots.length - 1]!];
  const ts = Array.from({ length: 201 }, (_, i) => (i === 200 ? b : a + ((b - a) * i) / 200));
  const gap = Math.max(...ts.map((t) => Math.abs(basis(knots, degree, t).reduce((s, v) => s + v, 0) - 1)));
  return agreement(gap);
}

const anyLabel = (knots: readonly number[], degree: number, n: number) =>
  `The ${n} basis functions of [${knots.join(", ")}], degree ${degree}; at the 201 points drawn, their sum and 1 ` +
  `are ${sumAgreement(knots, degree)}.`;

describe("Basis Functions: any knot vector", () => {
  it("draws the basis functions of a chosen knot vector, their support when pointed at, their sum", async () => {
    const { page, errors } = await open(url("Basis Functions: any knot vector"));
    expect(await figureLabel(page)).toBe(anyLabel(B.knots, B.degree, 7));
    expect(await on(page, "path.basis").count()).toBe(7);
    // The sum is a flat line (an empty box to the browser): its visibility says whether it is seen.
    const sum = () => on(page, "path.basis-sum").evaluate((e) => getComputedStyle(e).visibility);
    expect(await sum()).toBe("hidden");
    await page.keyboard.press("ArrowRight");
    await expect.poll(sum).toBe("visible");
    await on(page, ".knot-example", { hasText: "[0,0,1,2,2]" }).click();
    await expect
      .poll(() => page.url())
      .toMatch(new RegExp(String.raw`#/${SLIDE["Basis Functions: any knot vector"]}/1\?knots=0,0,1,2,2&degree=2$`));
    expect(await on(page, "path.basis").count()).toBe(4);
    expect(await figureLabel(page)).toBe(anyLabel(SMALL.knots, SMALL.degree, 4));
    await on(page, "path.basis").nth(1).dispatchEvent("mouseenter");
    const [lo, hi] = support(SMALL.knots, SMALL.degree, 1);
    expect(await on(page, ".caption").last().innerText()).toBe(
      `f₁ is positive on (${formatFraction(lo)}, ${formatFraction(hi)}) and zero elsewhere.`,
    );
    await on(page, "path.basis").nth(1).dispatchEvent("mouseleave");
    expect(await on(page, ".caption").last().innerText()).toBe("");
    // A knot vector the kernel refuses: the message beside the field, the figure as it was.
    await on(page, ".knot-text").fill("0 0 1 2");
    await expect
      .poll(() => on(page, ".knot-message").innerText())
      .toBe(`${refusal([0, 0, 1, 2], 2)} The figures still show [0, 0, 1, 2, 2], degree 2.`);
    expect(await on(page, "path.basis").count()).toBe(4);
    expect(page.url()).toMatch(/\?knots=0,0,1,2,2&degree=2$/);
    // The deck's Reset brings back the lecture's B.
    await on(page, "button.slide-reset").click();
    await expect.poll(() => figureLabel(page)).toBe(anyLabel(B.knots, B.degree, 7));
    expect(await on(page, ".knot-text").inputValue()).toBe("[0, 0, 0, 1, 2, 2, 4, 4, 4]");
    await expect
      .poll(() => page.url())
      .toMatch(new RegExp(String.raw`#/${SLIDE["Basis Functions: any knot vector"]}/1$`));
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("opens a knot vector from its link, and keeps it when a later link's knot vector is refused", async () => {
    const { page, errors } = await open(url("Basis Functions: any knot vector", "/1?knots=0,0,0,1,1,1&degree=3"));
    expect(await on(page, ".knot-text").inputValue()).toBe("[0, 0, 0, 1, 1, 1]");
    expect(await on(page, ".knot-degree").inputValue()).toBe("3");
    expect(await figureLabel(page)).toBe(anyLabel([0, 0, 0, 1, 1, 1], 3, 4));
    await follow(page, `#/${SLIDE["Basis Functions: any knot vector"]}/1?knots=0,0,1&degree=3`);
    await expect
      .poll(() => page.locator(".toast").innerText())
      .toBe(`The knot vector in this link was refused: ${refusal([0, 0, 1], 3)} The slide keeps what it showed.`);
    expect(await figureLabel(page)).toBe(anyLabel([0, 0, 0, 1, 1, 1], 3, 4));
    expect(await on(page, ".knot-text").inputValue()).toBe("[0, 0, 0, 1, 1, 1]");
    await expect
      .poll(() => page.url())
      .toMatch(new RegExp(String.raw`#/${SLIDE["Basis Functions: any knot vector"]}/1\?knots=0,0,0,1,1,1&degree=3$`));
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

const status = (page: Page) => on(page, ".eval-status").innerText();
const detail = (page: Page) => on(page, ".column-text .caption").innerText();
const count = (page: Page, selector: string) => on(page, `.column-figure svg.figure ${selector}`).count();
const texts = (page: Page, selector: string) => on(page, `.column-figure svg.figure ${selector}`).allTextContents();

/** How far each knot mark is from the curve drawn (SVG units). */
const marksOffCurve = (page: Page) =>
  on(page, ".column-figure svg.figure").evaluate((svg) => {
    const paths = [...svg.querySelectorAll<SVGPathElement>("path.curve")];
    return [...svg.querySelectorAll<SVGGElement>("g.knot-mark")].map((g) => {
      const m = /translate\(([-\d.]+),([-\d.]+)\)/.exec(g.getAttribute("transform") ?? "")!;
      const [x, y] = [Number(m[1]), Number(m[2])];
      let best = Infinity;
      for (const p of paths) {
        const length = p.getTotalLength();
        for (let i = 0; i <= 2000; i++) {
          const q = p.getPointAtLength((length * i) / 2000);
          best = Math.min(best, Math.hypot(q.x - x, q.y - y));
        }
      }
      return best;
    });
  });

describe("Decoupling", () => {
  it("says what must be inserted, for the lecture's B and for a knot vector from a link", async () => {
    const { page, errors } = await open(url("Decoupling"));
    expect(await status(page)).toBe("7 control points, degree 3.");
    expect(await detail(page)).toBe(
      "The knot vector [0, 0, 0, 1, 2, 2, 4, 4, 4]: under the curve, one dot for each time a knot occurs.",
    );
    // The control points by name, the interior knots marked on the curve, each knot as a stack of dots.
    expect(await texts(page, "text.point-label")).toEqual(["p₁", "p₂", "p₃", "p₄", "p₅", "p₆", "p₇"]);
    expect(await texts(page, "text.knot-mark-label")).toEqual(["t = 1", "t = 2"]);
    for (const d of await marksOffCurve(page)) expect(d).toBeLessThan(1);
    expect(await texts(page, "text.knot-value")).toEqual(["0", "1", "2", "4"]);
    expect(await count(page, "circle.knot-dot")).toBe(9);
    expect(await count(page, "circle.pending-dot")).toBe(0);
    await page.keyboard.press("ArrowRight");
    await expect
      .poll(() => detail(page))
      .toBe("Raise 1 (now 1 time) 2 more times, 2 (now 2 times) 1 more time: 3 insertions in all, the hollow dots.");
    expect(decouple(splineFor(B)).steps).toHaveLength(3);
    // The step changes the figure: the insertions to make stand hollow on their stacks.
    expect(await count(page, "circle.pending-dot")).toBe(3);
    expect(await texts(page, "text.pending-count")).toEqual(["", "+2", "+1", ""]);
    await page.goto(url("Decoupling", "/1?knots=0,0,0,2,4,4,4&degree=3"));
    await page.reload();
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    expect(await status(page)).toBe("5 control points, degree 3.");
    expect(await detail(page)).toBe("Raise 2 (now 1 time) 2 more times: 2 insertions in all, the hollow dots.");
    expect(decouple(splineFor(O)).steps).toHaveLength(2);
    expect(await texts(page, "text.knot-mark-label")).toEqual(["t = 2"]);
    for (const d of await marksOffCurve(page)) expect(d).toBeLessThan(1);
    expect(await count(page, "circle.pending-dot")).toBe(2);
    await follow(page, `#/${SLIDE["Decoupling"]}/1?knots=0,0,0,2,4,4,4&degree=x`);
    await expect
      .poll(() => page.locator(".toast").innerText())
      .toBe(
        'The knot vector in this link was refused: the degree "x" is not a number. The slide keeps what it showed.',
      );
    expect(await status(page)).toBe("5 control points, degree 3.");
    expect(await on(page, ".knot-text").inputValue()).toBe("[0, 0, 0, 2, 4, 4, 4]");
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("inserts each knot up to multiplicity D, one insertion per step, until the polygon falls apart", async () => {
    const run = decouple(splineFor(B));
    const D = B.degree;
    const { page, errors } = await open(url("Decoupling: the insertions"));
    expect(await status(page)).toBe("3 insertions to make: one per step.");
    expect(await on(page, "circle.handle:visible").count()).toBe(7);
    expect(await count(page, "circle.pending-dot")).toBe(3);
    expect(await texts(page, "text.knot-mark-label")).toEqual(["t = 1", "t = 2"]);
    for (const [k, s] of run.steps.entries()) {
      await page.keyboard.press("ArrowRight");
      await expect
        .poll(() => status(page))
        .toBe(
          `Insertion ${k + 1} of 3: ${s.t} now occurs ${s.multiplicityAfter} times; ` +
            `${s.spline.points.length} control points.`,
        );
      expect(await detail(page)).toBe(`Knot vector now [${s.spline.knots.join(", ")}].`);
      // The old polygon and the new one are drawn by the insertion, not as the polygon to move.
      expect(await on(page, "circle.handle:visible").count()).toBe(0);
      // On the knot strip: one more dot (the new one ringed in colour), one fewer still to insert.
      expect(await count(page, "circle.knot-dot")).toBe(s.spline.knots.length);
      expect(await count(page, "circle.inserted-dot")).toBe(1);
      expect(await count(page, "circle.pending-dot")).toBe(run.steps.length - k - 1);
      // The curve does not move: the knots stay where they were on it.
      for (const d of await marksOffCurve(page)) expect(d).toBeLessThan(1);
    }
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => status(page)).toBe("Nothing remains: all 3 insertions are made.");
    await page.keyboard.press("ArrowRight");
    await expect
      .poll(() => status(page))
      .toBe(
        "Every interior knot has multiplicity 3: the polygon falls apart into 3 Bézier polygons of " +
          `${D + 1} points each.`,
      );
    expect(await on(page, "g.bezier-piece").count()).toBe(run.segments.length);
    // Each piece's parameter interval on the knot strip, in the piece's colour.
    expect(await count(page, "line.strip-interval")).toBe(run.segments.length);
    await on(page, ".knot-example", { hasText: /^O$/ }).click();
    await expect
      .poll(() => page.url())
      .toMatch(new RegExp(String.raw`#/${SLIDE["Decoupling: the insertions"]}/5\?knots=0,0,0,2,4,4,4&degree=3$`));
    expect(await status(page)).toBe(
      "Every interior knot has multiplicity 3: the polygon falls apart into 2 Bézier polygons of 4 points each.",
    );
    expect(await on(page, "g.bezier-piece").count()).toBe(decouple(splineFor(O)).segments.length);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("opens the insertions of a linked knot vector, and refuses a knot that occurs more than D times", async () => {
    const run = decouple(splineFor(O));
    const { page, errors } = await open(url("Decoupling: the insertions", "/2?knots=0,0,0,2,4,4,4&degree=3"));
    expect(await status(page)).toBe(
      `Insertion 2 of 2: 2 now occurs 3 times; ${run.steps[1]!.spline.points.length} control points.`,
    );
    expect(await detail(page)).toBe("Knot vector now [0, 0, 0, 2, 2, 2, 4, 4, 4].");
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => status(page)).toBe("No insertion 3: all 2 are made.");
    await follow(page, `#/${SLIDE["Decoupling: the insertions"]}/3?knots=0,0,0,1,1,1,1,2,2,2&degree=3`);
    await expect
      .poll(() => page.locator(".toast").innerText())
      .toBe(
        `The knot vector in this link was refused: ${refusal([0, 0, 0, 1, 1, 1, 1, 2, 2, 2], 3)} ` +
          "The slide keeps what it showed.",
      );
    expect(await status(page)).toBe("No insertion 3: all 2 are made.");
    expect(await on(page, ".knot-text").inputValue()).toBe("[0, 0, 0, 2, 4, 4, 4]");
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("pulls the pieces apart and checks each against the B-spline, also for a typed knot vector", async () => {
    const { page, errors } = await open(url("Decoupling: the Bézier pieces"));
    const curveShown = () => on(page, "path.curve").first().isVisible();
    // Step 0: the decoupled polygon as one polygon, the knots on the curve, every knot D times on the strip.
    expect(await status(page)).toBe("The decoupled polygon.");
    expect(await on(page, "circle.handle:visible").count()).toBe(decouple(splineFor(B)).spline.points.length);
    expect(await count(page, "g.bezier-piece")).toBe(0);
    expect(await count(page, "circle.knot-dot")).toBe(12);
    expect(await texts(page, "text.knot-mark-label")).toEqual(["t = 1", "t = 2"]);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => status(page)).toBe("3 Bézier pieces of degree 3, on [0, 1], [1, 2], [2, 4].");
    expect(await curveShown()).toBe(true);
    expect(await on(page, "circle.handle:visible").count()).toBe(0);
    expect(await count(page, "g.bezier-piece")).toBe(3);
    expect(await count(page, "line.strip-interval")).toBe(3);
    await page.keyboard.press("ArrowRight");
    await expect.poll(curveShown).toBe(false);
    // Pulled apart, the pieces leave the curve, and its knot marks go with it.
    expect(await count(page, "g.knot-mark")).toBe(0);
    await page.keyboard.press("ArrowRight");
    await expect
      .poll(() => detail(page))
      .toBe(
        "Each piece, drawn by de Casteljau on its own 4 points, is the B-spline on its interval: at 21 points " +
          `per piece the two are ${agreement(checkPieces(splineFor(B)))}.`,
      );
    expect(await on(page, "path.piece-curve[d]").count()).toBe(3);
    const typed = [0, 0, 0, 1, 2, 3, 3, 3];
    await on(page, ".knot-text").fill("0 0 0 1 2 3 3 3");
    await expect
      .poll(() => page.url())
      .toMatch(new RegExp(String.raw`#/${SLIDE["Decoupling: the Bézier pieces"]}/3\?knots=0,0,0,1,2,3,3,3&degree=3$`));
    expect(await status(page)).toBe("3 Bézier pieces of degree 3, on [0, 1], [1, 2], [2, 3].");
    expect(await detail(page)).toMatch(
      new RegExp(`the two are ${agreement(checkPieces(splineFor({ knots: typed, degree: 3 })))}\\.$`),
    );
    await on(page, ".knot-text").fill("0 0 0 1 1 1 1 2 2 2");
    await expect
      .poll(() => on(page, ".knot-message").innerText())
      .toBe(`${refusal([0, 0, 0, 1, 1, 1, 1, 2, 2, 2], 3)} The figures still show [0, 0, 0, 1, 2, 3, 3, 3], degree 3.`);
    expect(await status(page)).toBe("3 Bézier pieces of degree 3, on [0, 1], [1, 2], [2, 3].");
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("opens the pieces of a linked knot vector, and keeps them when a later link is refused", async () => {
    const { page, errors } = await open(url("Decoupling: the Bézier pieces", "/3?knots=0,0,0,1,1,1&degree=3"));
    expect(await status(page)).toBe("1 Bézier piece of degree 3, on [0, 1].");
    expect(await on(page, "path.piece-curve[d]").count()).toBe(1);
    await follow(page, `#/${SLIDE["Decoupling: the Bézier pieces"]}/3?knots=0,0,0,1,1,1&degree=0`);
    await expect
      .poll(() => page.locator(".toast").innerText())
      .toBe(
        "The knot vector in this link was refused: The degree must be a whole number from 1 to 6; it is 0. " +
          "The slide keeps what it showed.",
      );
    expect(await status(page)).toBe("1 Bézier piece of degree 3, on [0, 1].");
    await expect
      .poll(() => page.url())
      .toMatch(new RegExp(String.raw`#/${SLIDE["Decoupling: the Bézier pieces"]}/3\?knots=0,0,0,1,1,1&degree=3$`));
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe("Wrap-Up", () => {
  it("links each item to the slide where the deck goes further", async () => {
    const { page, errors } = await open(url("Wrap-Up"));
    // What the lecture says is missing is now beyond it: each item links to its slides.
    const targets = [
      ["Clamped", "End Conditions: Clamped"],
      ["Floating", "End Conditions: Floating"],
      ["Closed", "End Conditions: Closed"],
      ["Corner cutting", "Subdivision: Corner Cutting"],
      ["Lane and Riesenfeld", "Subdivision: Lane and Riesenfeld"],
      ["Surfaces", "Tensor-Product Surfaces"],
      ["Curves of curves", "Surfaces: Curves of Curves"],
      ["Decoupling", "Surfaces: Decoupling and Dimension"],
      ["Basis Functions", "Basis Functions"],
      ["Any knot vector", "Basis Functions: any knot vector"],
      ["de Boor's Triangular Table", "de Boor's Triangular Table"],
    ] as const;
    for (const [text, title] of targets) {
      expect(await on(page, "a", { hasText: new RegExp(`^${text}$`) }).getAttribute("href")).toBe(`#/${SLIDE[title]}`);
    }
    expect(await on(page, "a").count()).toBe(targets.length);
    expect(await readText(on(page, ".wrap-list"))).not.toMatch(/Not in this deck/);
    await on(page, "a", { hasText: "Floating" }).click();
    await expect
      .poll(() => onScreen(page))
      .toEqual({ title: "End Conditions: Floating", slide: SLIDE["End Conditions: Floating"], step: 0 });
    expect(errors).toEqual([]);
    await page.context().close();
  });
  it("gives each link a finger's size on a phone", async () => {
    const { page, errors } = await open(url("Wrap-Up"), { viewport: { width: 390, height: 844 }, hasTouch: true });
    const links = on(page, ".wrap-links a");
    expect(await links.count()).toBe(11);
    for (const box of await links.evaluateAll((as) => as.map((a) => a.getBoundingClientRect().toJSON() as DOMRect))) {
      expect(box.width).toBeGreaterThanOrEqual(44);
      expect(box.height).toBeGreaterThanOrEqual(44);
    }
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
