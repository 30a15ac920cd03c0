/**
 * Global set-up of the browser tests: builds the deck twice (a static folder, and the single
 * HTML file), serves the folder under a sub-path from two origins (two ports, for the embedding
 * tests) and starts one headless Chromium that every test file connects to.
 */
import { createServer, type Server } from "node:http";
import { readFile, rm, stat } from "node:fs/promises";
import { extname, join, normalize, resolve } from "node:path";
import { build } from "vite";
import { chromium, type BrowserServer } from "playwright-core";
import type { TestProject } from "vitest/node";

declare module "vitest" {
  export interface ProvidedContext {
    wsEndpoint: string;
    deckOrigin: string;
    hostOrigin: string;
    subPath: string;
    singleFile: string;
  }
}

const root = resolve(import.meta.dirname, "../..");
const SUB_PATH = "/course/b-splines/";
/**
 * Where the test builds go: the project's dist/ and dist-single/ by default; TEST_OUT=dir puts
 * them (and the screenshots) elsewhere, so that two test runs on one machine do not collide.
 */
const OUT = process.env.TEST_OUT === undefined ? root : resolve(process.env.TEST_OUT);

const TYPES: Record<string, string> = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript",
  ".css": "text/css",
  ".svg": "image/svg+xml",
  ".woff2": "font/woff2",
  ".woff": "font/woff",
  ".ttf": "font/ttf",
  ".json": "application/json",
  ".png": "image/png",
};

/** A static server for `dir`, mounted at `prefix`, on a free port of the loopback address. */
async function serve(dir: string, prefix: string): Promise<{ server: Server; origin: string }> {
  const server = createServer((req, res) => void respond(req, res));
  async function respond(
    req: import("node:http").IncomingMessage,
    res: import("node:http").ServerResponse,
  ): Promise<void> {
    const url = new URL(req.url ?? "/", "http://localhost");
    if (!url.pathname.startsWith(prefix)) {
      res.writeHead(404).end("not here");
      return;
    }
    let file = normalize(join(dir, decodeURIComponent(url.pathname.slice(prefix.length))));
    if (!file.startsWith(dir)) {
      res.writeHead(403).end();
      return;
    }
    try {
      if ((await stat(file)).isDirectory()) file = join(file, "index.html");
      const body = await readFile(file);
      res.writeHead(200, { "content-type": TYPES[extname(file)] ?? "application/octet-stream" }).end(body);
    } catch {
      res.writeHead(404).end("not found");
    }
  }
  await new Promise<void>((ok) => server.listen(0, "127.0.0.1", ok));
  const address = server.address();
  if (address === null || typeof address === "string") throw new Error("no port");
  return { server, origin: `http://127.0.0.1:${address.port}` };
}

/** The Chromium to test with: CHROMIUM_PATH if set, else the one the npm package @sparticuz/chromium ships. */
export async function chromiumPath(): Promise<string> {
  if (process.env.CHROMIUM_PATH) return process.env.CHROMIUM_PATH;
  const sparticuz = (await import("@sparticuz/chromium")).default;
  return sparticuz.executablePath();
}

export const CHROMIUM_ARGS = [
  "--no-sandbox",
  "--disable-gpu",
  "--disable-quic",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--font-render-hinting=none",
];

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  // Screenshots of this run only.
  await rm(resolve(OUT, "test-results/screenshots"), { recursive: true, force: true });
  const quiet = { root, logLevel: "warn" as const, configFile: resolve(root, "vite.config.ts") };
  await build({ ...quiet, mode: "production", build: { outDir: resolve(OUT, "dist"), emptyOutDir: true } });
  await build({ ...quiet, mode: "single", build: { outDir: resolve(OUT, "dist-single"), emptyOutDir: true } });
  const dist = resolve(OUT, "dist");
  const deck = await serve(dist, SUB_PATH);
  const host = await serve(dist, "/");
  let browser: BrowserServer;
  try {
    browser = await chromium.launchServer({
      executablePath: await chromiumPath(),
      args: CHROMIUM_ARGS,
      headless: true,
    });
  } catch (e) {
    deck.server.close();
    host.server.close();
    throw new Error(`Chromium did not start (set CHROMIUM_PATH to use another one): ${String(e)}`);
  }
  project.provide("wsEndpoint", browser.wsEndpoint());
  project.provide("deckOrigin", deck.origin);
  project.provide("hostOrigin", host.origin);
  project.provide("subPath", SUB_PATH);
  project.provide("singleFile", resolve(OUT, "dist-single/index.html"));
  return async () => {
    await browser.close();
    deck.server.close();
    host.server.close();
  };
}
