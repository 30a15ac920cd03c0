import { bezierPointsExercise } from "../exercises/index.js";
import { exerciseSlide } from "./exercise.js";

export const exerciseDecoupling = exerciseSlide({
  title: "Exercise: Decoupling",
  exercises: [bezierPointsExercise],
  notes: `
    The Bézier points of one piece of a spline after decoupling, on the spline the Decoupling slides draw for
    the problem's knot vector; only the heights are asked, because knot insertion treats each coordinate
    alike. Give the room three or four minutes; the seed in the link gives everyone the same problem, "New
    problem" another.

    Ask first: which knots must be inserted for this one piece, and how often? Answer: only its two ends, each
    until it occurs $D$ times; the other knots do not change this piece. Then: which of the Bézier points are
    on the curve? Answer: the first and the last, at the ends of the piece.

    Misconceptions: giving the spline's own control points on the piece (nothing inserted), the points in
    reverse order, or a weight of an insertion taken from the wrong side. A wrong answer on a student's screen
    names which.
  `,
});
