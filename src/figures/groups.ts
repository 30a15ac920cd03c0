import type { Selection } from "d3-selection";
import type { G } from "./frame.js";

/** The groups of a join: one <g> per datum. */
export type Groups<D> = Selection<SVGGElement, D, SVGGElement, unknown>;

/**
 * One <g class="className"> per datum in parent, in the data's order (matched by key when one is
 * given): a new group gets its children from `make`, once; groups without a datum are removed.
 * Returns all the groups, for the caller to set what depends on the data.
 */
export function groups<D>(
  parent: G,
  className: string,
  data: readonly D[],
  make: (group: Groups<D>) => void,
  key?: (d: D) => string,
): Groups<D> {
  const selection = parent.selectAll<SVGGElement, D>(`g.${className}`);
  const bound = key === undefined ? selection.data(data) : selection.data(data, key);
  return bound.join((enter) => {
    const group = enter.append("g").attr("class", className);
    make(group);
    return group;
  });
}
