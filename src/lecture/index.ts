/** The lecture's data and its small pure constructions, shared by the slides. */
export * from "./knots.js";
export * from "./values.js";
export * from "./insertionTex.js";
export * from "./defect.js";
export { describeSpace } from "./describe.js";
export { agreement } from "./agreement.js";
export { controlValues } from "./controlValues.js";
export { functionSpline } from "./functionSpline.js";
export { knotState } from "./knotState.js";
export { parameterState } from "./parameterState.js";
export { planePoints } from "./planePoints.js";
export { END_DEGREE, END_POINTS, endKnots } from "./ends.js";
export {
  NET_BOX,
  NET_SIZE,
  SURFACE_KNOTS,
  SURFACE_NET,
  coordinate,
  netPointName,
  netRows,
  netState,
  surfaceOf,
  tiltState,
  turnState,
} from "./surface.js";
