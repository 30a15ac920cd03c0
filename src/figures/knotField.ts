import type { KnotVector } from "../deck/codecs.js";
import { writeNumber } from "../deck/codecs.js";
import type { NamedKnots } from "../lecture/knots.js";
import { parseKnotText } from "./parseKnots.js";

export interface KnotFieldOptions {
  /** The lecture's examples, as buttons. */
  examples: readonly NamedKnots[];
  /**
   * The reader typed a knot vector, or chose an example: the slide's state takes it, or refuses it
   * with a message (the codec's checks, the kernel's checkKnots).
   */
  input: (value: KnotVector) => string | null;
  label?: string;
  /** Highest degree the field offers. */
  maxDegree?: number;
}

/**
 * A knot vector and its degree, typed ("0 0 0 2 4 4 4", "[0, 1/3, ...]") or chosen from the
 * lecture's examples. It shows the slide's state and hands what is typed to the state: a refusal
 * appears beside the field in plain words, and the figures keep the last valid knot vector.
 */
export interface KnotField {
  /**
   * Shows the state's knot vector. While the reader's typing is refused, the field keeps what was
   * typed (with its message) unless `replace`: a link or Reset set the state.
   */
  show(value: KnotVector, replace?: boolean): void;
}

let fields = 0;
const text = (v: KnotVector) => `[${v.knots.map((k) => writeNumber(k)).join(", ")}]`;

/** The field, appended to parent. */
export function knotField(parent: HTMLElement, o: KnotFieldOptions): KnotField {
  const id = `knots-${++fields}`;
  const maxDegree = o.maxDegree ?? 6;
  const root = document.createElement("div");
  root.className = "knot-editor";
  root.innerHTML = `
    <div class="knot-fields">
      <label for="${id}-text">${o.label ?? "Knot vector"}</label>
      <input id="${id}-text" class="knot-text" type="text" inputmode="decimal" autocomplete="off"
        spellcheck="false" aria-describedby="${id}-msg">
      <span class="knot-degree-field">
        <label for="${id}-degree">degree D</label>
        <input id="${id}-degree" class="knot-degree" type="number" min="1" max="${maxDegree}" step="1"
          aria-describedby="${id}-msg">
      </span>
    </div>
    <div class="knot-examples" role="group" aria-label="The lecture's examples"></div>
    <div id="${id}-msg" class="knot-message" role="status" aria-live="polite"></div>`;
  const knots = root.querySelector<HTMLInputElement>(".knot-text")!;
  const degree = root.querySelector<HTMLInputElement>(".knot-degree")!;
  const message = root.querySelector<HTMLDivElement>(".knot-message")!;
  let shown: KnotVector | null = null;
  // The field is as wide as what it holds (deck.css, .knot-text: in ch of its monospace type, within the row),
  // so that a knot vector is read whole; the degree moves to the next line where both do not fit.
  const fit = () => knots.style.setProperty("--chars", String(Math.max(12, knots.value.length + 1)));

  const refuse = (problem: string | null) => {
    const bad = problem !== null;
    knots.setAttribute("aria-invalid", String(bad));
    root.classList.toggle("invalid", bad);
    message.textContent =
      bad && shown !== null ? `${problem} The figures still show ${text(shown)}, degree ${shown.degree}.` : "";
  };

  const typed = (): KnotVector | string => {
    const parsed = parseKnotText(knots.value);
    if (!parsed.ok) return parsed.message;
    if (degree.value.trim() === "") return "Type a degree D, a whole number such as 3.";
    const d = Number(degree.value);
    if (!Number.isInteger(d) || d < 1 || d > maxDegree) {
      return `The degree must be a whole number from 1 to ${maxDegree}; "${degree.value}" is not.`;
    }
    return { knots: parsed.knots, degree: d };
  };

  const onInput = () => {
    fit();
    const v = typed();
    refuse(typeof v === "string" ? v : o.input(v));
  };
  knots.addEventListener("input", onInput);
  degree.addEventListener("input", onInput);

  const examples = root.querySelector<HTMLDivElement>(".knot-examples")!;
  for (const ex of o.examples) {
    const b = document.createElement("button");
    b.type = "button";
    b.className = "knot-example";
    b.textContent = ex.name;
    b.title = `${text(ex)}, degree ${ex.degree}`;
    b.addEventListener("click", () => {
      knots.value = text(ex);
      degree.value = String(ex.degree);
      onInput();
    });
    examples.append(b);
  }
  parent.append(root);

  return {
    show(value, replace = false) {
      shown = value;
      if (replace) refuse(null);
      const now = typed();
      const same =
        typeof now !== "string" &&
        now.degree === value.degree &&
        now.knots.length === value.knots.length &&
        now.knots.every((k, i) => k === value.knots[i]);
      // An example that was refused stays in the field with its message; anything else shows the state.
      if (same || root.classList.contains("invalid")) {
        if (same) refuse(null);
        return;
      }
      knots.value = text(value);
      degree.value = String(value.degree);
      fit();
    },
  };
}
