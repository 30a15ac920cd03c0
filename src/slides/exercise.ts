/**
 * An exercise slide, declared: its title ("Exercise: ..."), the exercises it asks (one per step:
 * step 0 asks the first, step k the (k+1)-th), and notes. Its state is the seed, kept in the link,
 * so "#/N?seed=17" gives everyone the same problems; "New problem" draws another seed.
 *
 * Each exercise is a panel: the question, a picture of the problem, the answer (a field, or points
 * to drag), Check. A wrong answer says what is wrong, offers a hint, "Show me" (the lecture's slide
 * that constructs it, with this problem's data) and the worked solution. The kernel checks every
 * answer (src/exercises); progress is kept per exercise where the browser allows.
 */
import { number as numberCodec } from "../deck/codecs.js";
import { defineSlide, type Slide } from "../deck/slide.js";
import { prose } from "../figures/math.js";
import { problemFor, progress, type AnyExercise, type DragFigure } from "../exercises/index.js";
import { block } from "./layout.js";

/** The largest seed a link may carry. */
export const MAX_SEED = 99999;

export interface ExerciseSlideOptions {
  /** "Exercise: Dimension". */
  title: string;
  /** The part of the deck the slide opens, if it opens one. */
  part?: string;
  /** The exercises, in the order of the steps (at least one). */
  exercises: readonly AnyExercise[];
  /** What the lecturer says while the room works (speaker notes). */
  notes: string;
}

interface Panel {
  /** Shows the panel (its question and its side), or hides it. */
  show(visible: boolean): void;
  /** Builds the panel for a new problem (the answer cleared). */
  pose(seed: number): void;
  /** Says again whether the exercise is solved (the progress changed). */
  refresh(): void;
}

export function exerciseSlide(o: ExerciseSlideOptions): Slide {
  if (o.exercises.length === 0) throw new Error(`The exercise slide "${o.title}" asks no exercise.`);
  const names = o.exercises.slice(1).map((e) => e.name);
  return defineSlide({
    title: o.title,
    pages: "",
    ...(o.part === undefined ? {} : { part: o.part }),
    exercise: o.exercises.map((e) => e.id),
    // The notes name the questions as the steps do (the presenter's list of what comes next).
    notes: `${o.notes}\n\nThe questions, one per step: ${o.exercises.map((e, i) => `${i + 1}. ${e.name}`).join("; ")}.`,
    steps: names,
    state: {
      seed: numberCodec({ what: "the problem number (seed)", initial: 1, min: 1, max: MAX_SEED, whole: true }),
    },
    layout: { columns: "even", dense: true },
    build({ root, text, figure, set, state, linkTo, announce }) {
      // A long verdict or solution scrolls in its column instead of running under the step controls.
      root.classList.add("exercise-body");
      const solved = progress();
      // The problem's number and the tools that change it, on one line above the question.
      const top = block(text, "div", { className: "exercise-top" });
      const head = block(top, "p", { className: "exercise-head details" });
      const tools = block(top, "div", { className: "exercise-tools" });
      const panels = o.exercises.map((e, i) =>
        exercisePanel(text, figure, e, {
          number: i + 1,
          of: o.exercises.length,
          link: (title, step, params) => linkTo(title, step, params),
          announce,
          solved: () => solved.mark(e.id),
          isSolved: () => solved.solved(e.id),
        }),
      );
      const again = button(tools, "New problem", "exercise-new");
      again.title = "Draw other problems: the link changes, and gives everyone who opens it the same ones";
      again.addEventListener("click", () => {
        const now = state().seed;
        let next = now;
        while (next === now) next = 1 + Math.floor(Math.random() * 999);
        set({ seed: next });
        announce(`Problem number ${next}.`);
      });
      const clear = button(tools, "Clear my progress", "exercise-clear");
      // Two clicks: the first asks, the second clears (the ask lapses after a few seconds).
      let asking: number | null = null;
      const settle = () => {
        if (asking !== null) window.clearTimeout(asking);
        asking = null;
        clear.textContent = "Clear my progress";
      };
      clear.addEventListener("click", () => {
        if (asking === null) {
          clear.textContent = "Click again to clear";
          announce("Click again to forget every exercise solved on this device.");
          asking = window.setTimeout(settle, 4000);
          return;
        }
        settle();
        solved.clear();
        announce("Your progress is cleared: no exercise is marked solved.");
      });
      solved.listen(() => panels.forEach((p) => p.refresh()));
      let posed: number | null = null;
      return ({ seed }, step) => {
        if (posed !== seed) {
          panels.forEach((p) => p.pose(seed));
          posed = seed;
        }
        const which = o.exercises.length > 1 ? `Question ${step.index + 1} of ${o.exercises.length} · ` : "";
        head.textContent = `${which}Problem ${seed}`;
        head.title = "The link gives everyone who opens it this problem.";
        panels.forEach((p, i) => p.show(i === step.index));
      };
    },
  });
}

interface PanelEnv {
  number: number;
  of: number;
  link: (title: string, step: number, params: Record<string, string>) => string;
  announce: (message: string) => void;
  solved: () => void;
  isSolved: () => boolean;
}

/**
 * One exercise: its question, answer and verdict in the text column; its picture, the hint and the
 * worked solution in the figure column.
 */
function exercisePanel(text: HTMLElement, figure: HTMLElement, e: AnyExercise, env: PanelEnv): Panel {
  const root = block(text, "div", { className: "exercise" });
  root.dataset.exercise = e.id;
  const side = block(figure, "div", { className: "exercise-side" });
  const question = block(root, "div", { className: "exercise-question" });
  const badge = block(root, "p", { className: "exercise-solved" });
  const form = block(root, "form", { className: "exercise-answer" });
  form.noValidate = true;
  const fieldId = `exercise-${e.id}-answer`;
  let field: HTMLInputElement | null = null;
  if (e.answer.type === "typed") {
    const label = block(form, "label");
    label.htmlFor = fieldId;
    label.textContent = e.answer.label;
    field = block(form, "input");
    field.id = fieldId;
    field.type = "text";
    field.autocomplete = "off";
    field.spellcheck = false;
    field.setAttribute("autocapitalize", "off");
    field.setAttribute("inputmode", "text");
  } else {
    // What to do, in the small type of the typed answer's format line (the same kind of words).
    block(form, "p", { className: "exercise-drag-label details" }).textContent = e.answer.label;
  }
  const check = button(form, "Check", "exercise-check");
  check.type = "submit";
  let restart: HTMLButtonElement | null = null;
  if (e.answer.type === "drag") restart = button(form, "Start again", "exercise-restart");
  const format = block(root, "p", { className: "exercise-format details" });
  format.textContent = e.answer.type === "typed" ? `Answer with ${e.answer.format}.` : "";
  const printed = block(root, "p", { className: "exercise-print-answer" });
  printed.textContent = e.answer.type === "typed" ? `${e.answer.label} ____________` : "";
  const verdict = block(root, "p", { className: "exercise-verdict", role: "status" });
  verdict.setAttribute("aria-live", "polite");
  const help = block(root, "div", { className: "exercise-help" });
  const hintButton = button(help, "Hint", "exercise-hint-button");
  const showMe = block(help, "a", { className: "exercise-show-me" });
  const solutionButton = button(help, "Show the solution", "exercise-solution-button");
  const picture = block(side, "div", { className: "exercise-figure" });
  const hint = block(side, "div", { className: "exercise-hint" });
  const worked = block(side, "div", { className: "exercise-worked" });
  if (field !== null) field.setAttribute("aria-describedby", `${fieldId}-format`);
  format.id = `${fieldId}-format`;

  let problem: unknown = null;
  let drag: DragFigure<unknown> | null = null;
  const setHelp = (open: boolean) => {
    help.hidden = !open;
  };
  const showBadge = () => {
    const yes = env.isSolved();
    badge.textContent = yes ? "✓ Solved before (on this device)" : "";
    badge.hidden = !yes;
  };
  const pose = (seed: number) => {
    problem = problemFor(e, seed);
    question.replaceChildren(prose(`${env.of > 1 ? `${env.number}. ` : ""}${e.question(problem)}`, "p"));
    picture.replaceChildren();
    drag = null;
    if (e.answer.type === "drag") drag = e.answer.build(picture, problem, () => (verdict.textContent = ""));
    else e.figure?.(picture, problem);
    if (field !== null) field.value = "";
    verdict.textContent = "";
    verdict.className = "exercise-verdict";
    hint.replaceChildren();
    hint.hidden = true;
    worked.replaceChildren(prose("Worked solution", "h3"), ...e.solution(problem).map((line) => prose(line, "p")));
    worked.hidden = true;
    const target = e.showMe(problem);
    showMe.textContent = target.label;
    showMe.href = env.link(target.title, target.step, { ...target.params });
    // Out of this page (one slide shown alone): the whole deck opens beside it.
    if (showMe.getAttribute("href")!.startsWith("#")) showMe.removeAttribute("target");
    else {
      showMe.target = "_blank";
      showMe.rel = "noopener";
    }
    setHelp(false);
    showBadge();
  };
  form.addEventListener("submit", (event) => {
    event.preventDefault();
    if (problem === null) return;
    let answer: unknown;
    if (e.answer.type === "typed") {
      const read = e.answer.read(field!.value);
      if (!read.ok) {
        verdict.className = "exercise-verdict unreadable";
        verdict.textContent = read.message;
        return;
      }
      answer = read.value;
    } else {
      answer = drag!.value();
    }
    const v = e.check(problem, answer);
    verdict.className = `exercise-verdict ${v.correct ? "right" : "wrong"}`;
    verdict.textContent = `${v.correct ? "✓ Right." : "✗ Not yet."} ${v.message}`;
    if (v.correct) {
      env.solved();
      showBadge();
    }
    setHelp(true);
  });
  // A new answer on its way: the verdict on the last one goes.
  field?.addEventListener("input", () => {
    verdict.textContent = "";
    verdict.className = "exercise-verdict";
  });
  hintButton.addEventListener("click", () => {
    if (problem === null) return;
    // One help at a time beside the picture: the hint, or the worked solution (which says more).
    hint.replaceChildren(prose(`Hint: ${e.hint(problem)}`, "p"));
    hint.hidden = false;
    worked.hidden = true;
    bringIntoView(hint);
  });
  solutionButton.addEventListener("click", () => {
    worked.hidden = false;
    hint.hidden = true;
    bringIntoView(worked);
    env.announce("The worked solution is shown beside the question.");
  });
  restart?.addEventListener("click", () => {
    drag?.reset();
    verdict.textContent = "";
  });
  return {
    show(visible) {
      root.hidden = !visible;
      side.hidden = !visible;
    },
    pose,
    refresh: showBadge,
  };
}

/**
 * Scrolls the nearest scrolling ancestor (the column, or on a phone the slide) so that `el` is in
 * sight; never the stage or the page, which stay where they are.
 */
function bringIntoView(el: HTMLElement): void {
  for (let box = el.parentElement; box !== null; box = box.parentElement) {
    const overflow = getComputedStyle(box).overflowY;
    if ((overflow !== "auto" && overflow !== "scroll") || box.scrollHeight <= box.clientHeight) continue;
    const a = box.getBoundingClientRect();
    const b = el.getBoundingClientRect();
    if (b.bottom > a.bottom) box.scrollTop += Math.min(b.bottom - a.bottom + 8, b.top - a.top);
    else if (b.top < a.top) box.scrollTop -= a.top - b.top;
    return;
  }
}

function button(parent: HTMLElement, label: string, className: string): HTMLButtonElement {
  const b = block(parent, "button", { className });
  b.type = "button";
  b.textContent = label;
  return b;
}
