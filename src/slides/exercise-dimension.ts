import { dimensionExercise } from "../exercises/index.js";
import { exerciseSlide } from "./exercise.js";

export const exerciseDimension = exerciseSlide({
  title: "Exercise: Dimension",
  exercises: [dimensionExercise],
  notes: `
    The first exercise: the dimension of a spline space, from its knot vector. Give the room a minute per
    question; the seed in the link gives everyone the same problem, "New problem" another.

    Ask for the count both ways: piece by piece ($D + 1$, then each knot's multiplicity) and by the knot count
    $m - D + 1$. A wrong answer on a student's screen says which junction was miscounted.

    Misconception: counting the knots, or the coefficients of all the pieces before they are joined.
  `,
});
