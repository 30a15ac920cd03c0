/**
 * The page that `npm run dev` opens until the deck exists: the lecture's knot vectors run through
 * the kernel (checkKnots, dimension, greville, breakpoints) and one curve drawn with evaluateMany.
 */
import { breakpoints, checkKnots, dimension, evaluateMany, greville, type Spline } from "./kernel/index.js";

const examples: [string, number[], number][] = [
  ["S", [0, 0, 0, 1, 1, 1], 3],
  ["O", [0, 0, 0, 2, 4, 4, 4], 3],
  ["A", [0, 0, 0, 2, 2, 4, 4, 4], 3],
  ["B", [0, 0, 0, 1, 2, 2, 4, 4, 4], 3],
  ["D (as printed)", [0, 0, 0, 1, 2, 2, 3, 4, 4], 3],
  ["[0,0,1,2,2]", [0, 0, 1, 2, 2], 2],
];

const fmt = (x: number) => String(Number(x.toFixed(4)));

function cell(text: string, className?: string): HTMLTableCellElement {
  const td = document.createElement("td");
  td.textContent = text;
  if (className !== undefined) td.className = className;
  return td;
}

function table(): HTMLTableElement {
  const t = document.createElement("table");
  t.innerHTML = "<caption>The lecture's knot vectors, read by the kernel</caption><thead><tr><th>name</th><th>knot vector</th><th>D</th><th>dim V</th><th>Gr</th><th>breakpoints (defect, continuity)</th></tr></thead>";
  const body = document.createElement("tbody");
  for (const [name, knots, degree] of examples) {
    const row = document.createElement("tr");
    row.append(cell(name), cell(`[${knots.join(", ")}]`), cell(String(degree)));
    const problems = checkKnots(knots, degree);
    if (problems.length > 0) {
      const td = cell(`Refused: ${problems.map((p) => p.message).join(" ")}`, "refused");
      td.colSpan = 3;
      row.append(td);
    } else {
      row.append(
        cell(String(dimension(knots, degree))),
        cell(`{${greville(knots, degree).map(fmt).join(", ")}}`),
        cell(breakpoints(knots, degree).map((b) => `${b.value} (d = ${b.defect}, C${b.continuity})`).join("; ") || "none"),
      );
    }
    body.append(row);
  }
  t.append(body);
  return t;
}

function curve(): SVGSVGElement {
  const spline: Spline = { degree: 3, knots: [0, 0, 0, 2, 4, 4, 4], points: [[0, 0], [1, 3], [2.5, -1], [4, 2.5], [5, 0.5]] };
  const W = 500;
  const H = 260;
  const x = (v: number) => 20 + (v / 5) * (W - 40);
  const y = (v: number) => H - 20 - ((v + 1) / 4) * (H - 40);
  const ts = Array.from({ length: 201 }, (_, i) => Math.min(4, (4 * i) / 200));
  const values = evaluateMany(spline, ts);
  let d = "";
  for (let i = 0; i < ts.length; i++) d += `${i === 0 ? "M" : "L"}${x(values[2 * i]!).toFixed(2)},${y(values[2 * i + 1]!).toFixed(2)}`;
  const svg = document.createElementNS("http://www.w3.org/2000/svg", "svg");
  svg.setAttribute("viewBox", `0 0 ${W} ${H}`);
  svg.setAttribute("role", "img");
  svg.setAttribute("aria-label", "A cubic B-spline on the knot vector O = [0,0,0,2,4,4,4] with its 5 control points");
  const polygon = spline.points.map((p) => `${x(p[0]!).toFixed(2)},${y(p[1]!).toFixed(2)}`).join(" ");
  svg.innerHTML =
    `<polyline class="polygon" points="${polygon}"/><path class="curve" d="${d}"/>` +
    spline.points.map((p) => `<circle class="point" r="5" cx="${x(p[0]!).toFixed(2)}" cy="${y(p[1]!).toFixed(2)}"/>`).join("");
  return svg;
}

const app = document.getElementById("app")!;
const caption = document.createElement("p");
caption.textContent = "A cubic on O = [0, 0, 0, 2, 4, 4, 4]: five control points, one per Greville abscissa, drawn with evaluateMany at 201 parameters.";
app.append(table(), curve(), caption);
