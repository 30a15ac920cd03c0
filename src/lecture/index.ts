/** The lecture's data and its small pure constructions, shared by the slides. */
export * from "./knots.js";
export * from "./values.js";
export * from "./insertionTex.js";
export { describeSpace } from "./describe.js";
