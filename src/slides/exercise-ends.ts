import { floatingDomainExercise } from "../exercises/index.js";
import { exerciseSlide } from "./exercise.js";

export const exerciseEnds = exerciseSlide({
  title: "Exercise: End Conditions",
  exercises: [floatingDomainExercise],
  notes: `
    After the three end conditions: where a curve on a knot vector of the general form lives. The ends of the
    knot vector occur fewer than $D$ times, so the domain is no longer from the first knot to the last. Give
    the room a minute; the seed in the link gives everyone the same problem, "New problem" another.

    Ask the room: with $m$ knots, between which two knots do the basis functions sum to 1? Answer: from
    $b_D$ to $b_{m-D+1}$, counting each knot as often as it occurs. Then: where does the curve start, at $p_1$
    or inside the polygon? At $p_1$ only when the start occurs $D$ times.

    Misconception: "the curve runs from the first knot to the last", as it does in the lecture, where each end
    occurs $D$ times. A wrong answer on a student's screen says which end was counted wrong, and how.
  `,
});
