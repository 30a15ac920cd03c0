import { defineSlide } from "../deck/slide.js";
import { block, para } from "./layout.js";

/** The lecture's list of what it left out, each with where the deck goes further (or that it does not). */
export const wrapUp = defineSlide({
  title: "Wrap-Up",
  pages: "28",
  notes: `
    The lecture's last page: what it left out, and where the deck goes further. No steps.

    Go through the four items. End conditions: not in the deck; every knot vector here has its ends repeated
    exactly $D$ times, so the curve starts at the first control point and ends at the last. Subdivision: its
    engine is knot insertion and decoupling; the links go there. Tensor-product surfaces: not in the deck. Plot
    of the basis functions: now on two pages, also linked.

    Ask the room: which page of today already does subdivision? Answer: "The Knot Insertion", and on a large
    scale "Decoupling: the insertions": inserting knots refines the polygon without moving the curve, and
    repeated insertion makes the polygon converge to the curve.

    Misconception to leave them with: the lecture's knot vectors repeat the ends $D$ times, while SciPy and most
    books repeat them $D + 1$ times. Before comparing with a library, add one more copy of the first and the
    last knot; the curve does not change.

    Finish with the three ideas of the hour: evaluation by knot insertion, the dimension $m - D + 1$ counted
    from the knot vector, and decoupling into Bézier pieces.
  `,
  steps: [],
  build({ root, linkTo }) {
    root.classList.add("wrap-up");
    para(
      root,
      "This covers our discussion of splines. See my notes for much of the mathematics behind it. Things missing:",
    );
    const a = (title: string, text = title) => `<a href="${linkTo(title)}">${text}</a>`;
    const items: [string, string][] = [
      [
        "End Conditions.",
        "Not in this deck. Every knot vector here has its ends repeated exactly D times, so the curve starts at " +
          "its first control point and ends at its last.",
      ],
      [
        "Subdivision.",
        "Not as its own page, but its engine is here: inserting knots refines the polygon without changing the " +
          `curve (${a("The Knot Insertion")}), and inserting every knot D times cuts the curve into Bézier pieces ` +
          `(${a("Decoupling: the insertions", "Decoupling")}).`,
      ],
      ["Use in tensor-product surfaces.", "Not in this deck."],
      [
        "Plot of the basis functions.",
        `Now in the deck: ${a("Basis Functions")} plots those of [0,0,1,2,2], and ` +
          `${a("Basis Functions: any knot vector", "the next page")} those of any knot vector you type.`,
      ],
    ];
    block(root, "ul", { className: "wrap-list" }).innerHTML = items
      .map(([what, where]) => `<li><strong>${what}</strong> ${where}</li>`)
      .join("");
    para(
      root,
      "Every figure of this deck is drawn by one small spline kernel; press O for the contents, " +
        "or Home to start again.",
      { className: "caption" },
    );
    return () => {};
  },
});
