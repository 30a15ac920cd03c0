import "katex/dist/katex.min.css";
import "./styles/themes.css";
import "./styles/deck.css";
import { createDeck } from "./deck/deck.js";
import { connectEmbed } from "./deck/embed.js";
import { buildNotesPrint, buildPrint } from "./deck/print.js";
import { createPresenter } from "./deck/presenter.js";
import { twoScreens } from "./deck/twoScreens.js";
import { slides } from "./slides/index.js";

const query = new URLSearchParams(location.search);
const app = document.getElementById("app")!;
const printRoot = document.getElementById("print")!;

function onlyParam(): { only: number | null; problem: string | null } {
  const raw = query.get("only");
  if (raw === null) return { only: null, problem: null };
  const n = Number(raw);
  if (!Number.isInteger(n) || n < 1 || n > slides.length) {
    return {
      only: null,
      problem: `"only=${raw}" names no slide: the deck has slides 1 to ${slides.length}. Showing the whole deck.`,
    };
  }
  return { only: n, problem: null };
}

if (query.has("print")) {
  document.documentElement.classList.add("print-mode");
  app.remove();
  // ?print: every step of every slide; ?print=slides: each slide at its last step; ?print=notes: each
  // slide at its last step with its speaker notes; ?print=solutions: the exercises with their worked solutions.
  const form = query.get("print");
  const pages =
    form === "notes"
      ? buildNotesPrint(printRoot, slides)
      : buildPrint(printRoot, slides, form === "slides" || form === "solutions" ? form : "steps", query.get("seed"));
  printRoot.dataset.pages = String(pages);
  printRoot.dataset.ready = "true";
} else if (query.has("presenter") && !query.has("embed")) {
  // The presenter view, for the lecturer's own screen (S in the deck opens it).
  createPresenter(app, slides);
} else {
  const { only, problem } = onlyParam();
  if (only !== null && !/^#\/\d+/.test(location.hash))
    history.replaceState(null, "", `${location.pathname}${location.search}#/${only}`);
  const deck = createDeck(app, slides, { embed: query.has("embed"), only });
  if (problem !== null) deck.message(problem);
  connectEmbed(deck);
  // The audience's window follows the presenter's (a deck embedded in a page, or one slide, stands alone).
  if (!query.has("embed") && only === null) twoScreens(deck, { role: "audience", blankOver: app });
  // Printing from the browser's menu prints every slide and step, not the one on screen.
  window.addEventListener("beforeprint", () => {
    if (printRoot.dataset.ready !== "true") {
      printRoot.dataset.pages = String(buildPrint(printRoot, slides));
      printRoot.dataset.ready = "true";
    }
  });
}
