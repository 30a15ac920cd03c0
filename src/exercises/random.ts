/**
 * A seeded source of random numbers: the same seed gives the same problem on every machine, so a
 * teacher can hand out "#/N?seed=17". Pure: mulberry32, a small 32-bit generator.
 */
export interface Random {
  /** A number in [0, 1). */
  next(): number;
  /** A whole number from lo to hi, both included. */
  int(lo: number, hi: number): number;
  /** One of the items. */
  pick<T>(items: readonly T[]): T;
  /** True with probability p. */
  chance(p: number): boolean;
  /** The items in a random order (a new array). */
  shuffle<T>(items: readonly T[]): T[];
  /** k different items, in the order they come in `items`. */
  sample<T>(items: readonly T[], k: number): T[];
}

/** The generator for `seed`, mixed with a name (each exercise of a slide draws its own problem from one seed). */
export function seeded(seed: number, name = ""): Random {
  let state = hash(`${seed}:${name}`);
  const next = () => {
    state = (state + 0x6d2b79f5) | 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const int = (lo: number, hi: number) => lo + Math.floor(next() * (hi - lo + 1));
  const shuffle = <T>(items: readonly T[]): T[] => {
    const out = [...items];
    for (let i = out.length - 1; i > 0; i--) {
      const j = int(0, i);
      [out[i], out[j]] = [out[j]!, out[i]!];
    }
    return out;
  };
  return {
    next,
    int,
    pick: (items) => {
      if (items.length === 0) throw new Error("pick from no items");
      return items[int(0, items.length - 1)]!;
    },
    chance: (p) => next() < p,
    shuffle,
    sample: (items, k) => {
      const chosen = new Set(shuffle(items.map((_, i) => i)).slice(0, k));
      return items.filter((_, i) => chosen.has(i));
    },
  };
}

/** FNV-1a of a string, as a 32-bit seed. */
function hash(s: string): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < s.length; i++) {
    h ^= s.charCodeAt(i);
    h = Math.imul(h, 0x01000193);
  }
  return h | 0;
}
