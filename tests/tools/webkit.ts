/**
 * The deck in WebKit, the engine of Safari, by hand: WebKitGTK's MiniBrowser driven through its
 * WebDriver (W3C WebDriver, no Playwright), under a virtual display on Linux:
 *   xvfb-run -a npx tsx tests/tools/webkit.ts OUT_DIR [--phone]
 * (Debian: apt-get install webkit2gtk-driver xvfb). It builds the single-file deck into OUT_DIR,
 * saves a screenshot of the first, a middle and the last step of every slide (OUT_DIR/<slide>-<step>.png,
 * at 1280x720 or, with --phone, as narrow as the window goes), steps through the whole deck with
 * the → key, drags a point on every slide that has one, and prints what went wrong: a step the key
 * skipped, a drag that moved nothing, a script error. It exits with 1 if anything did.
 */
import { spawn } from "node:child_process";
import { mkdirSync, readdirSync, writeFileSync } from "node:fs";
import { resolve } from "node:path";
import { buildSingleFile } from "./singleFile.js";

const [out, ...rest] = process.argv.slice(2);
if (out === undefined) throw new Error("usage: webkit.ts OUT_DIR [--phone]");
const phone = rest.includes("--phone");
const single = await buildSingleFile(out);
mkdirSync(out, { recursive: true });

const lib = "/usr/lib/x86_64-linux-gnu";
const gtk = readdirSync(lib).find((d) => /^webkit2gtk-4\.\d$/.test(d));
if (gtk === undefined) throw new Error("No WebKitGTK here: apt-get install webkit2gtk-driver xvfb");
const port = 4400 + Math.floor(Math.random() * 500);
const driver = spawn("WebKitWebDriver", [`--port=${port}`], { stdio: "ignore" });
const origin = `http://127.0.0.1:${port}`;

type Json = null | boolean | number | string | Json[] | { [k: string]: Json };
async function call(method: string, path: string, body?: Json): Promise<Json> {
  const init: RequestInit = { method, headers: { "content-type": "application/json" } };
  if (body !== undefined) init.body = JSON.stringify(body);
  const answer = (await (await fetch(origin + path, init)).json()) as { value: Json };
  const value = answer.value as { error?: string; message?: string } | null;
  if (value !== null && typeof value === "object" && "error" in value) {
    throw new Error(`${value.error}: ${value.message}`);
  }
  return answer.value;
}

/** The driver answers once it is up. */
for (let i = 0; ; i++) {
  try {
    await call("GET", "/status");
    break;
  } catch (e) {
    if (i > 50) throw e;
    await new Promise((r) => setTimeout(r, 100));
  }
}
const session = (await call("POST", "/session", {
  capabilities: {
    alwaysMatch: { "webkitgtk:browserOptions": { binary: `${lib}/${gtk}/MiniBrowser`, args: ["--automation"] } },
  },
})) as { sessionId: string; capabilities: { browserVersion: string } };
const s = (path: string) => `/session/${session.sessionId}${path}`;
/** Runs `body` (an async function's body) in the page and returns what it returns. */
const run = (body: string, args: Json[] = []) =>
  call("POST", s("/execute/async"), {
    script:
      `const done = arguments[arguments.length - 1];` +
      `(async (...args) => { ${body} })(...[...arguments].slice(0, -1)).then(done, (e) => done("ERR " + e));`,
    args,
  });
/** Goes to slide/step through the address and waits until the deck is there and still. */
const show = (slide: number, step: number) =>
  run(
    `location.hash = "#/" + args[0] + "/" + args[1];
     for (let i = 0; i < 200; i++) {
       const d = document.querySelector(".deck");
       if (d?.dataset.ready === "true" && d.dataset.slide === String(args[0]) && d.dataset.step === String(args[1]) &&
           document.documentElement.dataset.animating !== "true") break;
       await new Promise((r) => setTimeout(r, 25));
     }
     await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));`,
    [slide, step],
  );
/** Where the deck is, once what a key did is painted. */
const where = async () =>
  (await run(`await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const d = document.querySelector(".deck"); return d.dataset.slide + "/" + d.dataset.step;`)) as string;

/**
 * A draggable point of the slide on screen: the second that is not held in place (the first is
 * often an end), or the first if there is only one.
 */
const POINT = `(() => {
  const all = [...document.querySelectorAll("section.slide:not([hidden]) circle[data-drag][aria-label]:not(.fixed)")];
  return all[1] ?? all[0] ?? null;
})()`;

const problems: string[] = [];
try {
  await call("POST", s("/window/rect"), phone ? { width: 390, height: 844 } : { width: 1280, height: 720 });
  await call("POST", s("/url"), { url: `file://${single}#/1/0` });
  // Script errors from now on, kept in the page.
  await run(`window.__errors = [];
    addEventListener("error", (e) => __errors.push(e.message + " (" + e.filename + ":" + e.lineno + ")"));
    addEventListener("unhandledrejection", (e) => __errors.push(String(e.reason)));
    const error = console.error; console.error = (...a) => { __errors.push(a.join(" ")); error(...a); };`);
  await show(1, 0);
  const shape = JSON.parse(
    (await run(`const total = Number(document.documentElement.dataset.slides); const steps = [];
      for (let s = 1; s <= total; s++) {
        location.hash = "#/" + s + "/0";
        for (let i = 0; i < 200 && document.querySelector(".deck").dataset.slide !== String(s); i++) {
          await new Promise((r) => setTimeout(r, 25));
        }
        const r = document.querySelector("section.slide:not([hidden]) .step-scrubber");
        steps.push(r ? Number(r.max) : 0);
      }
      return JSON.stringify({ steps, size: [innerWidth, innerHeight], ua: navigator.userAgent });`)) as string,
  ) as { steps: number[]; size: [number, number]; ua: string };
  console.log(`WebKitGTK ${session.capabilities.browserVersion}, window ${shape.size.join("x")}: ${shape.ua}`);

  // Every slide: screenshots, and a drag where there is a point to drag.
  for (const [i, last] of shape.steps.entries()) {
    for (const step of [...new Set([0, Math.ceil(last / 2), last])]) {
      await show(i + 1, step);
      const png = (await call("GET", s("/screenshot"))) as string;
      writeFileSync(resolve(out, `${i + 1}-${step}${phone ? "-phone" : ""}.png`), Buffer.from(png, "base64"));
    }
    const handle = (await run(`const h = ${POINT};
      if (!h) return null;
      // On a phone the figure may be below the text: brought into view, as a reader scrolls to it.
      h.scrollIntoView({ block: "center" });
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      const b = h.getBoundingClientRect();
      const [x, y] = [Math.round(b.x + b.width / 2), Math.round(b.y + b.height / 2)];
      return JSON.stringify({ x, y, name: h.getAttribute("aria-label") });`)) as string | null;
    if (handle === null) continue;
    const { x, y, name } = JSON.parse(handle) as { x: number; y: number; name: string };
    // Towards the middle of the window, which stays inside it.
    const [sx, sy] = [x < shape.size[0] / 2 ? 1 : -1, y < shape.size[1] / 2 ? 1 : -1];
    const to = (dx: number, dy: number, duration: number) => ({
      type: "pointerMove",
      x: x + sx * dx,
      y: y + sy * dy,
      duration,
    });
    await call("POST", s("/actions"), {
      actions: [
        {
          type: "pointer",
          id: "mouse",
          parameters: { pointerType: "mouse" },
          actions: [
            to(0, 0, 0),
            { type: "pointerDown", button: 0 },
            to(10, 8, 50),
            to(30, 24, 100),
            { type: "pointerUp", button: 0 },
          ],
        },
      ],
    });
    await call("DELETE", s("/actions"));
    const after = await run(`await new Promise((r) => setTimeout(r, 100));
      return ${POINT}.getAttribute("aria-label");`);
    if (after === name) problems.push(`slide ${i + 1}: dragging "${name}" moved nothing`);
  }

  // The whole deck with the → key, from the title's first step: every step in order, then the end.
  await show(1, 0);
  await run(`document.querySelector("section.slide:not([hidden]) h2").focus();`);
  const expected = shape.steps.flatMap((last, i) => Array.from({ length: last + 1 }, (_, k) => `${i + 1}/${k}`));
  for (let n = 1; n < expected.length; n++) {
    await call("POST", s("/actions"), {
      actions: [
        {
          type: "key",
          id: "keys",
          actions: [
            { type: "keyDown", value: "\uE014" },
            { type: "keyUp", value: "\uE014" },
          ],
        },
      ],
    });
    const at = await where();
    if (at !== expected[n]) {
      problems.push(`→ from ${expected[n - 1]} went to ${at}, not ${expected[n]}`);
      break;
    }
  }
  for (const e of (await run(`return __errors;`)) as string[]) problems.push(`script error: ${e}`);
} finally {
  await call("DELETE", s("")).catch(() => undefined);
  driver.kill();
}
console.log(problems.length === 0 ? "Nothing went wrong." : problems.join("\n"));
process.exitCode = problems.length === 0 ? 0 : 1;
