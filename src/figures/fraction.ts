/**
 * Numbers the lecture writes as fractions (2/3, 10/3, 1/2) shown as exact fractions. Pure.
 */
export interface Fraction {
  numerator: number;
  denominator: number;
}

/** The fraction p/q with q <= maxDenominator that equals x to within 1e-9 (relative), or null. */
export function toFraction(x: number, maxDenominator = 100): Fraction | null {
  if (!Number.isFinite(x)) return null;
  const sign = x < 0 ? -1 : 1;
  const v = Math.abs(x);
  // Continued fraction convergents.
  let [h0, h1] = [0, 1];
  let [k0, k1] = [1, 0];
  let rest = v;
  for (let i = 0; i < 40; i++) {
    const a = Math.floor(rest);
    [h0, h1] = [h1, a * h1 + h0];
    [k0, k1] = [k1, a * k1 + k0];
    if (k1 > maxDenominator) return null;
    if (Math.abs(h1 / k1 - v) <= 1e-9 * Math.max(1, v)) return { numerator: sign * h1, denominator: k1 };
    const frac = rest - a;
    if (frac < 1e-12) break;
    rest = 1 / frac;
  }
  return null;
}

/** "2/3", "-1/2", "4" — or the decimal to 4 places when x is no simple fraction. */
export function formatFraction(x: number): string {
  const f = toFraction(x);
  if (f === null) return String(Number(x.toFixed(4)));
  return f.denominator === 1 ? String(f.numerator) : `${f.numerator}/${f.denominator}`;
}

/** The same as TeX: \frac{2}{3}, -\frac{1}{2}, 4. */
export function fractionTex(x: number): string {
  const f = toFraction(x);
  if (f === null) return String(Number(x.toFixed(4)));
  if (f.denominator === 1) return String(f.numerator);
  const sign = f.numerator < 0 ? "-" : "";
  return `${sign}\\tfrac{${Math.abs(f.numerator)}}{${f.denominator}}`;
}

/** x to `digits` decimals, after snapping away float noise (so that equal values print alike). */
export function fixed(x: number, digits = 3): string {
  const snapped = Math.round(x * 1e9) / 1e9;
  return (snapped === 0 ? 0 : snapped).toFixed(digits);
}
