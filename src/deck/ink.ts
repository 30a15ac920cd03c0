/**
 * The pen and the laser pointer, drawn on an SVG layer above the slides, inside the stage: its
 * coordinates are stage pixels (1280x720, or the upright stage), so a drawing scales with the
 * stage, and the layer prints nothing (it is part of the deck's screen, not of the slides).
 *
 * L: the laser, a red dot ringed in white that follows the pointer over the slide and leaves no
 * trace. D: the pen, which draws in the colour chosen on its small palette. Either takes the
 * pointer (the slide's own controls are out of reach until it is put away); Esc or the same key
 * puts it away. C clears the drawing of the step on screen. Drawings are kept per step (key
 * "slide/step"): they go when the step changes and come back with it.
 *
 * Both are mirrored to the deck's other windows (the presenter's, the audience's) over the deck
 * channel: the laser's position, and the whole drawing of a step each time it changes.
 */
import { deckChannel, type DeckChannel, type DeckMessage, type Stroke } from "./sync.js";

export interface InkOptions {
  /** Mirror to and from the deck's other windows (not for an embedded deck). */
  mirror: boolean;
  /** Says something to screen readers. */
  announce(text: string): void;
}

export interface Ink {
  /** The step on screen is now `key` ("slide/step"): shows its drawing. */
  at(key: string): void;
  toggleLaser(): void;
  togglePen(): void;
  /** Clears the drawing of the step on screen. */
  clear(): void;
  /** The pen or the laser is on. */
  active(): boolean;
  /** Puts the pen or the laser away. */
  off(): void;
}

export const PEN_COLOURS: readonly { name: string; colour: string }[] = [
  { name: "Red", colour: "#d62828" },
  { name: "Blue", colour: "#1d4ed8" },
  { name: "Green", colour: "#047857" },
  { name: "Black", colour: "#111111" },
];

const SVG = "http://www.w3.org/2000/svg";
const PEN_WIDTH = 4;
/** Points closer than this (stage pixels) to the last one are skipped. */
const MIN_GAP = 1.5;

type Point = [number, number];
interface Drawing {
  colour: string;
  points: Point[];
  path: SVGPathElement;
}

export function createInk(stage: HTMLElement, viewport: HTMLElement, options: InkOptions): Ink {
  const layer = document.createElementNS(SVG, "svg");
  layer.classList.add("ink", "no-swipe");
  layer.setAttribute("aria-hidden", "true");
  const strokes = document.createElementNS(SVG, "g");
  strokes.classList.add("ink-strokes");
  const laser = document.createElementNS(SVG, "g");
  laser.classList.add("ink-laser");
  laser.setAttribute("display", "none");
  const glow = document.createElementNS(SVG, "circle");
  glow.setAttribute("r", "16");
  glow.setAttribute("fill", "rgb(255 0 0 / 0.22)");
  const dot = document.createElementNS(SVG, "circle");
  dot.setAttribute("r", "8");
  dot.setAttribute("fill", "#ff1a1a");
  dot.setAttribute("stroke", "#ffffff");
  dot.setAttribute("stroke-width", "3");
  const rim = document.createElementNS(SVG, "circle");
  rim.setAttribute("r", "10.5");
  rim.setAttribute("fill", "none");
  rim.setAttribute("stroke", "rgb(0 0 0 / 0.45)");
  rim.setAttribute("stroke-width", "1");
  laser.append(glow, dot, rim);
  layer.append(strokes, laser);
  stage.append(layer);

  const palette = document.createElement("div");
  palette.className = "ink-palette";
  palette.setAttribute("role", "toolbar");
  palette.setAttribute("aria-label", "Pen");
  palette.hidden = true;
  const swatches = PEN_COLOURS.map(({ name, colour }) => {
    const b = document.createElement("button");
    b.type = "button";
    b.className = "ink-colour";
    b.dataset.colour = colour;
    b.title = `${name} pen`;
    const swatch = document.createElement("span");
    swatch.className = "ink-swatch";
    swatch.setAttribute("aria-hidden", "true");
    swatch.style.background = colour;
    b.append(swatch, name);
    b.addEventListener("click", () => choose(colour));
    return b;
  });
  const clearButton = document.createElement("button");
  clearButton.type = "button";
  clearButton.textContent = "Clear (C)";
  clearButton.title = "Clear the drawing on this step";
  clearButton.addEventListener("click", () => ink.clear());
  const doneButton = document.createElement("button");
  doneButton.type = "button";
  doneButton.textContent = "Put away (D)";
  doneButton.title = "Put the pen away";
  doneButton.addEventListener("click", () => ink.off());
  palette.append(...swatches, clearButton, doneButton);
  viewport.append(palette);

  const drawings = new Map<string, Stroke[]>();
  let key = "";
  let mode: "pen" | "laser" | null = null;
  let colour = PEN_COLOURS[0]!.colour;
  let drawing: Drawing | null = null;
  let drawingKey = "";
  let pending = false;

  const channel: DeckChannel | null = options.mirror ? deckChannel(receive) : null;

  function receive(m: DeckMessage): void {
    if (m.kind === "ink") {
      drawings.set(
        m.key,
        m.strokes.map((s) => ({ colour: s.colour, points: s.points.map(([x, y]) => [x, y]) })),
      );
      if (m.key === key) {
        if (drawingKey === m.key) drawing = null;
        render();
      }
    } else if (m.kind === "laser") {
      placeLaser(m.at);
    } else if (m.kind === "hello") {
      // A window that opens gets the drawings made so far.
      for (const [k, s] of drawings) if (s.length > 0) channel?.post({ kind: "ink", key: k, strokes: s });
    }
  }

  function pathOf(points: readonly (readonly [number, number])[]): string {
    if (points.length === 0) return "";
    const [x0, y0] = points[0]!;
    // A single point is a dot: a tiny segment with round caps.
    if (points.length === 1) return `M${x0} ${y0}h0.01`;
    return (
      `M${x0} ${y0}` +
      points
        .slice(1)
        .map(([x, y]) => `L${x} ${y}`)
        .join("")
    );
  }
  function strokePath(stroke: Stroke): SVGPathElement {
    const p = document.createElementNS(SVG, "path");
    p.classList.add("ink-stroke");
    p.setAttribute("d", pathOf(stroke.points));
    p.setAttribute("stroke", stroke.colour);
    p.setAttribute("stroke-width", String(PEN_WIDTH));
    p.setAttribute("fill", "none");
    p.setAttribute("stroke-linecap", "round");
    p.setAttribute("stroke-linejoin", "round");
    return p;
  }
  function render(): void {
    strokes.replaceChildren(...(drawings.get(key) ?? []).map(strokePath));
  }

  function placeLaser(at: readonly [number, number] | null): void {
    if (at === null) {
      laser.setAttribute("display", "none");
      return;
    }
    laser.removeAttribute("display");
    laser.setAttribute("transform", `translate(${at[0]} ${at[1]})`);
  }

  /** The pointer in stage pixels. */
  function stagePoint(e: PointerEvent): Point {
    const box = layer.getBoundingClientRect();
    const scale = box.width / stage.offsetWidth || 1;
    const round = (v: number) => Math.round(v * 10) / 10;
    const x = Math.min(stage.offsetWidth, Math.max(0, (e.clientX - box.left) / scale));
    const y = Math.min(stage.offsetHeight, Math.max(0, (e.clientY - box.top) / scale));
    return [round(x), round(y)];
  }

  function post(m: DeckMessage): void {
    channel?.post(m);
  }
  function postDrawing(k: string): void {
    post({ kind: "ink", key: k, strokes: drawings.get(k) ?? [] });
  }
  /** While a stroke is drawn, the other windows get it once a frame. */
  function postSoon(): void {
    if (pending || channel === null) return;
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      postDrawing(drawingKey);
    });
  }

  layer.addEventListener("pointerdown", (e) => {
    if (mode !== "pen" || (e.pointerType === "mouse" && e.button !== 0)) return;
    e.preventDefault();
    layer.setPointerCapture(e.pointerId);
    const stroke: Drawing = { colour, points: [stagePoint(e)], path: strokePath({ colour, points: [] }) };
    stroke.path.setAttribute("d", pathOf(stroke.points));
    strokes.append(stroke.path);
    const list = drawings.get(key) ?? [];
    // The stroke's points grow in place while it is drawn.
    list.push({ colour, points: stroke.points });
    drawings.set(key, list);
    drawing = stroke;
    drawingKey = key;
    postSoon();
  });
  layer.addEventListener("pointermove", (e) => {
    if (mode === "laser") {
      const at = stagePoint(e);
      placeLaser(at);
      post({ kind: "laser", at });
      return;
    }
    if (mode !== "pen" || drawing === null || drawingKey !== key) return;
    const events = typeof e.getCoalescedEvents === "function" ? e.getCoalescedEvents() : [];
    for (const ev of events.length > 0 ? events : [e]) {
      const p = stagePoint(ev);
      const last = drawing.points[drawing.points.length - 1]!;
      if (Math.hypot(p[0] - last[0], p[1] - last[1]) >= MIN_GAP) drawing.points.push(p);
    }
    drawing.path.setAttribute("d", pathOf(drawing.points));
    postSoon();
  });
  const endStroke = () => {
    if (drawing === null) return;
    drawing = null;
    postDrawing(drawingKey);
  };
  layer.addEventListener("pointerup", endStroke);
  layer.addEventListener("pointercancel", endStroke);
  layer.addEventListener("pointerleave", () => {
    if (mode !== "laser") return;
    placeLaser(null);
    post({ kind: "laser", at: null });
  });

  function choose(c: string): void {
    colour = c;
    for (const b of swatches) b.setAttribute("aria-pressed", String(b.dataset.colour === c));
  }
  choose(colour);

  function setMode(next: "pen" | "laser" | null): void {
    if (mode === "laser" && next !== "laser") {
      placeLaser(null);
      post({ kind: "laser", at: null });
    }
    endStroke();
    mode = next;
    layer.classList.toggle("pen", mode === "pen");
    layer.classList.toggle("laser", mode === "laser");
    palette.hidden = mode !== "pen";
  }

  const ink: Ink = {
    at(k) {
      if (k === key) return;
      endStroke();
      key = k;
      render();
    },
    toggleLaser() {
      const on = mode !== "laser";
      setMode(on ? "laser" : null);
      options.announce(on ? "Laser pointer on: it follows the pointer. L or Esc turns it off." : "Laser pointer off.");
    },
    togglePen() {
      const on = mode !== "pen";
      setMode(on ? "pen" : null);
      options.announce(
        on
          ? "Pen on: draw with the pointer. C clears this step's drawing; D or Esc puts the pen away."
          : "Pen put away.",
      );
    },
    clear() {
      endStroke();
      const had = (drawings.get(key) ?? []).length > 0;
      drawings.delete(key);
      render();
      postDrawing(key);
      options.announce(had ? "Drawing cleared." : "Nothing is drawn on this step.");
    },
    active: () => mode !== null,
    off() {
      const was = mode;
      setMode(null);
      if (was !== null) options.announce(was === "pen" ? "Pen put away." : "Laser pointer off.");
    },
  };
  return ink;
}
