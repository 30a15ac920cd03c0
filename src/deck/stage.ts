/**
 * The stage scaled to fit its viewport. Wider than tall: a 16:9 stage (1280x720) scaled to fit.
 * Upright (a phone, a tablet held upright): a stage as wide as the screen in CSS pixels, between
 * 400 and 720, so that its type renders at the size the phone's own pages use; as tall as the
 * screen, and the slide scrolls when it says more than fits.
 */
const LANDSCAPE = [1280, 720] as const;
const PORTRAIT_WIDTH = [400, 720] as const;

export interface StageSize {
  width: number;
  height: number;
  scale: number;
  portrait: boolean;
}

/** The stage's size and scale in a viewport of w x h CSS pixels. Pure. */
export function stageSize(w: number, h: number): StageSize {
  if (h > w * 1.1) {
    const width = Math.min(PORTRAIT_WIDTH[1], Math.max(PORTRAIT_WIDTH[0], w));
    const scale = w / width;
    return { width, height: h / scale, scale, portrait: true };
  }
  const [W, H] = LANDSCAPE;
  return { width: W, height: H, scale: Math.min(w / W, h / H), portrait: false };
}

export function fitStage(host: HTMLElement, viewport: HTMLElement, stage: HTMLElement): void {
  const fit = () => {
    const w = viewport.clientWidth;
    const h = viewport.clientHeight;
    const { width, height, scale, portrait } = stageSize(w, h);
    host.classList.toggle("portrait", portrait);
    stage.style.width = `${width}px`;
    stage.style.height = `${height}px`;
    stage.style.transform = `translate(${(w - width * scale) / 2}px, ${(h - height * scale) / 2}px) scale(${scale})`;
  };
  new ResizeObserver(fit).observe(viewport);
  fit();
}
