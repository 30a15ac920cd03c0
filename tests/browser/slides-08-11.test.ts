import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { readNumber } from "../../src/deck/codecs.js";
import { fixed, formatFraction } from "../../src/figures/fraction.js";
import {
  checkInsertion,
  checkKnots,
  countDimension,
  dimension,
  evaluateMany,
  insertKnot,
  knotRuns,
  polynomialPieces,
  type Relation,
  type Spline,
} from "../../src/kernel/index.js";
import { agreement, B, D_AS_PRINTED, O, O_VALUES, SMALL, SMALL_VALUES } from "../../src/lecture/index.js";
import { drag, on, onScreen, readText, SHOTS, SLIDE, url, useBrowser } from "./harness.js";

const KV = SLIDE["Knot Vector"];
const { open } = useBrowser();

/** The state the address keeps now: its parameters. */
const linked = (page: Page) => new URLSearchParams(page.url().split("?")[1] ?? "");
const toast = (page: Page) => page.locator(".toast").innerText();
/** The first figure of the figure column: what a screen reader is told it shows. */
const figureLabel = (page: Page) => on(page, ".column-figure svg.figure").first().getAttribute("aria-label");
/** Keys go to the deck, not to a field. */
async function press(page: Page, key: string): Promise<void> {
  await on(page, "h2").focus();
  await page.keyboard.press(key);
}
/** Steps with the arrow keys to step k of the slide on screen. */
async function stepTo(page: Page, k: number): Promise<void> {
  for (let now = (await onScreen(page)).step; now !== k; now = (await onScreen(page)).step) {
    await press(page, now < k ? "ArrowRight" : "ArrowLeft");
  }
}

describe("Knot Vector", () => {
  /** What the knot axis says it shows, from the kernel's runs and dimension. */
  const axisLabel = (knots: readonly number[], degree: number) =>
    `Knot vector [${knots.map(formatFraction).join(", ")}], degree ${degree}, length ${knots.length}: ` +
    `${knotRuns(knots)
      .map((r) => `${formatFraction(r.value)} ${r.multiplicity} times`)
      .join(", ")}; ${dimension(knots, degree)} control points.`;

  it("refuses bad input with a message in plain words and keeps the last valid figure", async () => {
    const { page, errors } = await open(url("Knot Vector", "/3"));
    expect(await figureLabel(page)).toBe(axisLabel(O.knots, O.degree));
    const text = on(page, ".knot-text");
    const message = on(page, ".knot-message");
    await text.fill("0 0 0 2 4 4");
    await expect
      .poll(() => message.innerText())
      .toBe(
        "The last knot (4) occurs twice; a degree-3 knot vector ends with it exactly 3 times. " +
          "The figures still show [0, 0, 0, 2, 4, 4, 4], degree 3.",
      );
    expect(await text.getAttribute("aria-invalid")).toBe("true");
    expect(await figureLabel(page)).toBe(axisLabel(O.knots, O.degree));
    await text.fill("0 0 0 two 4 4 4");
    await expect.poll(() => message.innerText()).toMatch(/^Entry 4 \("two"\) is not a number\./);
    await text.fill("[0,0,0,3,1,4,4,4]");
    await expect
      .poll(() => message.innerText())
      .toMatch(/Knot 5 \(1\) is smaller than knot 4 \(3\); knots must never decrease\./);
    expect(await figureLabel(page)).toBe(axisLabel(O.knots, O.degree));
    await page.screenshot({ path: `${SHOTS}/knot-editor-refused.png` });
    // Keys typed into the field do not drive the deck.
    await text.press("ArrowLeft");
    await text.press("n");
    expect(await onScreen(page)).toMatchObject({ slide: KV, step: 3 });
    // A valid vector redraws, and the link carries it.
    await text.fill("0, 0, 0, 1, 2, 2, 4, 4, 4");
    await expect.poll(() => message.innerText()).toBe("");
    expect(await text.getAttribute("aria-invalid")).toBe("false");
    expect(await figureLabel(page)).toBe(axisLabel(B.knots, B.degree));
    expect(await on(page, ".meaning").innerText()).toMatch(/m − D \+ 1 = 9 − 3 \+ 1 = 7/);
    await expect
      .poll(() => decodeURIComponent(page.url()))
      .toMatch(new RegExp(`#/${KV}/3\\?knots=0,0,0,1,2,2,4,4,4&degree=3$`));
    await page.reload();
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    expect(await figureLabel(page)).toBe(axisLabel(B.knots, B.degree));
    expect(await on(page, ".knot-text").inputValue()).toBe("[0, 0, 0, 1, 2, 2, 4, 4, 4]");
    // The deck's Reset brings the lecture's O back, and the link loses the edit.
    await on(page, ".slide-reset").click();
    await expect.poll(() => figureLabel(page)).toBe(axisLabel(O.knots, O.degree));
    expect(await on(page, ".knot-text").inputValue()).toBe("[0, 0, 0, 2, 4, 4, 4]");
    await expect.poll(() => page.url()).toMatch(new RegExp(`#/${KV}/3$`));
    expect(errors).toEqual([]);
  });

  it("marks the rule's height D, then the end knots, then each breakpoint's defect, step by step", async () => {
    const { page, errors } = await open(url("Knot Vector", "/0"));
    const rule = on(page, "text", { hasText: "at most D = 3" });
    const defect = on(page, "text", { hasText: "d=1, C²" });
    const ends = () => on(page, ".end-knot").evaluateAll((els) => els.map((e) => e.getAttribute("aria-label")));
    // The panel under the axis names the breakpoint 2 from the start; its defect only at the step that tells it.
    const breakpointRow = () => readText(on(page, ".meaning dd").nth(3));
    expect(await rule.isVisible()).toBe(false);
    expect(await ends()).toEqual([]);
    expect(await breakpointRow()).toBe("2");
    await press(page, "ArrowRight");
    await expect.poll(() => rule.isVisible()).toBe(true);
    expect(await ends()).toEqual([]);
    expect(await breakpointRow()).toBe("2");
    await press(page, "ArrowRight");
    await expect.poll(ends).toEqual(["knot 0, multiplicity 3", "knot 4, multiplicity 3"]);
    expect(await defect.isVisible()).toBe(false);
    expect(await breakpointRow()).toBe("2");
    await press(page, "ArrowRight");
    await expect.poll(() => defect.isVisible()).toBe(true);
    expect(await breakpointRow()).toBe("2: defect 1, so C^{2}");
    // The marks follow the state: degree 2 on [0, 3], its ends twice each, defect 2 at 1.
    await on(page, ".knot-degree").fill("2");
    await on(page, ".knot-text").fill("0 0 1 1 3 3");
    await expect.poll(ends).toEqual(["knot 0, multiplicity 2", "knot 3, multiplicity 2"]);
    expect(await on(page, "text", { hasText: "at most D = 2" }).isVisible()).toBe(true);
    expect(await on(page, "text", { hasText: "d=2, C⁰" }).isVisible()).toBe(true);
    expect(errors).toEqual([]);
  });

  it("shows the checker's verdict on the lecture's printed example D", async () => {
    const { page } = await open(url("Knot Vector", "/4"));
    await on(page, ".knot-example", { hasText: "D (as printed)" }).click();
    await expect.poll(() => on(page, ".knot-message").innerText()).toMatch(/^The last knot \(4\) occurs twice/);
    expect(await on(page, ".examples-table").innerText()).toMatch(/D\s+\[0,0,0,1,2,2,3,4,4\]\s+9\s+not a knot vector/);
    // The correction under the table gives the checker's reason, in the lecture's terms.
    const why = checkKnots(D_AS_PRINTED.knots, D_AS_PRINTED.degree)[0]!.message;
    expect(await on(page, ".correction").innerText()).toBe(
      "Correction: the lecture prints D as “degree 3 and length 10”. It has 9 entries, and " +
        `${why.charAt(0).toLowerCase()}${why.slice(1)} It breaks the second rule.`,
    );
    await on(page, ".knot-example", { hasText: /^B$/ }).click();
    await expect.poll(() => figureLabel(page)).toBe(axisLabel(B.knots, B.degree));
    // The example on the axis is the marked row of the table.
    expect(await on(page, ".examples-table tr.shown").innerText()).toMatch(/^B\s+\[0,0,0,1,2,2,4,4,4\]\s+9/);
    await on(page, ".knot-text").fill("0 0 0 3 4 4 4");
    await expect.poll(() => on(page, ".examples-table tr.shown").count()).toBe(0);
  });

  it("reads the knot vector on the axis in words, and gives that place to the lecture's table at the end", async () => {
    const { page, errors } = await open(url("Knot Vector", "/3"));
    await on(page, ".knot-example", { hasText: /^B$/ }).click();
    await expect
      .poll(() => readText(on(page, ".meaning dd").nth(3)))
      .toBe("1: defect 1, so C^{2}; 2: defect 2, so C^{1}");
    expect(await on(page, ".examples-table").isVisible()).toBe(false);
    await press(page, "ArrowRight");
    await expect.poll(() => on(page, ".examples-table").isVisible()).toBe(true);
    expect(await on(page, ".meaning").isVisible()).toBe(false);
    expect(await on(page, ".examples-table tbody tr").count()).toBe(5);
    // The table and the correction fit above the step controls.
    const table = (await on(page, ".correction").boundingBox())!;
    const controls = (await on(page, ".step-controls").boundingBox())!;
    expect(table.y + table.height).toBeLessThanOrEqual(controls.y);
    await press(page, "ArrowLeft");
    await expect.poll(() => on(page, ".meaning").isVisible()).toBe(true);
    expect(errors).toEqual([]);
  });

  it("refuses a knot vector in a link with a message, and shows the lecture's own", async () => {
    const { page } = await open(url("Knot Vector", "/0?knots=0,0,1,1&degree=3"));
    expect(await toast(page)).toMatch(/^The knot vector in this link was refused: The first knot \(0\) occurs twice/);
    expect(await figureLabel(page)).toBe(axisLabel(O.knots, O.degree));
    expect(await on(page, ".knot-text").inputValue()).toBe("[0, 0, 0, 2, 4, 4, 4]");
  });
});

describe("Interpretation: A Small Example", () => {
  const count = countDimension(SMALL.knots, SMALL.degree);
  const [value, slope] = count.junctions[0]!.relations as [Relation, Relation];
  /** The caption under the relations, as readText gives it, computed from the control values. */
  function caption(values: readonly number[]): string {
    const s: Spline = { degree: SMALL.degree, knots: SMALL.knots, points: values.map((v) => [v]) };
    const [a, b] = polynomialPieces(s).map((p) => p.coefficients.map((c) => c[0]!)) as [number[], number[]];
    const n = (x: number) => fixed(x, 3);
    const lhs = (r: Relation, x: number[]) => r.coefficients.reduce((acc, c, j) => acc + c * x[j]!, 0);
    return (
      `Now a = (${a.map(n).join(", ")}) and b = (${b.map(n).join(", ")}): a_1 + 2a_2 = b_1 + 2b_2 reads ` +
      `${n(lhs(slope, a))} = ${n(lhs(slope, b))}, and a_0 + a_1 + a_2 = b_0 + b_1 + b_2 reads ` +
      `${n(lhs(value, a))} = ${n(lhs(value, b))}.`
    );
  }
  const live = (page: Page) => readText(on(page, ".caption.live"));

  it("typesets the two relations and shows a dragged member of V meeting both", async () => {
    const { page, errors } = await open(url("Interpretation: A Small Example", "/4"));
    const annotations = await on(page, ".relations annotation").allTextContents();
    expect(annotations).toEqual([
      "p_1'(1) = p_2'(1)",
      "a_1 + 2a_2 = b_1 + 2b_2",
      "p_1(1) = p_2(1)",
      "a_0 + a_1 + a_2 = b_0 + b_1 + b_2",
    ]);
    expect(await readText(on(page, ".count-sum"))).toBe(
      "So there are 6 variables and 2 relations between them: the dimension of V is 6 − 2 = 4.",
    );
    expect(await live(page)).toBe(caption(SMALL_VALUES));
    await drag(page, '[aria-roledescription="draggable point"]', 2, 0, 60);
    await expect.poll(() => linked(page).get("v")).not.toBeNull();
    const values = linked(page)
      .get("v")!
      .split(",")
      .map((x) => readNumber(x)!);
    // Only the third value moved, and down.
    expect(values).toHaveLength(4);
    expect(values[2]).toBeLessThan(SMALL_VALUES[2]!);
    expect(values.filter((_, i) => i !== 2)).toEqual(SMALL_VALUES.filter((_, i) => i !== 2));
    expect(await live(page)).toBe(caption(values));
    // Both relations read the same number on each side.
    for (const [, l, r] of (await live(page)).matchAll(/reads (-?\d+\.\d+) = (-?\d+\.\d+)/g)) expect(l).toBe(r);
    expect(errors).toEqual([]);
  });

  it("gives nothing away before its step: the relations, then the count, each at its own step", async () => {
    const { page, errors } = await open(url("Interpretation: A Small Example", "/1"));
    const s: Spline = { degree: SMALL.degree, knots: SMALL.knots, points: SMALL_VALUES.map((v) => [v]) };
    const [a, b] = polynomialPieces(s).map((p) => p.coefficients.map((c) => fixed(c[0]!, 3))) as [string[], string[]];
    const figureCaption = () => readText(on(page, ".column-figure .caption:not(.live)"));
    // Six unknowns: the coefficients, and no relation yet.
    expect(await live(page)).toBe(`Now a = (${a.join(", ")}) and b = (${b.join(", ")}).`);
    expect(await figureCaption()).toBe("A member of V: drag its control values up and down.");
    // Relation (i): the slopes, read with the coefficients; not yet the values.
    await press(page, "ArrowRight");
    await expect.poll(() => live(page)).toMatch(/a_1 \+ 2a_2 = b_1 \+ 2b_2 reads (\S+) = \1\.$/);
    expect(await live(page)).not.toMatch(/a_0/);
    // Relation (ii): both; the count only at the last step.
    await press(page, "ArrowRight");
    await expect.poll(() => live(page)).toBe(caption(SMALL_VALUES));
    expect(await figureCaption()).not.toMatch(/\d/);
    await press(page, "ArrowRight");
    await expect.poll(() => figureCaption()).toMatch(/^A member of V: drag its 4 free parameters/);
    expect(errors).toEqual([]);
  });

  it("names the two pieces p₁ and p₂ on the figure, as the text writes them", async () => {
    const { page } = await open(url("Interpretation: A Small Example", "/0"));
    expect(await on(page, "text.piece-name").allTextContents()).toEqual(["p₁", "p₂"]);
    // Each name stands over its own piece: p₁ over [0, 1], p₂ over [1, 2].
    const [x1, x2] = await on(page, "text.piece-name").evaluateAll((els) =>
      els.map((e) => e.getBoundingClientRect().x + e.getBoundingClientRect().width / 2),
    );
    const axis = (await on(page, ".column-figure .axis-x").boundingBox())!;
    expect(x1!).toBeLessThan(axis.x + axis.width / 2);
    expect(x2!).toBeGreaterThan(axis.x + axis.width / 2);
  });

  it("opens the control values of a link, and refuses one out of range, keeping the lecture's", async () => {
    const { page, errors } = await open(url("Interpretation: A Small Example", "/4?v=1,2,0.5,1"));
    expect(await live(page)).toBe(caption([1, 2, 0.5, 1]));
    const named = await on(page, '[aria-roledescription="draggable point"]').evaluateAll((els) =>
      els.map((e) => e.getAttribute("aria-label")),
    );
    expect(named).toEqual([
      "control value 1 at ξ₁ = 0: 1.00",
      "control value 2 at ξ₂ = 1/2: 2.00",
      "control value 3 at ξ₃ = 3/2: 0.50",
      "control value 4 at ξ₄ = 2: 1.00",
    ]);
    expect(errors).toEqual([]);
    const refused = await open(url("Interpretation: A Small Example", "/4?v=1,2,9,1"));
    expect(await toast(refused.page)).toBe(
      'The control values in this link ("1,2,9,1") must hold numbers between -0.5 and 3; 9 is not. ' +
        "The slide shows the lecture's example instead.",
    );
    expect(await live(refused.page)).toBe(caption(SMALL_VALUES));
  });
});

describe("Pictorially, a larger example", () => {
  const title = "Pictorially, a larger example";
  const samples = Array.from({ length: 161 }, (_, i) => (4 * i) / 160);
  const base: Spline = { degree: O.degree, knots: O.knots, points: O_VALUES.map((v) => [v]) };
  const chain = (ts: readonly number[]) =>
    ts.reduce<Spline[]>((all, t) => [...all, insertKnot(all[all.length - 1]!, t).spline], [base]);
  /** The table's rows, cell by cell. */
  const rows = async (page: Page) =>
    (await on(page, ".insert-table tbody tr").allInnerTexts()).map((r) => r.split("\t").map((c) => c.trim()));
  /** The rows the table must show for the chain O, O + ts[0], ...: names, knots, lengths, dimensions. */
  const expected = (ts: readonly number[], names: readonly string[]) =>
    chain(ts).map((s, i) => [
      names[i] ?? "",
      i === 0 ? "" : `+ ${formatFraction(ts[i - 1]!)}`,
      `[${s.knots.map(formatFraction).join(",")}]`,
      String(s.knots.length),
      String(dimension(s.knots, s.degree)),
    ]);
  /** What the function figure says, with the kernel's verdict on the function after the insertions. */
  const label = (ts: readonly number[]) => {
    const last = chain(ts)[ts.length]!;
    const before = evaluateMany(base, samples);
    const gap = Math.max(...evaluateMany(last, samples).map((v, i) => Math.abs(v - before[i]!)));
    return (
      `A cubic spline function after ${ts.length} insertion${ts.length === 1 ? "" : "s"}: knot vector ` +
      `[${last.knots.map(formatFraction).join(", ")}], ${last.points.length} control values; ` +
      `compared with the first at 161 points it is ${agreement(gap)}.`
    );
  };
  const clickAxisAt = async (page: Page, t: number) => {
    const box = (await on(page, ".knot-axis-hit").boundingBox())!;
    await page.mouse.click(box.x + (box.width * t) / 4, box.y + box.height / 2);
  };

  it("adds one dimension per knot inserted, by the lecture or a click on the axis; the function stays", async () => {
    const { page, errors } = await open(url(title, "/0"));
    expect(await rows(page)).toEqual(expected([], ["O"]));
    await press(page, "ArrowRight");
    await expect.poll(() => rows(page)).toEqual(expected([2], ["O", "A"]));
    await press(page, "ArrowRight");
    await expect.poll(() => rows(page)).toEqual(expected([2, 1], ["O", "A", "B"]));
    expect(await figureLabel(page)).toBe(label([2, 1]));
    // A click at 3 continues from B: the reader's chain is what was on screen, plus 3.
    await clickAxisAt(page, 3);
    await expect.poll(() => rows(page)).toEqual(expected([2, 1, 3], ["O", "A", "B"]));
    expect((await rows(page)).map((c) => c[4])).toEqual(["5", "6", "7", "8"]);
    expect(await figureLabel(page)).toBe(label([2, 1, 3]));
    await expect.poll(() => decodeURIComponent(page.url())).toMatch(/#\/10\/2\?ins=2,1,3$/);
    // The end of the domain is already there D times: the kernel refuses, in words, beside the axis.
    await clickAxisAt(page, 0.005);
    const last = chain([2, 1, 3])[3]!;
    await expect.poll(() => on(page, ".knot-message").innerText()).toBe(checkInsertion(last, 0)[0]!.message);
    expect(await on(page, ".knot-message").innerText()).toBe(
      "0 is an end of the domain and occurs 3 times, the most a degree-3 knot vector allows; " +
        "it cannot be inserted again.",
    );
    expect(await rows(page)).toEqual(expected([2, 1, 3], ["O", "A", "B"]));
    // The steps no longer change the reader's chain, back or forth.
    await press(page, "ArrowLeft");
    await press(page, "ArrowLeft");
    await expect.poll(() => onScreen(page)).toMatchObject({ step: 0 });
    expect(await rows(page)).toEqual(expected([2, 1, 3], ["O", "A", "B"]));
    await stepTo(page, 3);
    expect(await rows(page)).toEqual(expected([2, 1, 3], ["O", "A", "B"]));
    // Reset: the lecture's chain again, at this step.
    await on(page, ".slide-reset").click();
    await expect.poll(() => rows(page)).toEqual(expected([2, 1], ["O", "A", "B"]));
    await expect.poll(() => page.url()).toMatch(/#\/10\/3$/);
    expect(errors).toEqual([]);
  });

  it("draws the first graph as a band that the graph after each insertion stays inside", async () => {
    const { page, errors } = await open(url(title, "/2"));
    const band = on(page, "path.ghost-graph");
    // The band and the graph are the same curve: every point of the graph lies within the band's box.
    const [b, g] = await Promise.all([band.boundingBox(), on(page, "path.piece").first().boundingBox()]);
    expect(b!.x).toBeLessThanOrEqual(g!.x + 0.5);
    expect(b!.y).toBeLessThanOrEqual(g!.y + 0.5);
    expect(await band.getAttribute("d")).toBe(await on(page, "mask path.ghost-inside").getAttribute("d"));
    expect(errors).toEqual([]);
  });

  it("inserts a knot typed as a fraction, and refuses one the kernel cannot insert beside the field", async () => {
    const { page, errors } = await open(url(title, "/0"));
    const field = page.getByLabel("insert the knot");
    await field.fill("1/3");
    await on(page, "button", { hasText: "Insert" }).click();
    await expect.poll(() => rows(page)).toEqual(expected([1 / 3], ["O"]));
    await expect.poll(() => decodeURIComponent(page.url())).toMatch(/\?ins=1\/3$/);
    await field.fill("4");
    await on(page, "button", { hasText: "Insert" }).click();
    const problem = checkInsertion(chain([1 / 3])[1]!, 4)[0]!.message;
    await expect.poll(() => on(page, ".insert-message").innerText()).toBe(problem);
    expect(await field.getAttribute("aria-invalid")).toBe("true");
    expect(await rows(page)).toEqual(expected([1 / 3], ["O"]));
    // Stepping does not put the lecture's 2 and 1 into the reader's chain.
    await press(page, "ArrowRight");
    await press(page, "ArrowRight");
    await expect.poll(() => onScreen(page)).toMatchObject({ step: 2 });
    expect(await rows(page)).toEqual(expected([1 / 3], ["O"]));
    expect(errors).toEqual([]);
  });

  it("opens the inserted knots of a link, and refuses knots that cannot be inserted in turn", async () => {
    const { page, errors } = await open(url(title, "/1?ins=3,1/2"));
    expect(await rows(page)).toEqual(expected([3, 1 / 2], ["O"]));
    expect(await figureLabel(page)).toBe(label([3, 1 / 2]));
    expect(await on(page, ".caption", { hasText: "your insertions" }).innerText()).toBe(
      "These are your insertions into O, 2 of at most 12; the steps leave them as they are. " +
        "Reset brings back the lecture's: 2, then 1.",
    );
    expect(errors).toEqual([]);
    // 2 is in O once; inserted twice it is there 3 times, and a third time is refused.
    const refused = await open(url(title, "/2?ins=2,2,2"));
    const third = checkInsertion(chain([2, 2])[2]!, 2)[0]!.message;
    expect(await toast(refused.page)).toBe(
      `The inserted knots in this link ("2,2,2") cannot be inserted into O one after another: ${third} ` +
        "The slide shows the lecture's example instead.",
    );
    expect(await rows(refused.page)).toEqual(expected([2, 1], ["O", "A", "B"]));
  });

  it("keeps at most 12 insertions: a longer link is refused, and a 13th click is refused in words", async () => {
    const twelve = [0.25, 0.5, 0.75, 1, 1.25, 1.5, 1.75, 2.25, 2.5, 2.75, 3, 3.25];
    const { page } = await open(url(title, `/3?ins=${twelve.join(",")}`));
    expect(await rows(page)).toEqual(expected(twelve, ["O"]));
    // Thirteen rows scroll inside their box, the latest in view, and the text stays above the step controls.
    const box = (await on(page, ".insert-table-box").boundingBox())!;
    const latest = (await on(page, ".insert-table tbody tr").last().boundingBox())!;
    expect(latest.y).toBeGreaterThanOrEqual(box.y - 1);
    expect(latest.y + latest.height).toBeLessThanOrEqual(box.y + box.height + 1);
    const controls = (await on(page, ".step-controls").boundingBox())!;
    const lastText = (await on(page, ".column-text p").last().boundingBox())!;
    expect(lastText.y + lastText.height).toBeLessThanOrEqual(controls.y);
    // The reader's chain stands where the introduction, which asked for it, was.
    expect(await on(page, ".column-text > p").first().isVisible()).toBe(false);
    await clickAxisAt(page, 3.5);
    await expect
      .poll(() => on(page, ".knot-message").innerText())
      .toBe("At most 12 knots can be inserted here; Reset starts again from O.");
    expect(await rows(page)).toEqual(expected(twelve, ["O"]));
    const long = await open(url(title, `/3?ins=${[...twelve, 3.5].join(",")}`));
    expect(await toast(long.page)).toMatch(
      new RegExp(
        String.raw`^The inserted knots in this link \(".*"\) has too many entries \(13\); at most 12 are allowed\. ` +
          "The slide shows the lecture's example instead.$",
      ),
    );
    expect(await rows(long.page)).toEqual(expected([2, 1], ["O", "A", "B"]));
  });
});

describe("Interpretation: More Examples", () => {
  const title = "Interpretation: More Examples";
  it("gives the spaces S, O, A, B with dimensions 4, 5, 6, 7, and reads a knot vector the reader types", async () => {
    const { page, errors } = await open(url(title, "/5"));
    const rows = (await on(page, ".more-examples tbody tr").allInnerTexts()).map((r) => r.split("\t"));
    expect(rows.map((r) => r[3])).toEqual(["4", "5", "6", "7"]);
    expect(rows[0]![2]).toBe("the space of all cubic polynomial functions on [0, 1]");
    expect(rows[3]![2]).toBe(
      "the space of all piece-wise polynomial functions of degree 3 on [0, 4] with (i) defect 1 at 1 " +
        "and (ii) defect 2 at 2",
    );
    expect(await on(page, ".count-sum annotation").textContent()).toBe("V(O) \\subset V(A) \\subset V(B)");
    expect(await on(page, ".chain").innerText()).toBe(
      "A is O with the knot 2 added, B is A with 1 added: adding knots only adds freedom, each space lies " +
        "inside the next, and the dimensions grow 5, 6, 7.",
    );
    await on(page, ".knot-degree").fill("3");
    await on(page, ".knot-text").fill("0 0 0 1 1 1");
    await expect
      .poll(() => on(page, ".your-answer").innerText())
      .toBe(
        "V([0,0,0,1,1,1]) is the space of all cubic polynomial functions on [0, 1]; its dimension is 6 − 3 + 1 = 4.",
      );
    await expect.poll(() => decodeURIComponent(page.url())).toMatch(/\?knots=0,0,0,1,1,1&degree=3$/);
    await on(page, ".knot-text").fill("0 0 0 1 1");
    await expect.poll(() => on(page, ".knot-message").innerText()).toMatch(/^The last knot \(1\) occurs twice/);
    expect(await on(page, ".your-answer").innerText()).toMatch(/^V\(\[0,0,0,1,1,1\]\)/);
    expect(errors).toEqual([]);
  });

  it("shows the four knot vectors from the start, one space per step, then the chain O ⊂ A ⊂ B", async () => {
    const { page } = await open(url(title, "/0"));
    const cells = (n: number) => on(page, `.more-examples tbody td:nth-child(${n})`);
    const visible = async (n: number) => Promise.all((await cells(n).all()).map((c) => c.isVisible()));
    // Step 0 is not an empty frame: the knot vectors are there, what they are is not yet.
    expect(await cells(2).allInnerTexts()).toEqual(["[000111]", "[0002444]", "[00022444]", "[000122444]"]);
    expect(await visible(3)).toEqual([false, false, false, false]);
    await stepTo(page, 2);
    await expect.poll(() => visible(3)).toEqual([true, true, false, false]);
    expect(await visible(4)).toEqual([true, true, false, false]);
    expect(await on(page, ".chain").isVisible()).toBe(false);
    await stepTo(page, 5);
    await expect.poll(() => on(page, ".chain").isVisible()).toBe(true);
    expect(await visible(3)).toEqual([true, true, true, true]);
    expect(await on(page, ".chain-row text.added").allTextContents()).toEqual(["+2", "+1"]);
    // The chain and the reader's own vector fit above the step controls.
    const controls = (await on(page, ".step-controls").boundingBox())!;
    for (const what of [".column-text svg.figure", ".your-answer"]) {
      const box = (await on(page, what).boundingBox())!;
      expect(box.y + box.height, what).toBeLessThanOrEqual(controls.y);
    }
  });

  it("opens the knot vector of a link, and refuses a broken one, keeping the slide's own", async () => {
    const { page, errors } = await open(url(title, "/1?knots=0,0,1/2,1,1&degree=2"));
    expect(await on(page, ".your-answer").innerText()).toBe(
      "V([0,0,1/2,1,1]) is the space of all piece-wise polynomial functions of degree 2 on [0, 1] with defect 1 " +
        "at 1/2; its dimension is 5 − 2 + 1 = 4.",
    );
    expect(await on(page, ".knot-text").inputValue()).toBe("[0, 0, 1/2, 1, 1]");
    expect(errors).toEqual([]);
    const broken = [0, 0, 1, 1, 1, 2, 2];
    const refused = await open(url(title, `/1?knots=${broken.join(",")}&degree=2`));
    expect(await toast(refused.page)).toBe(
      `The knot vector in this link was refused: ${checkKnots(broken, 2)
        .map((p) => p.message)
        .join(" ")} The slide shows the lecture's example instead.`,
    );
    expect(await on(refused.page, ".your-answer").innerText()).toBe(
      "V([0,0,1,1,2,3,3]) is the space of all piece-wise polynomial functions of degree 2 on [0, 3] with (i) " +
        "defect 2 at 1 and (ii) defect 1 at 2; its dimension is 7 − 2 + 1 = 6.",
    );
  });
});
