import { describe, expect, it } from "vitest";
import { samplePath } from "../../src/figures/labelSpot.js";
import { deCasteljau } from "../../src/kernel/index.js";

describe("samplePath, the points a label keeps off", () => {
  it("walks a polyline every few units, ending on each corner", () => {
    const pts = samplePath("M0,0L9,0L9,6", 3)!;
    expect(pts[0]).toEqual([0, 0]);
    expect(pts).toContainEqual([9, 0]);
    expect(pts.at(-1)).toEqual([9, 6]);
    for (let i = 1; i < pts.length; i++)
      expect(Math.hypot(pts[i]![0] - pts[i - 1]![0], pts[i]![1] - pts[i - 1]![1])).toBeLessThanOrEqual(3 + 1e-9);
  });

  it("puts every sample of a cubic or quadratic segment on the curve de Casteljau draws", () => {
    const cubic: number[][] = [
      [10, 80],
      [40, 10],
      [65, 10],
      [95, 80],
    ];
    const d = `M${cubic[0]!.join(",")}C${cubic.slice(1).flat().join(",")}Q120,0,150,80`;
    const pts = samplePath(d, 2)!;
    // Each sample of the cubic part is de Casteljau's point at some parameter: close to one of 2000.
    const dense = Array.from({ length: 2001 }, (_, i) => deCasteljau(cubic, i / 2000).value);
    for (const p of pts.filter((q) => q[0] <= 95)) {
      const gap = Math.min(...dense.map((q) => Math.hypot(q[0]! - p[0], q[1]! - p[1])));
      expect(gap).toBeLessThan(0.1);
    }
    expect(pts.at(-1)).toEqual([150, 80]);
    expect(pts.length).toBeGreaterThan(60);
  });

  it("leaves what it does not read to the browser: relative commands and arcs", () => {
    expect(samplePath("m0,0l10,0")).toBeNull();
    expect(samplePath("M0,0A5,5,0,0,1,10,0")).toBeNull();
    expect(samplePath("M0,0L1")).toBeNull();
    expect(samplePath("")).toEqual([]);
  });
});
