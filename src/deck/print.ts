import type { Slide, SlideEnv } from "./slide.js";

/**
 * The printed deck: one page per slide, and one per step of an animated slide (step 0 to the
 * last), each built afresh and shown at its step without motion. Replay from a known state is
 * what makes this possible: a page for step k is just show(k).
 */
export function buildPrint(container: HTMLElement, slides: readonly Slide[]): number {
  container.replaceChildren();
  let pages = 0;
  slides.forEach((spec, i) => {
    for (let step = 0; step <= spec.steps.length; step++) {
      const page = document.createElement("section");
      page.className = "slide print-page";
      page.setAttribute(
        "aria-label",
        `${spec.title}${spec.steps.length > 0 ? `, step ${step} of ${spec.steps.length}` : ""}`,
      );
      const h = document.createElement("h2");
      h.className = "slide-title";
      h.textContent = spec.title;
      const body = document.createElement("div");
      body.className = "slide-body";
      const foot = document.createElement("footer");
      foot.className = "print-footer";
      const name = step > 0 ? `: ${spec.steps[step - 1]}` : "";
      const where = spec.steps.length > 0 ? ` · step ${step} of ${spec.steps.length}${name}` : "";
      foot.textContent = `${i + 1} / ${slides.length}${where}`;
      page.append(h, body, foot);
      container.append(page);
      const env: SlideEnv = {
        duration: () => 0,
        stateChanged: () => undefined,
        announce: () => undefined,
        linkTo: () => "#",
        replay: () => undefined,
      };
      spec.mount(body, env).show(step, false);
      pages++;
    }
  });
  return pages;
}
