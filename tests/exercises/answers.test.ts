import { describe, expect, it } from "vitest";
import {
  coarseMessage,
  compare,
  readTyped,
  readTypedList,
  readWhole,
  type Typed,
} from "../../src/exercises/answers.js";

const typed = (text: string): Typed => {
  const r = readTyped(text);
  if (!r.ok) throw new Error(r.message);
  return r.value;
};

describe("a typed answer, compared with the kernel's value", () => {
  it("is equal as an exact fraction or whole number, or as a decimal correctly rounded to two places or more", () => {
    expect(compare(typed("2/3"), 2 / 3)).toBe("equal");
    expect(compare(typed("4"), 4)).toBe("equal");
    expect(compare(typed("0.67"), 2 / 3)).toBe("equal");
    expect(compare(typed("0.6667"), 2 / 3)).toBe("equal");
    expect(compare(typed("0.5"), 1 / 2)).toBe("equal");
  });
  it("is coarse when rounded to one decimal, or cut off instead of rounded, and says which", () => {
    expect(compare(typed("0.7"), 2 / 3)).toBe("coarse");
    expect(coarseMessage(typed("0.7"), 2 / 3)).toBe(
      "0.7 is 2/3 rounded to one decimal: give it as a fraction, or with two decimals or more.",
    );
    expect(compare(typed("1.666"), 5 / 3)).toBe("coarse");
    expect(coarseMessage(typed("1.666"), 5 / 3)).toBe(
      "1.666 is 5/3 cut off after 3 decimals: round the last one (1.667), or give it as a fraction.",
    );
  });
  it("is different when it is another number", () => {
    expect(compare(typed("0.65"), 2 / 3)).toBe("different");
    expect(compare(typed("3/5"), 2 / 3)).toBe("different");
    expect(compare(typed("1.665"), 5 / 3)).toBe("different");
  });
});

describe("reading an answer", () => {
  it("takes numbers, lists in brackets, braces or none, and whole numbers, with words for what it cannot read", () => {
    expect(readTypedList("{0, 2/3, 2}").ok).toBe(true);
    expect(readTypedList("[0 1] [2]")).toEqual({
      ok: false,
      message: "Use one pair of brackets around the whole list, or none.",
    });
    expect(readTyped("x")).toEqual({ ok: false, message: '"x" is not a number: write it as 2, -1/2 or 0.75.' });
    expect(readWhole("7.5")).toEqual({ ok: false, message: '"7.5" is not a whole number.' });
  });
});
