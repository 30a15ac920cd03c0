/**
 * Before the first paint. The built page comes with the title slide's words in it, laid out where the deck puts
 * them (vite.config.ts writes them, deck.css's .first-paint places them without a script), and with this, a
 * classic script in its head (a file: the Content-Security-Policy allows no inline script) that runs before the
 * body is parsed. It says on the root element what the deck will show, so that the first paint shows nothing the
 * deck will not: `data-first-paint` holds "title" (the title slide, on a first visit), "other" (another slide: a
 * deep link, ?only=N), "none" (?print, ?presenter: not the deck), and "embed" (no bar); and the deck's theme is
 * set as the deck will set it (view.ts). Without a script, the page shows the title slide. The deck, once its
 * code is there, replaces the words with the slide itself (main.ts).
 */
import { initialView, STORAGE_KEY } from "./view.js";

const root = document.documentElement;
const query = new URLSearchParams(location.search);
// main.ts: ?print and ?presenter (not embedded) are other pages; ?only=N shows slide N whatever the address says.
const deck = !query.has("print") && !(query.has("presenter") && !query.has("embed"));
const only = query.get("only");
const named = only ?? /^#\/(\d+)/.exec(location.hash)?.[1] ?? "1";
const shows = !deck ? "none" : Number(named) === 1 ? "title" : "other";
root.dataset.firstPaint = query.has("embed") && deck ? `${shows} embed` : shows;
if (deck) {
  let stored: string | null = null;
  try {
    stored = window.localStorage.getItem(STORAGE_KEY);
  } catch {
    // No storage here (a sandboxed frame): the address's theme, or the system's.
  }
  const { theme } = initialView(stored, location.search).view;
  if (theme !== "system") root.dataset.theme = theme;
}
