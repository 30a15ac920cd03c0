import { readNumber } from "../deck/codecs.js";

/** The insert field: its form, and a way to take back its refusal once something else was inserted. */
export interface InsertField {
  element: HTMLFormElement;
  /** Clears the field's refusal (a knot inserted another way, or the state reset). */
  clear(): void;
}

/**
 * The keyboard's way to insert a knot: a field for t and a button, next to the clickable axis.
 * `insert` takes the number (the slide's state checks it) and returns a refusal or null; the
 * field shows the refusal right under itself, in words, until the next knot is inserted.
 */
export function insertField(parent: HTMLElement, insert: (t: number) => string | null): InsertField {
  const form = document.createElement("form");
  form.className = "insert-field";
  const id = `insert-${++fields}`;
  form.innerHTML =
    `<label for="${id}">insert the knot</label> ` +
    `<input id="${id}" type="text" inputmode="decimal" size="6" autocomplete="off" aria-describedby="${id}-msg"> ` +
    `<button type="submit">Insert</button> <span id="${id}-msg" class="insert-message" role="status"></span>`;
  const input = form.querySelector("input")!;
  const message = form.querySelector<HTMLSpanElement>(".insert-message")!;
  form.addEventListener("submit", (e) => {
    e.preventDefault();
    const typed = input.value.trim();
    const t = readNumber(typed);
    const problem =
      typed === ""
        ? "Type the knot to insert, for example 1 or 1/3."
        : t === null
          ? `"${typed}" is not one number; type one, for example 1 or 1/3.`
          : insert(t);
    message.textContent = problem ?? "";
    input.setAttribute("aria-invalid", String(problem !== null));
  });
  parent.append(form);
  return {
    element: form,
    clear() {
      message.textContent = "";
      input.setAttribute("aria-invalid", "false");
    },
  };
}

let fields = 0;
