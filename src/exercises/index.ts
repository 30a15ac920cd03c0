/**
 * The exercises: each a declaration (exercise.ts) of how its problem is drawn from a seed, what it
 * asks, and how the kernel checks the answer. This file is their public surface; the exercise
 * slides (src/slides/exercises.ts) place them after the sections of the lecture.
 */
export { problemFor } from "./exercise.js";
export type {
  AnyExercise,
  AnswerForm,
  DragAnswer,
  DragFigure,
  Exercise,
  ShowMe,
  TypedAnswer,
  Verdict,
} from "./exercise.js";
export { seeded, type Random } from "./random.js";
export { progress, type Progress } from "./progress.js";
export { compare, readTyped, readTypedList, readWhole, type Match, type Read, type Typed } from "./answers.js";
import type { AnyExercise } from "./exercise.js";
// Knot vectors, dimension, Greville abscissae
import { dimensionExercise } from "./kinds/dimension.js";
import { knotVectorExercise } from "./kinds/knotVector.js";
import { continuityExercise } from "./kinds/continuity.js";
import { grevilleExercise } from "./kinds/greville.js";
// Knot insertion and evaluation
import { insertWeightsExercise } from "./kinds/insertWeights.js";
import { insertPointsExercise } from "./kinds/insertPoints.js";
import { insertionsNeededExercise } from "./kinds/insertionsNeeded.js";
import { deBoorValueExercise } from "./kinds/deBoorValue.js";
// Locality, basis functions, decoupling
import { controlPointsExercise } from "./kinds/controlPoints.js";
import { basisValueExercise } from "./kinds/basisValue.js";
import { basisSupportExercise } from "./kinds/basisSupport.js";
import { bezierPointsExercise } from "./kinds/bezierPoints.js";
// Beyond the lecture
import { floatingDomainExercise } from "./kinds/floatingDomain.js";
import { subdivisionExercise } from "./kinds/subdivision.js";
import { surfaceDimensionExercise } from "./kinds/surfaceDimension.js";

export { dimensionExercise, knotVectorExercise, continuityExercise, grevilleExercise };
// Knot insertion and evaluation: exports
export { insertWeightsExercise, insertPointsExercise, insertionsNeededExercise, deBoorValueExercise };
// Locality, basis functions, decoupling: exports
export { controlPointsExercise, basisValueExercise, basisSupportExercise, bezierPointsExercise };
// Beyond the lecture: exports
export { floatingDomainExercise, subdivisionExercise, surfaceDimensionExercise };

/** Every exercise, by id: the exercise slides ask them, the tests check each. */
export const EXERCISES: readonly AnyExercise[] = [
  // Knot vectors, dimension, Greville abscissae: the list
  dimensionExercise,
  knotVectorExercise,
  continuityExercise,
  grevilleExercise,
  // Knot insertion and evaluation: the list
  insertWeightsExercise,
  insertPointsExercise,
  insertionsNeededExercise,
  deBoorValueExercise,
  // Locality, basis functions, decoupling: the list
  controlPointsExercise,
  basisValueExercise,
  basisSupportExercise,
  bezierPointsExercise,
  // Beyond the lecture: the list
  floatingDomainExercise,
  subdivisionExercise,
  surfaceDimensionExercise,
];
