import { insertPointsExercise, insertWeightsExercise } from "../exercises/index.js";
import { exerciseSlide } from "./exercise.js";

export const exerciseInsertion = exerciseSlide({
  title: "Exercise: Knot Insertion",
  exercises: [insertWeightsExercise, insertPointsExercise],
  notes: `
    Two questions on one knot insertion, as on "The Knot Insertion" and "Pictorially". First the weights: a
    knot $t$ inserted into $O = [0,0,0,2,4,4,4]$, and for each new point that combines two old ones the weight
    $w_j$ of $q_j = (1 - w_j)\\, p_{j-1} + w_j\\, p_j$, as fractions. Then the points: 2 inserted into $O$ with
    the control points in the plane; the room drags $q_3$ and $q_4$ where they go.

    Ask the room first: how many new points are true combinations? Answer: $D$ of them, fewer when $t$ is a
    knot already (at 2: two, $q_3$ and $q_4$). Then: which old point disappears? Answer: the corner between
    the new points, $p_3$ at $t = 2$.

    Misconceptions: the weight of the other side ($1 - w$, the share of the left point); placing $t$ itself
    between the old abscissae instead of the new abscissa $\\eta_j$; and, in the plane, leaving a new point on
    an old one: insertion cuts the corner, it does not add a point and keep the others.
  `,
});
