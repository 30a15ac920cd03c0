import fc from "fast-check";
import { describe, expect, it } from "vitest";
import { countDimension, dimension } from "../../src/kernel/index.js";
import { knotVectorArb } from "../helpers.js";

/** The rank of a matrix by Gaussian elimination with partial pivoting. */
function rank(rows: number[][]): number {
  const a = rows.map((r) => [...r]);
  const cols = a[0]?.length ?? 0;
  let r = 0;
  for (let c = 0; c < cols && r < a.length; c++) {
    let pivot = r;
    for (let i = r + 1; i < a.length; i++) if (Math.abs(a[i]![c]!) > Math.abs(a[pivot]![c]!)) pivot = i;
    const scale = Math.max(1, ...a.map((row) => Math.abs(row[c]!)));
    if (Math.abs(a[pivot]![c]!) <= 1e-9 * scale) continue;
    [a[r], a[pivot]] = [a[pivot]!, a[r]!];
    for (let i = r + 1; i < a.length; i++) {
      const f = a[i]![c]! / a[r]![c]!;
      for (let j = c; j < cols; j++) a[i]![j]! -= f * a[r]![j]!;
    }
    r++;
  }
  return r;
}

/** The relations of a count as rows of a matrix over all coefficients of all pieces. */
function relationMatrix(count: ReturnType<typeof countDimension>): number[][] {
  const width = count.degree + 1;
  return count.junctions.flatMap((j) =>
    j.relations.map((rel) => {
      const row = new Array<number>(count.pieces.length * width).fill(0);
      rel.coefficients.forEach((c, i) => {
        row[(rel.left - 1) * width + i] = c;
        row[(rel.right - 1) * width + i] = -c;
      });
      return row;
    }),
  );
}

describe("counting the dimension the lecture's way", () => {
  it("unknowns minus relations is m - D + 1, and the relations are independent", () => {
    const arb = fc.integer({ min: 1, max: 5 }).chain((d) => knotVectorArb(d).map((k) => [d, k] as const));
    fc.assert(
      fc.property(arb, ([degree, knots]) => {
        // Small integer breakpoints keep the monomial rows well conditioned.
        const values = [...new Set(knots)];
        const integer = knots.map((k) => values.indexOf(k));
        const count = countDimension(integer, degree);
        expect(count.dimension).toBe(integer.length - degree + 1);
        expect(count.dimension).toBe(dimension(integer, degree));
        expect(count.unknowns).toBe(count.pieces.length * (degree + 1));
        expect(count.running[count.running.length - 1]).toBe(count.dimension);
        const matrix = relationMatrix(count);
        if (matrix.length > 0) {
          expect(rank(matrix)).toBe(count.relations);
          // So the space of piecewise polynomials meeting them has dimension unknowns - rank.
          expect(count.unknowns - rank(matrix)).toBe(dimension(integer, degree));
        }
      }),
      { numRuns: 300 },
    );
  });

  it("lists each breakpoint with its defect, continuity and D - d + 1 relations", () => {
    const count = countDimension([0, 0, 0, 1, 2, 2, 4, 4, 4], 3);
    expect(count.breakpoints).toEqual([0, 1, 2, 4]);
    expect(count.pieces.map((p) => p.interval)).toEqual([
      [0, 1],
      [1, 2],
      [2, 4],
    ]);
    expect(count.junctions.map((j) => [j.at, j.defect, j.continuity, j.relations.length])).toEqual([
      [1, 1, 2, 3],
      [2, 2, 1, 2],
    ]);
    expect(count.unknowns).toBe(12);
    expect(count.relations).toBe(5);
    expect(count.dimension).toBe(7);
  });
});
