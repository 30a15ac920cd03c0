/// <reference types="vite/client" />

interface ImportMetaEnv {
  /** "1" in the test build (tests/browser/setup.ts): KaTeX throws on a TeX error. */
  readonly VITE_TEX_STRICT?: string;
}
