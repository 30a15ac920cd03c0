import type { Box } from "./constrain.js";
import { frame, type Frame } from "./frame.js";

/** The box [0, 8] × [0, 4] of every plane figure. */
export const PLANE_BOX: Box = { x: [0, 8], y: [0, 4] };

export interface PlaneFrameOptions {
  width: number;
  height: number;
  layers: readonly string[];
  /** The box in math units (default PLANE_BOX). */
  box?: Box;
  /** Default: 12 pixels all round. */
  margin?: { top: number; right: number; bottom: number; left: number };
}

/** The frame of a plane figure (by default PLANE_BOX, margins of 12 pixels), described by the slide when it draws. */
export function planeFrame(parent: HTMLElement, o: PlaneFrameOptions): Frame {
  const box = o.box ?? PLANE_BOX;
  return frame(parent, {
    width: o.width,
    height: o.height,
    x: [...box.x],
    y: [...box.y],
    label: "",
    layers: o.layers,
    margin: o.margin ?? { top: 12, right: 12, bottom: 12, left: 12 },
  });
}
