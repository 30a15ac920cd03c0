import { rangeInput } from "./rangeInput.js";

/**
 * The slider for the curve's parameter t, in steps of 0.01 from min to max (default [0, 1]).
 * onInput as for rangeInput: a message it returns is shown beside the slider.
 */
export function parameterSlider(
  parent: HTMLElement,
  o: { min?: number; max?: number; value: number; onInput(t: number): string | null | void },
): { set(t: number): void } {
  return rangeInput(parent, {
    label: "t",
    min: o.min ?? 0,
    max: o.max ?? 1,
    step: 0.01,
    value: o.value,
    onInput: (t) => o.onInput(t),
  });
}
