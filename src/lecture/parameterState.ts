/** The state of a slide whose reader moves t along a spline, or picks a knot to insert into it. Pure. */
import { number, type Codec } from "../deck/codecs.js";
import { checkParameter, type Spline } from "../kernel/index.js";

/**
 * A number in the spline's domain, refused with the kernel's message when `check` finds a problem
 * (default checkParameter: a parameter to evaluate at; checkInsertion for a knot to insert).
 */
export function parameterState(
  spline: Spline,
  initial: number,
  o: { what?: string; check?: (spline: Spline, t: number) => readonly { message: string }[] } = {},
): Codec<number> {
  const check = o.check ?? checkParameter;
  return number({
    what: o.what ?? "the parameter t",
    initial,
    min: spline.knots[0]!,
    max: spline.knots[spline.knots.length - 1]!,
    refine: (t) => check(spline, t)[0]?.message ?? null,
  });
}
