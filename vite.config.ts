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

export default defineConfig(({ mode }) => ({
  // Relative base: the built folder works from any sub-path of a web server.
  base: "./",
  plugins: [katexWoff2Only(), ...(mode === "single" ? [viteSingleFile({ removeViteModuleLoader: true })] : [])],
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
}));
