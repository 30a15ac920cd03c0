/** The tensor-product surface of "Beyond the lecture": the lecture's O in both directions, and its state. Pure. */
import { number, readNumber, textCodec, type Codec, type Result } from "../deck/codecs.js";
import { greville, type Surface } from "../kernel/index.js";
import { O } from "./knots.js";

export type XYZ = readonly [number, number, number];

const round = (v: number, digits = 2) => {
  const r = Number(v.toFixed(digits));
  return Object.is(r, -0) ? 0 : r;
};
const clamp = (v: number, [a, b]: readonly [number, number]) => Math.min(b, Math.max(a, v));

/** The knot vector in u and in v: the lecture's O = [0,0,0,2,4,4,4], a cubic with 5 control points. */
export const SURFACE_KNOTS = O;
const xi = greville(O.knots, O.degree);
/** Heights of the lecture's net: a hill in the middle, a dip at one corner. */
const HEIGHTS = [
  [0, 0.4, 0.6, 0.4, 0],
  [0.3, 1.4, 1.8, 1.2, 0.4],
  [0.5, 2, 3, 1.6, 0.6],
  [0.2, 1, 1.4, 0.8, -0.6],
  [0, 0.2, 0.4, -0.6, -1.4],
];
/** The net: point (i, j) over the pair of Greville abscissae (ξ_i, ξ_j) of O, at height HEIGHTS[j][i]. */
export const SURFACE_NET: readonly XYZ[] = HEIGHTS.flatMap((row, j) =>
  row.map((z, i): XYZ => [round(xi[i]!), round(xi[j]!), z]),
);
/** How many net points per row (u) and how many rows (v). */
export const NET_SIZE = { u: xi.length, v: xi.length } as const;
/** Where a net point may go: x and y a little beyond the domain, z within the box of the view. */
export const NET_BOX = { x: [-1, 5], y: [-1, 5], z: [-3, 5] } as const;

/** The surface of a net (row-major, NET_SIZE.u points per row). */
export function surfaceOf(net: readonly XYZ[]): Surface {
  const rows = Array.from({ length: NET_SIZE.v }, (_, j) => net.slice(j * NET_SIZE.u, (j + 1) * NET_SIZE.u));
  return { degreeU: O.degree, degreeV: O.degree, knotsU: O.knots, knotsV: O.knots, points: rows };
}

/** The net in a link: "x,y,z;x,y,z;..." row by row, 25 points, each coordinate moved into NET_BOX. */
export function netState(initial: readonly XYZ[] = SURFACE_NET): Codec<readonly XYZ[]> {
  const count = NET_SIZE.u * NET_SIZE.v;
  const no = (message: string): Result<readonly XYZ[]> => ({ ok: false, message });
  return textCodec({
    what: "the control net",
    initial,
    parse(text) {
      const triples = text.split(";");
      if (triples.length > count) return no(`has too many points (${triples.length}); it has ${count}.`);
      const out: XYZ[] = [];
      for (const [k, t] of triples.entries()) {
        const c = t.split(",").map(readNumber);
        if (c.length !== 3 || c.some((x) => x === null)) {
          return no(`cannot be read: point ${k + 1} is not three numbers x,y,z.`);
        }
        out.push([c[0]!, c[1]!, c[2]!]);
      }
      return { ok: true, value: out };
    },
    format: (v) => v.map((p) => p.map((x) => round(x)).join(",")).join(";"),
    check(v) {
      if (v.length !== count)
        return no(`must have ${count} points, ${NET_SIZE.v} rows of ${NET_SIZE.u}; it has ${v.length}.`);
      if (v.some((p) => p.length !== 3 || p.some((x) => typeof x !== "number" || !Number.isFinite(x)))) {
        return no("must hold numbers only.");
      }
      const kept = v.map((p): XYZ => [
        round(clamp(p[0], NET_BOX.x)),
        round(clamp(p[1], NET_BOX.y)),
        round(clamp(p[2], NET_BOX.z)),
      ]);
      return { ok: true, value: kept };
    },
  });
}

/** The view's turn about the vertical axis, in degrees. */
export const turnState = (initial = -35) =>
  number({ what: "the turn of the view", initial, min: -180, max: 180, whole: true });
/** The view's tilt, in degrees above the horizon. */
export const tiltState = (initial = 35) =>
  number({ what: "the tilt of the view", initial, min: 0, max: 90, whole: true });

/** The net (row-major) as its rows. */
export function netRows(net: readonly XYZ[]): XYZ[][] {
  return Array.from({ length: NET_SIZE.v }, (_, j) => net.slice(j * NET_SIZE.u, (j + 1) * NET_SIZE.u));
}

const SUB = "₀₁₂₃₄₅₆₇₈₉";
const subscript = (n: number) => [...String(n)].map((d) => SUB[Number(d)]).join("");
/** The name of net point k (row-major, `perRow` points a row): p with its column and row, from 1: p₃₂. */
export function netPointName(k: number, perRow: number = NET_SIZE.u): string {
  return `p${subscript((k % perRow) + 1)}${subscript(Math.floor(k / perRow) + 1)}`;
}

/** A coordinate as the slides write it: two decimals, a true minus sign. */
export const coordinate = (x: number): string => x.toFixed(2).replace("-", "−");
