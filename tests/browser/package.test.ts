/**
 * The package as another project sees it: `npm run build:lib`, `npm pack`, install the tarball in a
 * fixture project (tests/fixtures/consumer), then use the kernel from Node and from TypeScript, and
 * the elements in a page, each through the package's exports map.
 */
import { execFileSync } from "node:child_process";
import { cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { createServer } from "node:http";
import { createRequire } from "node:module";
import { tmpdir } from "node:os";
import { extname, join, relative, resolve } from "node:path";
import { afterAll, describe, expect, it } from "vitest";
import { countDimension, dimension, evaluate, greville, insertKnot } from "../../src/kernel/index.js";
import { useBrowser } from "./harness.js";

const { open } = useBrowser();
const root = resolve(import.meta.dirname, "../..");
const work = mkdtempSync(join(tmpdir(), "bspline-package-"));
afterAll(() => rmSync(work, { recursive: true, force: true }));
const run = (cmd: string, args: string[], cwd: string) =>
  execFileSync(cmd, args, { cwd, encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] });

describe("the package, installed in another project", () => {
  it("gives the kernel to Node and TypeScript, and the elements to a page, through its exports map", async () => {
    run("npm", ["run", "build:lib"], root);
    const packed = JSON.parse(run("npm", ["pack", "--json", "--pack-destination", work], root)) as {
      filename: string;
      files: { path: string }[];
    }[];
    const files = packed[0]!.files.map((f) => f.path);
    expect(files).toContain("dist-lib/bspline-elements.js");
    expect(files).toContain("dist-lib/kernel.js");
    expect(files).toContain("dist-lib/kernel/index.d.ts");
    expect(files.filter((f) => f.startsWith("src/"))).toEqual([]);
    const project = join(work, "consumer");
    cpSync(resolve(root, "tests/fixtures/consumer"), project, { recursive: true });
    // Everything the package needs is inside it: the install asks the registry for nothing.
    run("npm", ["install", join(work, packed[0]!.filename), "--offline", "--no-audit", "--no-fund"], project);

    // Node: the same numbers as the kernel here.
    const out = JSON.parse(run(process.execPath, ["use-kernel.mjs"], project)) as Record<string, unknown>;
    const spline = {
      degree: 3,
      knots: [0, 0, 0, 2, 4, 4, 4],
      points: [
        [0, 1],
        [1, 3],
        [3, 3.5],
        [5, 1],
        [8, 2],
      ],
    };
    expect(out).toEqual({
      value: evaluate(spline, 1),
      dimension: dimension(spline.knots, 3),
      greville: greville(spline.knots, 3),
      weights: insertKnot(spline, 2).weights.map((w) => w.weight),
    });
    // TypeScript: the declarations type-check a use and refuse a wrong one (check.ts's @ts-expect-error).
    run(process.execPath, [resolve(root, "node_modules/typescript/bin/tsc"), "-p", "tsconfig.json"], project);

    // A page: the elements where the exports map says they are.
    const elements = createRequire(join(project, "index.js")).resolve("bspline-lecture/elements");
    const map = JSON.stringify({ imports: { "bspline-lecture/elements": `./${relative(project, elements)}` } });
    const page = readFileSync(join(project, "page.html"), "utf8").replace(
      '<script type="importmap" id="map"></script>',
      `<script type="importmap">${map}</script>\n    <script type="module">import "bspline-lecture/elements";</script>`,
    );
    writeFileSync(join(project, "page.html"), page);
    const server = createServer((req, res) => {
      const path = join(project, decodeURIComponent(new URL(req.url ?? "/", "http://x").pathname));
      try {
        const body = readFileSync(path);
        const type = { ".html": "text/html", ".js": "text/javascript" }[extname(path)] ?? "application/octet-stream";
        res.writeHead(200, { "content-type": type }).end(body);
      } catch {
        res.writeHead(404).end();
      }
    });
    await new Promise<void>((done) => server.listen(0, "127.0.0.1", done));
    try {
      const { port } = server.address() as { port: number };
      const { page: p, errors } = await open(`http://127.0.0.1:${port}/page.html`, { ready: "bspline-insert svg" });
      const c = countDimension([0, 0, 1, 1, 2, 2], 2);
      await expect
        .poll(() => p.locator("#count .element-caption").innerText())
        .toBe(
          `dim V = ${[3, ...c.junctions.map((j) => j.defect)].join(" + ")} = ${c.dimension} = m − D + 1 = 6 − 2 + 1.`,
        );
      expect(await p.locator("#insert .weight-label").count()).toBe(
        insertKnot({ degree: 2, knots: [0, 0, 1, 2, 2], points: [[0], [0], [0], [0]] }, 0.5).weights.filter(
          (w) => w.left !== w.right,
        ).length,
      );
      expect(errors).toEqual([]);
    } finally {
      server.close();
    }
  }, 180_000);
});
