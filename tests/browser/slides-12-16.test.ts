import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { fixed, formatFraction, fractionTex } from "../../src/figures/fraction.js";
import { checkKnots, deCasteljau, greville, type Point } from "../../src/kernel/index.js";
import { O, O_VALUES, RECAP_POINTS, S, bezierKnots } from "../../src/lecture/index.js";
import { drag, on, readText, url, useBrowser, SLIDE } from "./harness.js";

const { open } = useBrowser();

const SUB = "₀₁₂₃₄₅₆₇₈₉";
const sub = (i: number) => [...String(i)].map((d) => SUB[Number(d)]).join("");
/** The slide's state in the address: the parameters after the hash's "?". */
const params = (page: Page) => new URLSearchParams(new URL(page.url()).hash.split("?")[1] ?? "");
const toast = (page: Page) => page.locator(".toast").innerText();
const kept = " The slide keeps what it showed.";
/** A first visit with a refused link shows the slide's own example. */
const firstVisit = " The slide shows the lecture's example instead.";
/** The accessible names of the draggable points of the visible slide. */
const handleNames = (page: Page) =>
  on(page, "circle.handle:visible").evaluateAll((cs) => cs.map((c) => c.getAttribute("aria-label")));

describe("Greville Abscissa", () => {
  it("puts ξᵢ = i/n under the Bernstein polynomials of the chosen degree", async () => {
    const { page, errors } = await open(url("Greville Abscissa", "/3"));
    expect(await on(page, "path.basis").count()).toBe(4);
    await on(page, ".t-slider input").fill("4");
    await expect.poll(() => on(page, "path.basis").count()).toBe(5);
    const xi = greville(bezierKnots(4), 4);
    expect(xi).toEqual([0, 1 / 4, 1 / 2, 3 / 4, 1]);
    expect(await readText(on(page, ".caption"))).toBe(
      "Each control value p_0, \\ldots, p_4 stands over its own \\xi_i; the curve follows their polygon.",
    );
    // The ξᵢ under the ticks, which are at the points i/n themselves, in both plots.
    expect(await on(page, ".xi-mark text").allTextContents()).toEqual(xi.map((_v, i) => `ξ${sub(i)}`));
    expect(await on(page, "text.tick-x").allTextContents()).toEqual([...xi, ...xi].map(formatFraction));
    expect(await on(page, ".layer-polygon .point-label").allTextContents()).toEqual(xi.map((_v, i) => `p${sub(i)}`));
    expect(await on(page, ".t-slider output").innerText()).toBe("4");
    await expect.poll(() => page.url()).toMatch(new RegExp(String.raw`#/${SLIDE["Greville Abscissa"]}/3\?n=4$`));
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("opens the degree of a link, the basis from its step on, and refuses a degree it cannot show", async () => {
    const { page, errors } = await open(url("Greville Abscissa", "/1?n=5"));
    expect(await on(page, ".t-slider output").innerText()).toBe("5");
    expect(await on(page, ".xi-mark text").count()).toBe(6);
    expect(await on(page, "path.basis").first().isVisible()).toBe(false);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, "path.basis").first().isVisible()).toBe(true);
    expect(await on(page, "path.basis").count()).toBe(6);
    await expect.poll(() => page.url()).toMatch(new RegExp(String.raw`#/${SLIDE["Greville Abscissa"]}/2\?n=5$`));
    expect(errors).toEqual([]);
    await page.context().close();

    const bad = await open(url("Greville Abscissa", "/3?n=9"));
    await expect
      .poll(() => toast(bad.page))
      .toBe(`The degree n in this link ("9") must be a whole number from 1 to 6.${firstVisit}`);
    expect(await on(bad.page, "path.basis").count()).toBe(4);
    expect(await on(bad.page, ".t-slider output").innerText()).toBe("3");
    await expect.poll(() => bad.page.url()).toMatch(new RegExp(String.raw`#/${SLIDE["Greville Abscissa"]}/3$`));
    await bad.page.goto(url("Greville Abscissa", "/3?n=2.5"));
    await expect
      .poll(() => toast(bad.page))
      .toBe(`The degree n in this link ("2.5") must be a whole number from 1 to 6.${kept}`);
    expect(await on(bad.page, "path.basis").count()).toBe(4);
    await bad.page.context().close();
  });

  it("starts from the function alone, and keeps each step's answer for that step", async () => {
    const { page, errors } = await open(url("Greville Abscissa", "/0"));
    const xi = greville(bezierKnots(3), 3);
    // Step 0: the Bézier function is drawn; no ξᵢ, no basis, no polygon, and the caption names no ξᵢ.
    expect(await on(page, "path.piece").first().isVisible()).toBe(true);
    expect(await on(page, ".xi-mark").count()).toBe(0);
    expect(await on(page, "path.basis").first().isVisible()).toBe(false);
    expect(await on(page, "polyline.polygon").isVisible()).toBe(false);
    const caption = on(page, ".caption");
    expect(await readText(caption)).toBe(
      "A Bézier function f of degree 3 on [0, 1]; its knot vector is [0,0,0,1,1,1].",
    );
    // Yet the ticks are already in thirds, where the points will be.
    expect(await on(page, "text.tick-x").allTextContents()).toEqual([...xi, ...xi].map(formatFraction));
    // The basis plot, which would be empty axes yet, is not shown; it comes with the ξᵢ under its axis.
    const basisPlot = on(page, "svg.figure").nth(1);
    expect(await on(page, "svg.figure").first().isVisible()).toBe(true);
    expect(await basisPlot.isVisible()).toBe(false);
    await page.keyboard.press("ArrowRight");
    await expect
      .poll(() => readText(caption))
      .toBe(
        "The special points of degree 3: \\xi_i = i/3, that is 0, 1/3, 2/3, 1. " +
          "They are not the knots: the knots are only 0 and 1.",
      );
    expect(await basisPlot.isVisible()).toBe(true);
    expect(await basisPlot.locator(".xi-mark text").allTextContents()).toEqual(["ξ₀", "ξ₁", "ξ₂", "ξ₃"]);
    expect(await on(page, ".xi-mark text").allTextContents()).toEqual(["ξ₀", "ξ₁", "ξ₂", "ξ₃"]);
    expect(await on(page, ".basis-name text").first().isVisible()).toBe(false);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, "path.basis").first().isVisible()).toBe(true);
    expect(await readText(caption)).toBe("Each Bernstein polynomial B_0^3, \\ldots, B_3^3 peaks at its own \\xi_i.");
    expect(await on(page, ".basis-name text").allTextContents()).toEqual(["B₀³", "B₁³", "B₂³", "B₃³"]);
    expect(await on(page, ".layer-polygon .point-label").first().isVisible()).toBe(false);
    await page.keyboard.press("ArrowRight");
    // "A control point per ξᵢ": the points, named, and their polygon, each point over its ξᵢ.
    await expect.poll(() => on(page, "polyline.polygon").isVisible()).toBe(true);
    const labels = on(page, ".layer-polygon .point-label");
    expect(await labels.allTextContents()).toEqual(["p₀", "p₁", "p₂", "p₃"]);
    for (let i = 0; i < 4; i++) expect(await labels.nth(i).isVisible()).toBe(true);
    const over = await on(page, "svg.figure")
      .first()
      .evaluate((svg) => {
        const cx = [...svg.querySelectorAll("circle.handle")].map((c) => Number(c.getAttribute("cx")));
        const ticks = [...svg.querySelectorAll("text.tick-x")].map((t) => Number(t.getAttribute("x")));
        return { cx, ticks };
      });
    expect(over.cx).toEqual(over.ticks);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe("Re-Cap", () => {
  const name = (i: number, p: readonly number[]) => `p${i} at (${p[0]!.toFixed(2)}, ${p[1]!.toFixed(2)})`;

  it("names the control points and the basis functions on the figures, the ticks at i/3", async () => {
    const { page, errors } = await open(url("Re-Cap"));
    expect(await on(page, ".point-labels text").allTextContents()).toEqual(["p₀", "p₁", "p₂", "p₃"]);
    expect(await on(page, ".basis-name text").allTextContents()).toEqual(["B₀³", "B₁³", "B₂³", "B₃³"]);
    expect(await on(page, "text.tick-x").allTextContents()).toEqual(["0", "1/3", "2/3", "1"]);
    // A name follows its point when it is dragged.
    const before = await on(page, ".point-labels text").nth(1).getAttribute("x");
    await drag(page, "circle.handle", 1, 40, 0);
    await expect.poll(() => on(page, ".point-labels text").nth(1).getAttribute("x")).not.toBe(before);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("shows which control point belongs to a basis function pointed at", async () => {
    const { page, errors } = await open(url("Re-Cap"));
    await on(page, "path.basis").nth(2).focus();
    const highlighted = on(page, "circle.handle.highlight");
    await expect.poll(() => highlighted.count()).toBe(1);
    expect(await highlighted.getAttribute("aria-label")).toBe(name(2, RECAP_POINTS[2]!));
    expect(await on(page, "path.basis.dim").count()).toBe(3);
    await on(page, "path.basis").nth(2).blur();
    await expect.poll(() => highlighted.count()).toBe(0);
    expect(await on(page, "path.basis.dim").count()).toBe(0);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("keeps dragged points in the link, opens them from it, and refuses a link it cannot read", async () => {
    const { page, errors } = await open(url("Re-Cap"));
    await drag(page, "circle.handle", 1, 30, 40);
    await expect.poll(() => params(page).get("p")).not.toBeNull();
    const moved = params(page)
      .get("p")!
      .split(";")
      .map((q) => q.split(",").map(Number));
    expect(moved.length).toBe(4);
    for (const i of [0, 2, 3]) expect(moved[i]).toEqual(RECAP_POINTS[i]);
    expect(moved[1]![0]).toBeGreaterThan(RECAP_POINTS[1]![0]);
    expect(moved[1]![1]).toBeLessThan(RECAP_POINTS[1]![1]);
    expect(await handleNames(page)).toEqual(moved.map((p, i) => name(i, p)));
    // One arrow key moves the last point left by 1% of the box's width, 8.
    await on(page, "circle.handle").nth(3).focus();
    await page.keyboard.press("ArrowLeft");
    const first = moved.slice(0, 3).map((p) => p.join(","));
    await expect.poll(() => params(page).get("p")).toBe(`${first.join(";")};7.42,0.7`);
    const names = await handleNames(page);
    const curve = await on(page, "path.curve").first().getAttribute("d");
    const fresh = await open(page.url());
    expect(await handleNames(fresh.page)).toEqual(names);
    expect(await on(fresh.page, "path.curve").first().getAttribute("d")).toBe(curve);
    // The deck's Reset brings the lecture's points back, and the link loses them.
    await on(fresh.page, ".slide-reset").click();
    await expect.poll(() => handleNames(fresh.page)).toEqual(RECAP_POINTS.map((p, i) => name(i, p)));
    await expect.poll(() => fresh.page.url()).toMatch(new RegExp(String.raw`#/${SLIDE["Re-Cap"]}$`));
    expect(errors).toEqual([]);
    expect(fresh.errors).toEqual([]);
    await page.context().close();
    await fresh.page.context().close();

    const bad = await open(url("Re-Cap", "?p=1,2;3"));
    await expect
      .poll(() => toast(bad.page))
      .toBe(
        'The control points in this link ("1,2;3") cannot be read: point 2 ("3") is not a pair of numbers x,y.' +
          firstVisit,
      );
    expect(await handleNames(bad.page)).toEqual(RECAP_POINTS.map((p, i) => name(i, p)));
    // A point outside the box is moved to its edge, as a drag would.
    await bad.page.goto(url("Re-Cap", "?p=0.5,0.5;1.5,3.5;5.5,3.6;9,-1"));
    await expect.poll(() => on(bad.page, "circle.handle").nth(3).getAttribute("aria-label")).toBe("p3 at (8.00, 0.00)");
    await bad.page.context().close();
  });
});

describe("The de Casteljau procedure", () => {
  it("names the control points, and f(t) once the last level has it, off the curve and the levels", async () => {
    const { page, errors } = await open(url("The de Casteljau procedure", "/2"));
    expect(await on(page, ".point-labels text").allTextContents()).toEqual(["p₀", "p₁", "p₂", "p₃"]);
    expect(await on(page, ".value-name text").count()).toBe(0);
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, ".value-name text").allTextContents()).toEqual(["f(2/5)"]);
    // The name's box holds no sample of the curve.
    const onCurve = await on(page, "svg.figure").evaluate((svg) => {
      const box = svg.querySelector(".value-name text")!.getBoundingClientRect();
      const path = svg.querySelector<SVGPathElement>("path.curve")!;
      const m = path.getScreenCTM()!;
      const length = path.getTotalLength();
      for (let k = 0; k <= 200; k++) {
        const p = path.getPointAtLength((length * k) / 200).matrixTransform(m);
        if (p.x >= box.left && p.x <= box.right && p.y >= box.top && p.y <= box.bottom) return true;
      }
      return false;
    });
    expect(onCurve).toBe(false);
    await on(page, ".t-slider input").fill("0.85");
    await expect.poll(() => on(page, ".value-name text").allTextContents()).toEqual(["f(17/20)"]);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  /** What the slide says at each level, from the kernel's construction. */
  const status = (t: number, points: readonly Point[], level: number) => {
    const dc = deCasteljau(points, t);
    if (level === 0) return `t = ${formatFraction(t)}: ${points.length} control points, 3 levels to go.`;
    const made = dc.levels.slice(1, level + 1).reduce((s, l) => s + l.length, 0);
    if (level < 3) return `Level ${level}: ${dc.levels[level]!.length} points, ${made} interpolations so far.`;
    const [x, y] = dc.value;
    return (
      `Level 3: one point, f(${formatFraction(t)}) = (${fixed(x!)}, ${fixed(y!)}), ` +
      `after ${dc.interpolations} interpolations.`
    );
  };

  it("builds de Casteljau's levels from the kernel and ends in f(t) after n(n+1)/2 interpolations", async () => {
    const { page, errors } = await open(url("The de Casteljau procedure", "/3"));
    expect(await on(page, ".eval-status").innerText()).toBe(status(0.4, RECAP_POINTS, 3));
    expect(await on(page, "g.level").count()).toBe(3);
    expect(await on(page, "g.level.final circle").getAttribute("r")).toBe("8");
    await on(page, ".t-slider input").fill("0.5");
    await expect.poll(() => on(page, ".eval-status").innerText()).toBe(status(0.5, RECAP_POINTS, 3));
    await expect
      .poll(() => page.url())
      .toMatch(new RegExp(String.raw`#/${SLIDE["The de Casteljau procedure"]}/3\?t=1/2$`));
    await page.goto(url("The de Casteljau procedure", "/1?t=5"));
    await expect
      .poll(() => toast(page))
      .toBe(`The parameter t in this link ("5") must be a number from 0 to 1.${kept}`);
    // The refused parameter leaves the address; what is on screen stays.
    await expect
      .poll(() => page.url())
      .toMatch(new RegExp(String.raw`#/${SLIDE["The de Casteljau procedure"]}/1\?t=1/2$`));
    expect(await on(page, ".t-slider output").innerText()).toBe("1/2");
    expect(await on(page, ".eval-status").innerText()).toBe(status(0.5, RECAP_POINTS, 1));
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("opens t and the points of a link at every level", async () => {
    const points: Point[] = [
      [1, 1],
      [2, 3],
      [6, 3],
      [7, 1],
    ];
    const edits = `?t=1/4&p=${points.map((p) => p.join(",")).join(";")}`;
    const { page, errors } = await open(url("The de Casteljau procedure", `/0${edits}`));
    expect(await handleNames(page)).toEqual(
      points.map((p, i) => `p${i} at (${p[0]!.toFixed(2)}, ${p[1]!.toFixed(2)})`),
    );
    expect(await on(page, ".t-slider output").innerText()).toBe("1/4");
    for (let level = 0; level <= 3; level++) {
      if (level > 0) await page.keyboard.press("ArrowRight");
      await expect.poll(() => on(page, ".eval-status").innerText()).toBe(status(0.25, points, level));
      expect(await on(page, "g.level").count()).toBe(level);
    }
    await expect
      .poll(() => page.url())
      .toMatch(new RegExp(String.raw`#/${SLIDE["The de Casteljau procedure"]}/3\?t=1/4&p=1,1;2,3;6,3;7,1$`));
    await page.goto(url("The de Casteljau procedure", "/2?t=1/4&p=1,1;2,3"));
    await expect
      .poll(() => toast(page))
      .toBe(`The control points in this link ("1,1;2,3") must have 4 points; it has 2.${kept}`);
    expect(await on(page, ".eval-status").innerText()).toBe(status(0.25, points, 2));
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe("The General Case", () => {
  const labels = (knots: readonly number[], degree: number) =>
    greville(knots, degree).map((v, i) => `ξ${sub(i + 1)}=${formatFraction(v)}`);

  it("writes the ξᵢ under the line in rows that do not overlap, and the correction under the figure", async () => {
    const { page, errors } = await open(url("The General Case", "/3?knots=0,0,0,1,2,2,4,4,4&degree=3"));
    const b = [0, 0, 0, 1, 2, 2, 4, 4, 4];
    await expect.poll(() => on(page, ".xi-label").allTextContents()).toEqual(labels(b, 3));
    const boxes = await on(page, ".xi-label, text.tick").evaluateAll((ts) =>
      ts.map((t) => {
        const r = t.getBoundingClientRect();
        return { l: r.left, r: r.right, t: r.top, b: r.bottom };
      }),
    );
    for (const [i, p] of boxes.entries())
      for (const q of boxes.slice(i + 1))
        expect(p.r <= q.l || q.r <= p.l || p.b <= q.t || q.b <= p.t, JSON.stringify([p, q])).toBe(true);
    const correction = on(page, ".correction");
    expect(await correction.isVisible()).toBe(true);
    expect(await correction.evaluate((c) => c.closest(".column-figure") !== null)).toBe(true);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("drops each average of D knots onto the line, and reads a typed knot vector", async () => {
    const { page, errors } = await open(url("The General Case", "/3"));
    expect(await on(page, "g.window").count()).toBe(5);
    expect(await readText(on(page, "p").filter({ hasText: "Thus" }))).toBe(
      `Thus Gr = \\{${greville(O.knots, O.degree).map(fractionTex).join(", ")}\\}.`,
    );
    expect(await on(page, ".xi-label").allTextContents()).toEqual(labels(O.knots, O.degree));
    await on(page, ".knot-example", { hasText: /^S$/ }).click();
    await expect.poll(() => on(page, "g.window").count()).toBe(4);
    expect(await on(page, ".xi-label").allTextContents()).toEqual(labels(S.knots, S.degree));
    await expect
      .poll(() => page.url())
      .toMatch(new RegExp(String.raw`#/${SLIDE["The General Case"]}/3\?knots=0,0,0,1,1,1&degree=3$`));
    await on(page, ".knot-text").fill("0 0 0 1 1");
    const problems = checkKnots([0, 0, 0, 1, 1], 3).map((p) => p.message);
    expect(problems.length).toBeGreaterThan(0);
    await expect
      .poll(() => on(page, ".knot-message").innerText())
      .toBe(`${problems.join(" ")} The figures still show [0, 0, 0, 1, 1, 1], degree 3.`);
    expect(await on(page, "g.window").count()).toBe(4);
    expect(params(page).get("knots")).toBe("0,0,0,1,1,1");
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("opens the knot vector of a link, window by window, and refuses one that breaks the rules", async () => {
    const knots = [0, 0, 1, 2, 2];
    const { page, errors } = await open(url("The General Case", "/1?knots=0,0,1,2,2&degree=2"));
    expect(await on(page, ".knot-text").inputValue()).toBe("[0, 0, 1, 2, 2]");
    expect(await on(page, ".knot-degree").inputValue()).toBe("2");
    expect(await on(page, ".xi-label").allTextContents()).toEqual(labels(knots, 2).slice(0, 1));
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, ".xi-label").allTextContents()).toEqual(labels(knots, 2));
    await page.keyboard.press("ArrowRight");
    await expect
      .poll(() => readText(on(page, "li").first()))
      .toBe(`|Gr| = ${greville(knots, 2).length} = m - D + 1 = 5 - 2 + 1.`);
    expect(errors).toEqual([]);
    await page.context().close();

    const bad = await open(url("The General Case", "/3?knots=0,0,0,1,1&degree=3"));
    const problems = checkKnots([0, 0, 0, 1, 1], 3).map((p) => p.message);
    await expect
      .poll(() => toast(bad.page))
      .toBe(`The knot vector in this link was refused: ${problems.join(" ")}${firstVisit}`);
    expect(await on(bad.page, ".xi-label").allTextContents()).toEqual(labels(O.knots, O.degree));
    expect(await on(bad.page, ".knot-text").inputValue()).toBe("[0, 0, 0, 2, 4, 4, 4]");
    await bad.page.context().close();
  });
});

describe("The Control Polygon", () => {
  const xi = greville(O.knots, O.degree);
  const valueNames = (values: readonly number[]) =>
    values.map((v, i) => `control value ${i + 1} at ξ${sub(i + 1)} = ${formatFraction(xi[i]!)}: ${v.toFixed(2)}`);
  const describes = (values: readonly number[]) =>
    `Gr(O) = {${xi.map(formatFraction).join(", ")}} on the real line, with the control values ` +
    `${values.map((v) => v.toFixed(2)).join(", ")} over them, and the curve they control.`;
  const functionFigure = (page: Page) => on(page, ".column-figure svg.figure").first();
  const planeFigure = (page: Page) => on(page, ".column-figure svg.figure").nth(1);

  it("starts with the knots of O on the line, then Gr(O), then the named points", async () => {
    const { page, errors } = await open(url("The Control Polygon", "/0"));
    // Step 0: a dot for each knot of O (0 and 4 three times, 2 once), the ticks at the knots.
    expect(await on(page, "circle.knot-dot").count()).toBe(O.knots.length);
    expect(await on(page, "text.tick-x").allTextContents()).toEqual(["0", "2", "4"]);
    expect(await on(page, ".xi-mark").count()).toBe(0);
    expect(await on(page, "circle.handle").first().isVisible()).toBe(false);
    const caption = on(page, ".caption");
    expect(await readText(caption)).toBe("The knots of \\beta = O = [0,0,0,2,4,4,4] on the real line, a dot for each.");
    await page.keyboard.press("ArrowRight");
    await expect
      .poll(() => readText(caption))
      .toBe(
        `Gr(O) = \\{${xi.map(fractionTex).join(", ")}\\}, averages of 3 consecutive knots: 2/3 and 10/3 are no knots.`,
      );
    expect(await on(page, ".xi-mark text").allTextContents()).toEqual(
      xi.map((v, i) => `ξ${sub(i + 1)}=${formatFraction(v)}`),
    );
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, "circle.handle").first().isVisible()).toBe(true);
    expect(await on(page, ".point-labels text:visible").allTextContents()).toEqual(["p₁", "p₂", "p₃", "p₄", "p₅"]);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("drags control values over Gr, and the same points as a plane curve", async () => {
    const { page, errors } = await open(url("The Control Polygon", "/3"));
    expect(await functionFigure(page).getAttribute("aria-label")).toBe(describes(O_VALUES));
    await drag(page, "circle.handle", 2, 0, -50);
    await expect.poll(() => params(page).get("v")).not.toBeNull();
    const dragged = params(page).get("v")!.split(",").map(Number);
    expect(dragged.filter((_v, i) => i !== 2)).toEqual(O_VALUES.filter((_v, i) => i !== 2));
    expect(dragged[2]).toBeGreaterThan(O_VALUES[2]!);
    expect(await handleNames(page)).toEqual(valueNames(dragged));
    expect(await functionFigure(page).getAttribute("aria-label")).toBe(describes(dragged));

    await on(page, "button", { hasText: "Plane curve / function" }).click();
    await expect.poll(() => planeFigure(page).isVisible()).toBe(true);
    expect(await functionFigure(page).isVisible()).toBe(false);
    // The plane points start where the control values stood: (ξᵢ, pᵢ), 3 decimals in the link.
    const start = xi.map((x, i) => `${Math.round(x * 1000) / 1000},${dragged[i]}`).join(";");
    await expect.poll(() => params(page).get("plane")).toBe(start);
    await drag(page, "circle.handle:visible", 1, 40, 0);
    await expect.poll(() => params(page).get("plane")).not.toBe(start);
    const plane = params(page)
      .get("plane")!
      .split(";")
      .map((q) => q.split(",").map(Number));
    expect(plane[1]![0]).toBeGreaterThan(xi[1]!);
    expect(await planeFigure(page).getAttribute("aria-label")).toBe(
      "The same knot vector O with 5 control points in the plane: " +
        `${plane.map((p) => `(${p[0]!.toFixed(1)}, ${p[1]!.toFixed(1)})`).join(", ")}.`,
    );
    await on(page, "button", { hasText: "Plane curve / function" }).click();
    await expect.poll(() => functionFigure(page).isVisible()).toBe(true);
    await expect.poll(() => params(page).get("plane")).toBeNull();
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("moves a value by 1% with an arrow key, shows the switch at its step, and resets with Reset", async () => {
    const { page, errors } = await open(url("The Control Polygon", "/2"));
    expect(await on(page, "button", { hasText: "Plane curve / function" }).isVisible()).toBe(false);
    expect(await functionFigure(page).getAttribute("aria-label")).toBe(
      describes(O_VALUES).replace(", and the curve they control", ""),
    );
    await on(page, "circle.handle").nth(2).focus();
    await page.keyboard.press("ArrowUp");
    await expect.poll(() => params(page).get("v")).toBe("0.5,2.6,0.84,2.9,1.3");
    expect(await handleNames(page)).toEqual(valueNames([0.5, 2.6, 0.84, 2.9, 1.3]));
    await page.locator("section.slide:not([hidden]) h2").focus();
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => on(page, "button", { hasText: "Plane curve / function" }).isVisible()).toBe(true);
    await on(page, ".slide-reset").click();
    await expect.poll(() => handleNames(page)).toEqual(valueNames(O_VALUES));
    await expect.poll(() => page.url()).toMatch(new RegExp(String.raw`#/${SLIDE["The Control Polygon"]}/3$`));
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("opens control values and plane points from a link, and refuses values it cannot show", async () => {
    const { page, errors } = await open(url("The Control Polygon", "/3?v=1,1.5,2,1.5,1"));
    expect(await handleNames(page)).toEqual(valueNames([1, 1.5, 2, 1.5, 1]));
    const points = [
      [0, 1],
      [1, 2],
      [2, 3],
      [3, 2],
      [4, 1],
    ];
    await page.goto(url("The Control Polygon", `/3?plane=${points.map((p) => p.join(",")).join(";")}`));
    await expect.poll(() => planeFigure(page).isVisible()).toBe(true);
    expect(await handleNames(page)).toEqual(
      points.map((p, i) => `control point ${i + 1} at (${p[0]!.toFixed(2)}, ${p[1]!.toFixed(2)})`),
    );
    expect(errors).toEqual([]);
    await page.context().close();

    const bad = await open(url("The Control Polygon", "/3?v=0,0,9,0,0"));
    await expect
      .poll(() => toast(bad.page))
      .toBe(
        `The control values in this link ("0,0,9,0,0") must hold numbers between -0.5 and 3.5; 9 is not.${firstVisit}`,
      );
    expect(await handleNames(bad.page)).toEqual(valueNames(O_VALUES));
    await expect.poll(() => bad.page.url()).toMatch(new RegExp(String.raw`#/${SLIDE["The Control Polygon"]}/3$`));
    await bad.page.goto(url("The Control Polygon", "/3?plane=1,2"));
    await expect
      .poll(() => toast(bad.page))
      .toBe(`The plane points in this link ("1,2") must have 5 points; it has 1.${kept}`);
    expect(await functionFigure(bad.page).isVisible()).toBe(true);
    expect(await handleNames(bad.page)).toEqual(valueNames(O_VALUES));
    await bad.page.context().close();
  });
});
