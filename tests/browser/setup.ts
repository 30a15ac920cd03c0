/**
 * Global set-up of the browser tests: builds the deck twice (a static folder, and the single
 * HTML file), serves the folder under a sub-path from two origins (two ports, for the embedding
 * tests) and starts one headless Chromium that every test file connects to: CHROMIUM_PATH if set,
 * else the Chromium of @sparticuz/chromium (Linux x64), else an installed Chrome, Edge or Chromium;
 * or, when FIREFOX_PATH is set, that Firefox instead (a check by hand: see the README).
 */
import { createServer, type Server } from "node:http";
import { readFile, rm, stat } from "node:fs/promises";
import { extname, join, normalize, resolve } from "node:path";
import { build } from "vite";
import { chromium, firefox, type BrowserServer, type LaunchOptions } from "playwright-core";
import type { TestProject } from "vitest/node";
import { browserCandidates, describeCandidate, firefoxPath, noBrowserMessage, type Candidate } from "./browsers.js";

declare module "vitest" {
  export interface ProvidedContext {
    wsEndpoint: string;
    /** "chromium", or "firefox" when FIREFOX_PATH asked for Firefox (see firefoxPath). */
    browserName: "chromium" | "firefox";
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

/**
 * The Content-Security-Policy the README documents for a deployment, sent by the test server on
 * /csp/: scripts, styles and fonts from the deck's own files only; KaTeX sets style attributes.
 */
export const CSP =
  "default-src 'none'; script-src 'self'; style-src 'self'; style-src-attr 'unsafe-inline'; " +
  "font-src 'self'; img-src 'self'; connect-src 'self'; base-uri 'none'; form-action 'self'";

/**
 * A static server for `dir`, mounted at `prefix`, on a free port of the loopback address; more
 * mounts (a folder at another prefix, with extra response headers) may share its origin.
 */
async function serve(
  dir: string,
  prefix: string,
  more: readonly { dir: string; prefix: string; headers: Record<string, string> }[] = [],
): Promise<{ server: Server; origin: string }> {
  const server = createServer((req, res) => void respond(req, res));
  async function respond(
    req: import("node:http").IncomingMessage,
    res: import("node:http").ServerResponse,
  ): Promise<void> {
    const url = new URL(req.url ?? "/", "http://localhost");
    const mount = [...more, { dir, prefix, headers: {} }].find((m) => url.pathname.startsWith(m.prefix));
    if (mount === undefined) {
      res.writeHead(404).end("not here");
      return;
    }
    try {
      let file = normalize(join(mount.dir, decodeURIComponent(url.pathname.slice(mount.prefix.length))));
      if (!file.startsWith(mount.dir)) {
        res.writeHead(403).end();
        return;
      }
      if ((await stat(file)).isDirectory()) file = join(file, "index.html");
      const body = await readFile(file);
      const type = TYPES[extname(file)] ?? "application/octet-stream";
      res.writeHead(200, { "content-type": type, ...mount.headers }).end(body);
    } catch {
      res.writeHead(404).end("not found");
    }
  }
  await new Promise<void>((ok) => server.listen(0, "127.0.0.1", ok));
  const address = server.address();
  if (address === null || typeof address === "string") throw new Error("no port");
  return { server, origin: `http://127.0.0.1:${address.port}` };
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

type Launch = Pick<LaunchOptions, "executablePath" | "channel" | "args" | "headless" | "timeout">;

/** Where a candidate's browser is, as launch options. */
async function target(candidate: Candidate): Promise<Launch> {
  switch (candidate.kind) {
    case "path":
      return { executablePath: candidate.path };
    case "channel":
      return { channel: candidate.channel };
    case "sparticuz": {
      const sparticuz = (await import("@sparticuz/chromium")).default;
      return { executablePath: await sparticuz.executablePath() };
    }
  }
}

/**
 * Starts the first browser that launches, in the order of browserCandidates (browsers.ts), with
 * `launch` (playwright-core's chromium.launch or chromium.launchServer); says in one message what
 * was tried if none does.
 */
export async function launchChromium<T>(
  launch: (options: Launch) => Promise<T>,
): Promise<{ browser: T; used: string }> {
  const tried: { candidate: Candidate; error: string }[] = [];
  for (const candidate of browserCandidates(process.env, process.platform, process.arch)) {
    try {
      const options = await target(candidate);
      const browser = await launch({ ...options, args: CHROMIUM_ARGS, headless: true, timeout: 60_000 });
      return { browser, used: describeCandidate(candidate) };
    } catch (e) {
      tried.push({ candidate, error: e instanceof Error ? e.message : String(e) });
    }
  }
  throw new Error(noBrowserMessage(tried));
}

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  // Screenshots of this run only.
  await rm(resolve(OUT, "test-results/screenshots"), { recursive: true, force: true });
  const quiet = { root, logLevel: "warn" as const, configFile: resolve(root, "vite.config.ts") };
  // A test build: KaTeX throws on a TeX error (src/figures/math.ts), so a typo fails a test.
  const strictTex = { "import.meta.env.VITE_TEX_STRICT": JSON.stringify("1") };
  await build({
    ...quiet,
    mode: "production",
    define: strictTex,
    build: { outDir: resolve(OUT, "dist"), emptyOutDir: true },
  });
  // The figure elements beside the deck, for public/elements.html (npm run build does the same).
  await build({
    ...quiet,
    mode: "lib-elements",
    logLevel: "error",
    build: { outDir: resolve(OUT, "dist"), emptyOutDir: false },
  });
  await build({
    ...quiet,
    mode: "single",
    define: strictTex,
    build: { outDir: resolve(OUT, "dist-single"), emptyOutDir: true },
  });
  const dist = resolve(OUT, "dist");
  const single = resolve(OUT, "dist-single");
  const deck = await serve(dist, SUB_PATH, [
    { dir: dist, prefix: "/csp/", headers: { "content-security-policy": CSP } },
    { dir: single, prefix: "/single/", headers: {} },
  ]);
  const host = await serve(dist, "/");
  let browser: BrowserServer | undefined;
  const ff = firefoxPath(process.env);
  try {
    const started =
      ff === null
        ? await launchChromium((options) => chromium.launchServer(options))
        : {
            browser: await firefox.launchServer({
              channel: "moz-firefox",
              executablePath: ff,
              headless: true,
              // Playwright cannot ask Firefox for less motion page by page (BiDi has no such call yet):
              // the whole browser wishes it, as a test's page does in Chromium unless it asks for motion.
              firefoxUserPrefs: { "ui.prefersReducedMotion": 1 },
            }),
            used: `the Firefox at FIREFOX_PATH (${ff}), through WebDriver BiDi`,
          };
    browser = started.browser;
    const probe = await (ff === null ? chromium : firefox).connect(browser.wsEndpoint());
    console.log(`Browser tests: ${started.used}, version ${probe.version()}.`);
    await probe.close();
  } catch (e) {
    await browser?.close();
    deck.server.close();
    host.server.close();
    throw e;
  }
  const server: BrowserServer = browser;
  project.provide("wsEndpoint", server.wsEndpoint());
  project.provide("browserName", ff === null ? "chromium" : "firefox");
  project.provide("deckOrigin", deck.origin);
  project.provide("hostOrigin", host.origin);
  project.provide("subPath", SUB_PATH);
  project.provide("singleFile", resolve(OUT, "dist-single/index.html"));
  return async () => {
    await server.close();
    deck.server.close();
    host.server.close();
  };
}
