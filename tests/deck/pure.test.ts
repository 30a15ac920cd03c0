import { describe, expect, it } from "vitest";
import { actionOf } from "../../src/deck/keys.js";
import { formatHash, parseHash } from "../../src/deck/location.js";
import { formatFraction, fractionTex, toFraction } from "../../src/figures/fraction.js";
import { parseKnotText } from "../../src/figures/parseKnots.js";
import { greville } from "../../src/kernel/index.js";

const key = (k: string, shift = false) => ({ key: k, shiftKey: shift, ctrlKey: false, metaKey: false, altKey: false });

describe("the URL hash", () => {
  const shape = [0, 4, 4];
  it("reads #/N and #/N/S, with a slide's edited state after ?", () => {
    const r = parseHash("#/3/2?knots=0,0,0,1,1,1&degree=3", shape);
    expect(r.ok && [r.location.slide, r.location.step, r.location.params.get("knots")]).toEqual([3, 2, "0,0,0,1,1,1"]);
    const plain = parseHash("#/2", shape);
    expect(plain.ok && [plain.location.slide, plain.location.step]).toEqual([2, 0]);
    const empty = parseHash("", shape);
    expect(empty.ok && empty.location.slide).toBe(1);
  });
  it("refuses what does not exist, saying why", () => {
    expect(parseHash("#/4", shape)).toEqual({ ok: false, message: "There is no slide 4: the deck has slides 1 to 3." });
    expect(parseHash("#/0", shape)).toMatchObject({ ok: false });
    expect(parseHash("#/1/1", shape)).toEqual({ ok: false, message: "Slide 1 has no steps; there is no step 1." });
    expect(parseHash("#/2/5", shape)).toEqual({ ok: false, message: "Slide 2 has steps 0 to 4; there is no step 5." });
    const two = parseHash("#/two", shape);
    expect(two.ok).toBe(false);
    expect(two.ok ? "" : two.message).toMatch(/expects #\/slide or #\/slide\/step/);
  });
  it("writes the shortest hash for a place", () => {
    expect(formatHash(2, 0)).toBe("#/2");
    expect(formatHash(2, 3)).toBe("#/2/3");
    expect(formatHash(3, 1, { knots: "0,1/3", p: "1,2;3,4" })).toBe("#/3/1?knots=0,1/3&p=1,2;3,4");
    expect(formatHash(3, 0, { t: "a&b=c" })).toBe("#/3?t=a%26b%3Dc");
  });
});

describe("the keys", () => {
  it("map as reveal.js users expect", () => {
    expect(["ArrowRight", " ", "PageDown", "n", "N"].map((k) => actionOf(key(k)))).toEqual(Array(5).fill("next"));
    expect(["ArrowLeft", "PageUp", "p", "P"].map((k) => actionOf(key(k)))).toEqual(Array(4).fill("previous"));
    expect(actionOf(key(" ", true))).toBe("previous");
    expect([
      actionOf(key("Home")),
      actionOf(key("End")),
      actionOf(key("f")),
      actionOf(key("o")),
      actionOf(key("Escape")),
      actionOf(key("g")),
      actionOf(key("?")),
    ]).toEqual(["first", "last", "fullscreen", "contents", "close", "goto", "help"]);
  });
  it("leave shortcuts with Ctrl, Alt or Meta to the browser", () => {
    expect(actionOf({ ...key("p"), ctrlKey: true })).toBeNull();
    expect(actionOf({ ...key("ArrowRight"), altKey: true })).toBeNull();
    expect(actionOf(key("x"))).toBeNull();
  });
});

describe("exact fractions", () => {
  it("writes the lecture's Greville abscissae of O as 0, 2/3, 2, 10/3, 4", () => {
    expect(greville([0, 0, 0, 2, 4, 4, 4], 3).map(formatFraction)).toEqual(["0", "2/3", "2", "10/3", "4"]);
    expect(formatFraction(4 / 3)).toBe("4/3");
    expect(formatFraction(-0.5)).toBe("-1/2");
  });
  it("falls back to decimals for numbers that are no simple fraction", () => {
    expect(toFraction(Math.PI)).toBeNull();
    expect(formatFraction(Math.SQRT2)).toBe("1.4142");
    expect(fractionTex(2 / 3)).toBe("\\tfrac{2}{3}");
    expect(fractionTex(-1.5)).toBe("-\\tfrac{3}{2}");
  });
});

describe("typed knot vectors", () => {
  it("accept spaces, commas, brackets and fractions", () => {
    expect(parseKnotText("0 0 0 2 4 4 4")).toEqual({ ok: true, knots: [0, 0, 0, 2, 4, 4, 4] });
    expect(parseKnotText("[0,0,0,2,4,4,4]")).toEqual({ ok: true, knots: [0, 0, 0, 2, 4, 4, 4] });
    expect(parseKnotText(" [0, 1/3, 2.5e0 ] ")).toEqual({ ok: true, knots: [0, 1 / 3, 2.5] });
  });
  it("say which entry is not a number", () => {
    expect(parseKnotText("0 0 x 1")).toEqual({ ok: false, message: 'Entry 3 ("x") is not a number.' });
    expect(parseKnotText("0 1/0")).toEqual({ ok: false, message: 'Entry 2 ("1/0") is not a number.' });
    expect(parseKnotText("")).toMatchObject({ ok: false, message: "Type the knots, for example 0 0 0 2 4 4 4." });
    expect(parseKnotText("[[0, 1]]")).toMatchObject({ ok: false });
    expect(parseKnotText("0 NaN 1")).toMatchObject({ ok: false });
  });
});
