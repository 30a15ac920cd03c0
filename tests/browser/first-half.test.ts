import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { deckUrl, readText, SHOTS, SLIDE, useBrowser } from "./harness.js";

const { open } = useBrowser();
const on = (page: Page, selector: string) => page.locator(`section.slide:not([hidden]) ${selector}`);

/** Drags the i-th handle of the visible slide by (dx, dy) pixels. */
async function drag(page: Page, i: number, dx: number, dy: number): Promise<void> {
  const box = (await on(page, "circle.handle").nth(i).boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + dx, box.y + box.height / 2 + dy, { steps: 4 });
  await page.mouse.up();
}

describe("Option 2", () => {
  const n = SLIDE["Option 2"];
  it("says which continuity holds at each junction; dragging a neighbour breaks C¹, the button restores it", async () => {
    const { page, errors } = await open(deckUrl(`index.html#/${n}/3`));
    const status = on(page, ".junction-status li");
    expect(await status.evaluateAll((li) => li.map((l) => l.getAttribute("data-continuity")))).toEqual(["C1", "C0"]);
    expect(await status.first().innerText()).toBe("At p2: C¹: the tangents agree (2.40, -3.60) and (2.40, -3.60)");
    expect(await on(page, "line.tangent").count()).toBe(4);
    await drag(page, 4, 30, -40);
    expect(await status.first().getAttribute("data-continuity")).toBe("C0");
    await expect.poll(() => page.url()).toMatch(/\?p=/);
    await on(page, "button").filter({ hasText: "Make C¹ at p3" }).click();
    await on(page, "button").filter({ hasText: "Make C¹ at p2" }).click();
    expect(await status.evaluateAll((li) => li.map((l) => l.getAttribute("data-continuity")))).toEqual(["C1", "C1"]);
    await page.screenshot({ path: `${SHOTS}/option-2-made-c1.png` });
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("refuses points in a link that it cannot read", async () => {
    const { page } = await open(deckUrl(`index.html#/${n}/3?p=1,2;3`));
    expect(await page.locator(".toast").innerText()).toMatch(/could not be read \(10 pairs x,y\)/);
    expect(await on(page, ".junction-status li").first().getAttribute("data-continuity")).toBe("C1");
    await page.context().close();
  });
});

describe("Piece-wise Polynomials and its picture", () => {
  it("keeps f and f′ continuous at α₂ while the control values are dragged; f″ jumps", async () => {
    const { page, errors } = await open(deckUrl(`index.html#/${SLIDE["Piece-wise Polynomials: the picture"]}/4`));
    const rows = async () => (await on(page, ".limits tbody tr").allInnerTexts()).map((r) => r.split("\t").pop());
    expect(await rows()).toEqual(["equal", "equal", "jumps by -25.200"]);
    expect(await on(page, ".caption").first().innerText()).toBe(
      "So f is C¹ at α₂ and no more: its knot appears 2 times (defect 2), leaving C¹.",
    );
    await drag(page, 2, 0, -50);
    const after = await rows();
    expect(after.slice(0, 2)).toEqual(["equal", "equal"]);
    expect(after[2]).not.toBe("jumps by -25.200");
    await expect.poll(() => page.url()).toMatch(/\?v=/);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("colours each of the three pieces and follows a dragged value", async () => {
    const { page } = await open(deckUrl(`index.html#/${SLIDE["Piece-wise Polynomials"]}/2`));
    expect(await on(page, "path.piece").count()).toBe(3);
    const strokes = await on(page, "path.piece").evaluateAll((ps) => ps.map((p) => p.getAttribute("stroke")));
    expect(new Set(strokes).size).toBe(3);
    const before = await on(page, "path.piece").nth(1).getAttribute("d");
    await drag(page, 3, 0, 40);
    expect(await on(page, "path.piece").nth(1).getAttribute("d")).not.toBe(before);
    await page.context().close();
  });
});

describe("Defect", () => {
  const n = SLIDE.Defect;
  it("forces derivatives 0 to D − d to agree, for each defect d chosen", async () => {
    const { page, errors } = await open(deckUrl(`index.html#/${n}/3`));
    const forced = () => on(page, ".limits tbody tr.forced").count();
    expect(await forced()).toBe(3);
    for (const [d, count] of [
      [0, 4],
      [2, 2],
      [3, 1],
    ] as const) {
      await on(page, `.defect-controls input[value="${d}"]`).check();
      expect(await forced()).toBe(count);
      const rows = await on(page, ".limits tbody tr.forced").allInnerTexts();
      for (const r of rows) {
        const [, left, right] = r.split("\t");
        expect(left).toBe(right);
      }
    }
    await expect.poll(() => page.url()).toMatch(/\?d=3$/);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("lets the free coefficients of p₂ be dragged while the forced ones follow p₁", async () => {
    const { page } = await open(deckUrl(`index.html#/${n}/4`));
    const cells = async () => (await on(page, ".limits tbody tr").allInnerTexts()).map((r) => r.split("\t"));
    const before = await cells();
    await drag(page, 4, 0, -60);
    const after = await cells();
    expect(after.slice(0, 3)).toEqual(before.slice(0, 3));
    expect(after[3]![2]).not.toBe(before[3]![2]);
    expect(after[3]![1]).toBe(before[3]![1]);
    // A point of p₁ does not move.
    const fixed = await on(page, "circle.handle").nth(1).getAttribute("cy");
    await drag(page, 1, 0, 50);
    expect(await on(page, "circle.handle").nth(1).getAttribute("cy")).toBe(fixed);
    await page.context().close();
  });

  it("shows p₁ = p₂ for the answer, and refuses a defect in a link that is not 0 to 3", async () => {
    const answer = await open(deckUrl(`index.html#/${n}/2`));
    expect(await on(answer.page, "path.piece").count()).toBe(1);
    expect(await on(answer.page, "svg.figure").getAttribute("aria-label")).toBe(
      "Defect 0 at α₂ = 1: p₁ and p₂ are one cubic on [0, 2].",
    );
    await answer.page.context().close();
    const bad = await open(deckUrl(`index.html#/${n}/3?d=7`));
    expect(await bad.page.locator(".toast").innerText()).toMatch(
      /The defect in this link \("7"\) must be 0, 1, 2 or 3/,
    );
    expect(await on(bad.page, ".defect-controls input:checked").getAttribute("value")).toBe("1");
    await bad.page.context().close();
  });
});

describe("Free Dimensions", () => {
  it("counts D + 1 + d₂ + … from the kernel, and replays the count for a new knot vector", async () => {
    const { page, errors } = await open(deckUrl(`index.html#/${SLIDE["Free Dimensions"]}/3`));
    const sum = on(page, ".count-sum");
    expect(await sum.innerText()).toBe("Here: 4 + 1 + 2 = 7, which is m − D + 1 = 9 − 3 + 1 = 7.");
    expect(await on(page, "g.piece-box text.total").allTextContents()).toEqual(["= 4", "= 5", "= 7"]);
    await on(page, ".knot-text").fill("0 0 1 1 2 3 3 4 4");
    await on(page, ".knot-degree").fill("2");
    expect(await sum.innerText()).toBe("Here: 3 + 2 + 1 + 2 = 8, which is m − D + 1 = 9 − 2 + 1 = 8.");
    await on(page, ".knot-text").fill("0 0 1 1 1 2 2");
    expect(await on(page, ".knot-message").innerText()).toMatch(
      /^Knot 3 \(1\) occurs 3 times; a degree-2 knot vector allows at most 2\./,
    );
    expect(await sum.innerText()).toBe("Here: 3 + 2 + 1 + 2 = 8, which is m − D + 1 = 9 − 2 + 1 = 8.");
    expect(errors).toEqual([]);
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
    await drag(page, 2, 0, 60);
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
