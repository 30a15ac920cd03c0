/**
 * The deck's slides, in the lecture's order (page by page), with an exercise slide after each section.
 * One file per slide.
 */
import type { Slide } from "../deck/slide.js";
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
import { exerciseDimension } from "./exercise-dimension.js";
import { grevilleAbscissa } from "./12-greville-abscissa.js";
import { reCap } from "./13-re-cap.js";
import { deCasteljauSlide } from "./14-de-casteljau.js";
import { generalCase } from "./15-general-case.js";
import { controlPolygonSlide } from "./16-control-polygon.js";
import { exerciseGreville } from "./exercise-greville.js";
import { knotInsertion } from "./17-knot-insertion.js";
import { pictorially } from "./18-pictorially.js";
import { exerciseInsertion } from "./exercise-insertion.js";
import { evaluation } from "./19-evaluation.js";
import { bezierCase } from "./20-bezier-case.js";
import { simpleGeneralCase } from "./21-simple-general-case.js";
import { exerciseEvaluation } from "./exercise-evaluation.js";
import { properties } from "./22-properties.js";
import { basisFunctions, basisFunctionsAny } from "./23-basis-functions.js";
import { decoupling, decouplingInsertions, decouplingPieces } from "./25-decoupling.js";
import { exerciseBasis } from "./exercise-basis.js";
import { exerciseDecoupling } from "./exercise-decoupling.js";
import { wrapUp } from "./28-wrap-up.js";
import { deBoorTableSlide } from "./29-de-boor-table.js";
import { endClamped } from "./30-end-clamped.js";
import { endFloating } from "./31-end-floating.js";
import { endClosed } from "./32-end-closed.js";
import { chaikin } from "./33-chaikin.js";
import { laneRiesenfeldSlide } from "./34-lane-riesenfeld.js";
import { surfaces } from "./35-surfaces.js";
import { surfaceEvaluation } from "./36-surface-evaluation.js";
import { surfaceDecoupling } from "./37-surface-decoupling.js";
import { exerciseEnds } from "./exercise-ends.js";
import { exerciseSubdivision } from "./exercise-subdivision.js";
import { exerciseSurfaces } from "./exercise-surfaces.js";

export const slides: readonly Slide[] = [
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
  exerciseDimension,
  grevilleAbscissa,
  reCap,
  deCasteljauSlide,
  generalCase,
  controlPolygonSlide,
  exerciseGreville,
  knotInsertion,
  pictorially,
  exerciseInsertion,
  evaluation,
  bezierCase,
  simpleGeneralCase,
  exerciseEvaluation,
  properties,
  basisFunctions,
  basisFunctionsAny,
  exerciseBasis,
  decoupling,
  decouplingInsertions,
  decouplingPieces,
  exerciseDecoupling,
  wrapUp,
  deBoorTableSlide,
  endClamped,
  endFloating,
  endClosed,
  exerciseEnds,
  chaikin,
  laneRiesenfeldSlide,
  exerciseSubdivision,
  surfaces,
  surfaceEvaluation,
  surfaceDecoupling,
  exerciseSurfaces,
];
