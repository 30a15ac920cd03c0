/** Where a pointer event falls in an SVG's own coordinates (its viewBox), or null off-screen. */
export function svgPoint(svg: SVGSVGElement, event: { clientX: number; clientY: number }): DOMPoint | null {
  const m = svg.getScreenCTM();
  return m === null ? null : new DOMPoint(event.clientX, event.clientY).matrixTransform(m.inverse());
}

/**
 * Makes an element inside an SVG draggable with any pointer (mouse, pen, touch): it captures the
 * pointer, takes the focus (so the arrow keys go on from there) and reports each move in the SVG's
 * coordinates; onEnd when the pointer is let go or the gesture is cancelled.
 */
export function pointerDrag(el: SVGElement, on: { move(p: DOMPoint): void; start?(): void; end?(): void }): void {
  el.addEventListener("pointerdown", (e) => {
    e.preventDefault();
    e.stopPropagation();
    el.setPointerCapture(e.pointerId);
    el.focus({ preventScroll: true });
    on.start?.();
    const svg = el.ownerSVGElement!;
    const move = (ev: PointerEvent) => {
      const p = svgPoint(svg, ev);
      if (p !== null) on.move(p);
    };
    const up = () => {
      el.removeEventListener("pointermove", move);
      el.removeEventListener("pointerup", up);
      el.removeEventListener("pointercancel", up);
      on.end?.();
    };
    el.addEventListener("pointermove", move);
    el.addEventListener("pointerup", up);
    el.addEventListener("pointercancel", up);
  });
}
