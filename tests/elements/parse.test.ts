import { describe, expect, it } from "vitest";
import {
  readDegree,
  readKnots,
  readPoints,
  readSpline,
  readStep,
  readT,
  writePoints,
} from "../../src/elements/parse.js";
import { forShadow } from "../../src/elements/styles.js";

const O = [0, 0, 0, 2, 4, 4, 4];

describe("reading an element's attributes", () => {
  it("takes a knot vector as typed, and says with the kernel's words what is wrong with a bad one", () => {
    expect(readKnots("0 0 0 2 4 4 4", 3, [])).toEqual({ ok: true, value: O });
    expect(readKnots("[0, 0, 0, 2/3, 4, 4, 4]", 3, [])).toEqual({ ok: true, value: [0, 0, 0, 2 / 3, 4, 4, 4] });
    expect(readKnots(null, 3, O)).toEqual({ ok: true, value: O });
    const bad = readKnots("0 1 2 3", 3, O);
    expect(bad.ok).toBe(false);
    if (!bad.ok) expect(bad.message).toMatch(/^The knots \[0, 1, 2, 3\]: The first knot \(0\) occurs once/);
    expect(readKnots("0 0 x", 2, O)).toEqual({
      ok: false,
      message: 'The knots "0 0 x": Entry 3 ("x") is not a number.',
    });
  });
  it("takes a degree from 1 to 6, and a step from 0 clamped to the last", () => {
    expect(readDegree("2", 3)).toEqual({ ok: true, value: 2 });
    expect(readDegree(null, 3)).toEqual({ ok: true, value: 3 });
    expect(readDegree("2.5", 3).ok).toBe(false);
    expect(readDegree("9", 3).ok).toBe(false);
    expect(readStep("7", 3)).toEqual({ ok: true, value: 3 });
    expect(readStep("-1", 3).ok).toBe(false);
  });
  it("reads points as x,y pairs (spaces or semicolons between) or as one value each, as many as the knots need", () => {
    expect(readPoints("0,1 2,3; 4 , 5", 3)).toEqual({
      ok: true,
      value: [
        [0, 1],
        [2, 3],
        [4, 5],
      ],
    });
    expect(readPoints("1 2 3", 3)).toEqual({ ok: true, value: [[1], [2], [3]] });
    expect(readPoints(null, 3)).toEqual({ ok: true, value: null });
    expect(readPoints("0,1 2,3", 3)).toEqual({
      ok: false,
      message: "The knot vector needs 3 control points (its length − its degree + 1); the points give 2.",
    });
    expect(readPoints("0,1 2,y 4,5", 3)).toEqual({ ok: false, message: 'Point 2 ("2,y") is not two numbers x,y.' });
  });
  it("checks the spline and t with the kernel, and writes points back rounded", () => {
    const s = readSpline(3, O, [
      [0, 0],
      [1, 1],
      [2, 0],
      [3, 1],
      [4, 0],
    ]);
    expect(s.ok).toBe(true);
    if (!s.ok) return;
    expect(readT("1/2", s.value, 0)).toEqual({ ok: true, value: 0.5 });
    const far = readT("9", s.value, 0);
    expect(far.ok).toBe(false);
    if (!far.ok) expect(far.message).not.toMatch(/NaN|undefined/);
    expect(
      writePoints([
        [1 / 3, 2],
        [0.5, -1],
      ]),
    ).toBe("0.333,2 0.5,-1");
  });
});

describe("the deck's CSS in a shadow root", () => {
  it("puts the root's rules on the element, and the themes on its theme attribute", () => {
    expect(
      forShadow(':root { --bg: #fff } :root[data-theme="dark"] { --bg: #000 } :root[data-theme=contrast] {}'),
    ).toBe(':host { --bg: #fff } :host([theme="dark"]) { --bg: #000 } :host([theme="contrast"]) {}');
    expect(forShadow(":root:not([data-theme], .print-mode) { a: b } @font-face { src: url(x) } p {}")).toBe(
      ":host(:not([theme])) { a: b }  p {}",
    );
  });
});
