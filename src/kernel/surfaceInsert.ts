import { refusal } from "./errors.js";
import { checkInsertion, insertKnot, type Insertion } from "./insert.js";
import { guarded } from "./prepared.js";
import type { SplineProblem } from "./problems.js";
import { assertSurface, checkSurface, rowCurve, transposed, type Direction, type Surface } from "./surface.js";

/** One knot inserted into a surface in one direction, with the curve insertions that made it. */
export interface SurfaceInsertion {
  /** The new surface: the same surface, one more knot in `direction` and one more row or column of points. */
  surface: Surface;
  direction: Direction;
  t: number;
  /**
   * The insertion into each curve of the net in that direction: each row (for u) or each column (for v),
   * in order. All have the same knots and the same weights; only the points differ.
   */
  insertions: Insertion[];
}

/**
 * Inserts the knot t once in direction u (into every row of the net, each a curve in u) or v (into
 * every column). The surface is unchanged; the input is not mutated. t must lie inside that
 * direction's domain and occur there fewer than its degree times.
 */
export function insertSurfaceKnot(surface: Surface, direction: Direction, t: number): SurfaceInsertion {
  assertSurface(surface);
  const problem = directionProblem(direction) ?? insertionProblems(surface, direction, t)[0];
  if (problem !== undefined) throw refusal(problem);
  const net = direction === "u" ? surface : transposed(surface);
  const insertions = net.points.map((_, j) => insertKnot(rowCurve(net, j), t));
  const first = insertions[0]!.spline;
  const refined: Surface = {
    ...net,
    knotsU: first.knots,
    points: insertions.map((ins) => ins.spline.points),
  };
  return { surface: direction === "u" ? refined : transposed(refined), direction, t, insertions };
}

/**
 * Everything wrong with `surface`, direction and t for `insertSurfaceKnot(surface, direction, t)`: []
 * exactly when it succeeds, otherwise the first problem is the one it throws. It never throws.
 */
export function checkSurfaceInsertion(surface: unknown, direction: unknown, t: unknown): SplineProblem[] {
  return guarded(() => {
    const problems = checkSurface(surface);
    const wrong = directionProblem(direction);
    if (wrong !== null) return [...problems, wrong];
    if (problems.length > 0) return problems;
    return insertionProblems(surface as Surface, direction as Direction, t);
  });
}

/** Why t cannot be inserted in `direction` of a valid surface, each message naming the direction. */
function insertionProblems(surface: Surface, direction: Direction, t: unknown): SplineProblem[] {
  return checkInsertion(curveOf(surface, direction), t).map((p) => ({
    ...p,
    message: `In ${direction}: ${p.message}`,
  }));
}

/** The first curve of the net in `direction`: its knots and degree are those of every curve in that direction. */
function curveOf(surface: Surface, direction: Direction) {
  return rowCurve(direction === "u" ? surface : transposed(surface), 0);
}

function directionProblem(direction: unknown): SplineProblem | null {
  if (direction === "u" || direction === "v") return null;
  return {
    code: "invalid-parameters",
    index: null,
    message: 'The direction of a knot on a surface is "u" (along the rows) or "v" (along the columns).',
  };
}
