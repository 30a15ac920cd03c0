import type { Deck, DeckPosition } from "./deck.js";
import { revealMessages } from "./reveal.js";

/**
 * The postMessage API for a page that embeds the deck in an iframe. The host sends
 *   { type: "bspline-deck", method, args, id }
 * with a method from the allowlist below; the deck answers { type: "bspline-deck", id, result }
 * or { ..., id, error }. The deck also tells the host, unasked, when it is ready and whenever
 * the slide or the step changes: { type: "bspline-deck", event: "ready" | "slidechange" |
 * "stepchange", ...position }.
 *
 * By default any page may embed and drive the deck (it exposes navigation only). A deployer can
 * name the pages allowed to: `?origins=https://a.example,https://b.example` in the deck's
 * address, or `<meta name="bspline-origins" content="https://a.example">` in its index.html.
 * Then messages from other origins are ignored and events go to the named origins only.
 *
 * A host written for reveal.js may drive the deck in reveal's format too (reveal.ts).
 */
export const METHODS = ["goTo", "step", "next", "previous", "position"] as const;
export type Method = (typeof METHODS)[number];

export const MESSAGE_TYPE = "bspline-deck";

/** The origins allowed to drive the deck; null: any. Pure. */
export function allowedOrigins(query: string | null, meta: string | null): readonly string[] | null {
  const list = [query, meta]
    .flatMap((v) => (v ?? "").split(/[\s,]+/))
    .filter((o) => o !== "")
    .map((o) => {
      try {
        return new URL(o).origin;
      } catch {
        return null;
      }
    })
    .filter((o): o is string => o !== null && o !== "null");
  return list.length === 0 ? null : [...new Set(list)];
}

/** A value from a message, named for an error message; never throws. */
function named(v: unknown): string {
  if (typeof v === "string") return `"${v.slice(0, 40)}"`;
  if (typeof v === "number" || typeof v === "boolean" || v === null || v === undefined) return String(v);
  if (typeof v === "bigint") return `${v.toString()}n`;
  return Array.isArray(v) ? "a list" : "an object";
}

export function connectEmbed(deck: Deck): void {
  if (window.parent === window) return;
  const meta = document.querySelector<HTMLMetaElement>('meta[name="bspline-origins"]')?.content ?? null;
  const origins = allowedOrigins(new URLSearchParams(location.search).get("origins"), meta);
  const send = (target: MessageEventSource, data: object, origin: string) => {
    try {
      (target as Window).postMessage({ type: MESSAGE_TYPE, ...data }, origin);
    } catch {
      // A reply that cannot be sent (the host went away): nothing to tell.
    }
  };
  const announce = (data: object) => {
    for (const origin of origins ?? ["*"]) send(window.parent, data, origin);
  };
  let last: DeckPosition = deck.position();
  deck.onChange((p) => {
    const event = p.slide !== last.slide ? "slidechange" : p.step !== last.step ? "stepchange" : null;
    last = p;
    if (event !== null) announce({ event, ...p });
  });
  window.addEventListener("message", (e: MessageEvent) => {
    if (e.source === null || (origins !== null && !origins.includes(e.origin))) return;
    const source = e.source;
    const data = e.data as { type?: unknown; method?: unknown; args?: unknown; id?: unknown } | null;
    if (data === null || typeof data !== "object" || data.type !== MESSAGE_TYPE || data.method === undefined) return;
    const id = data.id;
    const reply = (body: object) => send(source, { id, ...body }, e.origin === "null" ? "*" : e.origin);
    try {
      reply(answer(deck, data.method, data.args));
    } catch (error) {
      reply({ error: `The deck could not do that: ${error instanceof Error ? error.message : named(error)}` });
    }
  });
  announce({ event: "ready", ...deck.position() });
  revealMessages(deck, {
    accept: (e) => e.source !== null && (origins === null || origins.includes(e.origin)),
    post(target, message, origin) {
      const to = origin === null || origin === "null" ? null : origin;
      for (const o of to === null ? (origins ?? ["*"]) : [to]) {
        try {
          ((target ?? window.parent) as Window).postMessage(message, o);
        } catch {
          // The host went away: nothing to tell.
        }
      }
    },
    eventsAtStart: new URLSearchParams(location.search).get("postMessageEvents") === "true",
  });
}

/** What the deck answers to one call: { result } or { error }. */
function answer(deck: Deck, method: unknown, rawArgs: unknown): { result?: DeckPosition; error?: string } {
  if (typeof method !== "string" || !(METHODS as readonly string[]).includes(method)) {
    return { error: `Unknown method ${named(method)}; the deck accepts ${METHODS.join(", ")}.` };
  }
  const args: unknown[] = Array.isArray(rawArgs) ? rawArgs : [];
  if (!args.every((a) => typeof a === "number" && Number.isInteger(a))) {
    return { error: "Arguments must be whole numbers: goTo(slide, step), step(k)." };
  }
  const [a, b] = args as number[];
  switch (method as Method) {
    case "goTo": {
      const { slideCount } = deck.position();
      if (a === undefined || a < 1 || a > slideCount)
        return { error: `goTo needs a slide number from 1 to ${slideCount}.` };
      deck.goTo(a, b ?? 0);
      const p = deck.position();
      if (p.slide !== a) return { error: `This page shows slide ${p.slide} only.`, result: p };
      break;
    }
    case "step": {
      const { stepCount } = deck.position();
      if (a === undefined || a < 0 || a > stepCount)
        return { error: `step needs a step number from 0 to ${stepCount}.` };
      deck.step(a);
      break;
    }
    case "next":
      deck.next();
      break;
    case "previous":
      deck.previous();
      break;
    case "position":
      break;
  }
  return { result: deck.position() };
}
