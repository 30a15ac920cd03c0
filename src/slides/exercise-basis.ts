import { basisSupportExercise, basisValueExercise, controlPointsExercise } from "../exercises/index.js";
import { exerciseSlide } from "./exercise.js";

export const exerciseBasis = exerciseSlide({
  title: "Exercise: Basis Functions",
  exercises: [controlPointsExercise, basisValueExercise, basisSupportExercise],
  notes: `
    Three questions on locality and the basis functions (the first on the spline of "Properties"). Give the
    room two or three minutes each; the seed in the link gives everyone the same problems.

    Ask first: at one $t$, how many points can act? Answer: $D + 1$, those of locality, $p_{i-D+1}$ to
    $p_{i+1}$ for $\\beta_i \\le t < \\beta_{i+1}$; fewer when $t$ is a knot. Then: how do you compute $f_i(t)$
    by hand? Answer: $f_i$ is the spline of the control values that are 1 in place $i + 1$ and 0 elsewhere;
    evaluate it by inserting $t$.

    Misconceptions: counting the knots from 0, or not counting a repeated knot every time (an index off by
    one); naming $D$ points instead of $D + 1$; at a knot, keeping a point whose basis function starts there;
    numbering the basis functions from 1 (the deck's $f_0$ belongs to $p_1$); a support one knot short, over
    $D + 1$ knots instead of $D + 2$. A wrong answer on a student's screen names which.
  `,
});
