/** The deck's slides, their code loaded when needed (vite.config.ts writes this module; src/deck/lazySlides.ts). */
declare module "virtual:slides" {
  export const slides: readonly import("./deck/lazySlides.js").LazySlide[];
}
