import { frame, type Frame } from "./frame.js";

/**
 * The frame of a knot-vector figure (the count, the knot axis, the windows of Gr): 620 pixels
 * wide, y from 0 to 1, margins of 30 pixels left and right. Its x domain is the knot vector's,
 * set by the slide when it draws.
 */
export function knotFrame(parent: HTMLElement, o: { height: number; layers: readonly string[] }): Frame {
  return frame(parent, {
    width: 620,
    height: o.height,
    x: [0, 4],
    y: [0, 1],
    label: "",
    layers: o.layers,
    margin: { top: 10, right: 30, bottom: 10, left: 30 },
  });
}
