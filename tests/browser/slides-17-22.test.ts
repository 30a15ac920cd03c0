import { describe, expect, it } from "vitest";
import { drag, on, SHOTS, url, useBrowser } from "./harness.js";

const { open } = useBrowser();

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
        /they are (exactly the same|the same to 1[4-7] digits), and Q has 6 control points where P had 5/,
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

describe("Properties", () => {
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
});
