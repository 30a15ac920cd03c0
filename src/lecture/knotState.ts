/** The state of a slide whose reader types a knot vector. Pure. */
import { knotVector, type Codec, type KnotVector } from "../deck/codecs.js";

/** A knot vector with its degree, starting from one of the lecture's (knots=...&degree=... in a link). */
export function knotState(initial: KnotVector): Codec<KnotVector> {
  return knotVector({ initial: { knots: initial.knots, degree: initial.degree } });
}
