/**
 * What was seen trying the deck as a student and as a lecturer (issue 10): a refusal that stays
 * after a valid state, contents that stay open after the address changed, text selected by a
 * drag, a swipe that takes the browser back, a field whose place the text does not say, and a
 * refusal far from the field that caused it.
 */
import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { formatFraction } from "../../src/figures/fraction.js";
import { checkInsertion, dimension, insertKnot, type Spline } from "../../src/kernel/index.js";
import { A, B, O, O_VALUES, VALID_EXAMPLES, functionSpline } from "../../src/lecture/index.js";
import { slides } from "../../src/slides/index.js";
import { deckUrl, inChromium, on, onScreen, SHOTS, url, useBrowser } from "./harness.js";

const { open } = useBrowser();

const toast = (page: Page) => page.locator(".toast");
const contentsOpen = (page: Page) => page.locator(".contents-dialog").evaluate((d) => (d as HTMLDialogElement).open);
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
/** The knot vector as the knot field writes it. */
const written = (k: { knots: readonly number[] }) => `[${k.knots.map(formatFraction).join(", ")}]`;

describe("the error toast", () => {
  it("clears once a valid state follows: a refused link, then a good knot vector typed", async () => {
    const { page, errors } = await open(url("Knot Vector", "/0?knots=0,0,1,1&degree=3"));
    await expect.poll(() => toast(page).innerText()).toMatch(/^The knot vector in this link was refused/);
    // A bad one typed: refused beside the field; the toast still says what the link did.
    const field = on(page, ".knot-text");
    await field.fill("0 0 1 1");
    await expect.poll(() => on(page, ".knot-message").innerText()).not.toBe("");
    expect(await toast(page).isVisible()).toBe(true);
    // A good one: the field's refusal and the toast are both gone.
    await field.fill(written(B));
    await on(page, ".knot-degree").fill(String(B.degree));
    await expect.poll(() => toast(page).isVisible()).toBe(false);
    expect(await on(page, ".knot-message").innerText()).toBe("");
    expect(errors).toEqual([]);
  });

  it("stays while the reader steps through the slide it is about, and clears on another slide", async () => {
    const { page } = await open(url("Knot Vector", "/0?knots=0,0,1,1&degree=3"));
    await expect.poll(() => toast(page).isVisible()).toBe(true);
    await press(page, "ArrowRight");
    await expect.poll(() => onScreen(page)).toMatchObject({ step: 1 });
    expect(await toast(page).innerText()).toMatch(/^The knot vector in this link was refused/);
    await press(page, "End");
    await expect.poll(() => onScreen(page)).toMatchObject({ slide: slides.length });
    expect(await toast(page).isVisible()).toBe(false);
  });
});

describe("the contents", () => {
  it("close when the address changes: a link followed, Back, and an address the deck refuses", async () => {
    const { page, errors } = await open(deckUrl("index.html#/3"));
    await press(page, "ArrowRight");
    await expect.poll(() => page.url()).toMatch(/#\/3\/1$/);
    await press(page, "o");
    await expect.poll(() => contentsOpen(page)).toBe(true);
    await page.evaluate(() => (location.hash = "#/5"));
    await expect.poll(() => contentsOpen(page)).toBe(false);
    expect(await onScreen(page)).toMatchObject({ slide: 5, step: 0 });

    await press(page, "o");
    await expect.poll(() => contentsOpen(page)).toBe(true);
    await page.goBack();
    await expect.poll(() => contentsOpen(page)).toBe(false);
    expect(await onScreen(page)).toMatchObject({ slide: 3, step: 1 });

    await press(page, "o");
    await expect.poll(() => contentsOpen(page)).toBe(true);
    await page.evaluate(() => (location.hash = "#/99"));
    await expect.poll(() => contentsOpen(page)).toBe(false);
    expect(await toast(page).innerText()).toMatch(/There is no slide 99/);
    expect(await onScreen(page)).toMatchObject({ slide: 3, step: 1 });
    expect(errors).toEqual([]);
  });
});

describe("dragging", () => {
  /** The text selected in the page now. */
  const selected = (page: Page) => page.evaluate(() => getSelection()?.toString() ?? "");

  it("never selects text: not while a point is dragged across the text, nor from a figure's background", async () => {
    const { page, errors } = await open(url("Pictorially", "/4"));
    const text = (await on(page, ".column-text").boundingBox())!;
    const handle = (await on(page, ".handle").first().boundingBox())!;
    await page.mouse.move(handle.x + handle.width / 2, handle.y + handle.height / 2);
    await page.mouse.down();
    // Out of the figure and across the text column, as a hand overshooting would.
    await page.mouse.move(text.x + 20, text.y + 40, { steps: 12 });
    expect(await page.evaluate(() => getComputedStyle(document.body).userSelect)).toBe("none");
    expect(await selected(page)).toBe("");
    await page.mouse.up();
    expect(await selected(page)).toBe("");
    // After the drag the text can be selected again.
    expect(await page.evaluate(() => getComputedStyle(document.body).userSelect)).not.toBe("none");

    // A press on the figure's empty background, dragged across the text.
    const svg = (await on(page, ".column-figure svg.figure").first().boundingBox())!;
    await page.mouse.move(svg.x + svg.width - 4, svg.y + 4);
    await page.mouse.down();
    await page.mouse.move(text.x + 20, text.y + text.height / 2, { steps: 12 });
    await page.mouse.up();
    expect(await selected(page)).toBe("");
    expect(errors).toEqual([]);
  });
});

describe("on a phone", () => {
  it.skipIf(!inChromium())("a sideways swipe turns the slide and never takes the browser back a page", async () => {
    const { page, errors } = await open(deckUrl("index.html#/5"), {
      viewport: { width: 390, height: 844 },
      hasTouch: true,
      isMobile: true,
    });
    // Nothing overscrolls into the browser's back and forward gestures: not the page, not the stage.
    const overscroll = await page.evaluate(() =>
      [document.documentElement, document.body, document.querySelector(".viewport")!].map(
        (el) => getComputedStyle(el).overscrollBehaviorX,
      ),
    );
    expect(overscroll).toEqual(["none", "none", "none"]);
    // A real swipe from left to right, as the finger makes it: the previous slide, on this page.
    const cdp = await page.context().newCDPSession(page);
    const at = (x: number) => [{ x, y: 700 }];
    await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: at(40) });
    for (const x of [100, 160, 220, 280, 340]) {
      await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: at(x) });
    }
    await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
    await expect.poll(() => onScreen(page)).toMatchObject({ slide: 4 });
    await expect.poll(() => page.url()).toMatch(/\/index\.html#\/4\/\d+$/);
    expect(errors).toEqual([]);
  });
});

describe("Free Dimensions", () => {
  for (const size of [
    { name: "desktop", viewport: { width: 1280, height: 764 } },
    { name: "phone", viewport: { width: 390, height: 844 } },
  ]) {
    it(`says where the knot vector is changed, and it is there (${size.name})`, async () => {
      const { page } = await open(url("Free Dimensions", "/3"), { viewport: size.viewport });
      const caption = on(page, ".caption", { hasText: "knot vector in the field" });
      const names = VALID_EXAMPLES.map((e) => e.name);
      expect(await caption.innerText()).toContain(
        `Type another knot vector in the field above the figure, or choose ` +
          `${names.slice(0, -1).join(", ")} or ${names[names.length - 1]} there, and the count replays.`,
      );
      expect(await on(page, ".knot-example").allInnerTexts()).toEqual(names);
      const field = (await on(page, ".knot-editor").boundingBox())!;
      const figure = (await on(page, ".column-figure svg.figure").first().boundingBox())!;
      expect(field.y + field.height).toBeLessThanOrEqual(figure.y + 1);
      expect(field.x).toBeLessThan(figure.x + figure.width);
      expect(field.x + field.width).toBeGreaterThan(figure.x);
      await page.screenshot({ path: `${SHOTS}/free-dimensions-field-${size.name}.png` });
    });
  }
});

describe("Pictorially, a larger example: the reader's insertions", () => {
  const title = "Pictorially, a larger example";
  const base: Spline = functionSpline(O, O_VALUES);
  const chain = (ts: readonly number[]) =>
    ts.reduce<Spline[]>((all, t) => [...all, insertKnot(all[all.length - 1]!, t).spline], [base]);
  const named = (knots: readonly number[]) =>
    [O, A, B].find((k) => k.knots.length === knots.length && k.knots.every((x, i) => x === knots[i]))?.name ?? "";
  /** The table the kernel says the chain O, O + ts[0], ... makes: each row named when it is O, A or B. */
  const expected = (ts: readonly number[]) =>
    chain(ts).map((s, i) => [
      named(s.knots),
      i === 0 ? "" : `+ ${formatFraction(ts[i - 1]!)}`,
      `[${s.knots.map(formatFraction).join(",")}]`,
      String(s.knots.length),
      String(dimension(s.knots, s.degree)),
    ]);
  const rows = async (page: Page) =>
    (await on(page, ".insert-table tbody tr").allInnerTexts()).map((r) => r.split("\t").map((c) => c.trim()));
  const typeInsert = async (page: Page, t: string) => {
    await page.getByLabel("insert the knot").fill(t);
    await on(page, "button", { hasText: "Insert" }).click();
  };

  it("shows a typed knot's refusal right under its field, and a click's under the axis", async () => {
    const { page, errors } = await open(url(title, "/1"));
    await typeInsert(page, "0");
    const problem = checkInsertion(chain([2])[1]!, 0)[0]!.message;
    const said = on(page, ".insert-message");
    await expect.poll(() => said.innerText()).toBe(problem);
    expect(await on(page, ".column-figure .knot-message").innerText()).toBe("");
    const input = (await page.getByLabel("insert the knot").boundingBox())!;
    const box = (await said.boundingBox())!;
    // Under the field, on the next line, starting where the field's line starts.
    expect(box.y).toBeGreaterThanOrEqual(input.y + input.height - 1);
    expect(box.y - (input.y + input.height)).toBeLessThan(24);
    const form = (await on(page, ".insert-field").boundingBox())!;
    expect(Math.abs(box.x - form.x)).toBeLessThan(2);
    await page.screenshot({ path: `${SHOTS}/larger-example-insert-refused.png` });
    // A knot inserted by a click: the field's refusal is old news and goes.
    const axis = (await on(page, ".knot-axis-hit").boundingBox())!;
    await page.mouse.click(axis.x + (axis.width * 3) / 4, axis.y + axis.height / 2);
    await expect.poll(() => rows(page)).toEqual(expected([2, 3]));
    expect(await said.innerText()).toBe("");
    expect(await page.getByLabel("insert the knot").getAttribute("aria-invalid")).toBe("false");
    // Reset: the lecture's chain, and no refusal left from before.
    await typeInsert(page, "4");
    await expect.poll(() => said.innerText()).not.toBe("");
    await on(page, ".slide-reset").click();
    await expect.poll(() => rows(page)).toEqual(expected([2]));
    expect(await said.innerText()).toBe("");
    expect(errors).toEqual([]);
  });

  it("after the reader's own insertion, the steps never mix the lecture's rows into the reader's chain", async () => {
    const { page, errors } = await open(url(title, "/0"));
    // 1, then 2: the reader reaches B's knot vector by another road; the kernel's table says so.
    await typeInsert(page, "1");
    await expect.poll(() => rows(page)).toEqual(expected([1]));
    await typeInsert(page, "2");
    await expect.poll(() => rows(page)).toEqual(expected([1, 2]));
    expect((await rows(page)).map((r) => r[0])).toEqual(["O", "", "B"]);
    for (const k of [1, 2, 3, 1, 0]) {
      await stepTo(page, k);
      expect(await rows(page), `step ${k}`).toEqual(expected([1, 2]));
    }
    // From a step of the lecture: the chain the reader builds on is the one on screen, and then theirs.
    const other = await open(url(title, "/1"));
    await typeInsert(other.page, "3");
    await expect.poll(() => rows(other.page)).toEqual(expected([2, 3]));
    for (const k of [2, 3, 0]) {
      await stepTo(other.page, k);
      expect(await rows(other.page), `step ${k}`).toEqual(expected([2, 3]));
    }
    expect(errors).toEqual([]);
    expect(other.errors).toEqual([]);
  });
});
