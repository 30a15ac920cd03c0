/**
 * Numbers as a message to a student shows them: whole numbers plainly, others to 6 digits, and
 * powers of ten without a plus sign (1e150, 5e-324).
 */
export function formatNumber(x: unknown): string {
  if (typeof x !== "number") return x === undefined ? "nothing" : describeValue(x);
  if (Number.isNaN(x)) return "NaN";
  if (x === Infinity) return "infinity";
  if (x === -Infinity) return "minus infinity";
  if (Number.isInteger(x)) return String(x).replace("e+", "e");
  return String(Number(x.toPrecision(6))).replace("e+", "e");
}

/** "once", "twice", "3 times". */
export function formatTimes(count: number): string {
  if (count === 1) return "once";
  if (count === 2) return "twice";
  return `${count} times`;
}

/** x as `formatNumber` writes it, but with every digit when that would read like one of `others`. */
export function formatApart(x: number, others: readonly number[]): string {
  const short = formatNumber(x);
  return others.some((o) => o !== x && formatNumber(o) === short) ? String(x).replace("e+", "e") : short;
}

/** A value that is not a number, named for a message; never throws (BigInt, cycles, Proxies). */
function describeValue(x: unknown): string {
  try {
    if (typeof x === "bigint") return `${x.toString()}n`;
    if (typeof x === "string") return JSON.stringify(x);
    if (x === null || typeof x === "boolean") return String(x);
    if (typeof x === "function") return "a function";
    if (typeof x === "symbol") return "a symbol";
    if (x instanceof Number || x instanceof String || x instanceof Boolean) {
      return `an object that wraps ${describeValue(x.valueOf()).replace(/^(\d.*)$/, "the number $1")}`;
    }
    return JSON.stringify(x) ?? "an object";
  } catch {
    return isArray(x) ? "a list" : "an object";
  }
}

/** Array.isArray, but false for a revoked Proxy, on which Array.isArray throws. */
function isArray(x: unknown): boolean {
  try {
    return Array.isArray(x);
  } catch {
    return false;
  }
}
