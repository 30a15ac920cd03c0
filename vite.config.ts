import { defineConfig } from "vitest/config";

export default defineConfig({
  // Relative base: the built folder works from any sub-path of a web server.
  base: "./",
  test: {
    include: ["tests/**/*.test.ts"],
    reporters: ["default", "./tests/summary-reporter.ts"],
  },
});
