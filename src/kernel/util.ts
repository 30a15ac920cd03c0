/** Small helpers the kernel's files share. Not part of the public surface. */

/** An array or a typed array (not a DataView): something with numbered entries and a length. */
export function isListLike(x: unknown): x is ArrayLike<unknown> {
  return Array.isArray(x) || (ArrayBuffer.isView(x) && !(x instanceof DataView));
}

/**
 * The entries of a list (an array or a typed array) read once each, as a plain array, or null when
 * `x` is not a list. Later checks and computations work on this copy, so that a Proxy or a getter
 * that answers differently on a second look cannot slip past them. It throws when reading throws.
 */
export function readList(x: unknown): unknown[] | null {
  if (!isListLike(x)) return null;
  const length: unknown = x.length;
  if (typeof length !== "number" || !Number.isSafeInteger(length) || length < 0) return null;
  const out = new Array<unknown>(length);
  for (let i = 0; i < length; i++) out[i] = x[i];
  return out;
}

/** %TypedArray%.prototype[Symbol.toStringTag]: the name in a typed array's internal slot, never spoofed. */
const typedArrayTag: (this: unknown) => unknown = Reflect.getOwnPropertyDescriptor(
  Object.getPrototypeOf(Int8Array.prototype) as object,
  Symbol.toStringTag,
)!.get!;

/** "Float64Array", "Int8Array", ... for a typed array (read from its internal slot), else null. */
export function typedArrayName(x: unknown): string | null {
  const name = typedArrayTag.call(x);
  return typeof name === "string" ? name : null;
}

/** The binomial coefficient C(n, k), exact for the small n the kernel uses. */
export function binomial(n: number, k: number): number {
  let r = 1;
  for (let i = 1; i <= k; i++) r = (r * (n - k + i)) / i;
  return r;
}

/** Bytes per slab of `floats`, and the largest request it serves from one. */
const SLAB = 1 << 16;
const FROM_SLAB = SLAB >> 2;
let slab = new ArrayBuffer(SLAB);
let slabUsed = 0;

/**
 * A Float64Array of len zeros, for the numbers the kernel keeps: a spline's knots, points, Bezier
 * points. V8 allocates the numbers of a Float64Array of more than 8 outside its heap, at a cost of
 * some hundreds of nanoseconds each (a new spline would pay it several times), so up to 2,048
 * numbers they are cut from a shared slab of 64 KB instead: a view costs some tens. Outside the
 * heap, they cost the garbage collector nothing to keep. A slab lives as long as any of its views.
 */
export function floats(len: number): Float64Array {
  const bytes = len * 8;
  if (len <= 8 || bytes > FROM_SLAB) return new Float64Array(len);
  if (slabUsed + bytes > SLAB) {
    slab = new ArrayBuffer(SLAB);
    slabUsed = 0;
  }
  const view = new Float64Array(slab, slabUsed, len);
  slabUsed += bytes;
  return view;
}
