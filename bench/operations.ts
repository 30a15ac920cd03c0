/**
 * npm run bench, second part: the kernel's other operations side by side with every library that
 * offers them (evaluate at one point, derivativeAt, basis, insertKnot, toBezier and decouple), in
 * one process, on the curves of the first part: degree 3, plane, n = 10, 100 and 1000 control
 * points. Every contender first shows that it gives the kernel's answer. Then all of them are timed
 * in rounds, one after the other within each round, and each keeps the median of its rounds: time
 * per call, and the fastest peer's time divided by the kernel's (above 1: the kernel is faster).
 */
import { setFlagsFromString } from "node:v8";
import { runInNewContext } from "node:vm";
import {
  basis,
  decouple,
  derivativeAt,
  evaluate,
  insertKnot,
  toBezier,
  type Point,
  type Spline,
} from "../src/kernel/index.js";
import { operationPeers, type Answer, type Curve, type Operation, type Runner } from "./peers.js";

/** Parameters each contender cycles through (the same ones, in the same order, for all). */
const INPUTS = 256;
const ROUNDS = Number(process.env.BENCH_ROUNDS ?? 21);
/** Each round of each contender runs at least this long. */
const ROUND_MS = Number(process.env.BENCH_ROUND_MS ?? 8);

/**
 * A measure, not a contender: an insertion on plain arrays that keeps two of the kernel's promises,
 * every knot and point of its input read once and every point of its result a new array, and makes
 * none of its checks (nor a flat copy, nor the construction). The time that is left between it and
 * the kernel is what checking a spline the kernel has not seen costs; between it and a peer, what
 * sharing the old point arrays and checking nothing saves. Plane, degree p, t strictly inside.
 */
function uncheckedInsertion(p: number, knots: readonly number[], points: readonly Point[], t: number) {
  const m = knots.length;
  const n = points.length;
  // The new knots, in one pass: t after the knots <= t; k is then t's span in the padded vector.
  const out = new Array<number>(m + 1);
  let k = -1;
  for (let i = 0; i < m; i++) {
    const x = knots[i]!;
    if (k < 0 && x > t) {
      k = i;
      out[i] = t;
    }
    out[k < 0 ? i : i + 1] = x;
  }
  // The padded U[j] is knots[j - 1]: out[j - 1] for j <= k, out[j] above.
  const pts = new Array<Point>(n + 1);
  let x0 = 0;
  let y0 = 0;
  for (let i = 0; i < n; i++) {
    const q = points[i]!;
    const x = q[0]!;
    const y = q[1]!;
    if (i <= k - p) pts[i] = [x, y];
    else if (i <= k) {
      const alpha = (t - out[i - 1]!) / (out[i + p]! - out[i - 1]!);
      pts[i] = [(1 - alpha) * x0 + alpha * x, (1 - alpha) * y0 + alpha * y];
    }
    if (i >= k) pts[i + 1] = [x, y];
    x0 = x;
    y0 = y;
  }
  return { knots: out, points: pts };
}

/** The kernel's side of each operation: "new spline" means a new spline object on every call. */
const kernelOps: Record<
  Operation,
  {
    label: string;
    make: (c: Curve, ts: Float64Array) => Runner;
    /** Timed and printed beside the contenders, never counted as a peer. */
    measure?: { name: string; make: (c: Curve, ts: Float64Array) => Runner };
  }
> = {
  evaluate: {
    label: "evaluate, one point (same spline)",
    make: (c, ts) => {
      const s: Spline = { degree: c.degree, knots: c.knots, points: c.points };
      return { call: (i) => evaluate(s, ts[i]!), answer: (i) => evaluate(s, ts[i]!) };
    },
  },
  derivative: {
    label: "derivativeAt, 1st derivative (same spline)",
    make: (c, ts) => {
      const s: Spline = { degree: c.degree, knots: c.knots, points: c.points };
      return { call: (i) => derivativeAt(s, ts[i]!, 1), answer: (i) => derivativeAt(s, ts[i]!, 1) };
    },
  },
  basis: {
    label: "basis, all n values (same knots)",
    make: (c, ts) => ({
      call: (i) => basis(c.knots, c.degree, ts[i]!),
      answer: (i) => basis(c.knots, c.degree, ts[i]!),
    }),
  },
  insertKnot: {
    label: "insertKnot (new spline each call)",
    make: (c, ts) => {
      const run = (i: number) => insertKnot({ degree: c.degree, knots: c.knots, points: c.points }, ts[i]!);
      return {
        call: run,
        answer: (i) => {
          const { spline } = run(i);
          return [spline.knots, spline.points];
        },
      };
    },
    measure: {
      name: "unchecked, new arrays",
      make: (c, ts) => {
        const run = (i: number) => uncheckedInsertion(c.degree, c.knots, c.points, ts[i]!);
        return {
          call: run,
          answer: (i) => {
            const { knots, points } = run(i);
            return [knots, points];
          },
        };
      },
    },
  },
  insertKnotSame: {
    label: "insertKnot (same spline, checked once)",
    make: (c, ts) => {
      const s: Spline = { degree: c.degree, knots: c.knots, points: c.points };
      return {
        call: (i) => insertKnot(s, ts[i]!),
        answer: (i) => {
          const { spline } = insertKnot(s, ts[i]!);
          return [spline.knots, spline.points];
        },
      };
    },
  },
  toBezier: {
    label: "toBezier (new spline each call)",
    make: (c) => {
      const run = () => toBezier({ degree: c.degree, knots: c.knots, points: c.points });
      return { call: run, answer: () => run().map((s) => s.points) };
    },
  },
  decouple: {
    label: "decouple (new spline each call)",
    make: (c) => {
      const run = () => decouple({ degree: c.degree, knots: c.knots, points: c.points });
      return { call: run, answer: () => run().segments.map((s) => s.points) };
    },
  },
};

/** The largest difference between two answers of the same shape, or Infinity when the shapes differ. */
function difference(x: Answer, y: Answer): number {
  if (typeof x === "number" || typeof y === "number") {
    return typeof x === "number" && typeof y === "number" ? Math.abs(x - y) : Infinity;
  }
  if (x.length !== y.length) return Infinity;
  let d = 0;
  for (let i = 0; i < x.length; i++) d = Math.max(d, difference(x[i]!, y[i]!));
  return d;
}

/** Parameters inside the domain, away from the knots (insertKnot needs ones it can insert). */
function parameters(c: Curve, rand: () => number): Float64Array {
  const a = c.knots[0]!;
  const b = c.knots[c.knots.length - 1]!;
  const ts = new Float64Array(INPUTS);
  for (let i = 0; i < INPUTS; i++) {
    let t = a + (b - a) * rand();
    while (c.knots.includes(t)) t = a + (b - a) * rand();
    ts[i] = t;
  }
  return ts;
}

interface Timed {
  name: string;
  peer: boolean;
  runner: Runner;
  /** Calls per round, calibrated to take about ROUND_MS. */
  calls: number;
  rounds: number[];
}

// A full collection before each operation and size (then warm-up rounds: the first collections
// after a full one are slow), so that no block starts with the garbage of the one before.
setFlagsFromString("--expose-gc");
const collect = runInNewContext("gc") as () => void;

/** Keeps results alive, so that no call can be optimised away. */
let sink = 0;
function consume(x: unknown): void {
  if (x !== null && typeof x === "object") sink += (x as { length?: number }).length ?? 1;
}

/** One round: `calls` calls, the time per call in nanoseconds. */
function round(t: Timed): number {
  const runner = t.runner;
  const t0 = performance.now();
  for (let k = 0; k < t.calls; k++) consume(runner.call(k % INPUTS));
  return ((performance.now() - t0) * 1e6) / t.calls;
}

function calibrate(t: Timed): void {
  t.calls = 1;
  for (;;) {
    const t0 = performance.now();
    for (let k = 0; k < t.calls; k++) consume(t.runner.call(k % INPUTS));
    const ms = performance.now() - t0;
    if (ms >= ROUND_MS / 4 || t.calls > 1e7) {
      t.calls = Math.max(1, Math.ceil((t.calls * ROUND_MS) / Math.max(ms, 1e-3)));
      return;
    }
    t.calls *= 4;
  }
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)]!;

/** 1234 ns as "1.23 us", and so on. */
function duration(ns: number): string {
  if (ns < 1e3) return `${ns.toFixed(0)} ns`;
  if (ns < 1e6) return `${(ns / 1e3).toPrecision(3)} us`;
  return `${(ns / 1e6).toPrecision(3)} ms`;
}

export interface Row {
  operation: string;
  n: number;
  kernel: number;
  peer: string;
  peerTime: number;
}

/** Times every operation at every size; prints each contender and returns one row per operation and size. */
export function timeOperations(curves: Curve[], rand: () => number): Row[] {
  const rows: Row[] = [];
  console.log(
    `\nOther operations: time per call, median of ${ROUNDS} rounds of at least ${ROUND_MS} ms each, ` +
      "contenders interleaved in every round.",
  );
  const only = process.env.BENCH_OPERATIONS?.split(",");
  for (const op of Object.keys(kernelOps) as Operation[]) {
    if (only !== undefined && !only.includes(op)) continue;
    const kernel = kernelOps[op];
    console.log(`\n${kernel.label}`);
    for (const c of curves) {
      const n = c.points.length;
      const ts = parameters(c, rand);
      const contenders: Timed[] = [
        { name: "kernel", peer: false, runner: kernel.make(c, ts), calls: 1, rounds: [] },
        ...(kernel.measure === undefined
          ? []
          : [{ name: kernel.measure.name, peer: false, runner: kernel.measure.make(c, ts), calls: 1, rounds: [] }]),
        ...operationPeers(op).map((p) => ({ name: p.name, peer: true, runner: p.make(c, ts), calls: 1, rounds: [] })),
      ];
      // Agreement first: every peer gives the kernel's answer, to 1e-9 of the curve's size (100).
      for (const t of contenders) {
        for (let i = 0; i < INPUTS; i += 17) {
          const d = difference(t.runner.answer(i), contenders[0]!.runner.answer(i));
          if (!(d <= 1e-7)) throw new Error(`${t.name} disagrees with the kernel on ${op} at n = ${n}: ${d}`);
        }
      }
      collect();
      for (const t of contenders) calibrate(t);
      // Warm-up rounds, not counted: let the JIT settle for every contender.
      for (let r = 0; r < 3; r++) for (const t of contenders) round(t);
      for (let r = 0; r < ROUNDS; r++) {
        // A different order in every round, so that no contender always runs right after another.
        const order = contenders.map((_, i) => (i + r) % contenders.length);
        for (const i of order) contenders[i]!.rounds.push(round(contenders[i]!));
      }
      const times = contenders.map((t) => ({ ...t, ns: median(t.rounds) }));
      const peers = times.filter((t) => t.peer);
      const fastest = peers.reduce((best, t) => (t.ns < best.ns ? t : best));
      const own = times[0]!;
      const line = times.map((t) => `${t.name} ${duration(t.ns)}`).join(", ");
      console.log(
        `  n = ${String(n).padEnd(5)} ${line}; kernel ${(fastest.ns / own.ns).toFixed(2)} x ${fastest.name}` +
          `${own.ns <= fastest.ns ? "" : "  BEHIND"}`,
      );
      rows.push({ operation: kernel.label, n, kernel: own.ns, peer: fastest.name, peerTime: fastest.ns });
    }
  }
  if (sink === -1) console.log(sink);
  return rows;
}

/** The rows as the README's table: operation, n, kernel, fastest peer, ratio. */
export function table(rows: Row[]): string {
  const lines = [
    "| operation | n | kernel | fastest peer | peer | kernel / peer speed |",
    "| --- | --- | --- | --- | --- | --- |",
  ];
  for (const r of rows) {
    lines.push(
      `| ${r.operation} | ${r.n} | ${duration(r.kernel)} | ${duration(r.peerTime)} | ${r.peer} | ` +
        `${(r.peerTime / r.kernel).toFixed(2)} x |`,
    );
  }
  return lines.join("\n");
}
