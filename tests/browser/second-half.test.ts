import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { deckUrl, onScreen, readText, SHOTS, SLIDE, useBrowser } from "./harness.js";

const { open } = useBrowser();
const on = (page: Page, selector: string, options?: { hasText?: string | RegExp }) =>
  page.locator(`section.slide:not([hidden]) ${selector}`, options);
const url = (title: keyof typeof SLIDE, rest = "") => deckUrl(`index.html#/${SLIDE[title]}${rest}`);

async function drag(page: Page, selector: string, i: number, dx: number, dy: number): Promise<void> {
  const box = (await on(page, selector).nth(i).boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + dx, box.y + box.height / 2 + dy, { steps: 4 });
  await page.mouse.up();
}

describe("Greville Abscissa and the de Casteljau procedure", () => {
  it("puts ξᵢ = i/n under the Bernstein polynomials of the chosen degree", async () => {
    const { page, errors } = await open(url("Greville Abscissa", "/3"));
    expect(await on(page, "path.basis").count()).toBe(4);
    await on(page, ".t-slider input").fill("4");
    expect(await on(page, "path.basis").count()).toBe(5);
    expect(await on(page, ".caption").first().innerText()).toMatch(/are \{0, 1\/4, 1\/2, 3\/4, 1\}: exactly i\/n/);
    await expect.poll(() => page.url()).toMatch(/\?n=4$/);
    expect(errors).toEqual([]);
    await page.context().close();
    const bad = await open(url("Greville Abscissa", "/1?n=9"));
    expect(await bad.page.locator(".toast").innerText()).toMatch(/must be a whole number from 1 to 6/);
    await bad.page.context().close();
  });

  it("builds de Casteljau's levels from the kernel and ends in f(t) after n(n+1)/2 interpolations", async () => {
    const { page } = await open(url("The de Casteljau procedure", "/3"));
    expect(await on(page, ".eval-status").innerText()).toBe(
      "Level 3: one point, f(2/5) = (2.820, 2.702), after 6 interpolations.",
    );
    expect(await on(page, "g.level").count()).toBe(3);
    await on(page, ".t-slider input").fill("0.5");
    expect(await on(page, ".eval-status").innerText()).toMatch(/^Level 3: one point, f\(1\/2\) = /);
    await page.goto(url("The de Casteljau procedure", "/1?t=5"));
    await expect.poll(() => page.locator(".toast").innerText()).toMatch(/must be a number from 0 to 1/);
    // The refused parameter leaves the address; what is on screen stays.
    await expect.poll(() => page.url()).toMatch(/#\/14\/1\?t=0.5$/);
    await page.context().close();
  });

  it("shows, on Re-Cap, which control point belongs to a basis function pointed at", async () => {
    const { page } = await open(url("Re-Cap"));
    await on(page, "path.basis").nth(2).dispatchEvent("mouseenter");
    expect(await on(page, "circle.handle.focus").count()).toBe(1);
    expect(await on(page, "circle.handle").nth(2).getAttribute("class")).toMatch(/focus/);
    await page.context().close();
  });
});

describe("The General Case and The Control Polygon", () => {
  it("drops each average of D knots onto the line, and reads a typed knot vector", async () => {
    const { page, errors } = await open(url("The General Case", "/3"));
    expect(await on(page, "g.window").count()).toBe(5);
    expect(await readText(on(page, "p").filter({ hasText: "Thus" }))).toBe(
      "Thus Gr = \\{0, \\tfrac{2}{3}, 2, \\tfrac{10}{3}, 4\\}.",
    );
    await on(page, ".knot-example", { hasText: /^S$/ }).click();
    expect(await on(page, "g.window").count()).toBe(4);
    expect(await on(page, ".xi-label").allTextContents()).toEqual(["ξ₁=0", "ξ₂=1/3", "ξ₃=2/3", "ξ₄=1"]);
    await on(page, ".knot-text").fill("0 0 0 1 1");
    expect(await on(page, ".knot-message").innerText()).toMatch(/^The last knot \(1\) occurs twice/);
    expect(await on(page, "g.window").count()).toBe(4);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("drags control values over Gr, and the same points as a plane curve", async () => {
    const { page } = await open(url("The Control Polygon", "/3"));
    const label = () => on(page, ".column-figure svg.figure").first().getAttribute("aria-label");
    const before = await label();
    await drag(page, "circle.handle", 2, 0, -50);
    expect(await label()).not.toBe(before);
    await on(page, "button", { hasText: "Plane curve / function" }).click();
    const plane = on(page, ".column-figure svg.figure").nth(1);
    expect(await plane.isVisible()).toBe(true);
    await drag(page, "circle.handle:visible", 1, 40, 0);
    expect(await plane.getAttribute("aria-label")).toMatch(
      /^The same knot vector O with 5 control points in the plane/,
    );
    await expect.poll(() => page.url()).toMatch(/plane=/);
    await page.context().close();
  });
});

describe("Knot insertion", () => {
  it("writes each η of Gr(A) as a convex combination of two ξ, as the lecture does for 2 into O", async () => {
    const { page, errors } = await open(url("The Knot Insertion", "/3"));
    const formulas = await on(page, ".formulas annotation").allTextContents();
    expect(formulas).toContain("\\eta_3 = \\tfrac{4}{3} = \\tfrac{1}{2} \\cdot \\tfrac{2}{3} + \\tfrac{1}{2} \\cdot 2");
    expect(formulas).toContain(
      "\\eta_4 = \\tfrac{8}{3} = \\tfrac{1}{2} \\cdot 2 + \\tfrac{1}{2} \\cdot \\tfrac{10}{3}",
    );
    expect(formulas).toContain("q_3 = \\tfrac{1}{2}\\, p_2 + \\tfrac{1}{2}\\, p_3");
    // Insert elsewhere by clicking the axis; the end of the domain is refused in words.
    const box = (await on(page, ".knot-axis-hit").boundingBox())!;
    await page.mouse.click(box.x + box.width * 0.25, box.y + box.height / 2);
    expect(await on(page, ".formulas annotation").first().textContent()).toMatch(/^Gr\(O\)/);
    expect(await on(page, ".formulas p").first().innerText()).toMatch(/^Inserting 1:/);
    await page.mouse.click(box.x + box.width - 1, box.y + box.height / 2);
    expect(await on(page, ".knot-message").innerText()).toBe(
      "4 is an end of the domain and occurs 3 times, the most a degree-3 knot vector allows; it cannot be inserted again.",
    );
    await page.context().close();
    await open(url("The Knot Insertion", "/4")).then(async ({ page: p }) => {
      expect(await on(p, ".caption").last().innerText()).toMatch(
        /differ by at most (0|\d\.\de-1[5-7]), and Q has 6 control points where P had 5/,
      );
      await p.context().close();
    });
    expect(errors).toEqual([]);
  });

  it("shows q₃ and q₄ on the edges of the plane polygon (Pictorially)", async () => {
    const { page } = await open(url("Pictorially", "/4"));
    const tex = await on(page, ".formulas annotation").allTextContents();
    expect(tex).toEqual([
      "\\tfrac{4}{3} = \\tfrac{1}{2} \\cdot \\tfrac{2}{3} + \\tfrac{1}{2} \\cdot 2",
      "\\tfrac{8}{3} = \\tfrac{1}{2} \\cdot 2 + \\tfrac{1}{2} \\cdot \\tfrac{10}{3}",
      "q_3 = \\tfrac{1}{2}\\, p_2 + \\tfrac{1}{2}\\, p_3",
      "q_4 = \\tfrac{1}{2}\\, p_3 + \\tfrac{1}{2}\\, p_4",
    ]);
    expect(await on(page, "g.q.mixed").count()).toBe(2);
    await page.context().close();
  });
});

describe("Evaluation, the deck's centrepiece", () => {
  it("inserts t until its multiplicity is D, then reads f(t) off the polygon, equal to evaluate", async () => {
    const { page, errors } = await open(url("Evaluation", "/5"));
    expect(await on(page, ".caption").first().innerText()).toBe(
      "t = 3 occurs nowhere in A = [0,0,0,1,2,2,4,4,4], so it takes D − 0 = 3 insertions.",
    );
    const status = await on(page, ".eval-status").innerText();
    const m = /f\(t\) = q\S+ = (-?\d\.\d+) \(evaluate gives (-?\d\.\d+)\)/.exec(status)!;
    expect(m[1]).toBe(m[2]);
    expect(await on(page, ".history-polygon").count()).toBe(3);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("moves t with the keys, and needs fewer insertions where t is already a knot (t = 2 needs one)", async () => {
    const { page } = await open(url("Evaluation", "/3"));
    const marker = on(page, ".parameter-handle");
    await marker.focus();
    for (let k = 0; k < 10; k++) await page.keyboard.press("Shift+ArrowLeft");
    await expect.poll(() => marker.getAttribute("aria-valuetext")).toBe("t = 0");
    await page.goto(url("Evaluation", "/3?t=2"));
    await page.reload();
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    expect(await on(page, ".caption").first().innerText()).toBe(
      "t = 2 occurs twice in A = [0,0,0,1,2,2,4,4,4], so it takes D − 2 = 1 insertion.",
    );
    expect(await on(page, ".eval-status").innerText()).toBe(
      "No second insertion: t already occurs 3 times, which is D.",
    );
    await page.screenshot({ path: `${SHOTS}/evaluation-t-2.png` });
    await page.goto(url("Evaluation", "/1?t=9"));
    await expect
      .poll(() => page.locator(".toast").innerText())
      .toMatch(/must be a number from 0 to 4; the slide keeps t = 2\./);
    await page.context().close();
  });

  it("makes de Casteljau's points on the Bezier knot vector (The Bezier Case)", async () => {
    const { page } = await open(url("The Bezier Case", "/2"));
    expect(await on(page, ".caption").first().innerText()).toMatch(
      /^Insertion 2 made 2 new points; de Casteljau's level 2 has 2\. They differ by at most (0|\d\.\de-1[5-7])\.$/,
    );
    await on(page, ".t-slider input").fill("0.8");
    expect(await on(page, ".caption").first().innerText()).toMatch(/They differ by at most (0|\d\.\de-1[5-7])\./);
    await page.context().close();
  });

  it("derives f(t) on [1, 2] from the insertion weights, which are the basis functions (A Simple general Case)", async () => {
    const { page } = await open(url("A Simple general Case", "/4"));
    const tex = await on(page, ".formulas annotation").allTextContents();
    expect(tex.slice(0, 3)).toEqual([
      "q_2 = \\left(1 - (\\tfrac{1}{2}t)\\right) p_1 + (\\tfrac{1}{2}t)\\, p_2",
      "q_3 = \\left(1 - (t - 1)\\right) p_2 + (t - 1)\\, p_3",
      "f(t) = \\left(1 - (t - 1)\\right) q_2 + (t - 1)\\, q_3",
    ]);
    expect(await on(page, ".column-text .caption").last().innerText()).toMatch(
      /differ by at most (0|\d\.\de-1[5-7])\. The printed coefficients sum to 0\.875 at t = 3\/2\./,
    );
    expect(await on(page, ".printed-coefficient").count()).toBe(1);
    await page.context().close();
  });
});

describe("Properties and basis functions", () => {
  it("shades the hull of the D + 1 active points and shows that a moved point changes only its support", async () => {
    const { page } = await open(url("Properties", "/2"));
    expect(await on(page, ".caption").first().innerText()).toMatch(
      /^At t = 13\/5 the points p4 to p7 play a role, with weights .* \(they sum to 1\.000\)\.$/,
    );
    expect(await on(page, "polygon.hull").count()).toBe(1);
    await drag(page, "circle.handle", 0, 30, 40);
    expect(await on(page, ".caption").first().innerText()).toMatch(
      /Moving p1 changed the curve for t in \[0, \S+\] \(at 401 samples\); its support is \[0, 1\]\./,
    );
    expect(await on(page, ".moved-part").count()).toBe(1);
    await page.context().close();
  });

  it("draws the four basis functions of [0,0,1,2,2], and those of a typed knot vector summing to 1", async () => {
    const four = await open(url("Basis Functions", "/4"));
    expect(await on(four.page, "svg.figure").count()).toBe(4);
    await four.page.context().close();
    const { page, errors } = await open(url("Basis Functions: any knot vector", "/1"));
    await on(page, ".knot-example", { hasText: "[0,0,1,2,2]" }).click();
    expect(await on(page, "path.basis").count()).toBe(4);
    const label = (await on(page, "svg.figure").getAttribute("aria-label"))!;
    expect(label).toMatch(
      /^The 4 basis functions of \[0, 0, 1, 2, 2\], degree 2; their sum differs from 1 by at most /,
    );
    expect(Number(/at most (\S+)\.$/.exec(label)![1])).toBeLessThan(1e-12);
    await on(page, "path.basis").nth(1).dispatchEvent("mouseenter");
    expect(await on(page, ".caption").last().innerText()).toBe("f₁ is positive on (0, 2) and zero elsewhere.");
    await on(page, ".knot-text").fill("0 0 1 2");
    expect(await on(page, ".knot-message").innerText()).toMatch(/^The last knot \(2\) occurs once/);
    expect(await on(page, "path.basis").count()).toBe(4);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe("Decoupling", () => {
  it("inserts each knot up to multiplicity D, one insertion per step, until the polygon falls apart", async () => {
    const { page, errors } = await open(url("Decoupling: the insertions", "/1"));
    expect(await on(page, ".eval-status").innerText()).toBe(
      "Insertion 1 of 3: 1 now occurs 2 times; 8 control points.",
    );
    await page.keyboard.press("ArrowRight");
    await page.keyboard.press("ArrowRight");
    expect(await on(page, ".eval-status").innerText()).toBe(
      "Insertion 3 of 3: 2 now occurs 3 times; 10 control points.",
    );
    await page.keyboard.press("ArrowRight");
    await page.keyboard.press("ArrowRight");
    expect(await on(page, ".eval-status").innerText()).toBe(
      "Every interior knot has multiplicity 3: the polygon falls apart into 3 Bézier polygons of 4 points each.",
    );
    expect(await on(page, "g.bezier-piece").count()).toBe(3);
    await on(page, ".knot-example", { hasText: /^O$/ }).click();
    expect(await on(page, "g.bezier-piece").count()).toBe(2);
    await page.keyboard.press("Home");
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("pulls the pieces apart and checks each against de Casteljau", async () => {
    const { page } = await open(url("Decoupling: the Bézier pieces", "/3"));
    const detail = await on(page, ".caption").first().innerText();
    expect(detail).toMatch(
      /^Each piece, drawn by de Casteljau on its own 4 points, is the B-spline on its interval: they differ by at most (0|\d\.\de-1[4-7]) at 21 points per piece\.$/,
    );
    expect(await on(page, "path.piece-curve").count()).toBe(3);
    await on(page, ".knot-text").fill("0 0 0 1 2 3 3 3");
    expect(await on(page, "path.piece-curve").count()).toBe(3);
    await on(page, ".knot-text").fill("0 0 0 1 1 1 1 2 2 2");
    expect(await on(page, ".knot-message").innerText()).toMatch(/occurs 4 times/);
    await page.context().close();
  });

  it("links the Wrap-Up's items to where the deck goes further", async () => {
    const { page } = await open(url("Wrap-Up"));
    await on(page, "a", { hasText: "The Knot Insertion" }).click();
    expect(await onScreen(page)).toMatchObject({ title: "The Knot Insertion", slide: SLIDE["The Knot Insertion"] });
    await page.context().close();
  });
});
