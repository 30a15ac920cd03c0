/**
 * Which exercises a student has solved, kept in localStorage when the browser lets us, and
 * silently not kept when it does not (a sandboxed iframe, a private window, storage full): the
 * exercises work the same, they only forget. One key holds the ids solved.
 */
const KEY = "bspline-lecture.exercises";

export interface Progress {
  solved(id: string): boolean;
  /** Marks an exercise solved (and tells the listeners). */
  mark(id: string): void;
  /** Forgets every exercise solved. */
  clear(): void;
  /** Called after every change, here or in another tab. Returns the unsubscribe. */
  listen(fn: () => void): () => void;
}

function storage(): Storage | null {
  try {
    const s = window.localStorage;
    return s ?? null;
  } catch {
    return null;
  }
}

function load(): Set<string> {
  try {
    const raw = storage()?.getItem(KEY);
    if (raw === null || raw === undefined) return new Set();
    const parsed: unknown = JSON.parse(raw);
    return new Set(Array.isArray(parsed) ? parsed.filter((x): x is string => typeof x === "string") : []);
  } catch {
    return new Set();
  }
}

function save(ids: ReadonlySet<string>): void {
  try {
    const s = storage();
    if (ids.size === 0) s?.removeItem(KEY);
    else s?.setItem(KEY, JSON.stringify([...ids].sort()));
  } catch {
    // Not kept: the page goes on, it only forgets.
  }
}

let shared: Progress | null = null;

/** The page's progress (one for the page: the slides and the contents share it). */
export function progress(): Progress {
  if (shared !== null) return shared;
  let ids = load();
  const listeners = new Set<() => void>();
  const changed = () => listeners.forEach((fn) => fn());
  try {
    window.addEventListener("storage", (e) => {
      if (e.key !== KEY && e.key !== null) return;
      ids = load();
      changed();
    });
  } catch {
    // No window events (a test in Node): nothing to follow.
  }
  shared = {
    solved: (id) => ids.has(id),
    mark(id) {
      if (ids.has(id)) return;
      ids = new Set([...ids, id]);
      save(ids);
      changed();
    },
    clear() {
      ids = new Set();
      save(ids);
      changed();
    },
    listen(fn) {
      listeners.add(fn);
      return () => listeners.delete(fn);
    },
  };
  return shared;
}
