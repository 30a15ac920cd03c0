/** How closely two computations agree, in words for students. Pure. */

/**
 * "exactly the same" when the largest gap between them is 0, "the same to N digits" when it is
 * small (N: the decimals the gap leaves untouched), else "different".
 */
export function agreement(gap: number): string {
  if (gap === 0) return "exactly the same";
  if (!(gap < 0.1)) return "different";
  const digits = Math.floor(-Math.log10(gap));
  return `the same to ${digits} digit${digits === 1 ? "" : "s"}`;
}
