/**
 * Before the first paint. The built page comes with the title slide's words in it, laid out where the deck puts
 * them (vite.config.ts writes them, deck.css's .first-paint places them without a script), and with this, a
 * classic script in its head (a file: the Content-Security-Policy allows no inline script) that runs before the
 * body is parsed. It says on the root element what the deck will show, so that the first paint shows nothing the
 * deck will not: `data-first-paint` holds "title" (the title slide, on a first visit), "other" (another slide: a
 * deep link, ?only=N), "none" (?print, ?presenter: not the deck), and "embed" (no bar); and the deck's theme is
 * set as the deck will set it (view.ts). It reads the address as main.ts does (address.ts), with the deck's number
 * of slides, which the build writes on the root element (data-slides). Without a script, the page shows the title
 * slide without its key hint (no key works). When the deck starts, createChrome (chrome.ts) replaces the words
 * with the slide itself.
 */
import { addressPage } from "./address.js";
import { initialTheme, parseStored, STORAGE_KEY } from "./view.js";

const root = document.documentElement;
const shown = addressPage(location.search, location.hash, Number(root.dataset.slides));
const deck = shown.page === "deck";
root.dataset.firstPaint = !deck ? "none" : `${shown.slide === 1 ? "title" : "other"}${shown.embed ? " embed" : ""}`;
if (deck) {
  let stored: string | null = null;
  try {
    stored = window.localStorage.getItem(STORAGE_KEY);
  } catch {
    // No storage here (a sandboxed frame): the address's theme, or the system's.
  }
  const theme = initialTheme(parseStored(stored), location.search);
  if (theme !== "system") root.dataset.theme = theme;
}
