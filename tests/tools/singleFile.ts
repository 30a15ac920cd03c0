/**
 * The single-file deck the tools look at, built into OUT_DIR/single as the tests build theirs
 * (strict about TeX: a formula KaTeX cannot read throws). Returns the path of its index.html.
 */
import { resolve } from "node:path";
import { build } from "vite";

export async function buildSingleFile(out: string): Promise<string> {
  const root = resolve(import.meta.dirname, "../..");
  await build({
    root,
    logLevel: "warn",
    configFile: resolve(root, "vite.config.ts"),
    mode: "single",
    define: { "import.meta.env.VITE_TEX_STRICT": JSON.stringify("1") },
    build: { outDir: resolve(out, "single"), emptyOutDir: true },
  });
  return resolve(out, "single/index.html");
}
