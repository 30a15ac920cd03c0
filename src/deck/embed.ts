import type { Deck, DeckPosition } from "./deck.js";

/**
 * The postMessage API for a page that embeds the deck in an iframe. The host sends
 *   { type: "bspline-deck", method, args, id }
 * with a method from the allowlist below; the deck answers { type: "bspline-deck", id, result }
 * or { ..., id, error }. The deck also tells the host, unasked, when it is ready and whenever
 * the slide or the step changes: { type: "bspline-deck", event: "ready" | "slidechange" |
 * "stepchange", ...position }.
 */
export const METHODS = ["goTo", "step", "next", "previous", "position"] as const;
export type Method = (typeof METHODS)[number];

export const MESSAGE_TYPE = "bspline-deck";

export function connectEmbed(deck: Deck): void {
  if (window.parent === window) return;
  const post = (data: object, target: MessageEventSource | null = window.parent, origin = "*") => {
    (target as Window).postMessage({ type: MESSAGE_TYPE, ...data }, origin);
  };
  let last: DeckPosition = deck.position();
  deck.onChange((p) => {
    const event = p.slide !== last.slide ? "slidechange" : p.step !== last.step ? "stepchange" : null;
    last = p;
    if (event !== null) post({ event, ...p });
  });
  window.addEventListener("message", (e: MessageEvent) => {
    const data = e.data as { type?: unknown; method?: unknown; args?: unknown; id?: unknown } | null;
    if (data === null || typeof data !== "object" || data.type !== MESSAGE_TYPE || data.method === undefined) return;
    const id = data.id;
    if (e.source === null) return;
    const reply = (body: object) => post({ id, ...body }, e.source, e.origin === "null" ? "*" : e.origin);
    if (typeof data.method !== "string" || !(METHODS as readonly string[]).includes(data.method)) {
      reply({ error: `Unknown method ${JSON.stringify(data.method)}; the deck accepts ${METHODS.join(", ")}.` });
      return;
    }
    const args = Array.isArray(data.args) ? data.args : [];
    const numbers = args.every((a) => typeof a === "number" && Number.isInteger(a));
    if (!numbers) {
      reply({ error: "Arguments must be whole numbers: goTo(slide, step), step(k)." });
      return;
    }
    const [a, b] = args as number[];
    switch (data.method as Method) {
      case "goTo": {
        const { slideCount } = deck.position();
        if (a === undefined || a < 1 || a > slideCount)
          return reply({ error: `goTo needs a slide number from 1 to ${slideCount}.` });
        deck.goTo(a, b ?? 0);
        const p = deck.position();
        if (p.slide !== a) return reply({ error: `This page shows slide ${p.slide} only.`, result: p });
        break;
      }
      case "step": {
        const { stepCount } = deck.position();
        if (a === undefined || a < 0 || a > stepCount)
          return reply({ error: `step needs a step number from 0 to ${stepCount}.` });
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
    reply({ result: deck.position() });
  });
  post({ event: "ready", ...deck.position() });
}
