/**
 * A slide of the deck: what it says, what it draws and its named steps. Adding a slide is adding a
 * file under src/slides/ and a line in src/slides/index.ts.
 */
export interface SlideSpec {
  /** The lecture's title for the page, spelling corrected. */
  title: string;
  /** The lecture's page (or pages) the slide reconstructs. */
  pages: string;
  /** Named steps, in order. Step 0 is the state before the first of them. */
  steps: readonly string[];
  /** Builds the slide's content into `root` (a section, below its heading) and returns its view. */
  build(root: HTMLElement, context: SlideContext): SlideView;
}

/** What the deck lets a slide do. */
export interface SlideContext {
  /** Milliseconds for a tween: 0 with prefers-reduced-motion, while printing, or when jumping. */
  duration(): number;
  /** The slide's edited state changed (a point dragged, a knot vector typed): update the link. */
  stateChanged(): void;
  /** Say something to screen readers, once. */
  announce(message: string): void;
  /** Link to another slide of the deck, by its title. */
  linkTo(title: string): string;
  /** The slide's input changed while its steps play: play them again from the first step. */
  replay(): void;
}

/** A built slide. Every method derives what is shown from (edited state, step): no hidden history. */
export interface SlideView {
  /**
   * Shows step k (0 = before the first step). With animate, figures tween from what they show now;
   * without, they jump to the end state. Showing step k is the same whatever was shown before.
   */
  show(step: number, animate: boolean): void;
  /** The edited state as link parameters; {} when it is the lecture's default. */
  state?(): Record<string, string>;
  /** Restores an edited state from a link. Returns a message for the reader when it cannot. */
  restore?(params: URLSearchParams): string | null;
}
