import { parseKnotText } from "./parseKnots.js";

/** The keyboard's way to insert a knot: a field for t and a button, next to the clickable axis. */
export function insertField(parent: HTMLElement, onInsert: (t: number) => void): HTMLElement {
  const form = document.createElement("form");
  form.className = "insert-field";
  const id = `insert-${++fields}`;
  form.innerHTML = `<label for="${id}">insert the knot</label> <input id="${id}" type="text" inputmode="decimal" size="6" autocomplete="off"> <button type="submit">Insert</button>`;
  const input = form.querySelector("input")!;
  form.addEventListener("submit", (e) => {
    e.preventDefault();
    const parsed = parseKnotText(input.value);
    if (parsed.ok && parsed.knots.length === 1) onInsert(parsed.knots[0]!);
    else onInsert(Number.NaN);
  });
  parent.append(form);
  return form;
}

let fields = 0;
