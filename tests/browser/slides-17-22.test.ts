import type { Page } from "playwright-core";
import { polygonContains } from "d3-polygon";
import { describe, expect, it } from "vitest";
import { fixed, formatFraction } from "../../src/figures/fraction.js";
import type { XY } from "../../src/figures/xy.js";
import {
  basis,
  deCasteljau,
  evaluate,
  evaluateByInsertion,
  evaluateMany,
  insertKnot,
  support,
  type Spline,
} from "../../src/kernel/index.js";
import { agreement, B, B_VALUES, bezierSpline, O, O_VALUES, SMALL } from "../../src/lecture/index.js";
import { drag, on, SHOTS, SLIDE, url, useBrowser } from "./harness.js";

const { open } = useBrowser();

/** The control points a slide's draggable points are named with: "p1 at (0.50, 0.60)" → [0.5, 0.6]. */
async function namedPoints(page: Page, prefix: string): Promise<XY[]> {
  const labels = await on(page, `[aria-label^="${prefix}"][aria-roledescription="draggable point"]`).evaluateAll(
    (els) => els.map((e) => e.getAttribute("aria-label") ?? ""),
  );
  return labels.map((l): XY => {
    const m = /\((-?[\d.]+), (-?[\d.]+)\)$/.exec(l)!;
    return [Number(m[1]), Number(m[2])];
  });
}

/** The state the address keeps now: its parameters. */
const linked = (page: Page) => new URLSearchParams(page.url().split("?")[1] ?? "");
const readPoints = (text: string): XY[] =>
  text.split(";").map((p): XY => [Number(p.split(",")[0]), Number(p.split(",")[1])]);
const label = (prefix: string, p: XY) => `${prefix} at (${p[0].toFixed(2)}, ${p[1].toFixed(2)})`;
const toast = (page: Page) => page.locator(".toast").innerText();
const SUB = "₀₁₂₃₄₅₆₇₈₉";
const sub = (n: number) => [...String(n)].map((d) => SUB[Number(d)]).join("");

describe("Knot insertion", () => {
  const base: Spline = { degree: O.degree, knots: O.knots, points: O_VALUES.map((v) => [v]) };
  const texts = (page: Page, selector: string) => on(page, selector).allTextContents();
  /** The labels of the abscissae under the knot axis: "ξ₂=2/3", "η₃=4/3", as the kernel computes them. */
  const rows = (gr: readonly number[], name: string) => gr.map((x, i) => `${name}${sub(i + 1)}=${formatFraction(x)}`);

  it("shows the axis's values over the breakpoints' lines, each in a halo of the background", async () => {
    const { page, errors } = await open(url("The Knot Insertion"));
    const seen = await on(page, ".axes text.tick-x").evaluateAll((ticks) =>
      ticks.map((t) => {
        const r = t.getBoundingClientRect();
        const top = document.elementFromPoint(r.x + r.width / 2, r.y + r.height / 2);
        const style = getComputedStyle(t);
        // The colour behind the figure: that of the nearest box with a background of its own.
        let box: Element | null = t.closest("svg")!.parentElement;
        while (box !== null && getComputedStyle(box).backgroundColor === "rgba(0, 0, 0, 0)") box = box.parentElement;
        const background = getComputedStyle(box ?? document.documentElement).backgroundColor;
        return {
          text: t.textContent,
          onTop: top === t,
          halo: style.paintOrder.startsWith("stroke") && style.stroke === background,
        };
      }),
    );
    // The breakpoints 0, 2 and 4 draw dotted lines through their values: the values are on top, and read.
    expect(seen.filter((s) => !s.onTop || !s.halo)).toEqual([]);
    expect(seen.map((s) => s.text)).toEqual(expect.arrayContaining(["0", "2", "4"]));
    expect(errors).toEqual([]);
  });

  it("writes each η of Gr(A) as a convex combination of two ξ, as the lecture does for 2 into O", async () => {
    const { page, errors } = await open(url("The Knot Insertion", "/3"));
    const formulas = await on(page, ".formulas annotation").allTextContents();
    expect(formulas).toContain("A = [0,0,0,2,2,4,4,4]");
    expect(formulas).toContain("\\eta_3 = \\tfrac{4}{3} = \\tfrac{1}{2} \\cdot \\tfrac{2}{3} + \\tfrac{1}{2} \\cdot 2");
    expect(formulas).toContain(
      "\\eta_4 = \\tfrac{8}{3} = \\tfrac{1}{2} \\cdot 2 + \\tfrac{1}{2} \\cdot \\tfrac{10}{3}",
    );
    expect(formulas).toContain("q_3 = \\tfrac{1}{2}\\, p_2 + \\tfrac{1}{2}\\, p_3");
    // Insert elsewhere by clicking the axis: the new knot vector and its abscissae; the end of the
    // domain is refused in words.
    const box = (await on(page, ".knot-axis-hit").boundingBox())!;
    await page.mouse.click(box.x + box.width * 0.25, box.y + box.height / 2);
    await expect.poll(() => on(page, ".formulas annotation").allTextContents()).toContain("A = [0,0,0,1,2,4,4,4]");
    // 1/3 is close to 0: the row of Gr(A) gives the names only, in order along the axis.
    expect(insertKnot(base, 1).grevilleAfter).toEqual([0, 1 / 3, 1, 7 / 3, 10 / 3, 4]);
    expect(await texts(page, "text.eta")).toEqual(["η₁", "η₂", "η₃", "η₄", "η₅", "η₆"]);
    const xs = await on(page, "text.eta").evaluateAll((els) => els.map((e) => Number(e.getAttribute("x"))));
    expect(xs).toEqual([...xs].sort((a, b) => a - b));
    await page.mouse.click(box.x + box.width - 1, box.y + box.height / 2);
    expect(await on(page, ".knot-message").innerText()).toBe(
      "4 is an end of the domain and occurs 3 times, the most a degree-3 knot vector allows; " +
        "it cannot be inserted again.",
    );
    await page.context().close();
    await open(url("The Knot Insertion", "/4")).then(async ({ page: p }) => {
      expect(await on(p, ".caption").last().innerText()).toMatch(
        /they are (exactly the same|the same to 1[4-7] digits), and Q has 6 control points where P had 5/,
      );
      await p.context().close();
    });
    expect(errors).toEqual([]);
  });

  it("names p₁ to p₅, then q₃ and q₄ on the edges, then Q's six; Gr(A) under Gr(O) on the axis", async () => {
    const { page, errors } = await open(url("The Knot Insertion", "/0"));
    const ins = insertKnot(base, 2);
    // Step 0: P named, the abscissae of O under the axis, those of A not yet.
    expect(await texts(page, ".point-label")).toEqual(["p₁", "p₂", "p₃", "p₄", "p₅"]);
    expect(await texts(page, "text.xi")).toEqual(rows(ins.grevilleBefore, "ξ"));
    expect(await texts(page, "text.eta")).toEqual([]);
    expect(await on(page, ".formulas").innerText()).toMatch(/^Inserting 2 into/);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => texts(page, "text.eta")).toEqual(rows(ins.grevilleAfter, "η"));
    // Steps 2 and 3: the combinations of the abscissae, then the same weights on the points, named on the figure.
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, ".insertion-grid annotation").count()).toBe(2);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, ".insertion-grid annotation").count()).toBe(4);
    expect((await texts(page, ".weight-label")).filter((t) => t !== "")).toEqual(["q₃", "q₄"]);
    expect(await texts(page, ".point-label")).toEqual(["p₁", "p₂", "p₃", "p₄", "p₅"]);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => texts(page, ".point-label")).toEqual(["q₁", "q₂", "q₃", "q₄", "q₅", "q₆"]);
    expect(await on(page, "g.q").count()).toBe(0);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe("Pictorially", () => {
  const handles = (page: Page) =>
    on(page, '[aria-roledescription="draggable point"]').evaluateAll((els) =>
      els.map((e) => e.getAttribute("aria-label")),
    );
  /** Centres in pixels: of P's points, and of the new points that are true combinations (q₃, q₄). */
  const centres = (page: Page, selector: string) =>
    on(page, selector).evaluateAll((els) =>
      els.map((e) => [Number(e.getAttribute("cx")), Number(e.getAttribute("cy"))] as const),
    );
  /** q₃ halves the edge p₂p₃ and q₄ the edge p₃p₄, on screen as in the plane. */
  async function expectMidpoints(page: Page): Promise<void> {
    const p = await centres(page, '[aria-roledescription="draggable point"]');
    const q = await centres(page, "g.q.mixed circle");
    expect(q).toHaveLength(2);
    for (const [k, [a, b]] of [
      [0, [1, 2]],
      [1, [2, 3]],
    ] as const) {
      expect(q[k]![0]).toBeCloseTo((p[a]![0] + p[b]![0]) / 2, 1);
      expect(q[k]![1]).toBeCloseTo((p[a]![1] + p[b]![1]) / 2, 1);
    }
  }

  it("shows q₃, then q₄, on the edges of the plane polygon, then the new polygon", async () => {
    const { page, errors } = await open(url("Pictorially", "/2"));
    const weights = async () => (await on(page, ".weight-label").allTextContents()).filter((t) => t !== "");
    expect(await weights()).toEqual(["q₃ = 1/2·p₂ + 1/2·p₃"]);
    expect(await on(page, ".new-polygon").isVisible()).toBe(false);
    await page.keyboard.press("ArrowRight");
    await expect.poll(weights).toEqual(["q₃ = 1/2·p₂ + 1/2·p₃", "q₄ = 1/2·p₃ + 1/2·p₄"]);
    expect(await on(page, ".new-polygon").isVisible()).toBe(false);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, ".new-polygon").isVisible()).toBe(true);
    // Q: the six points of P(A), two of them new.
    expect(await on(page, "g.q").count()).toBe(6);
    const tex = await on(page, ".formulas annotation").allTextContents();
    expect(tex).toEqual([
      "\\tfrac{4}{3} = \\tfrac{1}{2} \\cdot \\tfrac{2}{3} + \\tfrac{1}{2} \\cdot 2",
      "\\tfrac{8}{3} = \\tfrac{1}{2} \\cdot 2 + \\tfrac{1}{2} \\cdot \\tfrac{10}{3}",
      "q_3 = \\tfrac{1}{2}\\, p_2 + \\tfrac{1}{2}\\, p_3",
      "q_4 = \\tfrac{1}{2}\\, p_3 + \\tfrac{1}{2}\\, p_4",
    ]);
    expect(await on(page, "p", { hasText: "The other points of" }).isVisible()).toBe(true);
    await expectMidpoints(page);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("names the points of P, marks the knots of O with Gr(O), then Gr(A) under them once 2 is in", async () => {
    const { page, errors } = await open(url("Pictorially", "/0"));
    const texts = (selector: string) => on(page, selector).allTextContents();
    const rows = (gr: readonly number[], name: string) => gr.map((x, i) => `${name}${sub(i + 1)}=${formatFraction(x)}`);
    const ins = insertKnot({ degree: O.degree, knots: O.knots, points: O_VALUES.map((v) => [v]) }, 2);
    expect(await texts(".point-label")).toEqual(["p₁", "p₂", "p₃", "p₄", "p₅"]);
    expect(await on(page, ".knot-dot").count()).toBe(O.knots.length);
    expect(await texts("text.xi")).toEqual(rows(ins.grevilleBefore, "ξ"));
    expect(await texts("text.eta")).toEqual([]);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => texts("text.eta")).toEqual(rows(ins.grevilleAfter, "η"));
    expect(await on(page, ".knot-dot").count()).toBe(O.knots.length + 1);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("keeps q₃ and q₄ at the midpoints while a point of P is dragged, and the link keeps the points", async () => {
    const { page } = await open(url("Pictorially", "/4"));
    const before = await namedPoints(page, "p");
    expect(before).toHaveLength(5);
    await drag(page, '[aria-label^="p3 at"]', 0, 40, 60);
    await expect.poll(() => linked(page).get("p")).not.toBeNull();
    const after = readPoints(linked(page).get("p")!);
    // Dragged right and down: only p3 moved.
    expect(after[2]![0]).toBeGreaterThan(before[2]![0]);
    expect(after[2]![1]).toBeLessThan(before[2]![1]);
    expect(after.filter((_, i) => i !== 2)).toEqual(before.filter((_, i) => i !== 2));
    expect(await handles(page)).toEqual(after.map((q, i) => label(`p${i + 1}`, q)));
    await expectMidpoints(page);
    // The engine's Reset brings the lecture's points back, and the link loses them.
    await on(page, ".slide-reset").click();
    await expect.poll(() => handles(page)).toEqual(before.map((q, i) => label(`p${i + 1}`, q)));
    await expect.poll(() => page.url()).toMatch(new RegExp(String.raw`#/${SLIDE["Pictorially"]}/4$`));
    await page.context().close();
  });

  it("opens the points of a link, and refuses a link with too few points, keeping what it shows", async () => {
    const points = "1,1;2,3;4,3.5;6,1;7,3";
    const { page, errors } = await open(url("Pictorially", `/4?p=${points}`));
    const expected = readPoints(points).map((q, i) => label(`p${i + 1}`, q));
    expect(await handles(page)).toEqual(expected);
    await expectMidpoints(page);
    await page.evaluate((h) => (location.hash = h), `#/${SLIDE["Pictorially"]}/4?p=1,1;2,3`);
    await expect
      .poll(() => toast(page))
      .toBe(
        'The control polygon in this link ("1,1;2,3") must have 5 points; it has 2. The slide keeps what it showed.',
      );
    expect(await handles(page)).toEqual(expected);
    await expect
      .poll(() => page.url())
      .toMatch(new RegExp(String.raw`#/${SLIDE["Pictorially"]}/4\?p=1,1;2,3;4,3\.5;6,1;7,3$`));
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe("Evaluation, the deck's centrepiece", () => {
  const spline: Spline = { degree: B.degree, knots: B.knots, points: B_VALUES.map((v) => [v]) };
  const why = (page: Page) => on(page, ".eval-why").innerText();
  const status = (page: Page) => on(page, ".eval-status").innerText();
  /** What the last step says, from the kernel: t is ξᵢ, f(t) = qᵢ, and f(t) computed directly (in words). */
  const readOff = (t: number) => {
    const run = evaluateByInsertion(spline, t);
    const i = sub(run.index + 1);
    return (
      `t = ${formatFraction(t)} is now the Greville abscissa ξ${i}, so f(t) = q${i} = ${fixed(run.value[0]!)}. ` +
      `Computed directly from the control values of B, ` +
      `f(${formatFraction(t)}) = ${fixed(evaluate(spline, t)[0]!)}.`
    );
  };

  it("inserts t until its multiplicity is D, then reads f(t) off the polygon, as computed directly", async () => {
    const { page, errors } = await open(url("Evaluation", "/5"));
    expect(await why(page)).toBe("t = 3 occurs nowhere in B = [0,0,0,1,2,2,4,4,4], so it takes D − 0 = 3 insertions.");
    expect(await status(page)).toBe(readOff(3));
    // The check is said in words: no name of a function of the program.
    expect(await status(page)).not.toMatch(/evaluate/);
    // The three polygons before the last, fainter, and the value on the last one.
    expect(await on(page, ".history-polygon").count()).toBe(3);
    expect(await on(page, "circle.value").count()).toBe(1);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("says why its A is the lecture's B, names the ξᵢ when Gr(A) is computed, and qᵢ where t is read", async () => {
    const { page, errors } = await open(url("Evaluation", "/0"));
    // The algorithm's A is a knot vector that grows; it starts as B, and the slide says so.
    const note = on(page, ".column-text .caption");
    expect(await note.locator("annotation").allTextContents()).toEqual(["A", "B = [0,0,0,1,2,2,4,4,4]", "A"]);
    expect(await note.textContent()).toMatch(/\(not the .*A.* of Knot Vector\) and gains a knot at each insertion\.$/);
    // The page it means, named by its title and linked: a number would drift when slides come in before it.
    const link = note.getByRole("link", { name: "Knot Vector" });
    expect(await link.getAttribute("href")).toBe(`#/${SLIDE["Knot Vector"]}`);
    const names = async () => (await on(page, ".greville-label").allTextContents()).filter((t) => t !== "");
    expect(await names()).toEqual([]);
    await page.keyboard.press("ArrowRight");
    await expect.poll(names).toEqual(["ξ₁", "ξ₂", "ξ₃", "ξ₄", "ξ₅", "ξ₆", "ξ₇"]);
    await page.keyboard.press("ArrowRight");
    await expect.poll(names).toEqual([]);
    for (let k = 0; k < 3; k++) await page.keyboard.press("ArrowRight");
    const run = evaluateByInsertion(spline, 3);
    await expect.poll(names).toEqual([`ξ${sub(run.index + 1)}`]);
    expect(await on(page, ".point-label").allTextContents()).toEqual([`q${sub(run.index + 1)}`]);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("moves t with the keys, and needs fewer insertions where t is already a knot (t = 2 needs one)", async () => {
    const { page } = await open(url("Evaluation", "/3"));
    const marker = on(page, ".parameter-handle");
    await marker.focus();
    for (let k = 0; k < 10; k++) await page.keyboard.press("Shift+ArrowLeft");
    await expect.poll(() => marker.getAttribute("aria-valuetext")).toBe("t = 0");
    await expect.poll(() => page.url()).toMatch(new RegExp(String.raw`#/${SLIDE["Evaluation"]}/3\?t=0$`));
    expect(await why(page)).toBe(
      "t = 0 occurs 3 times in B = [0,0,0,1,2,2,4,4,4], so it takes D − 3 = 0 insertions: " +
        "t is already a Greville abscissa.",
    );
    expect(await status(page)).toBe("No second insertion: t already occurs 3 times, which is D.");
    await page.goto(url("Evaluation", "/3?t=2"));
    await page.reload();
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    expect(await why(page)).toBe("t = 2 occurs twice in B = [0,0,0,1,2,2,4,4,4], so it takes D − 2 = 1 insertion.");
    expect(await status(page)).toBe("No second insertion: t already occurs 3 times, which is D.");
    await page.screenshot({ path: `${SHOTS}/evaluation-t-2.png` });
    await page.context().close();
  });

  it("opens t from a link, and refuses a t outside the domain, keeping the t it shows", async () => {
    const { page, errors } = await open(url("Evaluation", "/5?t=1/2"));
    expect(await on(page, ".parameter-handle").getAttribute("aria-valuetext")).toBe("t = 1/2");
    expect(await status(page)).toBe(readOff(0.5));
    await page.evaluate((h) => (location.hash = h), `#/${SLIDE["Evaluation"]}/1?t=9`);
    await expect
      .poll(() => toast(page))
      .toBe('The parameter t in this link ("9") must be a number from 0 to 4. The slide keeps what it showed.');
    await expect.poll(() => page.url()).toMatch(new RegExp(String.raw`#/${SLIDE["Evaluation"]}/1\?t=1/2$`));
    // Step 1 computes Gr(A) and does not yet count the insertions; step 2 does, for the t kept.
    expect(await on(page, ".eval-why").isVisible()).toBe(false);
    await page.keyboard.press("ArrowRight");
    await expect
      .poll(() => why(page))
      .toBe("t = 1/2 occurs nowhere in B = [0,0,0,1,2,2,4,4,4], so it takes D − 0 = 3 insertions.");
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe("The Bézier Case", () => {
  const compare = (page: Page) => on(page, ".caption").first().innerText();
  /** What the caption says after k insertions of t, from the kernel: insertion k against de Casteljau's level k. */
  function caption(points: readonly XY[], t: number, k: number): string {
    const run = evaluateByInsertion(bezierSpline(points), t);
    const ins = run.steps[k - 1]!;
    const made = ins.weights.filter((w) => w.left !== w.right).map((w) => ins.spline.points[w.index]!);
    const level = deCasteljau(points, t).levels[k]!;
    const gap = Math.max(...level.map((q, i) => Math.hypot(q[0]! - made[i]![0]!, q[1]! - made[i]![1]!)));
    const s = made.length === 1 ? "" : "s";
    const last = level.length === 1 ? ` The last is f(t) = (${fixed(run.value[0]!)}, ${fixed(run.value[1]!)}).` : "";
    return (
      `Insertion ${k} made ${made.length} new point${s}; de Casteljau's level ${k} has ${level.length}. ` +
      `They are ${agreement(gap)}.${last}`
    );
  }

  it("makes de Casteljau's points on the Bezier knot vector, level by level, as t moves", async () => {
    const { page, errors } = await open(url("The Bézier Case", "/2"));
    const points = await namedPoints(page, "control point");
    expect(points).toHaveLength(4);
    expect(await compare(page)).toBe(caption(points, 0.35, 2));
    expect(await on(page, ".level").count()).toBe(2);
    await on(page, ".t-slider input").fill("0.8");
    await expect.poll(() => compare(page)).toBe(caption(points, 0.8, 2));
    expect(await on(page, ".t-slider output").innerText()).toBe("4/5");
    await expect.poll(() => page.url()).toMatch(new RegExp(String.raw`#/${SLIDE["The Bézier Case"]}/2\?t=4/5$`));
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("titles both figures, names f(t) on both at the last level, and says neither left nor right", async () => {
    const { page, errors } = await open(url("The Bézier Case", "/0"));
    const titles = on(page, "h3.figure-title");
    expect(await titles.allInnerTexts()).toEqual(["By knot insertion", "By de Casteljau's construction"]);
    expect(await on(page, "p").first().innerText()).not.toMatch(/\b(left|right)\b/);
    const names = on(page, ".value-name text");
    expect(await names.count()).toBe(0);
    await page.keyboard.press("ArrowRight");
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, ".level").count()).toBe(2);
    expect(await names.count()).toBe(0);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => names.count()).toBe(2);
    expect(await compare(page)).toMatch(/The last is f\(t\) = /);
    // In each figure the name f(t) is next to the point f(t), and on no other point.
    const placed = await on(page, "svg.figure").evaluateAll((svgs) =>
      svgs.map((svg) => {
        const name = svg.querySelector<SVGTextElement>(".value-name text")!;
        const box = name.getBBox();
        // The point f(t): the one point of de Casteljau's last level, or the one the last insertion made.
        const dot = svg.querySelector(".level:last-of-type circle, .new-points .q.mixed circle")!;
        const [cx, cy] = [Number(dot.getAttribute("cx")), Number(dot.getAttribute("cy"))];
        const hit = [...svg.querySelectorAll("circle:not(.handle-hit)")].filter((c) => {
          const [x, y, r] = ["cx", "cy", "r"].map((a) => Number(c.getAttribute(a)));
          return x! + r! > box.x && x! - r! < box.x + box.width && y! + r! > box.y && y! - r! < box.y + box.height;
        }).length;
        const far = Math.hypot(box.x + box.width / 2 - cx, box.y + box.height / 2 - cy);
        return { text: name.textContent, far: far < 60, hit };
      }),
    );
    expect(placed).toEqual([
      { text: "f(t)", far: true, hit: 0 },
      { text: "f(t)", far: true, hit: 0 },
    ]);
    expect(errors).toEqual([]);
    await page.context().close();

    // On a phone the figures stand one above the other, each under its own title.
    const phone = await open(url("The Bézier Case", "/3"), { viewport: { width: 390, height: 844 } });
    const boxes = async (selector: string) =>
      Promise.all((await on(phone.page, selector).all()).map(async (l) => (await l.boundingBox())!));
    const [heads, figures] = [await boxes("h3.figure-title"), await boxes("svg.figure")];
    expect(heads[0]!.y + heads[0]!.height).toBeLessThanOrEqual(figures[0]!.y);
    expect(figures[0]!.y + figures[0]!.height).toBeLessThanOrEqual(heads[1]!.y);
    expect(heads[1]!.y + heads[1]!.height).toBeLessThanOrEqual(figures[1]!.y);
    await phone.page.context().close();
  });

  it("follows a dragged point in both figures: the last insertion is the curve's point", async () => {
    const { page } = await open(url("The Bézier Case", "/3"));
    const before = await namedPoints(page, "control point");
    await drag(page, '[aria-label^="control point 2 at"]', 0, 50, 40);
    await expect.poll(() => linked(page).get("p")).not.toBeNull();
    const after = readPoints(linked(page).get("p")!);
    expect(after[1]![0]).toBeGreaterThan(before[1]![0]);
    expect(after[1]![1]).toBeLessThan(before[1]![1]);
    expect(await compare(page)).toBe(caption(after, 0.35, 3));
    // The right figure draws the same polygon (it is only to look at: nothing there to focus).
    const drawn = (n: number) =>
      on(page, "svg.figure").nth(n).locator(".layer-polygon polyline").getAttribute("points");
    expect(await drawn(0)).toMatch(/^[\d.]+,[\d.]+( [\d.]+,[\d.]+){3}$/);
    expect(await drawn(1)).toBe(await drawn(0));
    expect(await on(page, "svg.figure").nth(1).locator("[tabindex]").count()).toBe(0);
    await page.context().close();
  });

  it("opens t and the points of a link, and refuses a t outside [0, 1], keeping what it shows", async () => {
    const points = "0,0;2,4;6,4;8,0";
    const { page, errors } = await open(url("The Bézier Case", `/3?t=1/2&p=${points}`));
    expect(await compare(page)).toBe(caption(readPoints(points), 0.5, 3));
    expect(await compare(page)).toMatch(/The last is f\(t\) = \(4\.000, 3\.000\)\.$/);
    expect(await on(page, ".t-slider output").innerText()).toBe("1/2");
    await page.evaluate((h) => (location.hash = h), `#/${SLIDE["The Bézier Case"]}/3?t=2&p=${points}`);
    await expect
      .poll(() => toast(page))
      .toBe('The parameter t in this link ("2") must be a number from 0 to 1. The slide keeps what it showed.');
    expect(await on(page, ".t-slider output").innerText()).toBe("1/2");
    expect(await compare(page)).toBe(caption(readPoints(points), 0.5, 3));
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe("A Simple general Case", () => {
  const unit: Spline = {
    degree: SMALL.degree,
    knots: SMALL.knots,
    points: [0, 1, 2, 3].map((i) => [0, 1, 2, 3].map((j) => (i === j ? 1 : 0))),
  };

  it("derives f(t) on [1, 2] from the insertion weights, which are the basis functions", async () => {
    const { page, errors } = await open(url("A Simple general Case", "/4"));
    const tex = await on(page, ".formulas annotation").allTextContents();
    expect(tex.slice(0, 3)).toEqual([
      "q_2 = \\left(1 - (\\tfrac{1}{2}t)\\right) p_1 + (\\tfrac{1}{2}t)\\, p_2",
      "q_3 = \\left(1 - (t - 1)\\right) p_2 + (t - 1)\\, p_3",
      "f(t) = \\left(1 - (t - 1)\\right) q_2 + (t - 1)\\, q_3",
    ]);
    let gap = 0;
    for (let i = 0; i <= 40; i++) {
      const t = 1 + i / 40;
      const b = basis(unit.knots, unit.degree, t);
      evaluateByInsertion(unit, t).value.forEach((v, j) => (gap = Math.max(gap, Math.abs(v - b[j]!))));
    }
    expect(await on(page, ".column-text .caption").last().innerText()).toBe(
      "At 41 values of t (the dots are every second one) the insertions and the basis functions are " +
        `${agreement(gap)}; ` +
        "the printed coefficients sum to 0.875 at t = 3/2.",
    );
    expect(await on(page, ".printed-coefficient").isVisible()).toBe(true);
    expect(await on(page, "path.basis").count()).toBe(3);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("shows the coefficients as dots with f(t) in p₁, p₂, p₃, then the basis functions and the erratum", async () => {
    const { page } = await open(url("A Simple general Case", "/2"));
    const plot = on(page, "svg.figure").nth(1);
    const seen = async () => ({
      plot: await plot.isVisible(),
      dots: await on(page, ".layer-coef circle").first().isVisible(),
      lines: await on(page, "path.basis").first().isVisible(),
      printed: await on(page, ".printed-coefficient").isVisible(),
      correction: await on(page, ".correction").isVisible(),
    });
    const legend = () => on(page, ".column-figure .caption").innerText();
    const names = () => on(page, ".layer-names text").allTextContents();
    // Before the coefficients, no empty plot: only the knots and the points.
    expect(await seen()).toEqual({ plot: false, dots: false, lines: false, printed: false, correction: false });
    // Before any insertion the figure shows the knots, t's span and which of the four points play a role there.
    expect(await on(page, "text.point-label").allTextContents()).toEqual(["p₀", "p₁", "p₂", "p₃"]);
    expect(await on(page, ".active-point").count()).toBe(
      [0, 1, 2, 3].filter((i) => {
        const [lo, hi] = support(SMALL.knots, SMALL.degree, i);
        return lo < 2 && hi > 1;
      }).length,
    );
    expect(await on(page, ".active-point").count()).toBe(3);
    await page.keyboard.press("ArrowRight");
    await expect.poll(seen).toEqual({ plot: true, dots: true, lines: false, printed: false, correction: true });
    // The dots named by their control point; the words tell only of marks there are.
    expect(await names()).toEqual(["of p₁", "of p₂", "of p₃"]);
    expect(await legend()).toBe(
      "Dots: the coefficients of p₁, p₂, p₃ in f(t), from the insertions, at 21 values of t.",
    );
    expect(await on(page, ".correction").innerText()).not.toMatch(/dash/);
    await page.keyboard.press("ArrowRight");
    await expect.poll(seen).toEqual({ plot: true, dots: true, lines: true, printed: true, correction: true });
    expect(await on(page, ".layer-coef circle").count()).toBe(3 * 21);
    expect(await names()).toEqual(["f₁", "f₂", "f₃"]);
    expect(await legend()).toMatch(/^Dots: the coefficients\. Lines: the basis functions f₁, f₂, f₃ .*Dash-dotted: /);
    // The printed coefficient is named, and drawn with a dash and a colour none of the basis functions has.
    expect(await on(page, ".printed-name").textContent()).toBe("as printed");
    expect(await on(page, ".printed-name").isVisible()).toBe(true);
    const look = (selector: string) =>
      on(page, selector).evaluateAll((els) =>
        els.map((e) => `${getComputedStyle(e).stroke} / ${getComputedStyle(e).strokeDasharray}`),
      );
    const [printed] = await look(".printed-coefficient");
    const lines = await look("path.basis");
    expect(lines).toHaveLength(3);
    for (const line of lines) {
      expect(printed!.split(" / ")[0]).not.toBe(line.split(" / ")[0]);
      expect(printed!.split(" / ")[1]).not.toBe(line.split(" / ")[1]);
    }
    await page.context().close();
  });
});

describe("Properties", () => {
  const SAMPLES = Array.from({ length: 401 }, (_, i) => (4 * i) / 400);
  const captionOf = (page: Page) => on(page, ".caption").first().innerText();
  /** What the caption says at t, from the kernel's basis functions. */
  function roles(t: number): string {
    const w = basis(B.knots, B.degree, t);
    const active = w.flatMap((v, i) => (v > 0 ? [i] : []));
    return (
      `At t = ${formatFraction(t)} the points p${sub(active[0]! + 1)} to p${sub(active[active.length - 1]! + 1)} ` +
      `play a role, ` +
      `with weights ${active.map((i) => w[i]!.toFixed(3)).join(", ")} ` +
      `(they sum to ${Math.abs(w.reduce((x, y) => x + y, 0) - 1) < 1e-12 ? "1" : "a number other than 1"}).`
    );
  }

  it("shades the hull of the D + 1 active points and shows that a moved point changes only its support", async () => {
    const { page, errors } = await open(url("Properties", "/2"));
    expect(await captionOf(page)).toBe(roles(2.6));
    expect(await captionOf(page)).toMatch(/^At t = 13\/5 the points p₄ to p₇ play a role/);
    expect(await on(page, "polygon.hull").count()).toBe(1);
    expect(await on(page, ".active-point").evaluateAll((els) => els.map((e) => e.getAttribute("aria-label")))).toEqual(
      (await namedPoints(page, "p")).slice(3).map((q, i) => label(`p${i + 4}`, q)),
    );
    const before = await namedPoints(page, "p");
    await drag(page, '[aria-label^="p1 at"]', 0, 30, 40);
    await expect.poll(() => linked(page).get("p")).not.toBeNull();
    const after = readPoints(linked(page).get("p")!);
    const spline = (p: readonly XY[]): Spline => ({ degree: B.degree, knots: B.knots, points: p });
    const [a, b] = [evaluateMany(spline(before), SAMPLES), evaluateMany(spline(after), SAMPLES)];
    const changed = SAMPLES.filter((_, i) => a[2 * i] !== b[2 * i] || a[2 * i + 1] !== b[2 * i + 1]);
    const [lo, hi] = support(B.knots, B.degree, 0);
    expect([lo, hi]).toEqual([0, 1]);
    expect(await captionOf(page)).toBe(
      `${roles(2.6)} Moving p₁ changed the curve for t in [${formatFraction(changed[0]!)}, ` +
        `${formatFraction(changed[changed.length - 1]!)}] (at 401 samples); its support is [0, 1].`,
    );
    expect(changed[changed.length - 1]!).toBeLessThanOrEqual(hi);
    expect(await on(page, ".moved-part").count()).toBe(1);
    // Every point carries its name on the figure; those that play a role, their weight too.
    const w = basis(B.knots, B.degree, 2.6);
    expect(await on(page, "text.point-label").allTextContents()).toEqual([
      ...w.map((v, i) => (v > 0 ? `p${"₀₁₂₃₄₅₆₇₈₉"[i + 1]}: ${v.toFixed(2)}` : `p${"₀₁₂₃₄₅₆₇₈₉"[i + 1]}`)),
      "f(t)",
    ]);
    // The knot axis marks t and shades its span [2, 4).
    expect(await on(page, ".t-label").textContent()).toBe("t = 13/5");
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("tells at first only the curve and where t is; then names f(t) on the figure, as the text does", async () => {
    const { page, errors } = await open(url("Properties", "/0"));
    // Step 0: which points play a role, and with which weights, is the next step's.
    expect(await captionOf(page)).toBe(
      "The cubic B-spline of B = [0,0,0,1,2,2,4,4,4] and its 7 control points; t = 13/5, between the knots 2 and 4.",
    );
    const name = on(page, ".value-point text");
    expect(await name.count()).toBe(0);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => captionOf(page)).toBe(roles(2.6));
    // The point f(t) the bullet speaks of carries its name, next to it, on no other point or name.
    expect(await name.textContent()).toBe("f(t)");
    expect(await name.isVisible()).toBe(true);
    const place = await on(page, "svg.figure")
      .first()
      .evaluate((svg) => {
        const label = svg.querySelector<SVGTextElement>(".value-point text")!.getBBox();
        const dot = svg.querySelector("circle.value")!;
        const [cx, cy] = [Number(dot.getAttribute("cx")), Number(dot.getAttribute("cy"))];
        const meets = (b: DOMRect) =>
          b.x < label.x + label.width &&
          label.x < b.x + b.width &&
          b.y < label.y + label.height &&
          label.y < b.y + b.height;
        const others = [...svg.querySelectorAll<SVGGraphicsElement>("circle:not(.handle-hit), text.point-label")];
        return {
          near: Math.hypot(label.x + label.width / 2 - cx, label.y + label.height / 2 - cy) < 50,
          overlaps: others.filter((e) => !e.closest(".value-point") && meets(e.getBBox())).length,
        };
      });
    expect(place).toEqual({ near: true, overlaps: 0 });
    // The caption writes the points as the figure does: p₄, not p4.
    expect(await on(page, "text.point-label").allTextContents()).toContain("p₄: 0.23");
    expect(await captionOf(page)).not.toMatch(/p\d/);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("opens t and the points of a link, and refuses a t outside the domain, keeping what it shows", async () => {
    const points = "0.5,0.5;1,3;2.5,3.5;4,1;5,1;6,3.5;7.5,2";
    const { page, errors } = await open(url("Properties", `/1?t=1&p=${points}`));
    expect(await captionOf(page)).toBe(roles(1));
    expect(await on(page, ".t-slider output").innerText()).toBe("1");
    const expected = readPoints(points).map((q, i) => label(`p${i + 1}`, q));
    const names = () =>
      on(page, '[aria-roledescription="draggable point"]').evaluateAll((els) =>
        els.map((e) => e.getAttribute("aria-label")),
      );
    expect(await names()).toEqual(expected);
    // f(t) is drawn inside the shaded hull of the points that play a role.
    const hull = (await on(page, "polygon.hull").getAttribute("points"))!
      .split(" ")
      .map((q) => q.split(",").map(Number) as [number, number]);
    const dot = on(page, "circle.value");
    const at: [number, number] = [Number(await dot.getAttribute("cx")), Number(await dot.getAttribute("cy"))];
    expect(hull.length).toBeGreaterThanOrEqual(3);
    expect(polygonContains(hull, at)).toBe(true);
    await page.evaluate((h) => (location.hash = h), `#/${SLIDE["Properties"]}/1?t=5&p=${points}`);
    await expect
      .poll(() => toast(page))
      .toBe('The parameter t in this link ("5") must be a number from 0 to 4. The slide keeps what it showed.');
    expect(await captionOf(page)).toBe(roles(1));
    expect(await names()).toEqual(expected);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
