import { breakpoints, distinctKnots } from "../kernel/index.js";
import { formatFraction } from "../figures/fraction.js";

const DEGREE_WORDS = ["constant", "linear", "quadratic", "cubic", "quartic", "quintic"];

/** What V(knots) is, in the lecture's words ("Interpretation: More Examples"). */
export function describeSpace(knots: readonly number[], degree: number): string {
  const alphas = distinctKnots(knots, degree);
  const domain = `[${formatFraction(alphas[0]!)}, ${formatFraction(alphas[alphas.length - 1]!)}]`;
  const bps = breakpoints(knots, degree);
  if (bps.length === 0)
    return `the space of all ${DEGREE_WORDS[degree] ?? `degree-${degree}`} polynomial functions on ${domain}`;
  const defects = bps.map((b) => `defect ${b.defect} at ${formatFraction(b.value)}`);
  const listed =
    defects.length === 1
      ? defects[0]
      : defects.map((d, i) => `(${["i", "ii", "iii", "iv", "v", "vi", "vii", "viii"][i] ?? i + 1}) ${d}`).join(" and ");
  return `the space of all piece-wise polynomial functions of degree ${degree} on ${domain} with ${listed}`;
}
