/** The deck's slides, in the lecture's order (../shared/lecture/OUTLINE.md). One file per slide. */
import type { SlideSpec } from "../deck/types.js";
import { title } from "./01-title.js";
import { anIssue } from "./02-an-issue.js";
import { option2 } from "./03-option-2.js";
import { piecewisePolynomials } from "./04-piecewise-polynomials.js";
import { piecewisePicture } from "./05-piecewise-picture.js";
import { defect } from "./06-defect.js";
import { freeDimensions } from "./07-free-dimensions.js";
import { knotVector } from "./08-knot-vector.js";
import { smallExample } from "./09-small-example.js";
import { largerExample } from "./10-larger-example.js";
import { moreExamples } from "./11-more-examples.js";

export const slides: readonly SlideSpec[] = [
  title,
  anIssue,
  option2,
  piecewisePolynomials,
  piecewisePicture,
  defect,
  freeDimensions,
  knotVector,
  smallExample,
  largerExample,
  moreExamples,
];
