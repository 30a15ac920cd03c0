/** Small helpers the kernel's files share. Not part of the public surface. */

/** An array or a typed array (not a DataView): something with numbered entries and a length. */
export function isListLike(x: unknown): x is ArrayLike<unknown> {
  return Array.isArray(x) || (ArrayBuffer.isView(x) && !(x instanceof DataView));
}

/** The binomial coefficient C(n, k), exact for the small n the kernel uses. */
export function binomial(n: number, k: number): number {
  let r = 1;
  for (let i = 1; i <= k; i++) r = (r * (n - k + i)) / i;
  return r;
}
