/**
 * What a visual audit found missing on the figures of slides 28 to 41: names for what only colour told apart,
 * polygons that read as curves, labels on lines, axes without values. Each test looks at what a reader sees:
 * the texts, their boxes on screen, and the computed dash patterns.
 */
import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { fixed } from "../../src/figures/fraction.js";
import { deBoorTable, type DeBoorCell } from "../../src/kernel/index.js";
import { B, B_VALUES, functionSpline } from "../../src/lecture/index.js";
import { on, SLIDE, url, useBrowser } from "./harness.js";

const { open } = useBrowser();

interface Box {
  x: number;
  y: number;
  width: number;
  height: number;
}
const meet = (a: Box, b: Box) =>
  a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
/** Pairs of boxes that overlap, by their texts. */
const overlaps = (labels: { text: string; box: Box }[]) =>
  labels.flatMap((a, i) =>
    labels
      .slice(i + 1)
      .filter((b) => meet(a.box, b.box))
      .map((b) => `${a.text} / ${b.text}`),
  );

/** The texts that match `selector` on the visible slide and are not in a hidden layer, with their boxes. */
const shownTexts = (page: Page, selector: string) =>
  on(page, selector).evaluateAll((els) =>
    els
      .filter((e) => e.closest(".layer-hidden") === null && (e.textContent ?? "") !== "")
      .map((e) => {
        const r = e.getBoundingClientRect();
        return { text: e.textContent ?? "", box: { x: r.x, y: r.y, width: r.width, height: r.height } };
      }),
  );

/** The computed dash pattern of each element that matches. */
const dashes = (page: Page, selector: string) =>
  on(page, selector).evaluateAll((els) => els.map((e) => getComputedStyle(e).strokeDasharray));

const go = (page: Page, hash: string) => page.evaluate((h) => (location.hash = h), hash);

describe("Basis Functions: any knot vector: names, and a sum of its own", () => {
  it("names every basis function (and, at the step, the sum) apart, and dashes the sum as no function", async () => {
    const { page, errors } = await open(url("Basis Functions: any knot vector"));
    const names = () => shownTexts(page, "g.basis-name text");
    expect((await names()).map((n) => n.text)).toEqual(["f₀", "f₁", "f₂", "f₃", "f₄", "f₅", "f₆"]);
    expect(overlaps(await names())).toEqual([]);
    await page.keyboard.press("ArrowRight");
    await expect.poll(async () => (await names()).map((n) => n.text)).toContain("sum");
    expect(overlaps(await names())).toEqual([]);
    // Each name beside its own function: near the highest point of its path on screen.
    const far = await on(page, "path.basis").evaluateAll((paths) => {
      const labels = [...document.querySelectorAll("section.slide:not([hidden]) g.basis-name text")];
      return paths.flatMap((p, i) => {
        const path = p as SVGPathElement;
        const m = path.getScreenCTM()!;
        let top = { x: 0, y: Infinity };
        for (let s = 0; s <= path.getTotalLength(); s += 2) {
          const q = path.getPointAtLength(s);
          const y = m.b * q.x + m.d * q.y + m.f;
          if (y < top.y) top = { x: m.a * q.x + m.c * q.y + m.e, y };
        }
        const r = labels[i]!.getBoundingClientRect();
        const dx = Math.max(r.left - top.x, 0, top.x - r.right);
        const dy = Math.max(r.top - top.y, 0, top.y - r.bottom);
        return Math.hypot(dx, dy) > 24 ? [`f${i}: ${Math.round(Math.hypot(dx, dy))} px off its peak`] : [];
      });
    });
    expect(far).toEqual([]);
    const [sum] = await dashes(page, "path.basis-sum");
    expect(sum).not.toBe("none");
    // Not a scaled copy of a function's pattern either: a rhythm of its own (dash, dot, dot).
    const rhythm = (d: string) => (d === "none" ? 0 : d.split(",").length);
    const own = (await dashes(page, "path.basis")).map(rhythm);
    expect(own.length).toBe(7);
    expect(own).not.toContain(rhythm(sum!));
    expect(errors).toEqual([]);
  });
});

describe("Decoupling: a Bézier piece's polygon reads as a polygon", () => {
  for (const [title, steps] of [
    ["Decoupling: the insertions", [5]],
    ["Decoupling: the Bézier pieces", [1, 2, 3]],
  ] as const) {
    it(`${title}: the polygons dashed, each as its interval on the knot strip; the curves solid`, async () => {
      const { page, errors } = await open(url(title, `/${steps[0]}`));
      for (const step of steps) {
        await go(page, `#/${SLIDE[title]}/${step}`);
        await expect.poll(() => on(page, "g.bezier-piece polyline").count()).toBe(3);
        const polygons = await dashes(page, "g.bezier-piece polyline");
        expect(polygons.filter((d) => d === "none")).toEqual([]);
        // Neighbours differ in pattern; each polygon's pattern is its interval's on the strip.
        expect(new Set(polygons).size).toBe(3);
        expect(await dashes(page, "line.strip-interval")).toEqual(polygons);
        const curves = await dashes(page, "path.curve:not([d='']), path.piece-curve[d]");
        expect(curves.length).toBeGreaterThan(0);
        expect(curves.filter((d) => d !== "none")).toEqual([]);
      }
      expect(errors).toEqual([]);
    });
  }
});

describe("de Boor's Triangular Table: every point the table names is named on the figure", () => {
  const spline = functionSpline(B, B_VALUES);
  const name = (c: DeBoorCell) =>
    `p${[...String(c.index + 1)].map((d) => "₀₁₂₃₄₅₆₇₈₉"[Number(d)]).join("")}` +
    (c.column === 0 ? "" : [...String(c.column)].map((d) => "⁰¹²³⁴⁵⁶⁷⁸⁹"[Number(d)]).join(""));

  /** Each figure name with its box, and the box of its own dot. */
  const named = (page: Page) =>
    on(page, "g.cell-point").evaluateAll((gs) =>
      gs.map((g) => {
        const box = (e: Element) => {
          const r = e.getBoundingClientRect();
          return { x: r.x, y: r.y, width: r.width, height: r.height };
        };
        return {
          text: g.querySelector("text")!.textContent ?? "",
          box: box(g.querySelector("text")!),
          dot: box(g.querySelector("circle.cell-dot")!),
        };
      }),
    );

  for (const [t, where, viewport] of [
    [3, "on the stage", { width: 1280, height: 764 }],
    [1.3, "on the stage", { width: 1280, height: 764 }],
    [0.5, "on the stage", { width: 1280, height: 764 }],
    [3, "on a phone", { width: 390, height: 844 }],
  ] as const)
    it(`at t = ${t} ${where}, at every step: each name by its own dot, nearer it than any other`, async () => {
      const table = deBoorTable(spline, t);
      const { page, errors } = await open(url("de Boor's Triangular Table", `/0?t=${t}`), { viewport });
      for (let step = 0; step <= 4; step++) {
        if (step > 0) await page.keyboard.press("ArrowRight");
        const shown = Math.min(step, table.columns.length - 1);
        const expected = table.columns.slice(0, shown + 1).flat();
        await expect.poll(async () => (await named(page)).map((n) => n.text).sort()).toEqual(expected.map(name).sort());
        // The table says the same names.
        const cells = await on(page, ".de-boor-table td.cell").allTextContents();
        expect(cells.filter((c) => c !== "").sort()).toEqual(
          expected.map((c) => `${name(c)} = ${fixed(c.point[0]!)}`).sort(),
        );
        const labels = await named(page);
        expect(overlaps(labels)).toEqual([]);
        const dots = labels.map((l) => ({ text: `dot of ${l.text}`, box: l.dot }));
        const onDots = labels.flatMap((l) =>
          dots.filter((d) => meet(l.box, d.box)).map((d) => `${l.text} on ${d.text}`),
        );
        expect(onDots).toEqual([]);
        // Each name next to its own dot (within about a label's height).
        const far = labels.filter((l) => {
          const dx = Math.max(l.box.x - (l.dot.x + l.dot.width), 0, l.dot.x - (l.box.x + l.box.width));
          const dy = Math.max(l.box.y - (l.dot.y + l.dot.height), 0, l.dot.y - (l.box.y + l.box.height));
          return Math.hypot(dx, dy) > 20;
        });
        expect(far.map((l) => l.text)).toEqual([]);
        // And nearer its own dot than any other point's (a point at the same spot aside): whose name it is is clear.
        const centre = (b: Box): [number, number] => [b.x + b.width / 2, b.y + b.height / 2];
        const away = (b: Box, [x, y]: [number, number]) =>
          Math.hypot(Math.max(b.x - x, 0, x - b.x - b.width), Math.max(b.y - y, 0, y - b.y - b.height));
        const misleading = labels.flatMap((l) => {
          const own = centre(l.dot);
          return labels
            .filter((o) => o !== l && Math.hypot(centre(o.dot)[0] - own[0], centre(o.dot)[1] - own[1]) > 2)
            .filter((o) => away(l.box, centre(o.dot)) < away(l.box, own))
            .map((o) => `${l.text} nearer ${o.text}'s dot`);
        });
        expect(misleading).toEqual([]);
        // The names are figure labels: at least 16 px on the stage, 12 on a phone.
        const sizes = await on(page, "g.cell-point text").evaluateAll((els) =>
          els.map((e) => parseFloat(getComputedStyle(e).fontSize) * (e as SVGGraphicsElement).getScreenCTM()!.a),
        );
        expect(Math.min(...sizes)).toBeGreaterThanOrEqual(viewport.width < 500 ? 12 : 16);
      }
      expect(errors).toEqual([]);
    });
});

describe("End Conditions: Clamped: the ends marked by more than colour", () => {
  for (const [where, viewport] of [
    ["on the stage", { width: 1280, height: 764 }],
    ["on a phone", { width: 390, height: 844 }],
  ] as const)
    it(`names each end's stack of knots on the axis from the step that marks them, ${where}`, async () => {
      const { page, errors } = await open(url("End Conditions: Clamped"), { viewport });
      expect(await shownTexts(page, "text.end-name")).toEqual([]);
      await page.keyboard.press("ArrowRight");
      await expect
        .poll(async () => (await shownTexts(page, "text.end-name")).map((n) => n.text))
        .toEqual(["b₁ = b₂ = b₃", "b₇ = b₈ = b₉"]);
      // Under the stacks at 0 and 4, inwards, clear of the dots and the values of the axis.
      const names = await shownTexts(page, "text.end-name");
      const dots = await on(page, ".knot-dot").evaluateAll((els) =>
        els.map((e) => {
          const r = e.getBoundingClientRect();
          return { text: "dot", box: { x: r.x, y: r.y, width: r.width, height: r.height } };
        }),
      );
      const values = await shownTexts(page, ".knot-stacks text.knot-value");
      expect(overlaps([...names, ...dots, ...values]).filter((p) => p.includes("="))).toEqual([]);
      // Each starts under its stack and runs inwards: from the middle of the first, up to the middle of the last.
      const stacks = await on(page, ".end-knot").evaluateAll((els) =>
        els.map((e) => e.getBoundingClientRect()).map((r) => r.x + r.width / 2),
      );
      expect(names[0]!.box.x).toBeGreaterThan(stacks[0]! - 1);
      expect(names[0]!.box.x).toBeLessThan(stacks[0]! + 4);
      expect(names[1]!.box.x + names[1]!.box.width).toBeLessThan(stacks[1]! + 1);
      expect(names[1]!.box.x + names[1]!.box.width).toBeGreaterThan(stacks[1]! - 4);
      // Inside the figure's box: nothing drawn past its lower edge.
      const figure = await on(page, "svg.figure").nth(1).boundingBox();
      for (const n of names) expect(n.box.y + n.box.height).toBeLessThanOrEqual(figure!.y + figure!.height + 1);
      expect(errors).toEqual([]);
    });
});

describe("End Conditions: Closed: the repeats' names off the new leg", () => {
  it("keeps p₁ = p₈ (and the other names) off the dashed leg p₇p₁", async () => {
    const { page, errors } = await open(url("End Conditions: Closed", "/1"));
    await expect.poll(() => on(page, "line.wrap-edge").count()).toBe(1);
    const crossing = await on(page, "line.wrap-edge").evaluate((line) => {
      const l = line as SVGLineElement;
      const m = l.getScreenCTM()!;
      const [x1, y1, x2, y2] = ["x1", "y1", "x2", "y2"].map((a) => Number(l.getAttribute(a)));
      const labels = [...document.querySelectorAll("section.slide:not([hidden]) .point-label")];
      return labels.flatMap((t) => {
        const r = t.getBoundingClientRect();
        for (let k = 0; k <= 100; k++) {
          const x = x1! + ((x2! - x1!) * k) / 100;
          const y = y1! + ((y2! - y1!) * k) / 100;
          const sx = m.a * x + m.c * y + m.e;
          const sy = m.b * x + m.d * y + m.f;
          if (sx > r.left && sx < r.right && sy > r.top && sy < r.bottom) return [t.textContent];
        }
        return [];
      });
    });
    expect(crossing).toEqual([]);
    expect(errors).toEqual([]);
  });
});

describe("Subdivision: Corner Cutting: values on the knot axis at every level", () => {
  it("writes at least the end values under the knots, also when there are too many to write them all", async () => {
    const { page, errors } = await open(url("Subdivision: Corner Cutting"));
    for (let step = 0; step <= 4; step++) {
      if (step > 0) await page.keyboard.press("ArrowRight");
      await expect
        .poll(async () => {
          const values = (await shownTexts(page, "text.knot-value")).map((v) => v.text);
          return [values[0], values[values.length - 1]];
        })
        .toEqual(["0", "5"]);
      expect(overlaps(await shownTexts(page, "text.knot-value"))).toEqual([]);
    }
    expect(errors).toEqual([]);
  });
});
