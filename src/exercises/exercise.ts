/**
 * An exercise, declared: how its problem is drawn from a seed, what it asks, how the answer is
 * given, and how the kernel checks it, explains a wrong answer, hints and works the solution.
 * Nothing here stores an answer: `solve` computes it from the problem with the kernel, and `check`
 * compares what the student gave with that. Everything but the figures is pure.
 */
import { seeded, type Random } from "./random.js";
import type { Read } from "./answers.js";

/** What the kernel says of an answer. */
export interface Verdict {
  readonly correct: boolean;
  /**
   * In words a student understands: on a wrong answer, what is wrong and where to look again
   * ("You have 6; count the junction relations again: the knot 2 has multiplicity 2, so it removes
   * 2 conditions."); on a right one, a sentence that confirms it ("Yes: 9 − 3 + 1 = 7.").
   */
  readonly message: string;
}

/** The slide of the lecture that constructs the answer, at its step, with the exercise's own data. */
export interface ShowMe {
  /** The slide's title, as in the deck. */
  readonly title: string;
  readonly step: number;
  /** The slide's link parameters (its state keys: knots=...&degree=..., t=..., p=...). */
  readonly params: Readonly<Record<string, string>>;
  /** The link's words: "Count it on Free Dimensions". */
  readonly label: string;
}

/** An answer typed in a field: read with the knot parser's rules, written back for the worked solution. */
export interface TypedAnswer<A> {
  readonly type: "typed";
  /** The field's label: "dim V(β) =". */
  readonly label: string;
  /** What a well-formed answer looks like, shown under the field: "a whole number", "fractions, such as 1/3 2/3". */
  readonly format: string;
  read(text: string): Read<A>;
  /** The answer as the student would type it (tests type it; the solution shows it). */
  write(answer: A): string;
}

/** The figure of an answer given by dragging: it draws the problem and the points to drag. */
export interface DragFigure<A> {
  /** What the student has placed so far. */
  value(): A;
  /** Puts the draggable points back where they started. */
  reset(): void;
}

/** An answer given by dragging points on the figure (and moving them with the arrow keys). */
export interface DragAnswer<P, A> {
  readonly type: "drag";
  /** What to do, under the figure: "Drag q₂, q₃ and q₄ where the insertion puts them." */
  readonly label: string;
  /** Builds the figure into host (empty), for problem p; onMove is called after each move. */
  build(host: HTMLElement, p: P, onMove: () => void): DragFigure<A>;
  /** The answer in words and numbers, for the worked solution: "q₂ = (1.5, 2)". */
  write(answer: A): string;
}

export type AnswerForm<P, A> = TypedAnswer<A> | DragAnswer<P, A>;

export interface Exercise<P, A> {
  /** Stable and unique: the progress key and the test's name ("dimension", "greville"). */
  readonly id: string;
  /** Short, for the step it is shown at and the contents: "The dimension of V(β)". */
  readonly name: string;
  /** A problem, drawn from the random source (the same seed, the same problem). */
  generate(random: Random): P;
  /** The question, prose with $TeX$. */
  question(p: P): string;
  readonly answer: AnswerForm<P, A>;
  /** The kernel's answer (for the worked solution and the tests; never stored). */
  solve(p: P): A;
  /** Checks an answer with the kernel. */
  check(p: P, answer: A): Verdict;
  /** A hint that points at the idea, without giving the answer away. */
  hint(p: P): string;
  /** The worked solution, one paragraph (prose with $TeX$) per step of it. */
  solution(p: P): readonly string[];
  /** The lecture's slide that constructs it, with the problem's data. */
  showMe(p: P): ShowMe;
  /** A picture of the problem (a typed answer; a drag answer draws its own). It must not give the answer away. */
  figure?(host: HTMLElement, p: P): void;
  /** A wrong answer near the right one (for the tests: the kernel must refuse it). */
  perturb(p: P, answer: A, random: Random): A;
}

/** An exercise of any problem and answer type, as a slide holds it. */
// eslint-disable-next-line @typescript-eslint/no-explicit-any
export type AnyExercise = Exercise<any, any>;

/** The problem of exercise `e` for `seed`: each exercise mixes its id into the seed, so the problems differ. */
export function problemFor<P, A>(e: Exercise<P, A>, seed: number): P {
  return e.generate(seeded(seed, e.id));
}
