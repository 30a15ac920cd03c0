import { deBoorValueExercise, insertionsNeededExercise } from "../exercises/index.js";
import { exerciseSlide } from "./exercise.js";

export const exerciseEvaluation = exerciseSlide({
  title: "Exercise: Evaluation",
  exercises: [insertionsNeededExercise, deBoorValueExercise],
  notes: `
    Two questions on de Boor's algorithm, on the spline of "Evaluation": the cubic on $B = [0,0,0,1,2,2,4,4,4]$
    with its seven control values. First how many insertions of $t$ it makes; then $f(t)$ itself, by hand.
    Give the room a minute for the first and five for the second; de Boor's table on paper helps.

    Ask the room: how many insertions at $t = 2$, and at $t = 0$? Answer: 2 occurs twice, so $3 - 2 = 1$; 0
    occurs 3 times, so none: $f(0) = p_1$. Then: how many control values play a role at $t$? Answer: $D + 1$
    minus the multiplicity of $t$.

    Misconceptions: inserting $D$ times whatever $t$ is; reading $f(t)$ off the control polygon instead of the
    curve; stopping one insertion early; rounding too early in the arithmetic. A wrong answer on a student's
    screen names which.
  `,
});
