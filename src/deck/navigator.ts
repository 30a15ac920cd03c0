/**
 * Where the deck is and where a key takes it: pure functions on positions, no DOM. A move to
 * another slide adds a history entry ("push"); a move between steps of one slide replaces it.
 */
export interface Position {
  /** 1-based. */
  readonly slide: number;
  /** 0 = before the first step. */
  readonly step: number;
}

export interface DeckShape {
  /** The number of steps of each slide. */
  readonly steps: readonly number[];
  /** ?only=N: slide N alone. */
  readonly only: number | null;
}

export interface Move {
  readonly to: Position;
  readonly history: "push" | "replace";
}

/** The slide may be shown (with ?only=N, only slide N may). */
export function allowed(shape: DeckShape, slide: number): boolean {
  return slide >= 1 && slide <= shape.steps.length && (shape.only === null || shape.only === slide);
}

/** Slide N at step S (clamped to its steps); null when slide N may not be shown. */
export function moveTo(from: Position, shape: DeckShape, slide: number, step = 0): Move | null {
  if (!Number.isInteger(slide) || !allowed(shape, slide)) return null;
  const s = Math.max(0, Math.min(Math.trunc(step) || 0, shape.steps[slide - 1]!));
  return { to: { slide, step: s }, history: slide === from.slide ? "replace" : "push" };
}

/** The next step, or the first step of the next slide. */
export function next(from: Position, shape: DeckShape): Move | null {
  if (from.step < shape.steps[from.slide - 1]!) return moveTo(from, shape, from.slide, from.step + 1);
  return moveTo(from, shape, from.slide + 1, 0);
}

/** The previous step, or the last step of the previous slide. */
export function previous(from: Position, shape: DeckShape): Move | null {
  if (from.step > 0) return moveTo(from, shape, from.slide, from.step - 1);
  const before = from.slide - 1;
  return before < 1 ? null : moveTo(from, shape, before, shape.steps[before - 1]);
}

/** The first and the last slide a key may reach. */
export function ends(shape: DeckShape): { first: number; last: number } {
  return shape.only === null ? { first: 1, last: shape.steps.length } : { first: shape.only, last: shape.only };
}
