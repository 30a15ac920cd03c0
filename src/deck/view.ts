/**
 * How the deck looks, for the room it is shown in: its theme (light, dark for a dark room, high
 * contrast for a washed-out projector, or the system's) and the back-row zoom of the figures'
 * labels and lines. Both hold while moving between slides, are kept in localStorage where there
 * is one (a sandboxed iframe has none: then for this visit only), and `?theme=dark` in the address
 * chooses a theme for that page. The audience's and the presenter's windows show the same.
 *
 * The theme is data-theme on the root element (src/styles/themes.css has its colours; without
 * data-theme the CSS follows prefers-color-scheme and prefers-contrast); the zoom is --zoom on it
 * (deck.css scales figure labels and strokes by it). The first part of this module is pure.
 */
import { deckChannel, type DeckChannel } from "./sync.js";

export type Theme = "light" | "dark" | "contrast";
/** A theme, or "system": whatever the system asks for. */
export type ThemeChoice = Theme | "system";

export interface ViewSettings {
  theme: ThemeChoice;
  zoom: number;
}

export const DEFAULT_VIEW: ViewSettings = { theme: "system", zoom: 1 };

/** The choices, as the View dialog lists them. */
export const THEME_CHOICES: readonly { value: ThemeChoice; name: string }[] = [
  { value: "light", name: "Light" },
  { value: "dark", name: "Dark" },
  { value: "contrast", name: "High contrast" },
  { value: "system", name: "Follow the system" },
];

export const themeName = (t: ThemeChoice): string => THEME_CHOICES.find((c) => c.value === t)!.name;

/** The zoom's steps: the labels and lines of the figures, times this. */
export const ZOOM_STEPS = [1, 1.25, 1.5, 1.75, 2] as const;

/** What T does: the next of light, dark, high contrast after the one on screen. */
export function nextTheme(shown: Theme): Theme {
  const order: readonly Theme[] = ["light", "dark", "contrast"];
  return order[(order.indexOf(shown) + 1) % order.length]!;
}

/** The theme on screen for a choice, given what the system asks for. */
export function shownTheme(choice: ThemeChoice, system: { dark: boolean; moreContrast: boolean }): Theme {
  if (choice !== "system") return choice;
  return system.moreContrast ? "contrast" : system.dark ? "dark" : "light";
}

/** The zoom one step larger (by +1) or smaller (by -1), within the steps. */
export function zoomStep(zoom: number, by: 1 | -1): number {
  const i = nearestStep(zoom);
  return ZOOM_STEPS[Math.min(ZOOM_STEPS.length - 1, Math.max(0, i + by))]!;
}

function nearestStep(zoom: number): number {
  let best = 0;
  ZOOM_STEPS.forEach((s, i) => {
    if (Math.abs(s - zoom) < Math.abs(ZOOM_STEPS[best]! - zoom)) best = i;
  });
  return best;
}

/** A theme's name in an address or in storage ("high-contrast" is "contrast"), or null. */
export function parseTheme(raw: string | null | undefined): ThemeChoice | null {
  const v = (raw ?? "").trim().toLowerCase();
  if (v === "high-contrast") return "contrast";
  return THEME_CHOICES.some((c) => c.value === v) ? (v as ThemeChoice) : null;
}

/** The settings kept in storage (JSON); anything unreadable is the default. */
export function parseStored(raw: string | null): ViewSettings {
  if (raw === null) return DEFAULT_VIEW;
  let data: unknown;
  try {
    data = JSON.parse(raw);
  } catch {
    return DEFAULT_VIEW;
  }
  if (data === null || typeof data !== "object") return DEFAULT_VIEW;
  const { theme, zoom } = data as { theme?: unknown; zoom?: unknown };
  return {
    theme: parseTheme(typeof theme === "string" ? theme : null) ?? DEFAULT_VIEW.theme,
    zoom: typeof zoom === "number" && Number.isFinite(zoom) ? ZOOM_STEPS[nearestStep(zoom)]! : DEFAULT_VIEW.zoom,
  };
}

export const formatStored = (v: ViewSettings): string => JSON.stringify({ theme: v.theme, zoom: v.zoom });

/**
 * The theme a page opens with: the address's ?theme= where it names one, else the stored one. (A function of its
 * own: the script before the first paint, firstPaint.ts, needs this and not initialView's words.)
 */
export function initialTheme(stored: ViewSettings, search: string): ThemeChoice {
  return parseTheme(new URLSearchParams(search).get("theme")) ?? stored.theme;
}

/**
 * The settings a page opens with: the stored ones, with the address's ?theme= over them; and what
 * to tell the reader when the address names no theme.
 */
export function initialView(stored: string | null, search: string): { view: ViewSettings; problem: string | null } {
  const kept = parseStored(stored);
  const view = { ...kept, theme: initialTheme(kept, search) };
  const raw = new URLSearchParams(search).get("theme");
  if (raw === null || parseTheme(raw) !== null) return { view, problem: null };
  const names = THEME_CHOICES.map((c) => c.value).join(", ");
  return { view, problem: `"theme=${raw.slice(0, 30)}" is no theme: the deck has ${names}.` };
}

/** Words for the zoom: "1.25 ×". */
export const formatZoom = (zoom: number): string => `${zoom} ×`;

// The DOM part.

export const STORAGE_KEY = "bspline-deck-view";

export interface View {
  settings(): ViewSettings;
  /** The theme on screen (a "system" choice resolved). */
  shown(): Theme;
  /** What the address asked for that is no theme, or null. */
  readonly problem: string | null;
  setTheme(choice: ThemeChoice): void;
  /** T: the next theme; returns it. */
  cycleTheme(): Theme;
  /** One zoom step larger or smaller; returns the zoom. */
  zoomBy(by: 1 | -1): number;
  onChange(listener: (v: ViewSettings) => void): void;
}

export interface ViewOptions {
  /** The address's query ("?theme=dark"). */
  search: string;
  /** Shown in the deck's other windows too (the presenter's and the audience's). */
  mirror: boolean;
}

/** localStorage, or null where reading it throws (a sandboxed iframe, storage turned off). */
function storage(): Storage | null {
  try {
    const s = window.localStorage;
    s.getItem(STORAGE_KEY);
    return s;
  } catch {
    return null;
  }
}

export function createView(root: HTMLElement, o: ViewOptions): View {
  const store = storage();
  const read = (): string | null => {
    try {
      return store?.getItem(STORAGE_KEY) ?? null;
    } catch {
      return null;
    }
  };
  const start = initialView(read(), o.search);
  let settings = start.view;
  const listeners: ((v: ViewSettings) => void)[] = [];
  const dark = window.matchMedia("(prefers-color-scheme: dark)");
  const more = window.matchMedia("(prefers-contrast: more)");
  const shown = () => shownTheme(settings.theme, { dark: dark.matches, moreContrast: more.matches });

  function apply(): void {
    if (settings.theme === "system") delete root.dataset.theme;
    else root.dataset.theme = settings.theme;
    root.style.setProperty("--zoom", String(settings.zoom));
    for (const l of listeners) l(settings);
  }

  let channel: DeckChannel | null = null;
  /** The reader's choice: shown, kept, and told to the other windows. */
  function choose(next: ViewSettings): void {
    if (next.theme === settings.theme && next.zoom === settings.zoom) return;
    settings = next;
    apply();
    try {
      store?.setItem(STORAGE_KEY, formatStored(settings));
    } catch {
      // Full or refused: the choice holds for this visit.
    }
    channel?.post({ kind: "view", theme: settings.theme, zoom: settings.zoom });
  }

  if (o.mirror) {
    channel = deckChannel((m) => {
      if (m.kind === "view") {
        const theme = parseTheme(m.theme);
        if (theme === null || !ZOOM_STEPS.includes(m.zoom as (typeof ZOOM_STEPS)[number])) return;
        settings = { theme, zoom: m.zoom };
        apply();
      } else if (m.kind === "hello") channel?.post({ kind: "view", theme: settings.theme, zoom: settings.zoom });
    });
  }
  const onSystem = () => {
    if (settings.theme === "system") apply();
  };
  dark.addEventListener("change", onSystem);
  more.addEventListener("change", onSystem);
  apply();

  return {
    settings: () => settings,
    shown,
    problem: start.problem,
    setTheme: (theme) => choose({ ...settings, theme }),
    cycleTheme() {
      choose({ ...settings, theme: nextTheme(shown()) });
      return shown();
    },
    zoomBy(by) {
      choose({ ...settings, zoom: zoomStep(settings.zoom, by) });
      return settings.zoom;
    },
    onChange: (l) => listeners.push(l),
  };
}

/**
 * The View dialog (the bar's View button): the theme as radio buttons, the zoom with Smaller and
 * Larger and its factor. A choice shows at once.
 */
export function createViewDialog(host: HTMLElement, view: View): { dialog: HTMLDialogElement; open(): void } {
  const dialog = document.createElement("dialog");
  dialog.className = "view-dialog";
  dialog.setAttribute("aria-labelledby", "view-title");
  const radios = THEME_CHOICES.map(
    (c) => `<label><input type="radio" name="view-theme" value="${c.value}"> ${c.name}</label>`,
  ).join("");
  dialog.innerHTML = `
    <h2 id="view-title">View</h2>
    <fieldset class="view-themes">
      <legend>Theme</legend>
      ${radios}
      <p class="view-note">Dark for a dark room; high contrast for a pale projector.</p>
    </fieldset>
    <fieldset class="view-zoom">
      <legend>Figure labels and lines</legend>
      <button type="button" class="view-smaller">Smaller</button>
      <output class="view-factor" aria-live="polite"></output>
      <button type="button" class="view-larger">Larger</button>
    </fieldset>
    <p class="view-keys"><kbd>T</kbd> the next theme; <kbd>+</kbd> <kbd>−</kbd> labels larger, smaller.</p>
    <button type="button" class="dialog-close">Close</button>`;
  host.append(dialog);
  const inputs = [...dialog.querySelectorAll<HTMLInputElement>("input[name=view-theme]")];
  const factor = dialog.querySelector<HTMLOutputElement>(".view-factor")!;
  const smaller = dialog.querySelector<HTMLButtonElement>(".view-smaller")!;
  const larger = dialog.querySelector<HTMLButtonElement>(".view-larger")!;
  const show = (v: ViewSettings) => {
    for (const r of inputs) r.checked = r.value === v.theme;
    factor.textContent = formatZoom(v.zoom);
    // aria-disabled, not disabled: the button keeps the focus at the end of the steps.
    smaller.setAttribute("aria-disabled", String(v.zoom <= ZOOM_STEPS[0]));
    larger.setAttribute("aria-disabled", String(v.zoom >= ZOOM_STEPS[ZOOM_STEPS.length - 1]!));
  };
  for (const r of inputs) r.addEventListener("change", () => r.checked && view.setTheme(r.value as ThemeChoice));
  smaller.addEventListener("click", () => view.zoomBy(-1));
  larger.addEventListener("click", () => view.zoomBy(1));
  dialog.querySelector(".dialog-close")!.addEventListener("click", () => dialog.close());
  view.onChange(show);
  show(view.settings());
  return {
    dialog,
    open() {
      show(view.settings());
      dialog.showModal();
    },
  };
}
