import fc from "fast-check";
import { describe, expect, it } from "vitest";
import {
  choice,
  flag,
  knotVector,
  number,
  numbers,
  optional,
  points,
  writeNumber,
  type Codec,
} from "../../src/deck/codecs.js";

const link = (text: string) => new URLSearchParams(text);
const read = <T>(c: Codec<T>, text: string, name = "x") => c.decode(link(text), name);

describe("a number codec", () => {
  const t = number({ what: "t", initial: 2, min: 0, max: 4 });
  it("reads decimals and fractions, and keeps a fraction a fraction in the link", () => {
    expect(read(t, "x=1/3")).toEqual({ ok: true, value: 1 / 3 });
    expect(t.encode(1 / 3, "x")).toEqual({ x: "1/3" });
    expect(read(t, "x=2.5")).toEqual({ ok: true, value: 2.5 });
  });
  it("means the default when the link leaves it out", () => {
    expect(read(t, "y=1")).toBeUndefined();
  });
  it("refuses what is not a number, or out of range, naming the value and what is allowed", () => {
    expect(read(t, "x=abc")).toEqual({ ok: false, message: 'T in this link ("abc") is not a number.' });
    expect(read(t, "x=5")).toEqual({ ok: false, message: 'T in this link ("5") must be a number from 0 to 4.' });
    expect(read(t, "x=1e308")).toMatchObject({ ok: false });
    expect(t.check(Number.NaN)).toMatchObject({ ok: false });
  });
  it("asks a further rule, such as the kernel's checkInsertion", () => {
    const odd = number({
      what: "k",
      initial: 1,
      min: 0,
      max: 9,
      whole: true,
      refine: (v) => (v % 2 ? null : "is even."),
    });
    expect(odd.check(3)).toEqual({ ok: true, value: 3 });
    expect(odd.check(4)).toEqual({ ok: false, message: "is even." });
    expect(odd.check(2.5)).toEqual({ ok: false, message: "must be a whole number from 0 to 9." });
  });
  it("gives a rule's sentence after the link's value as a sentence of its own", () => {
    const knot = number({
      what: "the knot to insert",
      initial: 1,
      min: 0,
      max: 4,
      refine: (v) => (v === 0 ? "0 is an end of the domain; it cannot be inserted again." : null),
    });
    expect(read(knot, "x=0")).toEqual({
      ok: false,
      message:
        'The knot to insert in this link ("0") was refused: 0 is an end of the domain; it cannot be inserted again.',
    });
    expect(read(knot, "x=5")).toEqual({
      ok: false,
      message: 'The knot to insert in this link ("5") must be a number from 0 to 4.',
    });
  });
  it("writes every number it accepts so that reading it back gives the same state", () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 4, noNaN: true }), (v) => {
        const checked = t.check(v);
        if (!checked.ok) return;
        const back = read(t, `x=${encodeURIComponent(t.encode(checked.value, "x").x!)}`);
        expect(back).toEqual({ ok: true, value: checked.value });
      }),
    );
  });
});

describe("writeNumber", () => {
  it("writes small fractions exactly and other numbers to a few decimals", () => {
    expect([writeNumber(2), writeNumber(10 / 3), writeNumber(-1 / 2), writeNumber(0.123456789, 3)]).toEqual([
      "2",
      "10/3",
      "-1/2",
      "0.123",
    ]);
  });
});

describe("a points codec", () => {
  const box = { x: [0, 8], y: [0, 4] } as const;
  const p = points({ what: "the control points", initial: [[1, 1]], count: [1, 3], box });
  it("reads x,y;x,y and moves points outside the figure to its edge, as a drag would", () => {
    expect(read(p, "x=1,2;9,-1")).toEqual({
      ok: true,
      value: [
        [1, 2],
        [8, 0],
      ],
    });
  });
  it("refuses a wrong count or a point that is not a pair, saying which", () => {
    const four = read(p, "x=1,1;2,2;3,3;4,4");
    expect(four?.ok === false && four.message).toMatch(/at most 3 are allowed/);
    expect(read(p, "x=1,1;2")).toEqual({
      ok: false,
      message: 'The control points in this link ("1,1;2") cannot be read: point 2 ("2") is not a pair of numbers x,y.',
    });
  });
  it("refuses a list far too long before reading it", () => {
    const long = Array.from({ length: 5000 }, () => "1,1").join(";");
    expect(read(p, `x=${long}`)).toMatchObject({ ok: false });
  });
});

describe("a list of numbers, a choice, a flag and an optional value", () => {
  it("keeps each within its rules", () => {
    const ins = numbers({ what: "the inserted knots", initial: [], length: [0, 3], min: 0, max: 4, open: true });
    expect(read(ins, "x=1,1/2")).toEqual({ ok: true, value: [1, 0.5] });
    expect(read(ins, "x=0")).toMatchObject({ ok: false });
    expect(read(ins, "x=1,1,1,1")).toMatchObject({ ok: false });
    const d = choice({ what: "the defect", initial: 1, options: [0, 1, 2, 3] });
    expect(read(d, "x=2")).toEqual({ ok: true, value: 2 });
    expect(read(d, "x=7")).toEqual({ ok: false, message: 'The defect in this link ("7") must be one of 0, 1, 2, 3.' });
    const moved = flag({ what: "moved" });
    expect([read(moved, "x=1"), moved.encode(false, "x")]).toEqual([{ ok: true, value: true }, { x: "0" }]);
    const plane = optional(points({ what: "the plane points", initial: [[0, 0]], box: { x: [0, 1], y: [0, 1] } }));
    expect(plane.initial).toBeNull();
    expect(plane.encode(null, "plane")).toEqual({});
  });
});

describe("a knot vector codec", () => {
  const kv = knotVector({ initial: { knots: [0, 0, 0, 2, 4, 4, 4], degree: 3 } });
  it("reads knots and degree as two keys, fractions kept", () => {
    expect(kv.decode(link("knots=0,0,0,1/3,1,1,1&degree=3"), "knots")).toEqual({
      ok: true,
      value: { knots: [0, 0, 0, 1 / 3, 1, 1, 1], degree: 3 },
    });
    expect(kv.encode({ knots: [0, 0, 0, 1 / 3, 1, 1, 1], degree: 3 }, "knots")).toEqual({
      knots: "0,0,0,1/3,1,1,1",
      degree: "3",
    });
  });
  it("refuses with the checker's words what breaks the lecture's rules", () => {
    const r = kv.decode(link("knots=0,0,0,1,2,2,3,4,4&degree=3"), "knots");
    expect(r?.ok === false && r.message).toMatch(/^The knot vector in this link was refused: /);
    expect(kv.decode(link("degree=1e9"), "knots")).toMatchObject({ ok: false });
    expect(kv.decode(link("knots=0,0,1,1&degree=1e9"), "knots")).toMatchObject({ ok: false });
  });
});
