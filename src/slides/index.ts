/** The deck's slides, in the lecture's order (../shared/lecture/OUTLINE.md). One file per slide. */
import type { SlideSpec } from "../deck/types.js";
import { title } from "./01-title.js";
import { anIssue } from "./02-an-issue.js";
import { knotVector } from "./08-knot-vector.js";

export const slides: readonly SlideSpec[] = [title, anIssue, knotVector];
