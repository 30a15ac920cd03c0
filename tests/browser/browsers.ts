/**
 * Which browser the tests run in, as pure choices (unit-tested in tests/tooling/browsers.test.ts).
 * setup.ts tries the candidates in order and keeps the first one that starts.
 */

/** The installed browsers playwright-core finds by itself, on macOS, Windows and Linux. */
export const CHANNELS = ["chrome", "msedge", "chromium"] as const;
export type Channel = (typeof CHANNELS)[number];

export type Candidate = { kind: "path"; path: string } | { kind: "sparticuz" } | { kind: "channel"; channel: Channel };

/**
 * The browsers to try, in order: CHROMIUM_PATH alone if it is set (a browser asked for by name is
 * never swapped for another); else the Chromium of @sparticuz/chromium where it runs (Linux x64),
 * then an installed Chrome, Edge or Chromium.
 */
export function browserCandidates(
  env: Readonly<Record<string, string | undefined>>,
  platform: string,
  arch: string,
): Candidate[] {
  const path = env.CHROMIUM_PATH?.trim();
  if (path) return [{ kind: "path", path }];
  const bundled: Candidate[] = platform === "linux" && arch === "x64" ? [{ kind: "sparticuz" }] : [];
  return [...bundled, ...CHANNELS.map((channel): Candidate => ({ kind: "channel", channel }))];
}

const CHANNEL_NAMES: Record<Channel, string> = {
  chrome: "the installed Google Chrome",
  msedge: "the installed Microsoft Edge",
  chromium: "the Chromium installed for Playwright",
};

/** A candidate in words, for the line that says which browser the tests use. */
export function describeCandidate(candidate: Candidate): string {
  switch (candidate.kind) {
    case "path":
      return `the browser at CHROMIUM_PATH (${candidate.path})`;
    case "sparticuz":
      return "the Chromium of the npm package @sparticuz/chromium";
    case "channel":
      return `${CHANNEL_NAMES[candidate.channel]} (channel "${candidate.channel}")`;
  }
}

/** The first line of an error, shortened: launch errors carry pages of browser log. */
function firstLine(error: string): string {
  const line = (error.split("\n").find((l) => l.trim() !== "") ?? error).trim();
  return line.length > 200 ? `${line.slice(0, 199)}…` : line;
}

/** The one message for "no browser started": what was tried, and how to set CHROMIUM_PATH. */
export function noBrowserMessage(tried: readonly { candidate: Candidate; error: string }[]): string {
  const asked = tried.length === 1 && tried[0]!.candidate.kind === "path";
  return [
    asked
      ? "The browser tests found no browser: CHROMIUM_PATH is set, but that browser did not start."
      : "The browser tests found no browser. Tried, in order:",
    ...tried.map(({ candidate, error }) => `  - ${describeCandidate(candidate)}: ${firstLine(error)}`),
    "Install Google Chrome, Chromium or Microsoft Edge, or set CHROMIUM_PATH to the executable of one, e.g.",
    '  macOS:    CHROMIUM_PATH="/Applications/Google Chrome.app/Contents/MacOS/Google Chrome" npm test',
    '  Windows:  $env:CHROMIUM_PATH = "C:\\Program Files\\Google\\Chrome\\Application\\chrome.exe"; npm test',
    '            (in cmd.exe: set "CHROMIUM_PATH=C:\\...\\chrome.exe" && npm test)',
    "  Linux:    CHROMIUM_PATH=/usr/bin/chromium npm test",
  ].join("\n");
}

/**
 * The Firefox to run the browser tests in instead of Chromium, or null: FIREFOX_PATH=/usr/bin/firefox
 * npm test. Playwright drives an installed Firefox through WebDriver BiDi, a web standard, so no
 * browser of its own is downloaded. A test that asks Chromium itself (its DevTools protocol) skips.
 */
export function firefoxPath(env: Readonly<Record<string, string | undefined>>): string | null {
  const path = env.FIREFOX_PATH?.trim();
  return path ? path : null;
}
