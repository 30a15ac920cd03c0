import { describe, expect, it } from "vitest";
import { surfaceQuads, isolineValues } from "../../src/figures/surfaceQuads.js";
import { paintersOrder, projection, turned } from "../../src/figures/surfaceView.js";
import { evaluateSurface } from "../../src/kernel/index.js";
import { SURFACE_NET, surfaceOf } from "../../src/lecture/index.js";
import { expectClose } from "../helpers.js";

const dot = (a: readonly number[], b: readonly number[]) => a.reduce((s, x, i) => s + x * b[i]!, 0);

describe("the orthographic view of a surface", () => {
  it("has a screen right and up that are unit vectors at right angles, for every turn and tilt", () => {
    for (const turn of [-180, -35, 0, 90, 170]) {
      for (const tilt of [0, 35, 90]) {
        const p = projection({ turn, tilt });
        expect(dot(p.right, p.right)).toBeCloseTo(1, 12);
        expect(dot(p.up, p.up)).toBeCloseTo(1, 12);
        expect(dot(p.right, p.up)).toBeCloseTo(0, 12);
        // The screen coordinates of a point are its components along right and up.
        const q = [0.3, -1.2, 2];
        const [x, y] = p(q);
        expect(x).toBeCloseTo(dot(q, p.right), 12);
        expect(y).toBeCloseTo(dot(q, p.up), 12);
      }
    }
  });

  it("puts what is higher nearer when it looks from straight above, and what is behind farther from the side", () => {
    const above = projection({ turn: 0, tilt: 90 });
    expect(above([0, 0, 1])[2]).toBeLessThan(above([0, 0, 0])[2]);
    const side = projection({ turn: 0, tilt: 0 });
    expect(side([0, 1, 0])[2]).toBeGreaterThan(side([0, 0, 0])[2]);
    expect(side([0, 0, 1])[1]).toBe(1);
  });

  it("turns around and around, and tilts from the horizon to straight above, no further", () => {
    expect(turned({ turn: 170, tilt: 30 }, 20, 0)).toEqual({ turn: -170, tilt: 30 });
    expect(turned({ turn: -175, tilt: 30 }, -10, 0)).toEqual({ turn: 175, tilt: 30 });
    expect(turned({ turn: 0, tilt: 85 }, 0, 20)).toEqual({ turn: 0, tilt: 90 });
    expect(turned({ turn: 0, tilt: 5 }, 0, -20)).toEqual({ turn: 0, tilt: 0 });
  });
});

describe("the surface as quadrilaterals", () => {
  const s = surfaceOf(SURFACE_NET);

  it("are drawn farthest first, so that nearer ones cover them", () => {
    const quads = surfaceQuads(s);
    for (const view of [
      { turn: -35, tilt: 35 },
      { turn: 120, tilt: 10 },
    ]) {
      const order = paintersOrder(quads, projection(view), [2, 2, 0.9]);
      expect(order).toHaveLength(144);
      for (let k = 1; k < order.length; k++) expect(order[k]!.depth).toBeLessThanOrEqual(order[k - 1]!.depth);
    }
    // Seen from straight above, the highest quadrilateral (the hill's top) is drawn last.
    const above = paintersOrder(quads, projection({ turn: 0, tilt: 90 }), [0, 0, 0]);
    const height = (q: (typeof quads)[number]) => q.corners.reduce((a, p) => a + p[2]!, 0);
    expect(height(above[above.length - 1]!.q)).toBe(Math.max(...quads.map(height)));
  });

  it("has isolines at the knots and the midpoints between them", () => {
    expect(isolineValues(s.knotsU, 3)).toEqual([0, 1, 2, 3, 4]);
  });

  it("is 12 by 12 quadrilaterals with corners on the surface, the isolines on every third edge", () => {
    const quads = surfaceQuads(s);
    expect(quads).toHaveLength(144);
    expectClose(quads[0]!.corners[0]!, evaluateSurface(s, 0, 0));
    expectClose(quads[143]!.corners[2]!, evaluateSurface(s, 4, 4));
    expectClose(quads[13]!.corners[0]!, evaluateSurface(s, 1 / 3, 1 / 3));
    expect(quads[0]!.edges).toEqual([true, false, false, true]);
    expect(quads[2]!.edges).toEqual([true, true, false, false]);
    expect(quads.filter((q) => q.patch[0] === 1 && q.patch[1] === 0)).toHaveLength(36);
  });
});
