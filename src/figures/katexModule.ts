/**
 * KaTeX and its stylesheet, loaded together when the first formula is needed (math.ts): the title
 * slide has none, so a first visit paints without them.
 */
import "katex/dist/katex.min.css";

export { default as katex } from "katex";
