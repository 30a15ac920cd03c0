/** The lecture's data and its small pure constructions, shared by the slides. */
export * from "./knots.js";
export * from "./values.js";
export * from "./insertionTex.js";
export * from "./defect.js";
export { describeSpace } from "./describe.js";
export { agreement } from "./agreement.js";
