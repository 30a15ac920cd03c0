import { surfaceView, type SurfaceView, type XYZ } from "../figures/surfaceView.js";
import { coordinate as fmt, netPointName } from "../lecture/index.js";
import { block } from "./layout.js";

/** What a surface slide keeps in its link: the lecture's net and the view's turn and tilt. */
interface NetEdit {
  net?: readonly XYZ[];
  turn?: number;
  tilt?: number;
}

/**
 * The view the three surface slides share: the lecture's net in one box of space, its points named
 * p_ij and dragged, the view turned; each change goes through the slide's `set`, and a refusal is
 * shown in the message line above the figure.
 */
export function netView(
  figure: HTMLElement,
  o: { label: string; net: () => readonly XYZ[]; set: (patch: NetEdit) => string | null },
): SurfaceView {
  const message = block(figure, "p", { className: "state-message", role: "status" });
  return surfaceView(figure, {
    width: 560,
    height: 470,
    radius: 3.2,
    center: [2, 2, 0.9],
    label: o.label,
    nameOf: (k, p) => `${netPointName(k)} at (${fmt(p[0])}, ${fmt(p[1])}, ${fmt(p[2])})`,
    onMove(k, to) {
      message.textContent = o.set({ net: o.net().map((p, j): XYZ => (j === k ? to : p)) }) ?? "";
    },
    onTurn: (v) => (message.textContent = o.set({ turn: v.turn, tilt: v.tilt }) ?? ""),
  });
}
