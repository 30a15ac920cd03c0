import { subdivisionExercise } from "../exercises/index.js";
import { exerciseSlide } from "./exercise.js";

export const exerciseSubdivision = exerciseSlide({
  title: "Exercise: Subdivision",
  exercises: [subdivisionExercise],
  notes: `
    After corner cutting and Lane and Riesenfeld: one round of corner cutting done by hand, on one leg of a
    polygon of seven points with whole coordinates. Give the room two minutes; the seed in the link gives
    everyone the same polygon and leg, "New problem" another.

    Ask the room: where are the new points on an inner leg, and on an end leg? Answer: at $\\tfrac14$ and
    $\\tfrac34$ of an inner leg; with the lecture's ends, $p_1$ and $p_7$ stay and each end leg is cut once, at
    its middle. Then: why is this knot insertion? Inserting the middle of every span of a quadratic gives
    the same points.

    Misconception: cutting at the middle of every leg, or into thirds, or cutting the end legs as Chaikin's
    own rule does. A wrong answer on a student's screen names which of these it was.
  `,
});
