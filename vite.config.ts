import { defineConfig, type Plugin } from "vitest/config";
import { viteSingleFile } from "vite-plugin-singlefile";

/**
 * KaTeX's stylesheet offers every font as woff2, woff and ttf; every browser the deck supports
 * reads woff2, so the others are dropped (the single-file build would inline all three).
 */
function katexWoff2Only(): Plugin {
  return {
    name: "katex-woff2-only",
    enforce: "pre",
    transform(code, id) {
      if (!/katex(\.min)?\.css$/.test(id)) return null;
      return code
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

export default defineConfig(({ mode }) =>
  mode === "lib-elements" || mode === "lib-kernel"
    ? libConfig(mode)
    : {
        // Relative base: the built folder works from any sub-path of a web server.
        base: "./",
        plugins: [
          elementsInDev(),
          katexWoff2Only(),
          ...(mode === "single" ? [viteSingleFile({ removeViteModuleLoader: true })] : []),
        ],
        build:
          mode === "single"
            ? { outDir: "dist-single", assetsInlineLimit: Number.MAX_SAFE_INTEGER, cssCodeSplit: false }
            : // Every font a file, none a data: URL, so that a strict Content-Security-Policy holds (README).
              { outDir: "dist", assetsInlineLimit: 0 },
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
