/**
 * The overview (O or Esc): a grid of every slide as a live thumbnail, with the contents' filter
 * by title. Each thumbnail is the slide itself, mounted small and read-only (inert, hidden from
 * screen readers; the tile's name is the slide's title), at its last step, with the edits the
 * reader made on the slide. Thumbnails are built the first time their tile scrolls into sight,
 * a few per frame, so opening the overview never waits for all of them.
 *
 * Keys: typing filters the tiles (by title or slide number) and marks the first match; the arrow
 * keys move the mark through the grid (Left and Right from the filter only while it is empty);
 * Enter goes to the marked slide; Esc closes. The slide on screen is marked "Now showing".
 */
import { slidePage } from "./slidePage.js";
import { formatHash } from "./location.js";
import type { MountedSlide, Slide, SlideEnv } from "./slide.js";
import { progress } from "../exercises/progress.js";

export interface OverviewActions {
  goTo(slide: number): void;
  /** The edits the reader made on slide n (its link parameters; {} for the lecture's example). */
  params(slide: number): Record<string, string>;
}

export interface Overview {
  readonly dialog: HTMLDialogElement;
  /** Opens the overview with slide `current` marked. */
  open(current: number): void;
}

interface Tile {
  item: HTMLLIElement;
  button: HTMLButtonElement;
  thumb: HTMLDivElement;
  view: MountedSlide | null;
  /** The parameters the thumbnail shows, as a string to compare. */
  shows: string;
}

/** Milliseconds of thumbnail building per frame. */
const FRAME_BUDGET_MS = 12;

export function createOverview(host: HTMLElement, slides: readonly Slide[], on: OverviewActions): Overview {
  const dialog = document.createElement("dialog");
  dialog.className = "contents-dialog overview";
  dialog.setAttribute("aria-labelledby", "contents-title");
  dialog.innerHTML = `
    <div class="overview-head">
      <h2 id="contents-title">Contents</h2>
      <label class="contents-hint" for="contents-filter">
        Type to filter, arrows to choose, Enter to go, Esc to close</label>
      <input id="contents-filter" type="search" autocomplete="off">
      <button type="button" class="overview-close">Close</button>
    </div>
    <p class="overview-none" role="status"></p>
    <ol class="contents-list overview-grid"></ol>`;
  host.append(dialog);
  const filter = dialog.querySelector<HTMLInputElement>("#contents-filter")!;
  const grid = dialog.querySelector<HTMLOListElement>(".overview-grid")!;
  const none = dialog.querySelector<HTMLParagraphElement>(".overview-none")!;
  dialog.querySelector(".overview-close")!.addEventListener("click", () => dialog.close());

  const tiles: Tile[] = slides.map((slide, i) => {
    const item = document.createElement("li");
    item.className = "overview-tile";
    item.dataset.slide = String(i + 1);
    const thumb = document.createElement("div");
    thumb.className = "overview-thumb";
    thumb.setAttribute("aria-hidden", "true");
    thumb.inert = true;
    const button = document.createElement("button");
    button.type = "button";
    button.textContent = slide.title;
    button.dataset.slide = String(i + 1);
    button.dataset.steps = String(slide.steps.length);
    button.tabIndex = -1;
    button.addEventListener("click", () => {
      dialog.close();
      on.goTo(i + 1);
    });
    item.append(thumb, button);
    // An exercise slide: how many of its exercises are solved (on this device), in words and a mark.
    if (slide.exercise !== undefined) {
      const solved = document.createElement("p");
      solved.className = "exercise-progress";
      item.append(solved);
    }
    // A slide that opens a part of the deck (beyond the lecture, the exercises): the part's name, a row of its own.
    if (slide.part !== undefined) {
      const head = document.createElement("li");
      head.className = "overview-part";
      head.innerHTML = `<h3></h3>`;
      head.firstElementChild!.textContent = slide.part;
      grid.append(head);
    }
    grid.append(item);
    return { item, button, thumb, view: null, shows: "" };
  });

  let current = 1;
  /** The tile Enter goes to (0-based), shown with a ring. */
  let marked = 0;

  const visible = () => tiles.filter((t) => !t.item.hidden);
  function mark(index: number, focus: boolean): void {
    marked = index;
    tiles.forEach((t, i) => {
      t.item.classList.toggle("marked", i === index);
      // One tab stop in the grid: the marked tile.
      t.button.tabIndex = i === index ? 0 : -1;
    });
    const tile = tiles[index]!;
    if (focus) tile.button.focus();
    tile.item.scrollIntoView({ block: "nearest" });
  }

  function applyFilter(): void {
    const q = filter.value.trim().toLowerCase();
    for (const [i, t] of tiles.entries()) {
      t.item.hidden = q !== "" && !slides[i]!.title.toLowerCase().includes(q) && String(i + 1) !== q;
    }
    grid.querySelectorAll<HTMLElement>(".overview-part").forEach((h) => (h.hidden = q !== ""));
    const shown = visible();
    none.textContent = shown.length === 0 ? `No slide title contains "${filter.value.trim()}".` : "";
    const first = shown[0];
    if (q === "") mark(current - 1, false);
    else if (first !== undefined) mark(tiles.indexOf(first), false);
  }
  filter.addEventListener("input", applyFilter);

  /** The tile `key` moves the mark to, among the visible ones; null if it is not a move. */
  function moveOf(key: string): number | null {
    const shown = visible();
    if (shown.length === 0) return null;
    const at = Math.max(
      0,
      shown.findIndex((t) => t === tiles[marked]),
    );
    const top = shown[0]!.item.offsetTop;
    const columns = Math.max(1, shown.filter((t) => t.item.offsetTop === top).length);
    const step: Record<string, number> = {
      ArrowLeft: -1,
      ArrowRight: 1,
      ArrowUp: -columns,
      ArrowDown: columns,
      Home: -shown.length,
      End: shown.length,
    };
    const delta = step[key];
    if (delta === undefined) return null;
    const to = Math.min(shown.length - 1, Math.max(0, at + delta));
    return tiles.indexOf(shown[to]!);
  }

  dialog.addEventListener("keydown", (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const inFilter = e.target === filter;
    const onTile = e.target instanceof HTMLButtonElement && tiles.some((t) => t.button === e.target);
    if (inFilter && e.key === "Enter") {
      e.preventDefault();
      const target = tiles[marked]!.item.hidden ? visible()[0] : tiles[marked];
      target?.button.click();
      return;
    }
    if (!inFilter && !onTile) return;
    const caretKeys = ["ArrowLeft", "ArrowRight", "Home", "End"];
    if (inFilter && filter.value !== "" && caretKeys.includes(e.key)) return;
    const to = moveOf(e.key);
    if (to !== null) {
      e.preventDefault();
      mark(to, true);
      return;
    }
    // Typing on a tile goes on in the filter.
    if (onTile && (e.key.length === 1 || e.key === "Backspace") && e.key !== " ") {
      e.preventDefault();
      filter.value = e.key === "Backspace" ? filter.value.slice(0, -1) : filter.value + e.key;
      filter.focus();
      applyFilter();
    }
  });

  // Thumbnails: built when their tile comes into sight, a few per frame.
  const queue: Tile[] = [];
  let pumping = false;
  const env = (): SlideEnv => ({
    duration: () => 0,
    stateChanged: () => undefined,
    announce: () => undefined,
    linkTo: (title, step = 0, params = {}) => formatHash(slides.findIndex((s) => s.title === title) + 1, step, params),
    replay: () => undefined,
  });
  function build(tile: Tile): void {
    const i = tiles.indexOf(tile);
    const slide = slides[i]!;
    const stage = document.createElement("div");
    stage.className = "overview-stage";
    // A div, not a section: the deck's slides are the only section.slide on the page.
    const { page, body } = slidePage(slide.title);
    stage.append(page);
    tile.thumb.append(stage);
    tile.view = slide.mount(body, env());
    refresh(tile);
    tile.thumb.dataset.built = "true";
  }
  /** Shows the slide's edits and its last step. */
  function refresh(tile: Tile): void {
    const i = tiles.indexOf(tile);
    const params = on.params(i + 1);
    const shows = new URLSearchParams(params).toString();
    if (tile.view === null || (tile.shows === shows && tile.thumb.dataset.built === "true")) return;
    tile.view.restore(new URLSearchParams(params));
    tile.view.show(slides[i]!.steps.length, false);
    tile.shows = shows;
  }
  function pump(): void {
    const start = performance.now();
    while (queue.length > 0 && performance.now() - start < FRAME_BUDGET_MS) build(queue.shift()!);
    if (queue.length > 0) requestAnimationFrame(pump);
    else pumping = false;
  }
  let observer: IntersectionObserver | null = null;
  function watch(): void {
    observer = new IntersectionObserver(
      (entries) => {
        for (const entry of entries) {
          if (!entry.isIntersecting) continue;
          const tile = tiles.find((t) => t.item === entry.target)!;
          observer!.unobserve(entry.target);
          queue.push(tile);
        }
        // The marked tile and its neighbours first.
        queue.sort((x, y) => Math.abs(tiles.indexOf(x) - marked) - Math.abs(tiles.indexOf(y) - marked));
        if (queue.length > 0 && !pumping) {
          pumping = true;
          requestAnimationFrame(pump);
        }
      },
      { root: grid, rootMargin: "50% 0px" },
    );
    for (const t of tiles) observer.observe(t.item);
  }

  return {
    dialog,
    open(now) {
      current = now;
      tiles.forEach((t, i) => {
        const here = i === now - 1;
        t.item.toggleAttribute("data-current", here);
        if (here) t.button.setAttribute("aria-current", "page");
        else t.button.removeAttribute("aria-current");
      });
      for (const t of tiles) refresh(t);
      const solved = progress();
      tiles.forEach((t, i) => {
        const ids = slides[i]!.exercise;
        const line = t.item.querySelector(".exercise-progress");
        if (ids === undefined || line === null) return;
        const done = ids.filter((id) => solved.solved(id)).length;
        line.textContent = `${done === ids.length ? "✓ " : ""}${done} of ${ids.length} solved`;
      });
      filter.value = "";
      dialog.showModal();
      applyFilter();
      filter.focus();
      if (observer === null) watch();
    },
  };
}
