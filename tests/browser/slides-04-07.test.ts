import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { readNumber } from "../../src/deck/codecs.js";
import { fixed } from "../../src/figures/fraction.js";
import { countDimension, evaluate, greville, polynomialPieces, type Spline } from "../../src/kernel/index.js";
import {
  B,
  DEFECT_AT,
  DEFECT_OFFSETS,
  O,
  PIECEWISE_KNOTS,
  PIECEWISE_VALUES,
  defectSpline,
} from "../../src/lecture/index.js";
import { drag, on, readText, url, useBrowser, visibleMarkup } from "./harness.js";

const { open } = useBrowser();

/** The slide's state as its link carries it. */
const linkParams = (page: Page) => new URLSearchParams(page.url().split("?")[1] ?? "");
const listIn = (page: Page, key: string) =>
  (linkParams(page).get(key) ?? "").split(",").map((x) => readNumber(x) ?? Number.NaN);

/**
 * The derivatives 0..orders of both pieces at t, from the kernel's polynomial pieces (powers of t),
 * independently of how the slides sample them: [left piece's, right piece's] for each order.
 */
function sides(spline: Spline, t: number, left: number, right: number, orders: number): [number, number][] {
  const pieces = polynomialPieces(spline);
  const derivative = (piece: number, order: number) =>
    pieces[piece]!.coefficients.reduce((sum, c, j) => {
      if (j < order) return sum;
      let factor = 1;
      for (let k = 0; k < order; k++) factor *= j - k;
      return sum + factor * c[0]! * t ** (j - order);
    }, 0);
  return Array.from({ length: orders + 1 }, (_, order) => [derivative(left, order), derivative(right, order)]);
}

const piecewise = (values: readonly number[]): Spline => ({
  degree: 3,
  knots: PIECEWISE_KNOTS,
  points: values.map((v) => [v]),
});

/** What the table of "the picture" must say at α₂ = 1 for these control values. */
const pictureRows = (values: readonly number[]) =>
  sides(piecewise(values), 1, 0, 1, 2).map(([l, r]) =>
    Math.abs(l - r) <= 1e-9 * Math.max(1, Math.abs(l)) ? "equal" : `jumps by ${fixed(r - l)}`,
  );

/** The value a handle's accessible name ends with. */
const handleValues = (page: Page) =>
  on(page, "circle.handle").evaluateAll((cs) => cs.map((c) => (c.getAttribute("aria-label") ?? "").split(": ").pop()));

/** f at the Greville abscissae of the piece-wise example, for these control values: where its dots stand. */
const graphAt = (values: readonly number[]) => {
  const s = piecewise(values);
  return greville(s.knots, s.degree).map((t) => evaluate(s, t)[0]!);
};

describe("Piece-wise Polynomials", () => {
  it("shows the data, then one polynomial on each interval, named, then dots to drag; never a polygon", async () => {
    const { page, errors } = await open(url("Piece-wise Polynomials"));
    // Step 0: the breakpoints of the example on the axis, named, and what they are.
    expect(await on(page, ".break-label").allTextContents()).toEqual(["α₁", "α₂", "α₃", "α₄"]);
    expect(await on(page, ".break-label").first().isVisible()).toBe(true);
    expect(await on(page, ".caption").first().innerText()).toBe("Here D = 3 and k = 4: α = (0, 1, 2, 3).");
    expect(await on(page, "path.piece").first().isVisible()).toBe(false);
    expect(await on(page, "text.piece-tag").count()).toBe(0);
    // No control polygon on this page, at any step: the lecture introduces it later.
    const polygon = () => on(page, "polyline.polygon").evaluateAll((ls) => ls.map((l) => l.getAttribute("points")));
    expect(await polygon()).toEqual([""]);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, "path.piece").first().isVisible()).toBe(true);
    expect(await on(page, "path.piece").count()).toBe(3);
    const strokes = await on(page, "path.piece").evaluateAll((ps) => ps.map((p) => p.getAttribute("stroke")));
    expect(new Set(strokes).size).toBe(3);
    expect(await on(page, "text.piece-tag").allTextContents()).toEqual(["p₁", "p₂", "p₃"]);
    expect(await on(page, ".caption").nth(1).innerText()).toBe("So 3 cubics p₁, …, p₃, each in its own colour.");
    expect(await on(page, "circle.handle").first().isVisible()).toBe(false);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, "circle.handle").first().isVisible()).toBe(true);
    // The dots stand on the graph, at the abscissae of the lecture's example.
    expect(await handleValues(page)).toEqual(graphAt(PIECEWISE_VALUES).map((y) => y.toFixed(2)));
    expect(await polygon()).toEqual([""]);
    expect(errors).toEqual([]);
  });

  it("moves the graph under a dragged dot, keeps the values in its link, opens it alike, and resets", async () => {
    const { page, errors } = await open(url("Piece-wise Polynomials", "/2"));
    const before = graphAt(PIECEWISE_VALUES);
    const y = () =>
      on(page, "circle.handle")
        .nth(3)
        .evaluate((c) => c.getBoundingClientRect().y);
    const from = await y();
    await drag(page, "circle.handle", 3, 0, 40);
    await expect.poll(() => page.url()).toMatch(/\?v=/);
    const v = listIn(page, "v");
    expect(v).toHaveLength(PIECEWISE_VALUES.length);
    // Only the dragged dot's control value changed, so that f followed the pointer there.
    v.forEach((x, i) =>
      i === 3 ? expect(x).toBeLessThan(PIECEWISE_VALUES[3]! - 0.1) : expect(x).toBe(PIECEWISE_VALUES[i]),
    );
    expect(await y()).toBeCloseTo(from + 40, 0);
    const after = graphAt(v);
    expect(after[3]).toBeLessThan(before[3]! - 0.1);
    expect(await handleValues(page)).toEqual(after.map((x) => x.toFixed(2)));
    const linked = await open(page.url());
    expect(await visibleMarkup(linked.page)).toBe(await visibleMarkup(page));
    await on(page, ".slide-reset").click();
    await expect.poll(() => page.url()).toMatch(/#\/4\/2$/);
    expect(await handleValues(page)).toEqual(before.map((x) => x.toFixed(2)));
    expect(await on(page, ".slide-reset").isDisabled()).toBe(true);
    expect(errors).toEqual([]);
    expect(linked.errors).toEqual([]);
  });

  it("refuses a control value in a link outside the figure, naming it, and keeps the lecture's values", async () => {
    const { page } = await open(url("Piece-wise Polynomials", "/2?v=1,1,1,1,1,1,9"));
    await expect
      .poll(() => page.locator(".toast").innerText())
      .toBe(
        'The control values in this link ("1,1,1,1,1,1,9") must hold numbers between -0.5 and 3.5; 9 is not. ' +
          "The slide shows the lecture's example instead.",
      );
    expect(await handleValues(page)).toEqual(graphAt(PIECEWISE_VALUES).map((x) => x.toFixed(2)));
    await expect.poll(() => page.url()).toMatch(/#\/4\/2$/);
  });
});

describe("Piece-wise Polynomials: the picture", () => {
  const title = "Piece-wise Polynomials: the picture";
  const rows = (page: Page) =>
    on(page, ".limits tbody tr")
      .allInnerTexts()
      .then((rs) => rs.map((r) => r.split("\t").pop()));

  it("keeps f and f′ continuous at α₂ while the control values are dragged; f″ jumps", async () => {
    const { page, errors } = await open(url(title, "/4"));
    expect(pictureRows(PIECEWISE_VALUES)).toEqual(["equal", "equal", "jumps by -25.200"]);
    expect(await rows(page)).toEqual(pictureRows(PIECEWISE_VALUES));
    expect(await on(page, ".caption").first().innerText()).toBe(
      "So f is C¹ at α₂ and no more: its knot appears 2 times (defect 2), leaving C¹.",
    );
    await drag(page, "circle.handle", 2, 0, -50);
    await expect.poll(() => page.url()).toMatch(/\?v=/);
    const v = listIn(page, "v");
    expect(v[2]).toBeGreaterThan(PIECEWISE_VALUES[2]! + 0.1);
    const expected = pictureRows(v);
    expect(expected.slice(0, 2)).toEqual(["equal", "equal"]);
    expect(expected[2]).not.toBe("jumps by -25.200");
    expect(await rows(page)).toEqual(expected);
    expect(await on(page, ".caption").first().innerText()).toMatch(/^So f is C¹ at α₂ and no more/);
    expect(errors).toEqual([]);
  });

  it("shows f′ from the second step and f″ from the third", async () => {
    const { page } = await open(url(title, "/1"));
    const panel = (name: string) => on(page, `svg.figure[aria-label^="The graph of ${name}:"]`);
    expect(await panel("f′").isVisible()).toBe(false);
    expect(await panel("f″").isVisible()).toBe(false);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => panel("f′").isVisible()).toBe(true);
    expect(await panel("f″").isVisible()).toBe(false);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => panel("f″").isVisible()).toBe(true);
    expect(await panel("f′").getAttribute("aria-label")).toBe("The graph of f′: at α₂ = 1 it has no jump.");
    expect(await panel("f″").getAttribute("aria-label")).toBe(
      "The graph of f″: at α₂ = 1 it jumps from 13.20 to -12.00.",
    );
  });

  it("names each derivative panel over its axis and the α's and t once, on f's panel; dots on f's graph", async () => {
    const { page } = await open(url(title, "/4"));
    expect(await on(page, "text.axis-name").allTextContents()).toEqual(["f′", "f″"]);
    const named = (await on(page, ".break-label").allTextContents()).filter((t) => t !== "");
    expect(named).toEqual(["α₁", "α₂", "α₃", "α₄"]);
    const ticks = await on(page, "svg.figure").evaluateAll((svgs) =>
      svgs.map((s) => s.querySelectorAll(".tick-x").length),
    );
    expect(ticks).toEqual([7, 0, 0]);
    expect(await handleValues(page)).toEqual(graphAt(PIECEWISE_VALUES).map((x) => x.toFixed(2)));
    expect(await on(page, "polyline.polygon").first().getAttribute("points")).toBe("");
  });

  it("names each derivative panel clear of its tick labels, on the stage and on a phone", async () => {
    for (const viewport of [
      { width: 1280, height: 764 },
      { width: 390, height: 844 },
    ]) {
      const { page } = await open(url(title, "/4"), { viewport });
      const touching = await on(page, "svg.figure").evaluateAll((svgs) =>
        svgs.flatMap((svg) => {
          const name = svg.querySelector("text.axis-name");
          if (name === null) return [];
          const b = name.getBoundingClientRect();
          return [...svg.querySelectorAll("text.tick-y")]
            .filter((t) => {
              const r = t.getBoundingClientRect();
              return r.left < b.right && b.left < r.right && r.top < b.bottom && b.top < r.bottom;
            })
            .map((t) => `${name.textContent} on ${t.textContent}`);
        }),
      );
      expect(await on(page, "text.axis-name").allTextContents()).toEqual(["f′", "f″"]);
      expect(touching, `${viewport.width} px wide`).toEqual([]);
    }
  });

  it("opens the control values of a link, and refuses a link with too few of them", async () => {
    const edited = [0.6, 2.6, 2, 2.8, 0.4, 1.6, 2.4];
    const { page } = await open(url(title, `/4?v=${edited.join(",")}`));
    expect(await handleValues(page)).toEqual(graphAt(edited).map((x) => x.toFixed(2)));
    expect(await rows(page)).toEqual(pictureRows(edited));
    expect(pictureRows(edited)[2]).not.toBe(pictureRows(PIECEWISE_VALUES)[2]);
    const bad = await open(url(title, "/4?v=1,2"));
    await expect
      .poll(() => bad.page.locator(".toast").innerText())
      .toBe(
        'The control values in this link ("1,2") must have 7 numbers; it has 2. ' +
          "The slide shows the lecture's example instead.",
      );
    expect(await rows(bad.page)).toEqual(pictureRows(PIECEWISE_VALUES));
  });
});

describe("Defect", () => {
  const title = "Defect";
  const cells = (page: Page) =>
    on(page, ".limits tbody tr")
      .allInnerTexts()
      .then((rs) => rs.map((r) => r.split("\t")));
  /** The table the slide must show for defect d and these offsets: order, p₁, p₂, verdict. */
  const table = (d: number, offsets: readonly number[]) =>
    sides(defectSpline(d, offsets), DEFECT_AT, 0, d === 0 ? 0 : 1, 3).map(([l, r], order) => [
      ["p", "p′", "p″", "p‴"][order],
      fixed(l),
      fixed(r),
      order <= 3 - d ? "forced equal" : "free",
    ]);

  it("forces derivatives 0 to D − d to agree, for each defect d chosen", async () => {
    const { page, errors } = await open(url(title, "/3"));
    expect(await cells(page)).toEqual(table(1, DEFECT_OFFSETS));
    for (const d of [0, 2, 3]) {
      await on(page, `.defect-controls input[value="${d}"]`).check();
      expect(await cells(page)).toEqual(table(d, DEFECT_OFFSETS));
      expect(await on(page, ".limits tbody tr.forced").count()).toBe(4 - d);
      for (const [, left, right] of await cells(page).then((c) => c.slice(0, 4 - d))) expect(left).toBe(right);
    }
    await expect.poll(() => page.url()).toMatch(/#\/6\/3\?d=3$/);
    expect(errors).toEqual([]);
  });

  it("lets the free coefficients of p₂ be dragged at the last step while those of p₁ stay", async () => {
    const { page, errors } = await open(url(title, "/4"));
    expect(await on(page, "circle.handle.free").count()).toBe(1);
    await drag(page, "circle.handle", 4, 0, -60);
    await expect.poll(() => page.url()).toMatch(/\?free=/);
    const free = listIn(page, "free");
    expect(free[0]).toBeGreaterThan(DEFECT_OFFSETS[0]! + 0.1);
    expect(free.slice(1)).toEqual(DEFECT_OFFSETS.slice(1));
    const after = await cells(page);
    expect(after).toEqual(table(1, free));
    // p₁'s column and the forced rows are p₁'s: the same as before the drag.
    expect(after.map((r) => r[1])).toEqual(table(1, DEFECT_OFFSETS).map((r) => r[1]));
    // A point of p₁ does not move, and the link stays.
    const link = page.url();
    const fixedAt = await on(page, "circle.handle").nth(1).getAttribute("cy");
    await drag(page, "circle.handle", 1, 0, 50);
    expect(await on(page, "circle.handle").nth(1).getAttribute("cy")).toBe(fixedAt);
    expect(page.url()).toBe(link);
    expect(errors).toEqual([]);
  });

  it("moves a free coefficient with the arrow keys by 1% of the figure, and not before its step", async () => {
    const { page } = await open(url(title, "/3"));
    expect(await on(page, "circle.handle.free").count()).toBe(0);
    await drag(page, "circle.handle", 4, 0, -60);
    expect(await cells(page)).toEqual(table(1, DEFECT_OFFSETS));
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, "circle.handle.free").count()).toBe(1);
    await on(page, "circle.handle.free").focus();
    await page.keyboard.press("ArrowUp");
    // The figure spans y from -1.5 to 3.5: one press is 0.05.
    await expect.poll(() => page.url()).toMatch(/#\/6\/4\?free=-1.55,1.2,-1$/);
    expect(await cells(page)).toEqual(table(1, [-1.55, 1.2, -1]));
  });

  it("says first what the figure shows, names p₁, α₂ and p₂ over it, and then asks the question", async () => {
    const { page, errors } = await open(url(title));
    const setting = on(page, ".column-text p", { hasText: "Two pieces" });
    expect(await readText(setting)).toBe("Two pieces p_1 and p_2 of a piece-wise polynomial meet at \\alpha_2.");
    expect(await setting.isVisible()).toBe(true);
    expect(
      await on(
        page,
        ".column-figure svg.figure text.piece-tag, .column-figure svg.figure text.break-label",
      ).allTextContents(),
    ).toEqual(["p₁", "α₂", "p₂"]);
    expect(await on(page, "path.piece").count()).toBe(2);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => setting.isVisible()).toBe(false);
    expect(await readText(on(page, ".column-text p.current"))).toMatch(/^Question: what is the maximum k/);
    expect(errors).toEqual([]);
  });

  it("ends each dashed continuation at the plot's edge, at every step that draws one", async () => {
    for (const step of ["", "/1", "/3", "/4"]) {
      const { page } = await open(url(title, step));
      const out = await on(page, ".column-figure svg.figure").evaluate((svg) => {
        const axis = svg.querySelector("line.axis-y")!;
        const [top, bottom] = [Number(axis.getAttribute("y2")), Number(axis.getAttribute("y1"))];
        return [...svg.querySelectorAll<SVGPathElement>("path.extension")].map((p) => {
          const b = p.getBBox();
          return { top: b.y >= top - 0.5, bottom: b.y + b.height <= bottom + 0.5 };
        });
      });
      expect(out.length, `step ${step}`).toBeGreaterThan(0);
      expect(out, `step ${step}`).toEqual(out.map(() => ({ top: true, bottom: true })));
    }
  });

  it("tells p₂'s free coefficients from p₁'s by their shape, filled or hollow, and says so", async () => {
    const { page } = await open(url(title, "/4"));
    const background = await page.evaluate(() => {
      const probe = document.createElement("div");
      probe.style.color = "var(--bg)";
      document.body.append(probe);
      const c = getComputedStyle(probe).color;
      probe.remove();
      return c;
    });
    const fills = (selector: string) => on(page, selector).evaluateAll((cs) => cs.map((c) => getComputedStyle(c).fill));
    const hollow = await fills("circle.handle.fixed");
    expect(hollow).toHaveLength(4);
    expect(new Set(hollow)).toEqual(new Set([background]));
    const filled = await fills("circle.handle.free");
    expect(filled).toHaveLength(1);
    expect(filled[0]).not.toBe(background);
    expect(await on(page, ".caption").first().innerText()).toBe(
      "Each cubic goes on past its own interval as a thin dashed line. " +
        "Drag p₂'s free coefficients, the filled dots; p₁'s hollow ones stay.",
    );
  });

  it("shows p₁ = p₂ for the answer", async () => {
    const { page } = await open(url(title, "/2"));
    expect(await on(page, "path.piece").count()).toBe(1);
    expect(await on(page, "svg.figure").getAttribute("aria-label")).toBe(
      "Defect 0 at α₂ = 1: p₁ and p₂ are one cubic on [0, 2].",
    );
  });

  it("opens a defect and free coefficients from a link, and refuses a defect that is not 0 to 3", async () => {
    const { page } = await open(url(title, "/4?d=2&free=0.5,-1,0.3"));
    expect(await on(page, ".defect-controls input:checked").getAttribute("value")).toBe("2");
    expect(await cells(page)).toEqual(table(2, [0.5, -1, 0.3]));
    expect(await on(page, "circle.handle.free").count()).toBe(2);
    const bad = await open(url(title, "/3?d=7"));
    await expect
      .poll(() => bad.page.locator(".toast").innerText())
      .toBe('The defect in this link ("7") must be one of 0, 1, 2, 3. The slide shows the lecture\'s example instead.');
    expect(await on(bad.page, ".defect-controls input:checked").getAttribute("value")).toBe("1");
    expect(await cells(bad.page)).toEqual(table(1, DEFECT_OFFSETS));
    await bad.page.goto(url(title, "/3?free=9,0,0"));
    await expect
      .poll(() => bad.page.locator(".toast").innerText())
      .toBe(
        'The free coefficients in this link ("9,0,0") must hold numbers between -5 and 5; 9 is not. ' +
          "The slide keeps what it showed.",
      );
    expect(await cells(bad.page)).toEqual(table(1, DEFECT_OFFSETS));
  });
});

describe("Defect on a phone", () => {
  it("writes each defect's number beside its button, the buttons a finger's size", async () => {
    const { page, errors } = await open(url("Defect", "/3"), { viewport: { width: 390, height: 844 } });
    const choices = await on(page, ".defect-controls label").evaluateAll((labels) =>
      labels.map((l) => {
        const input = l.querySelector("input")!.getBoundingClientRect();
        const range = document.createRange();
        range.selectNodeContents(l);
        range.setStartAfter(l.querySelector("input")!);
        const digit = range.getBoundingClientRect();
        return { text: range.toString().trim(), input, digit };
      }),
    );
    expect(choices.map((c) => c.text)).toEqual(["0", "1", "2", "3"]);
    for (const { input, digit } of choices) {
      expect(input.height).toBeGreaterThanOrEqual(44);
      // On the button's row, right of it.
      expect(digit.left).toBeGreaterThanOrEqual(input.right - 1);
      expect(digit.top + digit.height / 2).toBeGreaterThan(input.top);
      expect(digit.top + digit.height / 2).toBeLessThan(input.bottom);
    }
    expect(errors).toEqual([]);
  });
});

describe("Free Dimensions", () => {
  const title = "Free Dimensions";
  const totals = (page: Page) => on(page, "g.piece-box text.total").allTextContents();
  /** The sum the slide must write, from the kernel's count. */
  const sumOf = (knots: readonly number[], degree: number) => {
    const c = countDimension(knots, degree);
    const terms = [degree + 1, ...c.junctions.map((j) => j.defect)];
    const m = knots.length;
    return (
      `Here: ${terms.join(" + ")} = ${c.dimension}, ` + `which is m − D + 1 = ${m} − ${degree} + 1 = ${m - degree + 1}.`
    );
  };

  it("counts D + 1 + d₂ + … from the kernel, and keeps it while a typed knot vector is refused", async () => {
    const { page, errors } = await open(url(title, "/3"));
    const sum = on(page, ".count-sum");
    expect(sumOf(B.knots, B.degree)).toBe("Here: 4 + 1 + 2 = 7, which is m − D + 1 = 9 − 3 + 1 = 7.");
    expect(await sum.innerText()).toBe(sumOf(B.knots, B.degree));
    expect(await totals(page)).toEqual(["= 4", "= 5", "= 7"]);
    await on(page, ".knot-text").fill("0 0 1 1 2 3 3 4 4");
    await on(page, ".knot-degree").fill("2");
    const typed = [0, 0, 1, 1, 2, 3, 3, 4, 4];
    expect(await sum.innerText()).toBe(sumOf(typed, 2));
    expect(await totals(page)).toEqual(["= 3", "= 5", "= 6", "= 8"]);
    await expect.poll(() => page.url()).toMatch(/\?knots=0,0,1,1,2,3,3,4,4&degree=2$/);
    await on(page, ".knot-text").fill("0 0 1 1 1 2 2");
    expect(await on(page, ".knot-message").innerText()).toBe(
      "Knot 3 (1) occurs 3 times; a degree-2 knot vector allows at most 2. " +
        "The figures still show [0, 0, 1, 1, 2, 3, 3, 4, 4], degree 2.",
    );
    expect(await sum.innerText()).toBe(sumOf(typed, 2));
    expect(page.url()).toMatch(/\?knots=0,0,1,1,2,3,3,4,4&degree=2$/);
    expect(errors).toEqual([]);
  });

  it("counts p₁ first, then each further piece, and writes the sum at the last step", async () => {
    const { page } = await open(url(title, "/1"));
    const opacity = () => on(page, "g.piece-box").evaluateAll((gs) => gs.map((g) => g.getAttribute("opacity")));
    expect(await opacity()).toEqual(["1", "0", "0"]);
    expect(await on(page, ".count-sum").isVisible()).toBe(false);
    expect(await on(page, "svg.figure").last().getAttribute("aria-label")).toBe(
      "The count for [0, 0, 0, 1, 2, 2, 4, 4, 4], degree 3: p1 brings 4, total 4.",
    );
    await page.keyboard.press("ArrowRight");
    await expect.poll(opacity).toEqual(["1", "1", "1"]);
    expect(await on(page, ".count-sum").isVisible()).toBe(false);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, ".count-sum").isVisible()).toBe(true);
  });

  it("writes each equation of the sum on one line", async () => {
    const { page } = await open(url(title, "/3"));
    const lines = await on(page, ".count-sum .equation").evaluateAll((es) => es.map((e) => e.getClientRects().length));
    expect(lines).toEqual([1, 1]);
  });

  it("takes the lecture's examples, and the deck's Reset brings B back", async () => {
    const { page } = await open(url(title, "/3"));
    await on(page, ".knot-example", { hasText: /^O$/ }).click();
    await expect.poll(() => page.url()).toMatch(/\?knots=0,0,0,2,4,4,4&degree=3$/);
    expect(await totals(page)).toEqual(["= 4", "= 5"]);
    expect(await on(page, ".count-sum").innerText()).toBe(sumOf(O.knots, O.degree));
    await on(page, ".slide-reset").click();
    await expect.poll(() => page.url()).toMatch(/#\/7\/3$/);
    expect(await on(page, ".knot-text").inputValue()).toBe("[0, 0, 0, 1, 2, 2, 4, 4, 4]");
    expect(await totals(page)).toEqual(["= 4", "= 5", "= 7"]);
  });

  it("opens a knot vector from a link, and refuses one the kernel does not allow, keeping B", async () => {
    const { page } = await open(url(title, "/3?knots=0,0,1,1,2,3,3,4,4&degree=2"));
    expect(await on(page, ".knot-text").inputValue()).toBe("[0, 0, 1, 1, 2, 3, 3, 4, 4]");
    expect(await on(page, ".knot-degree").inputValue()).toBe("2");
    expect(await totals(page)).toEqual(["= 3", "= 5", "= 6", "= 8"]);
    const bad = await open(url(title, "/3?knots=0,0,1,1,1,2,2&degree=2"));
    await expect
      .poll(() => bad.page.locator(".toast").innerText())
      .toBe(
        "The knot vector in this link was refused: Knot 3 (1) occurs 3 times; a degree-2 knot vector allows " +
          "at most 2. The slide shows the lecture's example instead.",
      );
    expect(await on(bad.page, ".knot-text").inputValue()).toBe("[0, 0, 0, 1, 2, 2, 4, 4, 4]");
    expect(await on(bad.page, ".count-sum").innerText()).toBe(sumOf(B.knots, B.degree));
    await expect.poll(() => bad.page.url()).toMatch(/#\/7\/3$/);
  });
});
