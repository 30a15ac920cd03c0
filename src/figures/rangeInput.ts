import { formatFraction } from "./fraction.js";

/**
 * A labelled range input for a parameter, showing its value as an exact fraction where it is one.
 * onInput while it moves, onChange when it is let go. When onInput returns a message (the slide's
 * state refused the value), it is shown beside the slider until the next value is taken.
 */
export function rangeInput(
  parent: HTMLElement,
  o: {
    label: string;
    min: number;
    max: number;
    step: number;
    value: number;
    onInput(v: number): string | null | void;
    onChange?(v: number): void;
  },
): { set(v: number): void } {
  const root = document.createElement("label");
  root.className = "t-slider";
  root.innerHTML =
    `${o.label} <input type="range" min="${o.min}" max="${o.max}" step="${o.step}" ` +
    `value="${o.value}"> <output></output> <span class="slider-message" role="status"></span>`;
  parent.append(root);
  const input = root.querySelector("input")!;
  const output = root.querySelector("output")!;
  const message = root.querySelector<HTMLSpanElement>(".slider-message")!;
  input.addEventListener("input", () => {
    message.textContent = o.onInput(Number(input.value)) ?? "";
  });
  input.addEventListener("change", () => o.onChange?.(Number(input.value)));
  return {
    set(v) {
      input.value = String(v);
      output.textContent = formatFraction(v);
    },
  };
}
