import { defineSlide } from "../deck/slide.js";
import { block, para } from "./layout.js";

/** The lecture's list of what it left out, each with the slides where the deck goes further. */
export const wrapUp = defineSlide({
  title: "Wrap-Up",
  pages: "28",
  notes: `
    The lecture's last page: what it left out, and where the deck goes further. No steps.

    Go through the four items; each now links to its slides beyond the lecture, after this page. End
    conditions: the lecture's ends repeated $D$ times, fewer (floating), or wrapped round (closed).
    Subdivision: corner cutting as inserting every midpoint. Tensor-product surfaces: curves of curves. The
    basis functions: two pages of the lecture. De Boor's table is there too.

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
    // Each item's links in a row of their own under it, each large enough for a finger.
    const a = (title: string, text = title) => `<a href="${linkTo(title)}">${text}</a>`;
    const items: [string, string, string[]][] = [
      [
        "End Conditions.",
        "Now beyond the lecture, after this page: ends repeated D times, fewer times, or wrapped round.",
        [
          a("End Conditions: Clamped", "Clamped"),
          a("End Conditions: Floating", "Floating"),
          a("End Conditions: Closed", "Closed"),
        ],
      ],
      [
        "Subdivision.",
        "Now beyond the lecture: cutting corners is inserting every midpoint.",
        [
          a("Subdivision: Corner Cutting", "Corner cutting"),
          a("Subdivision: Lane and Riesenfeld", "Lane and Riesenfeld"),
        ],
      ],
      [
        "Use in tensor-product surfaces.",
        "Now beyond the lecture: curves of curves, and Bézier patches.",
        [
          a("Tensor-Product Surfaces", "Surfaces"),
          a("Surfaces: Curves of Curves", "Curves of curves"),
          a("Surfaces: Decoupling and Dimension", "Decoupling"),
        ],
      ],
      [
        "Plot of the basis functions.",
        "Now in the deck, for [0,0,1,2,2] and for any knot vector.",
        [a("Basis Functions"), a("Basis Functions: any knot vector", "Any knot vector")],
      ],
    ];
    block(root, "ul", { className: "wrap-list" }).innerHTML = items
      .map(
        ([what, where, links]) =>
          `<li><strong>${what}</strong> ${where}` +
          (links.length === 0 ? "" : `<span class="wrap-links">${links.join(" ")}</span>`) +
          "</li>",
      )
      .join("");
    para(
      root,
      "Every figure of this deck is computed as you watch, by the lecture's own algorithms. Beyond the lecture " +
        "too: de Boor's algorithm as a table. Press O for the contents, or Home to start again.",
      { className: "caption" },
    ).append(
      Object.assign(document.createElement("span"), {
        className: "wrap-links",
        innerHTML: a("de Boor's Triangular Table"),
      }),
    );
    return () => {};
  },
});
