/**
 * A slide's page outside the deck's stage (a printed page, an overview tile, the presenter's
 * preview): its title and an empty body for the slide to be mounted in.
 */
export function slidePage(
  title: string,
  o: { tag?: "section" | "div"; className?: string } = {},
): { page: HTMLElement; body: HTMLElement } {
  const page = document.createElement(o.tag ?? "div");
  page.className = o.className ?? "slide";
  const h = document.createElement("h2");
  h.className = "slide-title";
  h.textContent = title;
  const body = document.createElement("div");
  body.className = "slide-body";
  page.append(h, body);
  return { page, body };
}
