import { surfaceDimensionExercise } from "../exercises/index.js";
import { exerciseSlide } from "./exercise.js";

export const exerciseSurfaces = exerciseSlide({
  title: "Exercise: Surfaces",
  exercises: [surfaceDimensionExercise],
  notes: `
    The last exercise: the dimension of a space of tensor-product surfaces, from a knot vector and a degree in
    each direction. Give the room a minute; the seed in the link gives everyone the same problem, "New
    problem" another.

    Ask the room: how many basis functions has each direction, and how many has the surface? Answer: each
    direction $m - D + 1$, and the surface one $N_i(u)\\, M_j(v)$ for every pair, so the product; it is the
    number of points of the control net.

    Misconception: adding the two dimensions instead of multiplying them, or counting the knots, or the
    patches. A wrong answer on a student's screen says which of these it was.
  `,
});
