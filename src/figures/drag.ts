import { drag, type D3DragEvent } from "d3-drag";
import { select } from "d3-selection";

/** Where a pointer event falls in an SVG's own coordinates (its viewBox), or null off-screen. */
export function svgPoint(svg: SVGSVGElement, event: { clientX: number; clientY: number }): DOMPoint | null {
  const m = svg.getScreenCTM();
  return m === null ? null : new DOMPoint(event.clientX, event.clientY).matrixTransform(m.inverse());
}

/** A position in pixels, in the coordinates of the dragged element's parent. */
export interface PixelPoint {
  x: number;
  y: number;
}

export interface PointerDragOptions {
  /** Where the dragged thing is now (its cx, cy; its translation), in its parent's coordinates. */
  origin(): PixelPoint;
  /**
   * The pointer moved: where the thing should go, the origin plus the pointer's travel since it
   * went down (so the grab offset is kept). Not called until the pointer has gone clickDistance.
   */
  move(to: PixelPoint): void;
  /** The pointer went down on the element (primary button, or a touch). */
  start?(): void;
  /** The gesture is over; moved: it went further than clickDistance (a drag, not a click). */
  end?(moved: boolean): void;
  /** Pixels the pointer must travel before a press is a drag, not a click (default 3). */
  clickDistance?: number;
  /** The element the pointer presses, if not el itself (a larger, unseen hit target over it). */
  target?: SVGElement;
}

/**
 * Makes an element inside an SVG draggable with d3-drag: the primary mouse button, a pen or a
 * touch (each followed to the end of its gesture, wherever it goes, as a pointer capture would).
 * The element takes the focus, so the arrow keys go on from there; it is marked data-drag (the
 * deck's swipe leaves it alone) and has the class `dragging` while it is dragged (and the document
 * `drag-active`, so that no text is selected). A drag further
 * than clickDistance swallows the click that follows it.
 */
export function pointerDrag(el: SVGElement, o: PointerDragOptions): void {
  const distance = o.clickDistance ?? 3;
  const target = o.target ?? el;
  el.setAttribute("data-drag", "");
  target.setAttribute("data-drag", "");
  let from: PixelPoint = { x: 0, y: 0 };
  let moved = false;
  const behaviour = drag<SVGElement, unknown>()
    .clickDistance(distance)
    .subject(() => o.origin())
    .on("start", (e: D3DragEvent<SVGElement, unknown, PixelPoint>) => {
      from = { x: e.x, y: e.y };
      moved = false;
      el.classList.add("dragging");
      // While a drag lasts, no text of the page is selected (deck.css, .drag-active), wherever the pointer goes.
      document.documentElement.classList.add("drag-active");
      el.focus({ preventScroll: true });
      o.start?.();
    })
    .on("drag", (e: D3DragEvent<SVGElement, unknown, PixelPoint>) => {
      if (!moved && Math.hypot(e.x - from.x, e.y - from.y) <= distance) return;
      moved = true;
      o.move({ x: e.x, y: e.y });
    })
    .on("end", () => {
      el.classList.remove("dragging");
      document.documentElement.classList.remove("drag-active");
      o.end?.(moved);
    });
  // d3-drag also sets touch-action and the tap colour inline; deck.css sets them for [data-drag].
  select(target).call(behaviour).style("touch-action", null).style("-webkit-tap-highlight-color", null);
  if (target.getAttribute("style") === "") target.removeAttribute("style");
}

/** The unit direction of an arrow key (y up, as in math), or null for any other key. */
export function arrowDirection(key: string): readonly [number, number] | null {
  switch (key) {
    case "ArrowLeft":
      return [-1, 0];
    case "ArrowRight":
      return [1, 0];
    case "ArrowUp":
      return [0, 1];
    case "ArrowDown":
      return [0, -1];
    default:
      return null;
  }
}

/** What one arrow key press moves, as a fraction of the domain: 1%, with Shift 10%. */
export const arrowFraction = (e: { shiftKey: boolean }): number => (e.shiftKey ? 0.1 : 0.01);
