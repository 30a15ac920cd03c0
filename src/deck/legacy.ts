/** TEMPORARY, while slides move to defineSlide: a hand-wired SlideSpec as a Slide. Deleted after. */
import type { Slide } from "./slide.js";
import type { SlideSpec } from "./types.js";

export function legacy(spec: SlideSpec): Slide {
  return {
    title: spec.title,
    pages: spec.pages,
    steps: spec.steps,
    editable: false,
    mount(root, env) {
      const view = spec.build(root, {
        duration: () => env.duration(),
        stateChanged: () => env.stateChanged(),
        announce: (m) => env.announce(m),
        linkTo: (title) => env.linkTo(title),
        replay: () => env.replay(),
      });
      return {
        show: (step, animate) => view.show(step, animate),
        params: () => view.state?.() ?? {},
        restore: (params) => view.restore?.(params) ?? null,
        reset: () => undefined,
        isDefault: () => true,
      };
    },
  };
}
