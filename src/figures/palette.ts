/**
 * Colours that colour-blind viewers can tell apart (Okabe and Ito), as CSS variables so that high
 * contrast and forced-colours modes can replace them. Figures refer to them by role.
 */
export const PIECE_COLOURS = [
  "var(--c-blue)",
  "var(--c-orange)",
  "var(--c-green)",
  "var(--c-purple)",
  "var(--c-sky)",
  "var(--c-vermillion)",
  "var(--c-yellow)",
] as const;

export function pieceColour(i: number): string {
  return PIECE_COLOURS[((i % PIECE_COLOURS.length) + PIECE_COLOURS.length) % PIECE_COLOURS.length]!;
}
