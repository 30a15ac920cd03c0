import { pieceColour } from "./palette.js";

/** How each piece of a graph (a polynomial piece, a basis function) is drawn: its colour and classes. */
export interface PieceStyle {
  /** The stroke of piece i (default: its own colour of the palette, pieceColour(i + colourOffset)). */
  colourOf?: (index: number) => string;
  /** Classes of piece i besides its own (piece, basis), space-separated. */
  classOf?: (index: number) => string | null | undefined;
}

/** The stroke of piece i under a style, with the palette's colours by default. */
export const strokeOf = (style: PieceStyle, i: number, offset = 0): string =>
  style.colourOf?.(i) ?? pieceColour(i + offset);

/** The class attribute of piece i: its base class and the style's. */
export const classesOf = (base: string, style: PieceStyle, i: number): string =>
  `${base} ${style.classOf?.(i) ?? ""}`.trim();
