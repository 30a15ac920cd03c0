import { grevilleExercise } from "../exercises/index.js";
import { exerciseSlide } from "./exercise.js";

export const exerciseGreville = exerciseSlide({
  title: "Exercise: Greville Abscissae",
  exercises: [grevilleExercise],
  notes: `
    The Greville abscissae of a knot vector, by hand: the averages of $D$ consecutive knots, one window after
    another, as on "The General Case". Give the room two minutes; the seed in the link gives everyone the same
    problem, "New problem" another.

    Ask first: how many are there? Answer: $m - D + 1$, one per control point. Then: which are certain to be
    in $Gr(\\beta)$? Answer: the first and the last knot, and any knot of multiplicity $D$.

    Misconceptions: averaging $D + 1$ knots (one abscissa too few), starting at the second window, or writing
    the sums of the windows without dividing by $D$. A wrong answer on a student's screen names which.
  `,
});
