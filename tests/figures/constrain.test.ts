import { describe, expect, it } from "vitest";
import {
  compose,
  constrainToBox,
  free,
  horizontally,
  snap,
  snapValue,
  vertically,
  type Constraint,
} from "../../src/figures/constrain.js";
import type { XY } from "../../src/figures/xy.js";

const current: XY[] = [
  [1, 1],
  [2, 3],
  [5, 0.5],
];
const apply = (c: Constraint, i: number, to: XY) => c(i, to, current);

describe("the constraints of dragged points", () => {
  it("free lets a point go anywhere", () => {
    expect(apply(free, 0, [-3, 9])).toEqual([-3, 9]);
  });

  it("constrainToBox clamps each coordinate to the box, and leaves points inside alone", () => {
    const box = constrainToBox({ x: [0, 8], y: [0, 4] });
    expect(apply(box, 1, [3, 2])).toEqual([3, 2]);
    expect(apply(box, 1, [-1, 5])).toEqual([0, 4]);
    expect(apply(box, 1, [9, -0.5])).toEqual([8, 0]);
    expect(apply(box, 1, [8, 0])).toEqual([8, 0]);
  });

  it("vertically keeps the point's own x, and clamps y only when given a range", () => {
    expect(apply(vertically(), 1, [7, 10])).toEqual([2, 10]);
    expect(apply(vertically({ y: [-0.5, 3.5] }), 2, [0, 10])).toEqual([5, 3.5]);
    expect(apply(vertically({ x: [0, 1], y: [0, 1] }), 0, [4, -2])).toEqual([1, 0]);
  });

  it("horizontally keeps the point's own y", () => {
    expect(apply(horizontally(), 2, [7, 10])).toEqual([7, 0.5]);
    expect(apply(horizontally({ x: [0, 6] }), 2, [7, 10])).toEqual([6, 0.5]);
  });

  it("snap rounds to a grid, exactly for steps like 0.05, per axis with a pair, 0 for free", () => {
    expect(apply(snap(0.5), 0, [1.26, 2.74])).toEqual([1.5, 2.5]);
    expect(apply(snap(0.05), 0, [0.3249, 2.5751])).toEqual([0.3, 2.6]);
    expect(apply(snap([1, 0]), 0, [1.4, 2.345])).toEqual([1, 2.345]);
    expect(snapValue(0.1 + 0.2, 0.1)).toBe(0.3);
    expect(snapValue(-0.01, 0.5)).toBe(0);
    expect(Object.is(snapValue(-0.01, 0.5), -0)).toBe(false);
    expect(snapValue(2.96, 0.05)).toBe(2.95);
    // What the t marker snapped with before: Math.round(v * 20) / 20.
    for (const v of [0.123, 2.975, 3.0249, -1.2]) expect(snapValue(v, 0.05)).toBe(Math.round(v * 20) / 20);
  });

  it("compose applies the constraints left to right", () => {
    const box = constrainToBox({ x: [0, 8], y: [0, 4] });
    // Snapping after the box can leave it; the box after snapping cannot.
    expect(apply(compose(box, snap(3)), 0, [7.9, 3.9])).toEqual([9, 3]);
    expect(apply(compose(snap(3), box), 0, [7.9, 3.9])).toEqual([8, 3]);
    expect(apply(compose(vertically(), box), 1, [20, -1])).toEqual([2, 0]);
    expect(apply(compose(), 1, [20, -1])).toEqual([20, -1]);
  });

  it("never changes the points it is given", () => {
    const before = JSON.stringify(current);
    apply(compose(vertically({ y: [0, 1] }), snap(0.25)), 1, [0, 0.6]);
    expect(JSON.stringify(current)).toBe(before);
  });
});
