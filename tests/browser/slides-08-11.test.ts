import { describe, expect, it } from "vitest";
import { deckUrl, drag, on, onScreen, readText, SHOTS, SLIDE, useBrowser } from "./harness.js";

const KV = SLIDE["Knot Vector"];
const { open } = useBrowser();

describe("the knot-vector editor", () => {
  it("refuses bad input with a message in plain words and keeps the last valid figure", async () => {
    const { page, errors } = await open(deckUrl(`index.html#/${KV}/3`));
    const figure = page.locator("section.slide:not([hidden]) .column-figure svg.figure");
    const before = await figure.getAttribute("aria-label");
    expect(before).toMatch(/\[0, 0, 0, 2, 4, 4, 4\], degree 3, length 7: .* 5 control points/);
    const text = page.locator("section.slide:not([hidden]) .knot-text");
    await text.fill("0 0 0 2 4 4");
    const message = page.locator("section.slide:not([hidden]) .knot-message");
    expect(await message.innerText()).toBe(
      "The last knot (4) occurs twice; a degree-3 knot vector ends with it exactly 3 times. The figures still show [0, 0, 0, 2, 4, 4, 4], degree 3.",
    );
    expect(await text.getAttribute("aria-invalid")).toBe("true");
    expect(await figure.getAttribute("aria-label")).toBe(before);
    await text.fill("0 0 0 two 4 4 4");
    expect(await message.innerText()).toMatch(/^Entry 4 \("two"\) is not a number\./);
    await text.fill("[0,0,0,3,1,4,4,4]");
    expect(await message.innerText()).toMatch(/Knot 5 \(1\) is smaller than knot 4 \(3\); knots must never decrease\./);
    expect(await figure.getAttribute("aria-label")).toBe(before);
    await page.screenshot({ path: `${SHOTS}/knot-editor-refused.png` });
    // Keys typed into the field do not drive the deck.
    await text.press("ArrowLeft");
    await text.press("n");
    expect(await onScreen(page)).toMatchObject({ slide: KV, step: 3 });
    // A valid vector redraws, and the link carries it.
    await text.fill("0, 0, 0, 1, 2, 2, 4, 4, 4");
    expect(await message.innerText()).toBe("");
    expect(await figure.getAttribute("aria-label")).toMatch(/length 9: .* 7 control points/);
    expect(await page.locator("section.slide:not([hidden]) .meaning").innerText()).toMatch(
      /m − D \+ 1 = 9 − 3 \+ 1 = 7/,
    );
    await expect
      .poll(() => decodeURIComponent(page.url()))
      .toMatch(new RegExp(`#/${KV}/3\\?knots=0,0,0,1,2,2,4,4,4&degree=3$`));
    await page.reload();
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    expect(
      await page.locator("section.slide:not([hidden]) .column-figure svg.figure").getAttribute("aria-label"),
    ).toMatch(/length 9/);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("shows the checker's verdict on the lecture's printed example D", async () => {
    const { page } = await open(deckUrl(`index.html#/${KV}/4`));
    await page.locator("section.slide:not([hidden]) .knot-example", { hasText: "D (as printed)" }).click();
    expect(await page.locator("section.slide:not([hidden]) .knot-message").innerText()).toMatch(
      /^The last knot \(4\) occurs twice/,
    );
    expect(await page.locator("section.slide:not([hidden]) .examples-table").innerText()).toMatch(
      /D\s+\[0,0,0,1,2,2,3,4,4\]\s+9\s+The last knot \(4\) occurs twice/,
    );
    await page.locator("section.slide:not([hidden]) .knot-example", { hasText: /^B$/ }).click();
    const meaning = await page
      .locator("section.slide:not([hidden]) .meaning dd")
      .nth(3)
      .evaluate((el) =>
        el.querySelector(".katex-mathml")
          ? [...el.childNodes]
              .map((n) =>
                n instanceof Element ? (n.querySelector("annotation")?.textContent ?? n.textContent) : n.textContent,
              )
              .join("")
          : el.textContent,
      );
    expect(meaning).toBe("1: defect 1, so C^{2}; 2: defect 2, so C^{1}");
    await page.context().close();
  });

  it("refuses a knot vector in a link with a message, and shows the lecture's own", async () => {
    const { page } = await open(deckUrl(`index.html#/${KV}/0?knots=0,0,1,1&degree=3`));
    expect(await page.locator(".toast").innerText()).toMatch(
      /The knot vector in this link was refused: The first knot \(0\) occurs twice/,
    );
    expect(
      await page.locator("section.slide:not([hidden]) .column-figure svg.figure").getAttribute("aria-label"),
    ).toMatch(/\[0, 0, 0, 2, 4, 4, 4\]/);
    await page.context().close();
  });
});

describe("A Small Example", () => {
  it("typesets the two relations and shows a dragged member of V meeting both", async () => {
    const { page, errors } = await open(deckUrl(`index.html#/${SLIDE["Interpretation: A Small Example"]}/4`));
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
    await drag(page, "circle.handle", 2, 0, 60);
    const live = await readText(on(page, ".caption").first());
    const reads = [...live.matchAll(/reads (-?\d+\.\d+) = (-?\d+\.\d+)/g)];
    expect(reads).toHaveLength(2);
    for (const [, l, r] of reads) expect(l).toBe(r);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe("Pictorially, a larger example", () => {
  const n = SLIDE["Pictorially, a larger example"];
  it("adds one dimension per knot inserted, by the lecture or by a click on the axis, and keeps the function", async () => {
    const { page, errors } = await open(deckUrl(`index.html#/${n}/2`));
    const dims = async () => (await on(page, ".insert-table tbody tr").allInnerTexts()).map((r) => r.split("\t").pop());
    expect(await dims()).toEqual(["5", "6", "7"]);
    const axis = on(page, ".knot-axis-hit");
    const box = (await axis.boundingBox())!;
    await page.mouse.click(box.x + box.width * 0.75, box.y + box.height / 2);
    expect(await dims()).toEqual(["5", "6", "7", "8"]);
    expect(await on(page, ".insert-table tbody tr").last().innerText()).toMatch(/\+ 3\t\[0,0,0,1,2,2,3,4,4,4\]\t10\t8/);
    const label = (await on(page, ".column-figure svg.figure").first().getAttribute("aria-label"))!;
    const gap = Number(/at most (\S+)\.$/.exec(label)![1]);
    expect(gap).toBeLessThan(1e-12);
    await expect.poll(() => page.url()).toMatch(/\?ins=3$/);
    // The end of the domain is already there D times: the kernel refuses, in words.
    await page.mouse.click(box.x + 1, box.y + box.height / 2);
    expect(await on(page, ".knot-message").innerText()).toBe(
      "0 is an end of the domain and occurs 3 times, the most a degree-3 knot vector allows; it cannot be inserted again.",
    );
    expect(await dims()).toEqual(["5", "6", "7", "8"]);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe("Interpretation: More Examples", () => {
  it("gives the spaces S, O, A, B with dimensions 4, 5, 6, 7, and reads a knot vector the reader types", async () => {
    const { page, errors } = await open(deckUrl(`index.html#/${SLIDE["Interpretation: More Examples"]}/5`));
    const rows = (await on(page, ".more-examples tbody tr").allInnerTexts()).map((r) => r.split("\t"));
    expect(rows.map((r) => r[3])).toEqual(["4", "5", "6", "7"]);
    expect(rows[0]![2]).toBe("the space of all cubic polynomial functions on [0, 1]");
    expect(rows[3]![2]).toBe(
      "the space of all piece-wise polynomial functions of degree 3 on [0, 4] with (i) defect 1 at 1 and (ii) defect 2 at 2",
    );
    expect(await on(page, ".count-sum").innerText()).toBe(
      "V(O) ⊂ V(A) ⊂ V(B): A is O with the knot 2 added, B is A with 1 added, and the dimensions grow 5, 6, 7.",
    );
    await on(page, ".knot-degree").fill("3");
    await on(page, ".knot-text").fill("0 0 0 1 1 1");
    expect(await on(page, ".your-answer").innerText()).toBe(
      "V([0,0,0,1,1,1]) is the space of all cubic polynomial functions on [0, 1]; its dimension is 6 − 3 + 1 = 4.",
    );
    await on(page, ".knot-text").fill("0 0 0 1 1");
    expect(await on(page, ".knot-message").innerText()).toMatch(/^The last knot \(1\) occurs twice/);
    expect(await on(page, ".your-answer").innerText()).toMatch(/^V\(\[0,0,0,1,1,1\]\)/);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
