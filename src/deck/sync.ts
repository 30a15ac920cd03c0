/**
 * The channel between the windows of one deck (the audience's and the presenter's), same origin:
 * each tells the others where it is (the address: slide, step and edits), whether the screen is
 * blanked, the pen's drawing of a step, where the laser points, and the theme and zoom. BroadcastChannel; where it is
 * missing (or the page has an opaque origin) the deck simply runs alone.
 */
export interface Stroke {
  /** CSS colour of the pen. */
  colour: string;
  /** Points in stage pixels (1280x720, or the upright stage). */
  points: readonly (readonly [number, number])[];
}

export type DeckMessage =
  | { kind: "position"; hash: string }
  | { kind: "blank"; mode: "black" | "white" | null }
  /** The drawing of one step ("slide/step"), whole. */
  | { kind: "ink"; key: string; strokes: readonly Stroke[] }
  | { kind: "laser"; at: readonly [number, number] | null }
  /** The theme and the back-row zoom (view.ts), chosen in one window. */
  | { kind: "view"; theme: string; zoom: number }
  /** A window that opens asks the others where they are. */
  | { kind: "hello" };

export interface DeckChannel {
  post(message: DeckMessage): void;
  close(): void;
}

export function deckChannel(onMessage: (message: DeckMessage) => void): DeckChannel {
  let channel: BroadcastChannel | null = null;
  try {
    channel = new BroadcastChannel(`bspline-deck:${location.pathname}`);
  } catch {
    // No channel here (an opaque origin, an old browser): one window only.
    return { post: () => undefined, close: () => undefined };
  }
  channel.onmessage = (e: MessageEvent) => {
    const m = e.data as DeckMessage | null;
    if (m !== null && typeof m === "object" && typeof m.kind === "string") onMessage(m);
  };
  return {
    post: (m) => channel.postMessage(m),
    close: () => channel.close(),
  };
}
