/**
 * The step controls of an animated slide: back, forward, play/pause with a speed, and a scrubber.
 * They only ask the deck to move; the deck decides and tells them where it is.
 */
export interface StepControls {
  element: HTMLElement;
  /** Shows where the slide is: step k of the slide's steps. */
  update(step: number): void;
  /** Stops playing. */
  pause(): void;
  playing(): boolean;
}

export interface StepControlHandlers {
  go(step: number): void;
}

const SPEEDS = [0.5, 1, 2];
const BASE_INTERVAL_MS = 1600;

export function stepControls(steps: readonly string[], on: StepControlHandlers): StepControls {
  const root = document.createElement("div");
  root.className = "step-controls";
  root.setAttribute("role", "group");
  root.setAttribute("aria-label", "Steps of this slide");
  const speeds = SPEEDS.map((s) => `<option value="${s}"${s === 1 ? " selected" : ""}>${s}×</option>`).join("");
  root.innerHTML = `
    <button type="button" class="step-back" aria-label="Previous step">◀</button>
    <button type="button" class="step-play" aria-label="Play the steps" aria-pressed="false">▶ Play</button>
    <button type="button" class="step-forward" aria-label="Next step">▶</button>
    <label class="step-speed-label">speed <select class="step-speed">${speeds}</select></label>
    <input type="range" class="step-scrubber" min="0" max="${steps.length}" step="1" value="0" aria-label="Step">
    <span class="step-name" aria-live="off"></span>`;
  const back = root.querySelector<HTMLButtonElement>(".step-back")!;
  const forward = root.querySelector<HTMLButtonElement>(".step-forward")!;
  const play = root.querySelector<HTMLButtonElement>(".step-play")!;
  const speed = root.querySelector<HTMLSelectElement>(".step-speed")!;
  const scrubber = root.querySelector<HTMLInputElement>(".step-scrubber")!;
  const name = root.querySelector<HTMLSpanElement>(".step-name")!;
  let current = 0;
  let timer: ReturnType<typeof setInterval> | undefined;

  const stop = () => {
    if (timer !== undefined) clearInterval(timer);
    timer = undefined;
    play.textContent = "▶ Play";
    play.setAttribute("aria-pressed", "false");
    play.setAttribute("aria-label", "Play the steps");
  };
  const start = () => {
    if (current >= steps.length) on.go(0);
    play.textContent = "❚❚ Pause";
    play.setAttribute("aria-pressed", "true");
    play.setAttribute("aria-label", "Pause");
    timer = setInterval(
      () => {
        if (current >= steps.length) stop();
        else on.go(current + 1);
      },
      BASE_INTERVAL_MS / Number(speed.value),
    );
  };
  back.addEventListener("click", () => on.go(Math.max(0, current - 1)));
  forward.addEventListener("click", () => on.go(Math.min(steps.length, current + 1)));
  play.addEventListener("click", () => (timer === undefined ? start() : stop()));
  speed.addEventListener("change", () => {
    if (timer !== undefined) {
      stop();
      start();
    }
  });
  scrubber.addEventListener("input", () => on.go(Number(scrubber.value)));

  return {
    element: root,
    update(step) {
      current = step;
      scrubber.value = String(step);
      scrubber.setAttribute(
        "aria-valuetext",
        step === 0 ? "before the first step" : `step ${step} of ${steps.length}: ${steps[step - 1]}`,
      );
      back.disabled = step === 0;
      forward.disabled = step === steps.length;
      name.textContent =
        step === 0 ? `Step 0 of ${steps.length}` : `Step ${step} of ${steps.length}: ${steps[step - 1]}`;
      if (step >= steps.length && timer !== undefined) stop();
    },
    pause: stop,
    playing: () => timer !== undefined,
  };
}
