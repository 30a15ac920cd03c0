import { pieceColour, pieceDash } from "./palette.js";

/** How each piece of a graph (a polynomial piece, a basis function) is drawn: its colour, dash pattern and classes. */
export interface PieceStyle {
  /** The stroke of piece i (default: its own colour of the palette, pieceColour(i + colourOffset)). */
  colourOf?: (index: number) => string;
  /**
   * The dash pattern of piece i, as an index of the palette's patterns (pieceDash). Default: its own,
   * i + colourOffset, with the palette's colours; solid when colourOf chooses the colours.
   */
  dashOf?: (index: number) => number;
  /** Classes of piece i besides its own (piece, basis), space-separated. */
  classOf?: (index: number) => string | null | undefined;
}

/** The stroke of piece i under a style, with the palette's colours by default. */
export const strokeOf = (style: PieceStyle, i: number, offset = 0): string =>
  style.colourOf?.(i) ?? pieceColour(i + offset);

/** The class attribute of piece i: its base class, its dash pattern and the style's classes. */
export const classesOf = (base: string, style: PieceStyle, i: number, offset = 0): string => {
  const dash = style.dashOf?.(i) ?? (style.colourOf === undefined ? i + offset : 0);
  return `${base} ${pieceDash(dash)} ${style.classOf?.(i) ?? ""}`.trim();
};
