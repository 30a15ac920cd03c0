import { continuityExercise, dimensionExercise, knotVectorExercise } from "../exercises/index.js";
import { exerciseSlide } from "./exercise.js";

export const exerciseDimension = exerciseSlide({
  title: "Exercise: Dimension",
  exercises: [dimensionExercise, knotVectorExercise, continuityExercise],
  notes: `
    Three questions on knot vectors. Give the room a minute per question; the seed in the link gives everyone
    the same problems, "New problem" others.

    1. The dimension. Ask for the count both ways: piece by piece ($D + 1$, then each knot's multiplicity) and
    by the knot count $m - D + 1$. A wrong answer on a student's screen says which junction was miscounted.
    Misconception: counting the knots, or the coefficients of all the pieces before they are joined.

    2. The knot vector. Ask: how often does each end occur, and a breakpoint where the pieces meet $C^k$?
    Answer: each end $D$ times; the breakpoint $D - k$ times (its defect). Misconceptions: the ends $D + 1$
    times (the books' and SciPy's convention, not the lecture's), and a knot written $k$ times for $C^k$.

    3. The continuity. Ask: what does a knot that occurs twice in a cubic leave? Answer: $C^1$, the derivatives
    0 and 1 agree. Misconceptions: answering the multiplicity itself, or the number of derivatives that agree
    (one more than $k$).
  `,
});
