import { describe, expect, it } from "vitest";
import { addressPage, onlyProblem } from "../../src/deck/address.js";

const deck = (slide: number, only: number | null = null, embed = false) => ({ page: "deck", slide, only, embed });

describe("the address", () => {
  it("names the print and the presenter's view; the presenter's embedded is the deck", () => {
    expect(addressPage("?print=notes", "#/3", 10).page).toBe("print");
    expect(addressPage("?presenter", "", 10).page).toBe("presenter");
    expect(addressPage("?presenter&embed", "", 10)).toEqual(deck(1, null, true));
  });

  it("shows slide N of ?only=N whatever the hash says, else the hash's slide, else slide 1", () => {
    expect(addressPage("?only=3", "", 10)).toEqual(deck(3, 3));
    expect(addressPage("?only=3&embed", "#/5", 10)).toEqual(deck(3, 3, true));
    expect(addressPage("", "#/4/2?knots=0,1", 10)).toEqual(deck(4));
    expect(addressPage("", "#/4/", 10)).toEqual(deck(4));
    expect(addressPage("", "", 10)).toEqual(deck(1));
  });

  it("leaves out an ?only= or a hash that names no slide, and says so of ?only=", () => {
    for (const only of ["11", "abc", "0", "", "2.5", "-1"]) {
      expect(addressPage(`?only=${only}`, "", 10), only).toEqual(deck(1));
      expect(onlyProblem(`?only=${only}`, 10), only).toBe(
        `"only=${only}" names no slide: the deck has slides 1 to 10. Showing the whole deck.`,
      );
    }
    expect(addressPage("?only=11", "#/4", 10)).toEqual(deck(4));
    for (const hash of ["#/11", "#/0", "#/two", "#/3x", "#3"]) expect(addressPage("", hash, 10), hash).toEqual(deck(1));
    expect(onlyProblem("?only=10", 10)).toBe(null);
    expect(onlyProblem("", 10)).toBe(null);
  });

  it("shows slide 1 where the number of slides is not known", () => {
    expect(addressPage("?only=3", "#/3", NaN)).toEqual(deck(1));
  });
});
