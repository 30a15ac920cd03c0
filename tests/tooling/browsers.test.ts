import { describe, expect, it } from "vitest";
import { browserCandidates, describeCandidate, firefoxPath, noBrowserMessage } from "../browser/browsers.js";

const channels = [
  { kind: "channel", channel: "chrome" },
  { kind: "channel", channel: "msedge" },
  { kind: "channel", channel: "chromium" },
];

describe("the browser the tests use", () => {
  it("is CHROMIUM_PATH alone when it is set, on every platform", () => {
    for (const [platform, arch] of [
      ["linux", "x64"],
      ["darwin", "arm64"],
      ["win32", "x64"],
    ] as const) {
      expect(browserCandidates({ CHROMIUM_PATH: "/opt/x/chrome" }, platform, arch)).toEqual([
        { kind: "path", path: "/opt/x/chrome" },
      ]);
    }
  });

  it("starts with the bundled Chromium on Linux x64 only, then the installed browsers", () => {
    expect(browserCandidates({}, "linux", "x64")).toEqual([{ kind: "sparticuz" }, ...channels]);
    expect(browserCandidates({ CHROMIUM_PATH: "  " }, "linux", "x64")).toEqual([{ kind: "sparticuz" }, ...channels]);
    expect(browserCandidates({}, "linux", "arm64")).toEqual(channels);
    expect(browserCandidates({}, "darwin", "arm64")).toEqual(channels);
    expect(browserCandidates({}, "darwin", "x64")).toEqual(channels);
    expect(browserCandidates({}, "win32", "x64")).toEqual(channels);
  });

  it("says in one message what was tried and how to set CHROMIUM_PATH on each system", () => {
    const tried = browserCandidates({}, "darwin", "arm64").map((candidate) => ({
      candidate,
      error: `browserType.launchServer: not found\n=========================== logs ===========================\n...`,
    }));
    const message = noBrowserMessage(tried);
    for (const c of tried) expect(message).toContain(describeCandidate(c.candidate));
    for (const system of ["macOS", "Windows", "Linux"])
      expect(message).toMatch(new RegExp(`${system}:.*CHROMIUM_PATH`));
    expect(message).not.toContain("logs");
    const asked = noBrowserMessage([{ candidate: { kind: "path", path: "/x/chrome" }, error: "spawn ENOENT" }]);
    expect(asked).toContain("CHROMIUM_PATH is set");
    expect(asked).toContain("/x/chrome");
  });
});

describe("Firefox instead of Chromium", () => {
  it("is asked for by FIREFOX_PATH alone, and a blank one asks for nothing", () => {
    expect(firefoxPath({ FIREFOX_PATH: "/usr/bin/firefox" })).toBe("/usr/bin/firefox");
    expect(firefoxPath({ FIREFOX_PATH: " /opt/firefox/firefox " })).toBe("/opt/firefox/firefox");
    expect(firefoxPath({ FIREFOX_PATH: "  " })).toBeNull();
    expect(firefoxPath({ CHROMIUM_PATH: "/usr/bin/chromium" })).toBeNull();
  });
});
