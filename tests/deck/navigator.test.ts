import { describe, expect, it } from "vitest";
import { moveTo, next, previous } from "../../src/deck/navigator.js";
import { stepAt } from "../../src/deck/slide.js";

const shape = { steps: [0, 2, 1], only: null };

describe("the navigator", () => {
  it("steps through a slide, then on to the next slide's first step, adding a history entry", () => {
    expect(next({ slide: 2, step: 1 }, shape)).toEqual({ to: { slide: 2, step: 2 }, history: "replace" });
    expect(next({ slide: 2, step: 2 }, shape)).toEqual({ to: { slide: 3, step: 0 }, history: "push" });
    expect(next({ slide: 3, step: 1 }, shape)).toBeNull();
  });
  it("steps back to the previous slide's last step", () => {
    expect(previous({ slide: 3, step: 0 }, shape)).toEqual({ to: { slide: 2, step: 2 }, history: "push" });
    expect(previous({ slide: 1, step: 0 }, shape)).toBeNull();
  });
  it("clamps a step and refuses a slide that is not there, or not allowed with ?only", () => {
    expect(moveTo({ slide: 1, step: 0 }, shape, 2, 9)).toEqual({ to: { slide: 2, step: 2 }, history: "push" });
    expect(moveTo({ slide: 1, step: 0 }, shape, 4)).toBeNull();
    expect(moveTo({ slide: 2, step: 0 }, { ...shape, only: 2 }, 3)).toBeNull();
    expect(next({ slide: 2, step: 2 }, { ...shape, only: 2 })).toBeNull();
  });
});

describe("steps by name", () => {
  const steps = ["Tangents", "Normals"] as const;
  it("answers from, before and is by name", () => {
    const s = stepAt("Demo", steps, 1);
    expect([s.from("Tangents"), s.before("Normals"), s.is("Tangents"), s.name]).toEqual([true, true, true, "Tangents"]);
    expect(stepAt("Demo", steps, 0).name).toBeNull();
  });
  it("throws on a name that is not a step, so a typo fails at once", () => {
    const s = stepAt<string>("Demo", steps, 1);
    expect(() => s.from("Tangent")).toThrow('The slide "Demo" has no step named "Tangent".');
  });
});
