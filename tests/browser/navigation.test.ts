import { describe, expect, it } from "vitest";
import { WRITE_BURST, WRITE_RATE } from "../../src/deck/history.js";
import { deckShape, deckUrl, onScreen, settledAddress, SHOTS, SLIDE, useBrowser, visibleMarkup } from "./harness.js";

const KV = SLIDE["Knot Vector"];

const { open } = useBrowser();

describe("the deck in a real browser, served from a sub-path", () => {
  it("has the slides in the lecture's order, where the other tests expect them", async () => {
    const { page } = await open(deckUrl("index.html"));
    const titles = (await deckShape(page)).map((s) => s.title);
    for (const [title, n] of Object.entries(SLIDE)) expect(titles[n - 1]).toBe(title);
    await page.context().close();
  });

  it("reaches every slide and step with the keyboard alone, in order, with no console error", async () => {
    const { page, errors } = await open(deckUrl("index.html"));
    const shape = await deckShape(page);
    expect(shape.length).toBeGreaterThanOrEqual(3);
    const seen: string[] = [];
    for (const [i, slide] of shape.entries()) {
      for (let step = 0; step <= slide.steps; step++) {
        const now = await onScreen(page);
        expect(now).toEqual({ title: slide.title, slide: i + 1, step });
        // The address follows: checked as each slide opens (every step would ask for more writes
        // than the deck makes in a few seconds, at a rate Safari allows, and wait for them).
        if (step === 0) await expect.poll(() => page.url()).toMatch(new RegExp(`#/${i + 1}$`));
        seen.push(`${now.slide}/${now.step}`);
        await page.keyboard.press(step % 2 === 0 ? "ArrowRight" : "Space");
      }
    }
    // Past the end nothing changes; going back with Left walks the same way in reverse.
    const end = { slide: shape.length, step: shape[shape.length - 1]!.steps };
    expect(await onScreen(page)).toMatchObject(end);
    await expect.poll(() => page.url()).toMatch(new RegExp(`#/${end.slide}${end.step > 0 ? `/${end.step}` : ""}$`));
    for (let k = seen.length - 1; k > 0; k--) {
      await page.keyboard.press(k % 2 === 0 ? "ArrowLeft" : "PageUp");
      const now = await onScreen(page);
      expect(`${now.slide}/${now.step}`).toBe(seen[k - 1]);
    }
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("shows nothing of the next slide while it is drawn unseen before it is shown (not a knot's defect)", async () => {
    const fd = SLIDE["Free Dimensions"];
    const { page } = await open(deckUrl(`index.html#/${fd - 1}`));
    // The next slide is built and drawn in idle time; then it is laid out unseen for a frame, as here.
    const next = page.locator(`#slide-${fd}`);
    await next.waitFor({ state: "attached" });
    await expect.poll(() => next.locator("text.knot-defect").count()).toBeGreaterThan(0);
    const seen = await next.evaluate((section) => {
      section.dataset.prerender = "";
      const shown = [...section.querySelectorAll("*")].filter((el) => getComputedStyle(el).visibility === "visible");
      delete section.dataset.prerender;
      return shown.map((el) => `${el.tagName.toLowerCase()}.${el.getAttribute("class") ?? ""}`);
    });
    expect(seen).toEqual([]);
    await page.context().close();
  });

  it("opens every slide and step from a deep link exactly as stepping there shows it", async () => {
    const stepping = await open(deckUrl("index.html#/1"));
    const shape = await deckShape(stepping.page);
    const linked = await open(deckUrl("index.html#/1"));
    for (const [i, slide] of shape.entries()) {
      for (let step = 0; step <= slide.steps; step++) {
        await linked.page.goto(deckUrl(`index.html#/${i + 1}/${step}`));
        await linked.page.reload();
        await linked.page.waitForSelector("[data-ready=true]", { state: "attached" });
        expect(await onScreen(linked.page)).toEqual({ title: slide.title, slide: i + 1, step });
        expect(await visibleMarkup(linked.page)).toBe(await visibleMarkup(stepping.page));
        await linked.page.screenshot({ path: `${SHOTS}/slide-${i + 1}-step-${step}.png` });
        await stepping.page.keyboard.press("ArrowRight");
      }
    }
    expect(stepping.errors).toEqual([]);
    expect(linked.errors).toEqual([]);
    await stepping.page.context().close();
    await linked.page.context().close();
  });

  it("opens an edited state from its link as it was left: An Issue after a drag at its last step", async () => {
    const { page } = await open(deckUrl("index.html#/2/4"));
    // Positions to the pixel: a link keeps coordinates to 3 decimals.
    const at = (cs: Element[]) =>
      cs.map((c) => `${Math.round(Number(c.getAttribute("cx")))},${Math.round(Number(c.getAttribute("cy")))}`);
    const handles = () => page.locator("section.slide:not([hidden]) circle.handle").evaluateAll(at);
    const curve = () => page.locator("section.slide:not([hidden]) path.curve").first().getAttribute("d");
    const box = (await page.locator("section.slide:not([hidden]) circle.handle").nth(2).boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + 20, box.y - 60, { steps: 3 });
    await page.mouse.up();
    await expect.poll(() => page.url()).toMatch(/\?p=.*&moved=1$/);
    // The address is written after the paint: the last move's, once it stops changing.
    const link = await settledAddress(page);
    const [before, path] = [await handles(), await curve()];
    // Away and back, and from the link in a fresh page: the same points and curve.
    await page.locator("section.slide:not([hidden]) h2").focus();
    await page.keyboard.press("ArrowLeft");
    await page.keyboard.press("ArrowRight");
    expect(await handles()).toEqual(before);
    const fresh = await open(link);
    expect(await fresh.page.locator("section.slide:not([hidden]) circle.handle").evaluateAll(at)).toEqual(before);
    const fix = (d: string | null) => (d ?? "").replace(/-?\d+\.\d+/g, (m) => String(Math.round(Number(m))));
    expect(fix(await fresh.page.locator("section.slide:not([hidden]) path.curve").first().getAttribute("d"))).toBe(
      fix(path),
    );
    await page.context().close();
    await fresh.page.context().close();
  });

  it("resets a slide's edits when a link without them is followed, and keeps the linked step", async () => {
    const { page } = await open(deckUrl(`index.html#/${KV}/2?knots=0,0,0,1,1,1&degree=3`));
    const label = () =>
      page.locator("section.slide:not([hidden]) .column-figure svg.figure").getAttribute("aria-label");
    expect(await label()).toMatch(/\[0, 0, 0, 1, 1, 1\]/);
    await page.evaluate((kv) => (location.hash = `#/${kv}/3`), KV);
    await expect.poll(label).toMatch(/\[0, 0, 0, 2, 4, 4, 4\]/);
    expect(await onScreen(page)).toMatchObject({ slide: KV, step: 3 });
    await expect.poll(() => page.url()).toMatch(new RegExp(`#/${KV}/3$`));
    await page.context().close();
  });

  it("ends tweened steps in the same state as jumps, on every animated slide (with motion on)", async () => {
    const moving = await open(deckUrl("index.html#/1"), { motion: true });
    const jumped = await open(deckUrl("index.html#/1"));
    for (const [i, slide] of (await deckShape(moving.page)).entries()) {
      if (slide.steps === 0) continue;
      await moving.page.goto(deckUrl(`index.html#/${i + 1}/0`));
      await moving.page.reload();
      await moving.page.waitForSelector("[data-ready=true]", { state: "attached" });
      // Steps pressed faster than they tween: each tween is cut short by the next, and still ends right.
      for (let k = 0; k < slide.steps; k++) await moving.page.keyboard.press("ArrowRight");
      await jumped.page.goto(deckUrl(`index.html#/${i + 1}/${slide.steps}`));
      await jumped.page.reload();
      await jumped.page.waitForSelector("[data-ready=true]", { state: "attached" });
      expect(await onScreen(moving.page)).toEqual(await onScreen(jumped.page));
      expect(await visibleMarkup(moving.page), slide.title).toBe(await visibleMarkup(jumped.page));
    }
    expect(moving.errors).toEqual([]);
  });

  it("shows only the current slide: the others are hidden from sight, focus and screen readers", async () => {
    const { page } = await open(deckUrl("index.html#/2/1"));
    await page.keyboard.press("ArrowLeft");
    await page.keyboard.press("ArrowLeft");
    expect(await page.locator("section.slide:not([hidden])").count()).toBe(1);
    expect(await page.locator("section.slide[hidden]").count()).toBeGreaterThanOrEqual(1);
    expect(await page.locator("section.slide:not([hidden]) h2").innerText()).toBe("B-Splines");
    await page.context().close();
  });

  it("steps replace the history entry, slides add one: Back and Forward land where they should", async () => {
    const { page } = await open(deckUrl("index.html#/2"));
    const length = await page.evaluate(() => history.length);
    await page.keyboard.press("ArrowRight");
    await page.keyboard.press("ArrowRight");
    expect(await page.evaluate(() => history.length)).toBe(length);
    await page.keyboard.press("End");
    await expect.poll(() => page.evaluate(() => history.length)).toBe(length + 1);
    const last = (await onScreen(page)).slide;
    expect(last).toBe((await deckShape(page)).length);
    await page.goBack();
    await expect.poll(() => onScreen(page)).toMatchObject({ slide: 2, step: 2 });
    await page.goForward();
    await expect.poll(() => onScreen(page)).toMatchObject({ slide: last, step: 0 });
    await page.context().close();
  });

  it("keeps the address up with a held-down → at the rate browsers allow, and with one Safari refuses", async () => {
    const { page, errors } = await open(deckUrl("index.html#/2"));
    // Every write of the address, timed; and, once armed, the next one refused as Safari refuses
    // more than 100 in 10 seconds (a SecurityError).
    await page.addInitScript(() => {
      const w = window as unknown as { writes: number[]; refuseNext: boolean };
      w.writes = [];
      w.refuseNext = false;
      for (const name of ["pushState", "replaceState"] as const) {
        const write = history[name].bind(history);
        history[name] = (...args: Parameters<History["pushState"]>) => {
          if (w.refuseNext) {
            w.refuseNext = false;
            throw new DOMException(
              `Attempt to use history.${name}() more than 100 times per 10 seconds`,
              "SecurityError",
            );
          }
          w.writes.push(performance.now());
          write(...args);
        };
      }
    });
    await page.reload();
    await page.waitForSelector("[data-ready=true]", { state: "attached" });
    // A key held down: 120 presses, each after the frame that showed the last (and so each one a
    // write of its own, were there no ration), through a third of the deck.
    const started = await page.evaluate(() => performance.now());
    for (let i = 0; i < 120; i++) {
      await page.keyboard.press("ArrowRight");
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0))));
    }
    const there = await onScreen(page);
    const address = new URL(await settledAddress(page)).hash;
    expect(address).toBe(there.step === 0 ? `#/${there.slide}` : `#/${there.slide}/${there.step}`);
    const writes = await page.evaluate(() => (window as unknown as { writes: number[] }).writes);
    const took = (writes.at(-1)! - started) / 1000;
    // Under 10 seconds: the first 40 at once, then 5 a second, under Safari's 100 in 10 s.
    expect(took).toBeLessThan(10);
    expect(WRITE_BURST + 10 * WRITE_RATE).toBeLessThan(100);
    expect(writes.length).toBeGreaterThan(WRITE_BURST);
    expect(writes.length).toBeLessThanOrEqual(WRITE_BURST + Math.ceil(WRITE_RATE * took) + 1);
    // One write refused: no error, and the address is right a second later.
    await page.evaluate(() => ((window as unknown as { refuseNext: boolean }).refuseNext = true));
    await page.keyboard.press("ArrowRight");
    const next = await onScreen(page);
    await expect
      .poll(() => new URL(page.url()).hash, { timeout: 5000 })
      .toBe(next.step === 0 ? `#/${next.slide}` : `#/${next.slide}/${next.step}`);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it("says what is wrong with a malformed link and keeps the slide that was on screen", async () => {
    const { page } = await open(deckUrl("index.html#/2/1"));
    await page.evaluate(() => (location.hash = "#/99"));
    await expect
      .poll(() => page.locator(".toast").innerText())
      .toMatch(/There is no slide 99: the deck has slides 1 to \d+\. Showing slide 2 instead\./);
    expect(await onScreen(page)).toMatchObject({ slide: 2, step: 1 });
    await expect.poll(() => page.url()).toMatch(/#\/2\/1$/);
    await page.evaluate(() => (location.hash = "#/2/77"));
    await expect
      .poll(() => page.locator(".toast").innerText())
      .toMatch(/Slide 2 has steps 0 to 4; there is no step 77/);
    await page.evaluate(() => (location.hash = "#hello"));
    await expect.poll(() => page.locator(".toast").innerText()).toMatch(/not one this deck understands/);
    expect(await onScreen(page)).toMatchObject({ slide: 2, step: 1 });
    await page.context().close();
    const fresh = await open(deckUrl("index.html#/zero"));
    expect(await onScreen(fresh.page)).toMatchObject({ slide: 1, step: 0 });
    expect(await fresh.page.locator(".toast").innerText()).toMatch(/not one this deck understands/);
    await fresh.page.context().close();
  });

  it("opens the contents with O or Esc, filters as one types, and goes with Enter", async () => {
    const { page } = await open(deckUrl("index.html"));
    // The contents are the overview: a grid of tiles, each a thumbnail and the slide's title.
    const titles = () => page.locator(".contents-list > li:not([hidden]) > button").allInnerTexts();
    await page.keyboard.press("o");
    await expect.poll(() => page.locator(".contents-dialog").getAttribute("open")).not.toBeNull();
    await page.keyboard.type("knot");
    expect(await titles()).toEqual([
      "Knot Vector",
      "The Knot Insertion",
      "Exercise: Knot Insertion",
      "Basis Functions: any knot vector",
    ]);
    await page.keyboard.type(" v");
    expect(await titles()).toEqual(["Knot Vector", "Basis Functions: any knot vector"]);
    await page.keyboard.press("Enter");
    expect(await onScreen(page)).toMatchObject({ title: "Knot Vector", step: 0 });
    await page.keyboard.press("Escape");
    await expect.poll(() => page.locator(".contents-dialog").getAttribute("open")).not.toBeNull();
    await page.locator(".contents-list > li > button", { hasText: "An Issue" }).click();
    expect(await onScreen(page)).toMatchObject({ title: "An Issue" });
    await page.context().close();
  });

  it("goes to a slide by number with G, and back to the slide seen before with Go Back", async () => {
    const { page } = await open(deckUrl(`index.html#/${KV}`));
    await page.keyboard.press("g");
    await page.keyboard.type("99");
    await page.keyboard.press("Enter");
    expect(await page.locator(".goto-message").innerText()).toMatch(
      /There is no slide "99": type a number from 1 to \d+/,
    );
    await page.locator("#goto-number").fill("1");
    await page.keyboard.press("Enter");
    expect(await onScreen(page)).toMatchObject({ slide: 1 });
    await page.locator(".nav-back").click();
    expect(await onScreen(page)).toMatchObject({ slide: KV });
    await page.keyboard.press("Home");
    await page.keyboard.press("ArrowRight");
    await page.locator(".nav-back").click();
    expect(await onScreen(page)).toMatchObject({ slide: 1 });
    await page.context().close();
  });

  it("shows a help card with the keys on ?", async () => {
    const { page } = await open(deckUrl("index.html"));
    await page.keyboard.press("Shift+Slash");
    await expect.poll(() => page.locator(".help-dialog").getAttribute("open")).not.toBeNull();
    expect(await page.locator(".help-dialog").innerText()).toMatch(/full screen/);
    await page.keyboard.press("Escape");
    await expect.poll(() => page.locator(".help-dialog").getAttribute("open")).toBeNull();
    await page.context().close();
  });

  it("swipes between slides on a touch screen, but not while dragging a point", async () => {
    const { page } = await open(deckUrl(`index.html#/${KV}`), {
      hasTouch: true,
      isMobile: true,
      viewport: { width: 844, height: 390 },
    });
    const swipe = async (fromX: number, toX: number, y: number) => {
      await page.evaluate(
        ([a, b, yy]) => {
          const target = document.elementFromPoint(a!, yy!) ?? document.body;
          const touch = (x: number) => new Touch({ identifier: 1, target, clientX: x, clientY: yy! });
          target.dispatchEvent(
            new TouchEvent("touchstart", { touches: [touch(a!)], changedTouches: [touch(a!)], bubbles: true }),
          );
          target.dispatchEvent(new TouchEvent("touchend", { touches: [], changedTouches: [touch(b!)], bubbles: true }));
        },
        [fromX, toX, y],
      );
    };
    await swipe(100, 500, 370);
    expect(await onScreen(page)).toMatchObject({ slide: KV - 1, step: 3 });
    await swipe(500, 100, 370);
    expect(await onScreen(page)).toMatchObject({ slide: KV, step: 0 });
    await page.context().close();
  });

  it("fits the 16:9 stage to a projector and turns it upright on a phone held upright", async () => {
    const projector = await open(deckUrl(`index.html#/${KV}/4`), { viewport: { width: 1280, height: 720 } });
    const box = await projector.page.locator(".stage").boundingBox();
    expect(box!.width / box!.height).toBeCloseTo(16 / 9, 2);
    await projector.page.screenshot({ path: `${SHOTS}/projector-1280x720.png` });
    const phone = await open(deckUrl("index.html#/2/4"), {
      viewport: { width: 390, height: 844 },
      isMobile: true,
      hasTouch: true,
    });
    expect(await phone.page.locator(".deck").getAttribute("class")).toMatch(/portrait/);
    // Upright, the stage is the screen's width and the height under the bar: phone-sized type, no letterbox.
    const p = await phone.page.locator(".stage").boundingBox();
    const bar = await phone.page.locator(".bar").boundingBox();
    expect(p!.width).toBeCloseTo(390, 0);
    expect(p!.y).toBeCloseTo(bar!.y + bar!.height, 0);
    expect(p!.height).toBeCloseTo(844 - bar!.height, 0);
    await phone.page.screenshot({ path: `${SHOTS}/phone-390x844.png` });
    await projector.page.context().close();
    await phone.page.context().close();
  });
});

describe("playing the steps", () => {
  it("plays a slide's steps like a film at the chosen speed, and pauses", async () => {
    const { page } = await open(deckUrl(`index.html#/${KV}`), { motion: true });
    await page.locator("section.slide:not([hidden]) .step-speed").selectOption("2");
    await page.locator("section.slide:not([hidden]) .step-play").click();
    expect(await page.locator("section.slide:not([hidden]) .step-play").getAttribute("aria-pressed")).toBe("true");
    await expect.poll(async () => (await onScreen(page)).step, { timeout: 8000 }).toBe(4);
    await expect
      .poll(() => page.locator("section.slide:not([hidden]) .step-play").getAttribute("aria-pressed"))
      .toBe("false");
    await page.locator("section.slide:not([hidden]) .step-scrubber").fill("1");
    expect(await onScreen(page)).toMatchObject({ slide: KV, step: 1 });
    expect(await page.locator("section.slide:not([hidden]) .step-name").innerText()).toBe(
      "Step 1 of 4: No entry more than D times",
    );
    await page.context().close();
  });

  it("goes full screen with F, and leaves it with F again", async () => {
    const { page } = await open(deckUrl("index.html#/2"));
    await page.keyboard.press("f");
    await expect.poll(() => page.evaluate(() => document.fullscreenElement?.className ?? null)).toMatch(/deck/);
    await page.keyboard.press("f");
    await expect.poll(() => page.evaluate(() => document.fullscreenElement)).toBeNull();
    await page.context().close();
  });
});
