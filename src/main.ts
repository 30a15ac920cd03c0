import "./styles/themes.css";
import "./styles/deck.css";
import { createDeck } from "./deck/deck.js";
import { afterPaint, whenIdle } from "./deck/idle.js";
import { twoScreens } from "./deck/twoScreens.js";
import { addressPage, onlyProblem } from "./deck/address.js";
import { loadAll } from "./deck/lazySlides.js";
import { loadTex } from "./figures/math.js";
import { slides } from "virtual:slides";

const query = new URLSearchParams(location.search);
const app = document.getElementById("app")!;
const printRoot = document.getElementById("print")!;

// What the address asks for, read as the script before the first paint reads it (address.ts, firstPaint.ts).
const shown = addressPage(location.search, location.hash, slides.length);

if (shown.page === "print") {
  document.documentElement.classList.add("print-mode");
  app.remove();
  // ?print: every step of every slide; ?print=slides: each slide at its last step; ?print=notes: each
  // slide at its last step with its speaker notes; ?print=solutions: the exercises with their worked solutions.
  // Every page has its formulas and figures: KaTeX and every slide's code first.
  const form = query.get("print");
  void Promise.all([import("./deck/print.js"), loadTex(), loadAll(slides)]).then(
    ([{ buildNotesPrint, buildPrint }]) => {
      const pages =
        form === "notes"
          ? buildNotesPrint(printRoot, slides)
          : buildPrint(
              printRoot,
              slides,
              form === "slides" || form === "solutions" ? form : "steps",
              query.get("seed"),
            );
      printRoot.dataset.pages = String(pages);
      printRoot.dataset.ready = "true";
    },
  );
} else if (shown.page === "presenter") {
  // The presenter view, for the lecturer's own screen (S in the deck opens it): notes and the next
  // step have formulas, so KaTeX and every slide's code first.
  void Promise.all([import("./deck/presenter.js"), loadTex(), loadAll(slides)]).then(([{ createPresenter }]) =>
    createPresenter(app, slides),
  );
} else {
  const { only } = shown;
  if (only !== null && !/^#\/\d+/.test(location.hash))
    history.replaceState(null, "", `${location.pathname}${location.search}#/${only}`);
  // The code of the slide the deck shows first comes first (a failure shows on the slide).
  void slides[shown.slide - 1]!.load()
    .catch(() => undefined)
    .then(() => start(only, onlyProblem(location.search, slides.length)));
}

function start(only: number | null, problem: string | null): void {
  const deck = createDeck(app, slides, { embed: shown.embed, only });
  if (problem !== null) deck.message(problem);
  // In a page's iframe: the messages to and from that page (embed.ts).
  if (window.parent !== window) void import("./deck/embed.js").then((m) => m.connectEmbed(deck));
  // The audience's window follows the presenter's (a deck embedded in a page, or one slide, stands alone).
  if (!shown.embed && only === null) twoScreens(deck, { role: "audience", blankOver: app });
  // KaTeX, the other slides and the print load once the first slide is painted, in idle time, so
  // that the next slide never waits for them (data-preloaded: all is there).
  let print: typeof import("./deck/print.js") | null = null;
  afterPaint(() =>
    whenIdle(() => {
      const next = slides[deck.position().slide] ?? null;
      const printing = import("./deck/print.js").then((m) => (print = m));
      void Promise.all([loadTex(), next?.load(), loadAll(slides), printing]).then(
        () => (app.dataset.preloaded = "true"),
      );
    }),
  );
  // Printing from the browser's menu prints every slide and step, not the one on screen.
  window.addEventListener("beforeprint", () => {
    const { buildPrint } = print ?? {};
    if (buildPrint !== undefined && printRoot.dataset.ready !== "true") {
      printRoot.dataset.pages = String(buildPrint(printRoot, slides));
      printRoot.dataset.ready = "true";
    }
  });
}
