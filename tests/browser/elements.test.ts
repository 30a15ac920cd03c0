import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { countDimension, dimension, insertKnot, type Spline } from "../../src/kernel/index.js";
import { formatFraction } from "../../src/figures/fraction.js";
import { sub } from "../../src/figures/knotAxis.js";
import { deckUrl, SHOTS, useBrowser } from "./harness.js";

const { open } = useBrowser();
const page$ = () => open(deckUrl("elements.html"), { ready: "bspline-dimension svg.figure" });

/** An element's caption: what it shows, in words. */
const caption = (page: Page, id: string) => page.locator(`#${id} .element-caption`).innerText();
const message = (page: Page, id: string) => page.locator(`#${id} .element-message`);
const setAttr = (page: Page, id: string, name: string, value: string) =>
  page.evaluate(([i, n, v]) => document.getElementById(i!)!.setAttribute(n!, v!), [id, name, value]);
const curvePath = (page: Page, id: string) =>
  page.locator(`#${id} .layer-curve path`).evaluateAll((ps) => ps.map((p) => p.getAttribute("d")).join(""));

describe("the figure elements on a course page", () => {
  it("draws every element from the kernel, with no other set-up than one script", async () => {
    const { page, errors } = await page$();
    for (const tag of ["curve", "basis", "insert", "evaluate", "decouple", "dimension"]) {
      await expect.poll(() => page.locator(`bspline-${tag} svg.figure`).count(), { message: tag }).toBeGreaterThan(0);
    }
    const B = [0, 0, 0, 1, 2, 2, 4, 4, 4];
    expect(await caption(page, "basis-1")).toBe(
      `The ${dimension(B, 3)} basis functions of degree 3 on the knot vector [${B.join(", ")}]; they sum to 1 ` +
        "everywhere (dashed).",
    );
    expect(await page.locator("#basis-1 .layer-basis path.basis").count()).toBe(dimension(B, 3));
    expect(await caption(page, "dimension-1")).toBe("The first piece p₁ is free: 4 coefficients (degree 3).");
    // The element is in its shadow root: the page's own CSS cannot reach its figure.
    expect(await page.evaluate(() => document.querySelectorAll("svg").length)).toBe(0);
    await page.screenshot({ path: `${SHOTS}/elements.png`, fullPage: true });
    expect(errors).toEqual([]);
  });

  it("steps with its buttons, tells the page (stepchange), and shows the kernel's weights", async () => {
    const { page } = await page$();
    await page.evaluate(() => {
      (window as unknown as { steps: unknown[] }).steps = [];
      document
        .getElementById("insert-1")!
        .addEventListener("stepchange", (e) =>
          (window as unknown as { steps: unknown[] }).steps.push((e as CustomEvent).detail),
        );
    });
    const next = page.locator("#insert-1 .element-steps button", { hasText: "Next" });
    await next.click();
    await next.click();
    await expect.poll(() => page.locator("#insert-1").getAttribute("step")).toBe("2");
    const events = (await page.evaluate(() => (window as unknown as { steps: { step: number }[] }).steps)).map(
      (d) => d.step,
    );
    expect(events).toEqual([1, 2]);
    const points = (await page.locator("#insert-1").evaluate((el) => (el as unknown as { value: Spline }).value))
      .points;
    const ins = insertKnot({ knots: [0, 0, 0, 2, 4, 4, 4], degree: 3, points }, 2);
    const mixed = ins.weights.filter((w) => w.left !== w.right);
    expect(await page.locator("#insert-1 .weight-label").allTextContents()).toEqual(
      mixed.map(
        (w) =>
          `q${sub(w.index + 1)} = ${formatFraction(1 - w.weight)}·p${sub(w.left + 1)} + ` +
          `${formatFraction(w.weight)}·p${sub(w.right + 1)}`,
      ),
    );
    await page.locator("#insert-1").screenshot({ path: `${SHOTS}/element-insert-2.png` });
  });

  it("redraws when an attribute changes, and keeps its last figure with the kernel's words for a bad one", async () => {
    const { page } = await page$();
    await setAttr(page, "dimension-1", "knots", "0 0 1 1 2 3 3");
    await setAttr(page, "dimension-1", "degree", "2");
    await setAttr(page, "dimension-1", "step", "9");
    const c = countDimension([0, 0, 1, 1, 2, 3, 3], 2);
    await expect
      .poll(() => caption(page, "dimension-1"))
      .toBe(`dim V = ${[3, ...c.junctions.map((j) => j.defect)].join(" + ")} = 6 = m − D + 1 = 7 − 2 + 1.`);
    const before = await curvePath(page, "curve-2");
    await setAttr(page, "curve-2", "knots", "0 1 2");
    await expect.poll(() => message(page, "curve-2").innerText()).toMatch(/^The knots \[0, 1, 2\]: The first knot/);
    expect(await message(page, "curve-2").innerText()).toMatch(/The figure shows the last valid values\.$/);
    expect(await curvePath(page, "curve-2")).toBe(before);
    await setAttr(page, "curve-2", "points", "0,0 1,1");
    await setAttr(page, "curve-2", "knots", "0 0 1 2 3 3");
    await expect
      .poll(() => message(page, "curve-2").innerText())
      .toMatch(/^The knot vector needs 5 control points \(its length − its degree \+ 1\); the points give 2\./);
    await setAttr(page, "curve-2", "points", "0,0 2,3 4,0 6,3 9,1");
    await expect.poll(() => message(page, "curve-2").isVisible()).toBe(false);
    expect(await curvePath(page, "curve-2")).not.toBe(before);
    await setAttr(page, "basis-1", "theme", "blue");
    await expect
      .poll(() => message(page, "basis-1").innerText())
      .toBe(
        `The theme "blue" is not one of the figures': light, dark or contrast. The figure shows the last valid values.`,
      );
    await setAttr(page, "evaluate-1", "t", "9");
    await expect.poll(() => message(page, "evaluate-1").innerText()).toMatch(/t/);
    expect(await message(page, "evaluate-1").innerText()).not.toMatch(/NaN|undefined/);
  });

  it("drags a point by pointer and by keys, tells the page (change), leaves the other curves alone", async () => {
    const { page } = await page$();
    const other = await curvePath(page, "curve-2");
    const handle = page.locator("#curve-1 .handle").nth(2);
    await handle.scrollIntoViewIfNeeded();
    const box = (await handle.boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 40, box.y + box.height / 2 + 30, { steps: 4 });
    await page.mouse.up();
    await expect.poll(() => page.locator("#curve-log").innerText()).toMatch(/^change: points="/);
    const dragged = await page.locator("#curve-1").getAttribute("points");
    expect(dragged).not.toBe("0,1 1,3 3,3.5 5,1 8,2");
    // The event carries the points as the kernel has them; the attribute, rounded, follows them.
    const value = await page
      .locator("#curve-1")
      .evaluate((el) => (el as unknown as { value: { points: number[][] } }).value.points);
    expect(await page.locator("#curve-log").innerText()).toBe(
      `change: points="${value.map((p) => p.join(",")).join(" ")}"`,
    );
    expect(dragged).toBe(value.map((p) => p.map((v) => Math.round(v * 1000) / 1000).join(",")).join(" "));
    await handle.focus();
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => page.locator("#curve-1").getAttribute("points")).not.toBe(dragged);
    expect(await curvePath(page, "curve-2")).toBe(other);
    // The page changes the knots after the drag: the element's own points for the new count, no refusal.
    await setAttr(page, "curve-1", "knots", "0 0 0 1 2 3 4 4 4");
    await expect
      .poll(() => page.locator("#curve-1").evaluate((el) => (el as unknown as { value: Spline }).value.points.length))
      .toBe(7);
    expect(await message(page, "curve-1").isVisible()).toBe(false);
    expect(await page.locator("#curve-1").getAttribute("points")).toBeNull();
  });

  it("lays out at the width of the page's flow, takes a theme, and the page's CSS cannot break it", async () => {
    const { page } = await page$();
    await page.addStyleTag({ content: "svg, circle, path { display: none !important; fill: red !important; }" });
    await page.evaluate(() => (document.getElementById("curve-1")!.style.width = "320px"));
    await expect
      .poll(() =>
        page
          .locator("#curve-1 svg.figure")
          .first()
          .evaluate((s) => s.getBoundingClientRect().width),
      )
      .toBeLessThanOrEqual(320);
    expect(await page.locator("#curve-1 .handle").first().isVisible()).toBe(true);
    const bg = () => page.locator("#curve-1").evaluate((el) => getComputedStyle(el).backgroundColor);
    const light = await bg();
    await setAttr(page, "curve-1", "theme", "dark");
    await expect.poll(bg).not.toBe(light);
    // The page's own colours, set on the element, win over the element's theme.
    expect(await page.locator("#curve-3").evaluate((el) => getComputedStyle(el).backgroundColor)).toBe(
      "rgb(250, 247, 252)",
    );
  });
});

describe("the figure elements, for every reader", () => {
  it("have no serious or critical axe-core violation on the elements' page, in each theme", async () => {
    const { readFileSync } = await import("node:fs");
    const { createRequire } = await import("node:module");
    const axeSource = readFileSync(createRequire(import.meta.url).resolve("axe-core/axe.min.js"), "utf8");
    const { page } = await page$();
    await page.addScriptTag({ content: axeSource });
    const found: string[] = [];
    for (const theme of ["light", "dark", "contrast"]) {
      await page.evaluate((t) => {
        // Every element but the one the page itself colours (#curve-3: its page chose a light background).
        const all =
          "bspline-curve, bspline-basis, bspline-insert, bspline-evaluate, bspline-decouple, bspline-dimension";
        for (const el of document.querySelectorAll(`:is(${all}):not(#curve-3)`)) el.setAttribute("theme", t);
      }, theme);
      const violations = await page.evaluate(async () => {
        const axe = (
          window as unknown as {
            axe: {
              run(
                c: unknown,
                o: unknown,
              ): Promise<{ violations: { id: string; impact: string | null; nodes: unknown[] }[] }>;
            };
          }
        ).axe;
        const result = await axe.run(document, { resultTypes: ["violations"] });
        return result.violations.map(
          (v) => `${v.impact ?? ""} ${v.id} (${v.nodes.length}) ${JSON.stringify(v.nodes).slice(0, 400)}`,
        );
      });
      found.push(...violations.filter((v) => /^(serious|critical)/.test(v)).map((v) => `${theme}: ${v}`));
    }
    expect(found).toEqual([]);
  });
});
