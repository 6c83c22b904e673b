// The 3D view's legend: the drones' colours and names, what the line styles mean, the
// workspace's size and how to move the camera.
import { type DroneTrack, type SceneData, droneColour } from "./three-data";

const MAX_NAMED = 12;
const MARKS =
  '<circle cx="6" cy="6" r="4" fill="none" stroke="#39424e" stroke-width="1.6"/>' +
  '<path d="M20 1 L25 6 L20 11 L15 6 Z" fill="#39424e"/>';

/** How to move the camera (shown in a corner of the view). */
export function controlsHint(): HTMLElement {
  const hint = document.createElement("div");
  hint.className = "view3d-hint";
  hint.textContent = "drag: orbit · right-drag: pan · wheel: zoom · double-click: reset view";
  Object.assign(hint.style, {
    position: "absolute", right: "8px", bottom: "6px", zIndex: "2", pointerEvents: "none",
    font: "11px system-ui, sans-serif", color: "#6b7480",
  });
  return hint;
}

function row(swatch: Element, text: string): HTMLElement {
  const el = document.createElement("div");
  Object.assign(el.style, { display: "flex", alignItems: "center", gap: "6px", lineHeight: "18px" });
  const span = document.createElement("span");
  span.textContent = text;
  el.append(swatch, span);
  return el;
}

function svg(width: number, draw: string): SVGSVGElement {
  const s = document.createElementNS("http://www.w3.org/2000/svg", "svg");
  s.setAttribute("width", String(width));
  s.setAttribute("height", "12");
  s.setAttribute("viewBox", `0 0 ${width} 12`);
  s.innerHTML = draw;
  return s;
}

function lineKey(dashed: boolean, width: number): SVGSVGElement {
  const dash = dashed ? ' stroke-dasharray="4 3"' : "";
  return svg(26, `<line x1="1" y1="6" x2="25" y2="6" stroke="#39424e" stroke-width="${width}"${dash}/>`);
}

function dot(colour: string): SVGSVGElement {
  return svg(12, `<circle cx="6" cy="6" r="5" fill="${colour}"/>`);
}

function square(fill: string, opacity: number, stroke: string): SVGSVGElement {
  return svg(12, `<rect x="1" y="1" width="10" height="10" fill="${fill}" fill-opacity="${opacity}" stroke="${stroke}"/>`);
}

function metres(v: number): string {
  return Number(v.toFixed(2)).toString();
}

export function buildLegend(data: SceneData | null, tracks: DroneTrack[], flying: boolean): HTMLElement[] {
  const out: HTMLElement[] = [];
  if (data !== null) {
    const [x0, y0, z0, x1, y1, z1] = data.bounds;
    const head = document.createElement("div");
    head.style.fontWeight = "600";
    head.textContent =
      data.dim === 3
        ? `workspace ${metres(x1 - x0)} × ${metres(y1 - y0)} × ${metres(z1 - z0)} m`
        : `workspace ${metres(x1 - x0)} × ${metres(y1 - y0)} m (2D, drawn flat)`;
    out.push(head);
    if (data.obstacles.length > 0) out.push(row(square("#8a9099", 0.8, "#4a5059"), "obstacle"));
    if (data.regions.length > 0) out.push(row(square("#4e79a7", 0.25, "#4e79a7"), "region (named)"));
  }
  const names = tracks.length > 0 ? tracks.map((t) => t.name) : (data?.robots.map((r) => r.name) ?? []);
  const n = names.length;
  names.slice(0, MAX_NAMED).forEach((name, i) => {
    const tr = tracks[i];
    const err = tr?.rms != null ? ` — RMS ${(100 * tr.rms).toFixed(1)} cm` : "";
    out.push(row(dot(droneColour(i)), `${name}${err}`));
  });
  if (n > MAX_NAMED) {
    const more = document.createElement("div");
    more.textContent = `… and ${n - MAX_NAMED} more drones`;
    out.push(more);
  }
  if (flying) {
    out.push(row(lineKey(false, 2.6), "flown"), row(lineKey(true, 1.6), "planned"));
  } else if (tracks.length > 0) {
    out.push(row(lineKey(false, 2.6), "planned path"));
    if (tracks.some((t) => t.cycle !== null)) out.push(row(lineKey(true, 2), "cycle (loops)"));
  }
  if (tracks.length > 0) out.push(row(svg(26, MARKS), "start, end"));
  return out;
}
