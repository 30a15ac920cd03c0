import { describe, expect, it } from "vitest";
import { actionOf } from "../../src/deck/keys.js";
import {
  DEFAULT_VIEW,
  formatStored,
  initialView,
  nextTheme,
  parseStored,
  parseTheme,
  shownTheme,
  ZOOM_STEPS,
  zoomStep,
} from "../../src/deck/view.js";

const key = (k: string, shift = false) => ({ key: k, shiftKey: shift, ctrlKey: false, metaKey: false, altKey: false });

describe("the view settings", () => {
  it("cycle the theme with T from the one on screen: light, dark, high contrast, light", () => {
    expect(nextTheme("light")).toBe("dark");
    expect(nextTheme("dark")).toBe("contrast");
    expect(nextTheme("contrast")).toBe("light");
    expect(["t", "T"].map((k) => actionOf(key(k)))).toEqual(["theme", "theme"]);
  });

  it("resolve a choice of the system's theme by what the system asks for, high contrast first", () => {
    expect(shownTheme("system", { dark: false, moreContrast: false })).toBe("light");
    expect(shownTheme("system", { dark: true, moreContrast: false })).toBe("dark");
    expect(shownTheme("system", { dark: true, moreContrast: true })).toBe("contrast");
    expect(shownTheme("light", { dark: true, moreContrast: true })).toBe("light");
  });

  it("zoom by the steps 1, 1.25, 1.5, 1.75, 2, never below 1 nor above 2", () => {
    expect(ZOOM_STEPS).toEqual([1, 1.25, 1.5, 1.75, 2]);
    let z = 1;
    const up: number[] = [];
    for (let i = 0; i < 6; i++) up.push((z = zoomStep(z, 1)));
    expect(up).toEqual([1.25, 1.5, 1.75, 2, 2, 2]);
    const down: number[] = [];
    for (let i = 0; i < 6; i++) down.push((z = zoomStep(z, -1)));
    expect(down).toEqual([1.75, 1.5, 1.25, 1, 1, 1]);
    // A value between the steps moves from the nearest one.
    expect(zoomStep(1.3, 1)).toBe(1.5);
    expect(["+", "=", "-", "_"].map((k) => actionOf(key(k, k === "+" || k === "_")))).toEqual([
      "larger",
      "larger",
      "smaller",
      "smaller",
    ]);
    // Ctrl + and Ctrl - stay the browser's own zoom.
    expect(actionOf({ ...key("+"), ctrlKey: true })).toBe(null);
  });

  it("read the stored settings back, and the default from anything unreadable", () => {
    const kept = { theme: "contrast" as const, zoom: 1.5 };
    expect(parseStored(formatStored(kept))).toEqual(kept);
    expect(parseStored(null)).toEqual(DEFAULT_VIEW);
    for (const bad of ["", "{", "null", "3", '{"theme":"purple","zoom":"big"}', '{"zoom":1e999}'])
      expect(parseStored(bad)).toEqual(DEFAULT_VIEW);
    expect(parseStored('{"theme":"dark","zoom":7}')).toEqual({ theme: "dark", zoom: 2 });
  });

  it("take a theme from the address over the stored one, and say what a wrong one should be", () => {
    const stored = formatStored({ theme: "light", zoom: 1.25 });
    expect(initialView(stored, "?theme=dark")).toEqual({ view: { theme: "dark", zoom: 1.25 }, problem: null });
    expect(initialView(stored, "?embed&theme=High-Contrast").view.theme).toBe("contrast");
    expect(initialView(stored, "?embed")).toEqual({ view: { theme: "light", zoom: 1.25 }, problem: null });
    expect(initialView(null, "?theme=sepia")).toEqual({
      view: DEFAULT_VIEW,
      problem: '"theme=sepia" is no theme: the deck has light, dark, contrast, system.',
    });
    expect(parseTheme(" Dark ")).toBe("dark");
    expect(parseTheme("")).toBe(null);
  });
});
