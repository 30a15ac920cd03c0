/**
 * The URL hash is the deck's state: #/N is slide N (1-based), #/N/S step S of it (0 = before the
 * first step), and #/N/S?key=value... a slide's edited state. Pure functions, no DOM.
 */
export interface DeckLocation {
  slide: number;
  step: number;
  params: URLSearchParams;
}

export type ParsedLocation = { ok: true; location: DeckLocation } | { ok: false; message: string };

/** Reads a hash against the deck's shape: how many slides, how many steps each has. */
export function parseHash(hash: string, stepCounts: readonly number[]): ParsedLocation {
  const total = stepCounts.length;
  const raw = hash.startsWith("#") ? hash.slice(1) : hash;
  if (raw === "" || raw === "/") return { ok: true, location: { slide: 1, step: 0, params: new URLSearchParams() } };
  const [path = "", query = ""] = splitOnce(raw, "?");
  const match = /^\/(\d+)(?:\/(\d+))?\/?$/.exec(path);
  if (match === null) {
    return {
      ok: false,
      message:
        `The link "#${raw}" is not one this deck understands: ` +
        "it expects #/slide or #/slide/step, such as #/2 or #/2/1.",
    };
  }
  const slide = Number(match[1]);
  if (slide < 1 || slide > total) {
    return { ok: false, message: `There is no slide ${slide}: the deck has slides 1 to ${total}.` };
  }
  const steps = stepCounts[slide - 1]!;
  const step = match[2] === undefined ? 0 : Number(match[2]);
  if (step > steps) {
    const has = steps === 0 ? "has no steps" : `has steps 0 to ${steps}`;
    return { ok: false, message: `Slide ${slide} ${has}; there is no step ${step}.` };
  }
  return { ok: true, location: { slide, step, params: new URLSearchParams(query) } };
}

/** The hash of a location; the step is left out at 0 and the parameters when there are none. */
export function formatHash(slide: number, step: number, params: Record<string, string> = {}): string {
  // Commas, semicolons and slashes stay as they are, so a shared link reads as 0,0,1/3;1,2.
  const query = new URLSearchParams(params).toString().replace(/%2C/g, ",").replace(/%3B/g, ";").replace(/%2F/g, "/");
  return `#/${slide}${step > 0 ? `/${step}` : ""}${query === "" ? "" : `?${query}`}`;
}

function splitOnce(s: string, sep: string): [string, string] {
  const i = s.indexOf(sep);
  return i < 0 ? [s, ""] : [s.slice(0, i), s.slice(i + 1)];
}
