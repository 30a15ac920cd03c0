import { checkKnots } from "../kernel/index.js";
import { parseKnotText } from "./parseKnots.js";

export interface KnotVectorValue {
  knots: number[];
  degree: number;
}

export interface KnotExample extends KnotVectorValue {
  name: string;
}

export interface KnotEditorOptions {
  initial: KnotVectorValue;
  examples: readonly KnotExample[];
  /** Called with every new valid knot vector; never with an invalid one. */
  onChange(value: KnotVectorValue): void;
  label?: string;
}

export interface KnotEditor {
  element: HTMLElement;
  /** The last valid knot vector (what the figures show). */
  value(): KnotVectorValue;
  /** Puts a knot vector in the fields, as if typed: returns the messages if it is refused. */
  set(knots: readonly number[], degree: number): string[];
}

let editors = 0;

/**
 * Typed input ("0 0 0 2 4 4 4" or "[0,0,0,2,4,4,4]") and a degree, checked with checkKnots as the
 * reader types. Messages appear beside it in plain words; while the input is invalid the last
 * valid knot vector stays on screen.
 */
export function knotEditor(o: KnotEditorOptions): KnotEditor {
  const id = `knots-${++editors}`;
  const root = document.createElement("div");
  root.className = "knot-editor";
  root.innerHTML = `
    <div class="knot-fields">
      <label for="${id}-text">${o.label ?? "Knot vector"}</label>
      <input id="${id}-text" class="knot-text" type="text" inputmode="decimal" autocomplete="off"
        spellcheck="false" aria-describedby="${id}-msg">
      <label for="${id}-degree">degree D</label>
      <input id="${id}-degree" class="knot-degree" type="number" min="1" max="6" step="1" aria-describedby="${id}-msg">
    </div>
    <div class="knot-examples" role="group" aria-label="The lecture's examples"></div>
    <div id="${id}-msg" class="knot-message" role="status" aria-live="polite"></div>`;
  const text = root.querySelector<HTMLInputElement>(".knot-text")!;
  const degree = root.querySelector<HTMLInputElement>(".knot-degree")!;
  const message = root.querySelector<HTMLDivElement>(".knot-message")!;
  const examples = root.querySelector<HTMLDivElement>(".knot-examples")!;
  let valid: KnotVectorValue = { knots: [...o.initial.knots], degree: o.initial.degree };

  function check(): string[] {
    const parsed = parseKnotText(text.value);
    const d = Number(degree.value);
    let problems: string[];
    if (!parsed.ok) problems = [parsed.message];
    else if (degree.value.trim() === "") problems = ["Type a degree D, a whole number such as 3."];
    else if (d > 6) problems = [`This editor takes degrees 1 to 6; ${degree.value} is more than the figures can show.`];
    else problems = checkKnots(parsed.knots, d).map((p) => p.message);
    const bad = problems.length > 0;
    text.setAttribute("aria-invalid", String(bad));
    root.classList.toggle("invalid", bad);
    if (bad) {
      message.textContent =
        `${problems.join(" ")} ` + `The figures still show [${valid.knots.join(", ")}], degree ${valid.degree}.`;
      return problems;
    }
    message.textContent = "";
    if (parsed.ok) {
      valid = { knots: parsed.knots, degree: d };
      o.onChange(valid);
    }
    return [];
  }

  text.addEventListener("input", () => check());
  degree.addEventListener("input", () => check());
  for (const ex of o.examples) {
    const b = document.createElement("button");
    b.type = "button";
    b.className = "knot-example";
    b.textContent = ex.name;
    b.title = `[${ex.knots.join(", ")}], degree ${ex.degree}`;
    b.addEventListener("click", () => api.set(ex.knots, ex.degree));
    examples.append(b);
  }
  const api: KnotEditor = {
    element: root,
    value: () => valid,
    set(knots, d) {
      text.value = `[${knots.join(", ")}]`;
      degree.value = String(d);
      return check();
    },
  };
  text.value = `[${o.initial.knots.join(", ")}]`;
  degree.value = String(o.initial.degree);
  return api;
}
