/** The deck's keys, as reveal.js and Slidev users expect them. Pure: no DOM. */
export type DeckAction =
  | "next"
  | "previous"
  | "first"
  | "last"
  | "fullscreen"
  | "contents"
  | "close"
  | "goto"
  | "help"
  /** S: the presenter view in a second window. */
  | "presenter"
  /** B or . (a clicker's "blank" key): a black screen; W: a white one. Any key returns. */
  | "black"
  | "white"
  /** L: the laser pointer; D: the pen; C: clear the pen's drawing on this step. */
  | "laser"
  | "pen"
  | "clear"
  /** T: the next theme (light, dark, high contrast); + or = and -: figure labels and lines larger, smaller. */
  | "theme"
  | "larger"
  | "smaller";

export interface KeyLike {
  key: string;
  shiftKey: boolean;
  ctrlKey: boolean;
  metaKey: boolean;
  altKey: boolean;
}

/** The action of a key press, or null for keys the deck leaves alone. */
export function actionOf(e: KeyLike): DeckAction | null {
  if (e.ctrlKey || e.metaKey || e.altKey) return null;
  switch (e.key) {
    case "ArrowRight":
    case "PageDown":
    case "n":
    case "N":
      return "next";
    case " ":
    case "Spacebar":
      return e.shiftKey ? "previous" : "next";
    case "ArrowLeft":
    case "PageUp":
    case "p":
    case "P":
      return "previous";
    case "Home":
      return "first";
    case "End":
      return "last";
    case "f":
    case "F":
      return "fullscreen";
    case "o":
    case "O":
      return "contents";
    case "Escape":
      return "close";
    case "g":
    case "G":
      return "goto";
    case "?":
      return "help";
    case "s":
    case "S":
      return "presenter";
    case "b":
    case "B":
    case ".":
      return "black";
    case "w":
    case "W":
      return "white";
    case "l":
    case "L":
      return "laser";
    case "d":
    case "D":
      return "pen";
    case "c":
    case "C":
      return "clear";
    case "t":
    case "T":
      return "theme";
    case "+":
    case "=":
      return "larger";
    case "-":
    case "_":
      return "smaller";
    default:
      return null;
  }
}

/** The keys, as the help card lists them. */
export const KEY_HELP: readonly [string, string][] = [
  ["→  Space  Page Down  N", "next step, then next slide"],
  ["←  Shift+Space  Page Up  P", "previous step, then previous slide"],
  ["Home  End", "first, last slide"],
  ["O", "all the slides, as a grid (arrows and Enter to go, type to filter)"],
  ["G", "go to a slide by number"],
  ["F", "full screen"],
  ["Esc", "close what is open, put the pen or laser away; else all the slides"],
  ["?", "this help"],
  ["S", "presenter view, in a second window"],
  ["B  .  W", "black or white screen; any key returns"],
  ["L  D  C", "laser pointer, pen, clear the drawing"],
  ["T", "theme: light, dark, high contrast (the View button has them all)"],
  ["+  −", "figure labels and lines larger, smaller, for the back row"],
  ["Tab, then arrows", "move a control point (Shift: bigger moves)"],
];
