/**
 * npm run bench: the kernel's evaluateMany side by side with the libraries a user could pick
 * instead, in one process, on the same curves: degree 3, plane, n = 10, 100 and 1000 control
 * points on non-uniform knots, 100,000 sorted parameters across the domain (both ends included).
 * It first checks that every contender agrees with the kernel, then prints points per second and
 * ratios. Then the other operations (operations.ts) on the same curves, against every library that
 * offers them. Numbers depend on the machine; the ratios are what to compare.
 */
import { evaluate, evaluateMany, type Point, type Spline } from "../src/kernel/index.js";
import { table, timeOperations } from "./operations.js";
import { bSpline, loadRhino, nurbsLib, rhino3dm, verbNurbs, type Contender, type Curve } from "./peers.js";

const PARAMETERS = 100_000;
const SIZES = [10, 100, 1000];
const MIN_TIME_MS = Number(process.env.BENCH_MS ?? 1000);
const MIN_RUNS = 5;
const TARGET = 4;

/** A small seeded generator (mulberry32), so every run times the same curves. */
function random(seed: number): () => number {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Degree 3, n points, non-uniform knots in the lecture's convention (end multiplicity 3). */
function curve(n: number, rand: () => number): Curve {
  const degree = 3;
  const interior = n + degree - 1 - 2 * degree;
  const knots: number[] = [0, 0, 0];
  let x = 0;
  for (let i = 0; i < interior; i++) knots.push((x += 0.2 + rand() * 1.8));
  x += 0.2 + rand() * 1.8;
  knots.push(x, x, x);
  const points: Point[] = Array.from({ length: n }, () => [rand() * 100, rand() * 100]);
  return { degree, knots, points };
}

function parameters(c: Curve): Float64Array {
  const a = c.knots[0]!;
  const b = c.knots[c.knots.length - 1]!;
  const ts = new Float64Array(PARAMETERS);
  for (let i = 0; i < PARAMETERS; i++) ts[i] = Math.min(b, a + ((b - a) * i) / (PARAMETERS - 1));
  return ts;
}

interface Entry {
  name: string;
  peer: boolean;
  make: Contender;
}

const kernelCold: Contender = (c) => (ts, out) => {
  // A new spline object every run: validation and the Bezier pieces are paid for each time.
  evaluateMany({ degree: c.degree, knots: c.knots, points: c.points }, ts, out);
};
const kernelHot: Contender = (c) => {
  const spline: Spline = { degree: c.degree, knots: c.knots, points: c.points };
  return (ts, out) => evaluateMany(spline, ts, out);
};
const kernelDeBoor: Contender = (c) => {
  const spline: Spline = { degree: c.degree, knots: c.knots, points: c.points };
  return (ts, out) => {
    for (let i = 0; i < ts.length; i++) {
      const p = evaluate(spline, ts[i]!);
      out[2 * i] = p[0]!;
      out[2 * i + 1] = p[1]!;
    }
  };
};

const entries: Entry[] = [
  { name: "kernel evaluateMany, new spline each run", peer: false, make: kernelCold },
  { name: "kernel evaluateMany, same spline", peer: false, make: kernelHot },
  { name: "kernel evaluate (de Boor per point)", peer: false, make: kernelDeBoor },
  { name: "b-spline", peer: true, make: bSpline },
  { name: "nurbs", peer: true, make: nurbsLib },
  { name: "verb-nurbs", peer: true, make: verbNurbs },
  { name: "rhino3dm (OpenNURBS, wasm)", peer: true, make: rhino3dm },
];

function time(run: (ts: Float64Array, out: Float64Array) => void, ts: Float64Array, out: Float64Array): number {
  // Warm-up, the same for every contender: let the JIT settle before the clock runs.
  const warm = performance.now();
  do run(ts, out);
  while (performance.now() - warm < MIN_TIME_MS / 4);
  const times: number[] = [];
  const started = performance.now();
  while (times.length < MIN_RUNS || performance.now() - started < MIN_TIME_MS) {
    const t0 = performance.now();
    run(ts, out);
    times.push(performance.now() - t0);
    if (times[0]! > 2000) break; // a very slow contender: one timed run is enough
  }
  times.sort((x, y) => x - y);
  return times[Math.floor(times.length / 2)]!;
}

function maxDifference(x: Float64Array, y: Float64Array): number {
  let d = 0;
  for (let i = 0; i < x.length; i++) d = Math.max(d, Math.abs(x[i]! - y[i]!));
  return d;
}

async function main(): Promise<void> {
  await loadRhino();
  const rand = random(2026);
  const mpts = (ms: number) => PARAMETERS / ms / 1000; // million points per second
  console.log(
    `Degree 3, plane curves, ${PARAMETERS.toLocaleString("en")} sorted parameters; ` +
      `median of at least ${MIN_RUNS} runs.`,
  );
  console.log(`Node ${process.version}. Ratios compare contenders in this one run.\n`);
  const summary: string[] = [];
  const curves: Curve[] = [];
  for (const n of SIZES) {
    const c = curve(n, rand);
    curves.push(c);
    if (process.env.BENCH_OPERATIONS_ONLY) continue;
    const ts = parameters(c);
    const reference = evaluateMany(c, ts);
    const runs = entries.map((e) => ({ ...e, run: e.make(c) }));
    // Agreement first: every contender gives the kernel's points (to 1e-9 of the curve's size).
    for (const r of runs) {
      const out = new Float64Array(2 * PARAMETERS);
      r.run(ts, out);
      const diff = maxDifference(out, reference);
      if (!(diff <= 1e-9 * 100))
        throw new Error(`${r.name} disagrees with the kernel at n = ${n}: max difference ${diff}`);
    }
    console.log(`n = ${n} control points (${c.knots.length} knots): all ${runs.length} contenders agree to 1e-7.`);
    const results = runs.map((r) => ({ ...r, ms: time(r.run, ts, new Float64Array(2 * PARAMETERS)) }));
    const fastestPeer = results.filter((r) => r.peer).reduce((best, r) => (r.ms < best.ms ? r : best));
    for (const r of results) {
      const ratio = fastestPeer.ms / r.ms;
      console.log(
        `  ${r.name.padEnd(42)} ${mpts(r.ms).toFixed(2).padStart(8)} M points/s   ` +
          `${ratio.toFixed(2).padStart(6)} x fastest peer`,
      );
    }
    const cold = results[0]!;
    const hot = results[1]!;
    const coldRatio = fastestPeer.ms / cold.ms;
    summary.push(
      `n = ${String(n).padEnd(5)} evaluateMany is ${coldRatio.toFixed(1)} x (new spline each run) and ` +
        `${(fastestPeer.ms / hot.ms).toFixed(1)} x (same spline) the fastest peer, ${fastestPeer.name}: ` +
        `${coldRatio >= TARGET ? "meets" : "MISSES"} the ${TARGET} x target`,
    );
    console.log("");
  }
  console.log(summary.join("\n"));
  const rows = timeOperations(curves, rand);
  const behind = rows.filter((r) => r.kernel > r.peerTime);
  console.log(`\n${table(rows)}\n`);
  console.log(
    behind.length === 0
      ? "The kernel is at least as fast as the fastest peer on every operation at every n."
      : `The kernel is BEHIND on: ${behind.map((r) => `${r.operation} at n = ${r.n}`).join("; ")}.`,
  );
}

main().catch((e: unknown) => {
  console.error(e);
  process.exit(1);
});
