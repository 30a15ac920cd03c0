import { slidePage } from "./slidePage.js";
import { prose } from "../figures/math.js";
import type { Slide, SlideEnv } from "./slide.js";

/** What a printed slide asks of the deck: nothing moves, nothing is written to the address. */
const PRINT_ENV: SlideEnv = {
  duration: () => 0,
  stateChanged: () => undefined,
  announce: () => undefined,
  linkTo: () => "#",
  replay: () => undefined,
};

/**
 * A slide's section (title and an empty body), and how to show it at `step`: built afresh, without
 * motion, with its controls as paper shows them (`asPrinted`). Show it once the section is in the
 * page, so that its figures are laid out.
 */
function printedSlide(
  spec: Slide,
  step: number,
  className: string,
  solutions = false,
  params: URLSearchParams | null = null,
): { section: HTMLElement; show: () => void } {
  const { page: section, body } = slidePage(spec.title, { tag: "section", className });
  return {
    section,
    show: () => {
      const view = spec.mount(body, PRINT_ENV);
      if (params !== null) view.restore(params);
      view.show(step, false);
      asPrinted(body);
      // An exercise's worked solution is on its page, hidden until asked for: the solutions print shows it.
      if (solutions) {
        section.classList.add("print-solutions");
        body.querySelectorAll<HTMLElement>(".exercise-worked").forEach((el) => (el.hidden = false));
      }
    },
  };
}

/**
 * A slide's controls as a printed page shows them: nothing to press or drag. A field prints what
 * it holds as text (a knot vector, a degree), a slider its value ("t = 0.4"), a choice of radio
 * buttons or a menu the one chosen; buttons, and fields left empty with their labels, are left
 * out (deck.css hides every control inside the print root).
 */
function asPrinted(root: HTMLElement): void {
  const text = (value: string) => {
    const span = document.createElement("span");
    span.className = "print-value";
    span.textContent = value;
    return span;
  };
  const gone = (el: Element | null) => el?.classList.add("print-gone");
  root.querySelectorAll<HTMLInputElement>("input").forEach((input) => {
    const labels = input.id === "" ? [] : [...root.querySelectorAll(`label[for="${input.id}"]`)];
    switch (input.type) {
      case "radio":
      case "checkbox":
        // The choice made is the label's text; the others are left out.
        if (!input.checked) gone(input.closest("label"));
        return;
      case "range": {
        // "t = 0.4": the slider's own output shows the value (as a fraction where it is one).
        const output = input.parentElement?.querySelector("output")?.textContent ?? "";
        input.after(text(output === "" ? `= ${input.value}` : "="));
        return;
      }
      case "hidden":
      case "button":
      case "submit":
      case "reset":
        return;
      default:
        // "Knot vector [0, 0, 0, 2, 4, 4, 4]", "degree D = 3"; an empty field is left out with its label.
        if (input.value.trim() === "") labels.forEach(gone);
        else input.after(text(input.type === "number" ? `= ${input.value}` : input.value));
    }
  });
  root.querySelectorAll("select").forEach((select) => {
    select.after(text(select.selectedOptions[0]?.textContent ?? ""));
  });
  root.querySelectorAll("textarea").forEach((area) => {
    if (area.value.trim() !== "") area.after(text(area.value));
  });
}

/**
 * The printed forms: every step of every slide (?print), each slide at its last step (?print=slides),
 * or the exercises alone with their worked solutions (?print=solutions). An exercise slide prints every
 * question (one per step) in each form.
 */
export type PrintForm = "steps" | "slides" | "solutions";

/**
 * The printed deck: one page per slide, and with "steps" one per step of an animated slide (step 0
 * to the last), each built afresh and shown at its step without motion; with "slides" one page per
 * slide, at its last step. Replay from a known state is what makes this possible: a page for step
 * k is just show(k).
 */
export function buildPrint(
  container: HTMLElement,
  slides: readonly Slide[],
  form: PrintForm = "steps",
  /** The exercises' problem number (?print=solutions&seed=17: the sheet of the problems handed out as #/N?seed=17). */
  seed: string | null = null,
): number {
  container.replaceChildren();
  let pages = 0;
  slides.forEach((spec, i) => {
    const last = spec.steps.length;
    const exercise = spec.exercise !== undefined;
    if (form === "solutions" && !exercise) return;
    for (let step = form === "slides" && !exercise ? last : 0; step <= last; step++) {
      const params = exercise && seed !== null ? new URLSearchParams({ seed }) : null;
      const { section: page, show } = printedSlide(spec, step, "slide print-page", form === "solutions", params);
      const foot = document.createElement("footer");
      foot.className = "print-footer";
      if (exercise) {
        const of = last > 0 ? `, question ${step + 1} of ${last + 1}` : "";
        page.setAttribute("aria-label", `${spec.title}${of}${form === "solutions" ? ", with its solution" : ""}`);
        foot.textContent = `${i + 1} / ${slides.length}${last > 0 ? ` · question ${step + 1} of ${last + 1}` : ""}`;
      } else if (form === "slides") {
        page.setAttribute("aria-label", `${spec.title}${last > 0 ? `, at its last step, ${last} of ${last}` : ""}`);
        foot.textContent = `${i + 1} / ${slides.length}${last > 0 ? ` · its last step, ${last} of ${last}` : ""}`;
      } else {
        page.setAttribute("aria-label", `${spec.title}${last > 0 ? `, step ${step} of ${last}` : ""}`);
        const name = step > 0 ? `: ${spec.steps[step - 1]}` : "";
        foot.textContent = `${i + 1} / ${slides.length}${last > 0 ? ` · step ${step} of ${last}${name}` : ""}`;
      }
      page.append(foot);
      container.append(page);
      show();
      pages++;
    }
  });
  return pages;
}

/** A slide's notes as paragraphs: split at blank lines, each paragraph's line breaks and indents made spaces. */
export function noteParagraphs(notes: string): string[] {
  return notes
    .split(/\n[ \t]*\n/)
    .map((p) => p.replace(/\s+/g, " ").trim())
    .filter((p) => p !== "");
}

/** The notes' largest and smallest type, in pixels: long notes are set smaller until they fit their column. */
const NOTES_TYPE = { largest: 16, smallest: 12.5 };

/**
 * The printed speaker notes (?print=notes): one page per slide, the slide at its last step scaled
 * down on the left, the steps it walks through below it, and its notes in a column on the right.
 */
export function buildNotesPrint(container: HTMLElement, slides: readonly Slide[]): number {
  container.replaceChildren();
  const texts: HTMLElement[] = [];
  slides.forEach((spec, i) => {
    const last = spec.steps.length;
    const page = document.createElement("section");
    page.className = "print-page notes-page";
    page.setAttribute("aria-label", `Slide ${i + 1} of ${slides.length}, ${spec.title}, with its notes`);

    const side = document.createElement("div");
    side.className = "notes-left";
    const frame = document.createElement("div");
    frame.className = "notes-slide-frame";
    const { section: slide, show } = printedSlide(spec, last, "slide notes-slide");
    slide.setAttribute("aria-label", `${spec.title}${last > 0 ? `, at its last step, ${last} of ${last}` : ""}`);
    frame.append(slide);
    const where = document.createElement("p");
    where.className = "notes-where";
    const at = last > 0 ? ` · shown at its last step, ${last} of ${last}` : "";
    where.textContent = `Slide ${i + 1} of ${slides.length} · the lecture's page ${spec.pages}${at}`;
    side.append(frame, where);
    if (last > 0) {
      const steps = document.createElement("ol");
      steps.className = "notes-steps";
      steps.setAttribute("aria-label", "Its steps");
      for (const name of spec.steps) {
        const li = document.createElement("li");
        li.textContent = name;
        steps.append(li);
      }
      side.append(steps);
    } else {
      const none = document.createElement("p");
      none.className = "notes-steps";
      none.textContent = "No steps.";
      side.append(none);
    }

    const column = document.createElement("div");
    column.className = "notes-column";
    const heading = document.createElement("h3");
    heading.className = "notes-heading";
    heading.textContent = `Notes: ${spec.title}`;
    const text = document.createElement("div");
    text.className = "notes-text";
    for (const p of noteParagraphs(spec.notes)) text.append(prose(p));
    column.append(heading, text);

    page.append(side, column);
    container.append(page);
    show();
    texts.push(text);
    fit(text);
  });
  // The formulas' fonts change the notes' height a little once they have loaded: fit again then.
  void document.fonts.ready.then(() => texts.forEach(fit));
  return slides.length;
}

/** Sets the notes smaller, half a pixel at a time, until they fit their column (or the smallest size is reached). */
function fit(text: HTMLElement): void {
  for (let size = NOTES_TYPE.largest; size >= NOTES_TYPE.smallest; size -= 0.5) {
    text.style.fontSize = `${size}px`;
    if (text.scrollHeight <= text.clientHeight) return;
  }
}
