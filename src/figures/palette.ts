/**
 * Colours that colour-blind viewers can tell apart (Okabe and Ito's hues, src/styles/themes.css),
 * as CSS variables so that each theme and forced-colours mode can replace them. Figures refer to
 * them by role. Colour is never the only cue: piece i also has a dash pattern of its own.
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

/** How many dash patterns pieces cycle through: solid, dashes, dots, dash-dot (deck.css, .dash-0 to .dash-3). */
export const DASH_PATTERNS = 4;

/** The class of piece i's dash pattern: neighbouring pieces differ in pattern as well as in colour. */
export function pieceDash(i: number): string {
  return `dash-${((i % DASH_PATTERNS) + DASH_PATTERNS) % DASH_PATTERNS}`;
}

/**
 * The class of the dash pattern of piece i's control polygon: never solid, so that a polygon never
 * reads as a curve (curves are solid); neighbouring pieces differ in pattern as well as colour.
 */
export function polygonDash(i: number): string {
  return pieceDash(1 + (((i % (DASH_PATTERNS - 1)) + DASH_PATTERNS - 1) % (DASH_PATTERNS - 1)));
}
