import { createHash } from "node:crypto";
import { build, createServer, isRunnableDevEnvironment } from "vite";
import { defineConfig, type Plugin } from "vitest/config";
import { viteSingleFile } from "vite-plugin-singlefile";

/**
 * `virtual:slides`: the deck's slides (src/slides/index.ts), each with its code in a chunk of its
 * own, loaded when needed (src/deck/lazySlides.ts). The build runs the slide modules once in Node
 * to write the catalog the deck needs from the start: each slide's title, pages, part, steps and
 * whether it can be edited, and the module that exports it. The dev server imports them all.
 * What the title slide says (its title and `titleWords`) and the number of slides go to `titlePage`, for
 * firstPaint (below).
 */
function slideCatalog(titlePage: TitlePage): Plugin {
  const id = "\0virtual:slides";
  let serve = false;
  let root = "";
  return {
    name: "slide-catalog",
    configResolved(config) {
      serve = config.command === "serve";
      root = config.root;
    },
    resolveId: (source) => (source === "virtual:slides" ? id : null),
    async load(loaded) {
      if (loaded !== id) return null;
      const lazy = JSON.stringify(`${root}/src/deck/lazySlides.ts`);
      const index = `${root}/src/slides/index.ts`;
      if (serve)
        return (
          `import { loadedSlide } from ${lazy};\n` +
          `import { slides as all } from ${JSON.stringify(index)};\n` +
          `export const slides = all.map(loadedSlide);\n`
        );
      const { entries, words } = await catalog(root, index);
      for (const e of entries) this.addWatchFile(e.file);
      titlePage.title = String(entries[0]!.info.title);
      titlePage.words = words;
      titlePage.slides = entries.length;
      // The first slide (the title) comes with the page: a first visit asks for no more code.
      const first = entries[0]!;
      const lines = entries.map((e, i) =>
        i === 0
          ? `  loadedSlide(first),`
          : `  lazySlide(${JSON.stringify(e.info)}, () => import(${JSON.stringify(e.file)}).then((m) => m.${e.name})),`,
      );
      return (
        `import { lazySlide, loadedSlide } from ${lazy};\n` +
        `import { ${first.name} as first } from ${JSON.stringify(first.file)};\n` +
        `export const slides = [\n${lines.join("\n")}\n];\n`
      );
    },
  };
}

/**
 * What the page shows before its script runs: the title slide's title and its words (01-title.ts); and how many
 * slides the deck has, for the script before the first paint (it reads the address as the deck does).
 */
interface TitlePage {
  title: string;
  words: { className: string; html: string } | null;
  slides: number;
}

/**
 * Every slide of `index` with what the deck needs of it before its code loads, and the module that exports it;
 * and the words of the first slide, if its module exports them as `titleWords`.
 */
async function catalog(
  root: string,
  index: string,
): Promise<{ entries: { info: Record<string, unknown>; file: string; name: string }[]; words: TitlePage["words"] }> {
  const server = await createServer({
    configFile: false,
    root,
    logLevel: "error",
    appType: "custom",
    server: { middlewareMode: true, hmr: false, ws: false },
    optimizeDeps: { noDiscovery: true, include: [] },
  });
  try {
    const env = server.environments.ssr;
    if (!isRunnableDevEnvironment(env)) throw new Error("Vite's SSR environment cannot run modules here.");
    type Meta = Record<string, unknown> & { title: string };
    const { slides } = await env.runner.import<{ slides: readonly Meta[] }>(index);
    const at = new Map<unknown, number>(slides.map((s, i) => [s, i]));
    // The module of each slide: of the modules that export it, the one that exports fewest slides.
    const found: { file: string; name: string; count: number }[] = [];
    for (const file of [...env.moduleGraph.idToModuleMap.keys()].filter((f) => f.startsWith(`${root}/src/`))) {
      if (file === index) continue;
      const exports = Object.entries(await env.runner.import<Record<string, unknown>>(file)).filter(([, v]) =>
        at.has(v),
      );
      for (const [name, v] of exports) {
        const i = at.get(v)!;
        if (found[i] === undefined || exports.length < found[i].count) found[i] = { file, name, count: exports.length };
      }
    }
    const entries = slides.map((s, i) => {
      // A slide no module exports by name comes with the whole list (every slide's code at once).
      const where = found[i] ?? { file: index, name: `slides[${i}]` };
      // All the slide says of itself but its code and its notes (they come with the code).
      const info = Object.fromEntries(Object.entries(s).filter(([k, v]) => k !== "notes" && typeof v !== "function"));
      return { info, file: where.file, name: where.name };
    });
    const { titleWords } = await env.runner.import<{ titleWords?: TitlePage["words"] }>(entries[0]!.file);
    return { entries, words: titleWords ?? null };
  } finally {
    await server.close();
  }
}

/**
 * The title slide painted with the page (issue 11). The build writes the title slide's title and words
 * (`titleWords` of its module, which its build() writes too) into index.html's #app, in the deck's markup, so
 * that the first paint shows them where the deck will put them: deck.css's .first-paint lays the stage out as
 * src/deck/stage.ts does, without a script. The deck replaces them when it starts (createChrome, chrome.ts). A
 * classic script in the head, src/deck/firstPaint.ts (a file of its own under the Content-Security-Policy, inline
 * in the single file), runs before the first paint: it reads the address as main.ts does (src/deck/address.ts),
 * with the number of slides written on the root element (data-slides), hides them when the address names another
 * slide or page, hides the bar in an embed, and sets the theme the deck will set; deck.css hides the key hint
 * when it did not run (no key works without a script). The dev server has none of it.
 */
function firstPaint(first: TitlePage, o: { inline: boolean }): Plugin {
  let root = "";
  let script: Promise<{ code: string; fileName: string }> | null = null;
  const escape = (text: string) => text.replace(/&/g, "&amp;").replace(/</g, "&lt;");
  return {
    name: "first-paint",
    apply: "build",
    configResolved(config) {
      root = config.root;
    },
    buildStart() {
      script = classicScript(`${root}/src/deck/firstPaint.ts`).then((code) => ({
        code,
        fileName: `assets/first-paint-${createHash("sha256").update(code).digest("hex").slice(0, 8)}.js`,
      }));
    },
    async generateBundle() {
      const { code, fileName } = await script!;
      if (!o.inline) this.emitFile({ type: "asset", fileName, source: code });
    },
    transformIndexHtml: {
      order: "post",
      async handler(html) {
        const app = '<div id="app"></div>';
        if (first.words === null) throw new Error("The first slide's module exports no titleWords (01-title.ts).");
        const htmlTag = /<html(?=[\s>])/;
        if (!html.includes(app) || !html.includes("<script") || !htmlTag.test(html))
          throw new Error(`index.html has no <html>, ${app} or script.`);
        const { code, fileName } = await script!;
        const page =
          `<div class="first-paint"><div class="bar" aria-hidden="true"></div>` +
          `<main class="viewport"><div class="stage"><div class="slide">` +
          `<h2 class="slide-title" elementtiming="slide-1">${escape(first.title)}</h2>` +
          `<div class="slide-body ${first.words.className}">${first.words.html}</div>` +
          `</div></div></main></div>`;
        const tag = o.inline ? `<script>${code}</script>` : `<script src="./${fileName}"></script>`;
        // Before the page's other scripts and its stylesheet: it runs as soon as it is there. (Replaced by
        // functions: no "$&" in the code or the words is read as a pattern.)
        return html
          .replace(htmlTag, `<html data-slides="${first.slides}"`)
          .replace("<script", () => `${tag}\n    <script`)
          .replace(app, () => `<div id="app">${page}</div>`);
      },
    },
  };
}

/** A module and what it imports as one classic script (no import, no export), minified. */
async function classicScript(entry: string): Promise<string> {
  const built = await build({
    configFile: false,
    logLevel: "silent",
    publicDir: false,
    build: {
      write: false,
      minify: true,
      lib: { entry, formats: ["iife"], name: "script", fileName: () => "script.js" },
    },
  });
  const chunk = (Array.isArray(built) ? built : [built])
    .flatMap((b) => ("output" in b ? b.output : []))
    .find((c) => c.type === "chunk");
  if (chunk === undefined) throw new Error(`No script built from ${entry}.`);
  return chunk.code.trim();
}

/**
 * KaTeX's stylesheet offers every font as woff2, woff and ttf; every browser the deck supports
 * reads woff2, so the others are dropped (the single-file build would inline all three). Its
 * KaTeX_Main faces are dropped too: KaTeX_Main is the body font, declared in src/styles/deck.css
 * (font-display: swap), which loads before KaTeX's stylesheet.
 */
function katexWoff2Only(): Plugin {
  return {
    name: "katex-woff2-only",
    enforce: "pre",
    transform(code, id) {
      if (!/katex(\.min)?\.css$/.test(id)) return null;
      return code
        .replace(/@font-face\s*\{[^}]*font-family:\s*KaTeX_Main;[^}]*\}/g, "")
        .replace(/,\s*url\([^)]*\.woff\)\s*format\("woff"\)/g, "")
        .replace(/,\s*url\([^)]*\.ttf\)\s*format\("truetype"\)/g, "");
    },
  };
}

/** In the dev server, public/elements.html's `./bspline-elements.js` is the elements' source. */
function elementsInDev(): Plugin {
  return {
    name: "elements-in-dev",
    configureServer(server) {
      server.middlewares.use((req, _res, next) => {
        if (req.url !== undefined && /\/bspline-elements\.js(\?|$)/.test(req.url)) req.url = "/src/elements/index.ts";
        next();
      });
    },
  };
}

/**
 * The library build (npm run build:lib), one file per entry: `bspline-elements.js` (the figure
 * elements, src/elements; every module they need inside, KaTeX none) and `kernel.js` (src/kernel).
 * Each is a build of its own, so neither shares a chunk with the other.
 */
function libConfig(mode: "lib-elements" | "lib-kernel") {
  const elements = mode === "lib-elements";
  // The deck's fonts stay out: an element sets its text in the host page's font.
  const noFonts: Plugin = {
    name: "no-fonts",
    enforce: "pre",
    transform: (code, id) => (/\/src\/styles\/.*\.css/.test(id) ? code.replace(/@font-face\s*\{[^}]*\}/g, "") : null),
  };
  return {
    base: "./",
    plugins: [noFonts],
    publicDir: false as const,
    build: {
      outDir: "dist-lib",
      emptyOutDir: false,
      copyPublicDir: false,
      minify: true,
      lib: {
        entry: elements ? "src/elements/index.ts" : "src/kernel/index.ts",
        formats: ["es" as const],
        fileName: () => (elements ? "bspline-elements.js" : "kernel.js"),
      },
      rolldownOptions: { output: { codeSplitting: false } },
    },
  };
}

/** The title slide's title and words, found by slideCatalog, written into the page by firstPaint. */
const first: TitlePage = { title: "", words: null, slides: 0 };

export default defineConfig(({ mode }) =>
  mode === "lib-elements" || mode === "lib-kernel"
    ? libConfig(mode)
    : {
        // Relative base: the built folder works from any sub-path of a web server.
        base: "./",
        plugins: [
          elementsInDev(),
          slideCatalog(first),
          firstPaint(first, { inline: mode === "single" }),
          katexWoff2Only(),
          ...(mode === "single" ? [viteSingleFile({ removeViteModuleLoader: true })] : []),
        ],
        build: {
          ...(mode === "single"
            ? { outDir: "dist-single", assetsInlineLimit: Number.MAX_SAFE_INTEGER, cssCodeSplit: false }
            : // Every font a file, none a data: URL, so that a strict Content-Security-Policy holds (README).
              { outDir: "dist", assetsInlineLimit: 0 }),
          // The kernel and the lecture's data are pure: a module of theirs that no slide in a chunk uses
          // stays out of that chunk (the slides import them through index.ts files).
          rolldownOptions: {
            treeshake: { moduleSideEffects: (id: string) => !/\/src\/(kernel|lecture)\//.test(id) },
            // The catalog runs the slides in Node (a few seconds): no warning that a plugin took long.
            checks: { bundlerTimings: false },
          },
        },
        test: {
          include: ["tests/**/*.test.ts"],
          reporters: ["default", "./tests/summary-reporter.ts"],
          globalSetup: ["./tests/browser/setup.ts"],
          // Browser tests share one Chromium and the machine's two cores.
          hookTimeout: 120_000,
          testTimeout: 60_000,
        },
      },
);
