/**
 * What the address asks the page to show, read in one place: by the deck (main.ts) and, before the first paint, by
 * the script that hides what the deck will not show (firstPaint.ts), so that the two cannot disagree. Pure, no DOM.
 */

/** The page an address shows: the print, the presenter's view, or the deck (the rest is the deck's). */
export interface AddressPage {
  page: "print" | "presenter" | "deck";
  /** The slide the deck shows first (1-based). */
  slide: number;
  /** ?only=N: slide N alone; null for the whole deck. */
  only: number | null;
  /** ?embed: no bar. */
  embed: boolean;
}

/** A slide's number written in the address, if the deck has that slide: a whole number from 1 to slideCount. */
function slideIn(raw: string | null | undefined, slideCount: number): number | null {
  const n = Number(raw);
  return Number.isInteger(n) && n >= 1 && n <= slideCount ? n : null;
}

/**
 * The page that `search` and `hash` ask for in a deck of `slideCount` slides. ?print is the print; ?presenter
 * (not embedded) the presenter's view; anything else the deck. Its first slide is N of ?only=N (slide N whatever
 * the hash says), else the hash's #/N or #/N/S, else slide 1; an ?only= or a hash that names no slide is left out
 * (onlyProblem says so of ?only=). Whether the hash's step is one the slide has is the deck's to check: the steps
 * are not known before its script.
 */
export function addressPage(search: string, hash: string, slideCount: number): AddressPage {
  const query = new URLSearchParams(search);
  const embed = query.has("embed");
  const only = slideIn(query.get("only"), slideCount);
  // As location.ts's parseHash reads a hash: #/N, #/N/ or #/N/S, then perhaps ?state.
  const named = slideIn(/^#\/(\d+)(\/\d+)?\/?(\?|$)/.exec(hash)?.[1], slideCount);
  const page = query.has("print") ? "print" : query.has("presenter") && !embed ? "presenter" : "deck";
  return { page, slide: only ?? named ?? 1, only, embed };
}

/**
 * What the deck says of an ?only= that names no slide (addressPage leaves it out), or null. A function of its
 * own: the script before the first paint (firstPaint.ts) has no use for these words.
 */
export function onlyProblem(search: string, slideCount: number): string | null {
  const raw = new URLSearchParams(search).get("only");
  return raw === null || slideIn(raw, slideCount) !== null
    ? null
    : `"only=${raw}" names no slide: the deck has slides 1 to ${slideCount}. Showing the whole deck.`;
}
