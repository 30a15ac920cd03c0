/** The 16:9 stage (1280x720) scaled to fit its viewport; on an upright screen a 9:16 stage (720x1280). */
const DESIGN = { landscape: [1280, 720], portrait: [720, 1280] } as const;

export function fitStage(host: HTMLElement, viewport: HTMLElement, stage: HTMLElement): void {
  const fit = () => {
    const w = viewport.clientWidth;
    const h = viewport.clientHeight;
    const portrait = h > w * 1.1;
    const [W, H] = portrait ? DESIGN.portrait : DESIGN.landscape;
    const scale = Math.min(w / W, h / H);
    host.classList.toggle("portrait", portrait);
    stage.style.width = `${W}px`;
    stage.style.height = `${H}px`;
    stage.style.transform = `translate(${(w - W * scale) / 2}px, ${(h - H * scale) / 2}px) scale(${scale})`;
  };
  new ResizeObserver(fit).observe(viewport);
  fit();
}
