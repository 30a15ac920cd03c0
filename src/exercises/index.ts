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
// Knot insertion and evaluation
// Locality, basis functions, decoupling
// Beyond the lecture

export { dimensionExercise };
// Knot insertion and evaluation: exports
// Locality, basis functions, decoupling: exports
// Beyond the lecture: exports

/** Every exercise, by id: the exercise slides ask them, the tests check each. */
export const EXERCISES: readonly AnyExercise[] = [
  // Knot vectors, dimension, Greville abscissae: the list
  dimensionExercise,
  // Knot insertion and evaluation: the list
  // Locality, basis functions, decoupling: the list
  // Beyond the lecture: the list
];
