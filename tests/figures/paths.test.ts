import { describe, expect, it } from "vitest";
import { deCasteljau, evaluate, toBezier, type Spline } from "../../src/kernel/index.js";
import { bezierPath, polylinePath } from "../../src/figures/paths.js";
import { labelPlace } from "../../src/figures/points.js";
import { fromXY, overGreville, xy, xys } from "../../src/figures/xy.js";

const id = (v: number) => v;
/** A linear scale such as a figure's: x to 10 + 50x, y to 300 - 50y. */
const sx = (v: number) => 10 + 50 * v;
const sy = (v: number) => 300 - 50 * v;

/** The commands of a path with their numbers: [["M", 1, 2], ["C", ...], ...]. */
function commands(d: string): (string | number)[][] {
  return [...d.matchAll(/([MLQC])([^MLQC]*)/g)].map((m) => [m[1]!, ...m[2]!.split(",").map(Number)]);
}

describe("bezierPath draws each Bézier piece exactly", () => {
  it("writes a cubic as C, a quadratic as Q and a line as L, with one M and coordinates to 0.01", () => {
    expect(
      bezierPath(
        [
          {
            points: [
              [0, 0],
              [1, 2],
              [2, 2],
              [3, 0],
            ],
          },
        ],
        id,
        id,
      ),
    ).toBe("M0,0C1,2,2,2,3,0");
    expect(
      bezierPath(
        [
          {
            points: [
              [0, 0],
              [1, 1],
            ],
          },
          {
            points: [
              [1, 1],
              [2, 0],
              [3, 1],
            ],
          },
        ],
        id,
        id,
      ),
    ).toBe("M0,0L1,1Q2,0,3,1");
    expect(
      bezierPath(
        [
          {
            points: [
              [1 / 3, 2 / 3],
              [1, 1],
            ],
          },
        ],
        sx,
        sy,
      ),
    ).toBe("M26.67,266.67L60,250");
  });

  it("refuses degrees above 3, which SVG has no command for", () => {
    expect(() =>
      bezierPath(
        [
          {
            points: [
              [0, 0],
              [1, 1],
              [2, 0],
              [3, 1],
              [4, 0],
            ],
          },
        ],
        id,
        id,
      ),
    ).toThrow(RangeError);
  });

  it("runs through the spline: the path's own Bézier pieces, evaluated, are the kernel's curve", () => {
    const spline: Spline = {
      degree: 3,
      knots: [0, 0, 0, 1, 2, 2, 4, 4, 4],
      points: [
        [0.4, 0.6],
        [1, 3],
        [2.6, 3.5],
        [3.8, 1],
        [5.2, 0.8],
        [6.2, 3.4],
        [7.6, 2],
      ],
    };
    const pieces = toBezier(spline);
    const d = bezierPath(pieces, sx, sy);
    const cmds = commands(d);
    expect(cmds.map((c) => c[0]).join("")).toBe("MCCC");
    // Rebuild each piece from the path and check it against evaluate, in pixels, to the rounding.
    let start = [cmds[0]![1] as number, cmds[0]![2] as number];
    cmds.slice(1).forEach((c, s) => {
      const n = c.slice(1) as number[];
      const control = [start, [n[0]!, n[1]!], [n[2]!, n[3]!], [n[4]!, n[5]!]];
      const [a, b] = pieces[s]!.interval;
      for (const u of [0, 0.25, 0.5, 0.9, 1]) {
        const onPath = deCasteljau(control, u).value;
        const p = evaluate(spline, a + u * (b - a));
        expect(Math.abs(onPath[0]! - sx(p[0]!))).toBeLessThan(0.01);
        expect(Math.abs(onPath[1]! - sy(p[1]!))).toBeLessThan(0.01);
      }
      start = [n[4]!, n[5]!];
    });
  });
});

describe("polylinePath", () => {
  it("moves to the first point and draws a line to each next one, rounded to 0.01", () => {
    const xs = [0, 0.5, 1];
    const ys = [1, 0.123456, -0.001];
    expect(
      polylinePath(
        3,
        (i) => sx(xs[i]!),
        (i) => sy(ys[i]!),
      ),
    ).toBe("M10,250L35,293.83L60,300.05");
    expect(polylinePath(0, id, id)).toBe("");
  });

  it("writes what the figures wrote before d3-path: M and L with r2-rounded numbers", () => {
    const r2 = (v: number) => Math.round(v * 100) / 100;
    const ts = Array.from({ length: 30 }, (_, i) => i / 7 - 1.3);
    const old = ts.map((t, k) => `${k === 0 ? "M" : "L"}${r2(sx(t))},${r2(sy(Math.sin(t) * 1e-3))}`).join("");
    expect(
      polylinePath(
        ts.length,
        (i) => sx(ts[i]!),
        (i) => sy(Math.sin(ts[i]!) * 1e-3),
      ),
    ).toBe(old);
  });
});

describe("labelPlace puts a point's label off the polygon", () => {
  it("goes along the outer bisector at a corner, and away from the one neighbour at an end", () => {
    // A peak (y down on screen): the label goes above it.
    const peak = labelPlace(
      [
        [0, 100],
        [50, 0],
        [100, 100],
      ],
      1,
      10,
    );
    expect(peak).toEqual({ x: 50, y: -10, anchor: "middle" });
    const end = labelPlace(
      [
        [0, 0],
        [10, 0],
      ],
      0,
      12,
    );
    expect(end).toEqual({ x: -12, y: 0, anchor: "end" });
    const other = labelPlace(
      [
        [0, 0],
        [10, 0],
      ],
      1,
      12,
    );
    expect(other).toEqual({ x: 22, y: 0, anchor: "start" });
  });

  it("treats the ends of a closed polygon as corners: the first point's label goes off both of its legs", () => {
    // A square, screen y down: p₁ at the top left; closed, its legs go right and down, so its label goes up-left.
    const square: [number, number][] = [
      [0, 0],
      [10, 0],
      [10, 10],
      [0, 10],
    ];
    const open = labelPlace(square, 0, 10);
    const closed = labelPlace(square, 0, 10, true);
    expect(open).toEqual({ x: -10, y: 0, anchor: "end" });
    expect(closed.x).toBeCloseTo(-7.07, 1);
    expect(closed.y).toBeCloseTo(-7.07, 1);
    expect(closed.anchor).toBe("end");
    // The last point likewise, off the leg back to the first.
    const last = labelPlace(square, 3, 10, true);
    expect(last.x).toBeLessThan(0);
    expect(last.y).toBeGreaterThan(10);
  });

  it("goes to the side, upwards, on a straight run, and above a lone point", () => {
    expect(
      labelPlace(
        [
          [0, 0],
          [10, 0],
          [20, 0],
        ],
        1,
        10,
      ),
    ).toEqual({ x: 10, y: -10, anchor: "middle" });
    expect(
      labelPlace(
        [
          [0, 0],
          [0, 10],
          [0, 20],
        ],
        1,
        10,
      ),
    ).toEqual({ x: 10, y: 10, anchor: "start" });
    expect(labelPlace([[5, 5]], 0, 10)).toEqual({ x: 5, y: -5, anchor: "middle" });
  });

  it("is never closer to a neighbour than the point is, for a random polygon", () => {
    let seed = 3;
    const rand = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
    const pts = Array.from({ length: 40 }, (): [number, number] => [rand() * 600, rand() * 400]);
    for (let i = 0; i < pts.length; i++) {
      const at = labelPlace(pts, i, 16);
      for (const j of [i - 1, i + 1]) {
        const q = pts[j];
        if (q === undefined) continue;
        const before = Math.hypot(q[0] - pts[i]![0], q[1] - pts[i]![1]);
        expect(Math.hypot(q[0] - at.x, q[1] - at.y)).toBeGreaterThanOrEqual(before - 0.02);
      }
    }
  });
});

describe("one point type", () => {
  it("converts kernel points to figure points and back", () => {
    expect(xy([1, 2, 3])).toEqual([1, 2]);
    expect(fromXY([1, 2])).toEqual([1, 2]);
    expect(
      xys([
        [0, 1],
        [2, 3],
      ]),
    ).toEqual([
      [0, 1],
      [2, 3],
    ]);
    expect(overGreville({ degree: 2, knots: [0, 0, 1, 2, 2], points: [[1], [2], [3], [4]] })).toEqual([
      [0, 1],
      [0.5, 2],
      [1.5, 3],
      [2, 4],
    ]);
  });
});
