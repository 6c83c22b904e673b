// The 2D editor: an SVG drawing of the scenario (world layer under one transform, so pan and zoom
// move one attribute) with a screen layer on top (labels, robots, handles, the polygon being
// drawn, the animation's markers: constant size in pixels, positions set by transform).

import type { Cell, PlanResult } from "./api";
import { regionColor, robotColor } from "./colors";
import * as D from "./doc";
import { s } from "./dom";
import type { Store } from "./store";

export type Tool = "select" | "hand" | "workspace" | "obstacle" | "region" | "robot";

type Pt = D.Pt;

type Drag =
  | { kind: "pan"; x0: number; y0: number; tx0: number; ty0: number }
  | { kind: "move"; ref: D.Ref; start: Pt; orig: unknown }
  | { kind: "vertex"; ref: D.Ref; index: number; orig: unknown }
  | { kind: "rect"; start: Pt; cur: Pt };

const CLOSE_PX = 10;
const MARKER_R = 7;

function pathD(pts: Pt[], close = true): string {
  if (!pts.length) return "";
  return "M" + pts.map((p) => `${p[0]} ${p[1]}`).join("L") + (close ? "Z" : "");
}

function refFromKey(key: string): D.Ref | null {
  if (key === "workspace") return { kind: "workspace" };
  const m = /^(obstacle|robot)-(\d+)$/.exec(key);
  if (m) return { kind: m[1] as "obstacle" | "robot", index: Number(m[2]) };
  if (key.startsWith("region-")) return { kind: "region", name: key.slice(7) };
  return null;
}

function centroid(pts: Pt[]): Pt {
  let x = 0;
  let y = 0;
  for (const p of pts) {
    x += p[0];
    y += p[1];
  }
  return [x / pts.length, y / pts.length];
}

export class Editor {
  readonly svg: SVGSVGElement;
  readonly overlay = s("svg", { class: "overlay", "aria-hidden": "true" });
  tool: Tool = "select";
  snap = true;
  step = 0.5;
  showCells = true;
  showPaths = true;
  onTool: (t: Tool) => void = () => {};
  onCursor: (p: Pt | null) => void = () => {};
  private view = { s: 40, tx: 40, ty: 440 };
  /** Fit the drawing on resizes until the user pans or zooms. */
  autoFit = true;
  private size = "";
  private draft: Pt[] | null = null;
  private cursor: Pt | null = null;
  private drag: Drag | null = null;
  private spaceDown = false;
  private result: PlanResult | null = null;
  private markers: SVGGElement[] = [];
  private markerPos: (number[] | null)[] = [];
  private conflictKey = "";
  private readonly gGrid = s("g", { class: "grid" });
  private readonly gBack = s("g", { class: "world" });
  private readonly gWorld = s("g", { class: "world" });
  private readonly gWs = s("g");
  private readonly gCells = s("g", { class: "cells" });
  private readonly gRegions = s("g");
  private readonly gObstacles = s("g");
  private readonly gPaths = s("g", { class: "paths" });
  private readonly gConflict = s("g", { class: "conflicts" });
  private readonly gLabels = s("g", { class: "labels" });
  private readonly gRobots = s("g", { class: "robots" });
  private readonly gMarkers = s("g", { class: "markers" });
  private readonly gHandles = s("g", { class: "handles" });
  private readonly gDraft = s("g", { class: "draft" });

  constructor(
    private readonly store: Store,
    host: HTMLElement,
  ) {
    this.svg = s("svg", { class: "canvas", testid: "canvas" });
    this.gBack.append(this.gWs);
    this.gWorld.append(this.gCells, this.gRegions, this.gObstacles, this.gPaths, this.gConflict);
    this.svg.append(this.gBack, this.gGrid, this.gWorld, this.gLabels, this.gRobots, this.gHandles, this.gDraft);
    // the markers move every frame: a layer of their own, so the drawing under them is not
    // painted again at each frame
    this.overlay.append(this.gMarkers);
    host.append(this.svg, this.overlay);
    this.svg.addEventListener("pointerdown", (e) => this.down(e));
    this.svg.addEventListener("pointermove", (e) => this.move(e));
    this.svg.addEventListener("pointerup", (e) => this.up(e));
    this.svg.addEventListener("pointercancel", () => this.cancelDrag());
    this.svg.addEventListener("dblclick", (e) => this.dblclick(e));
    this.svg.addEventListener("wheel", (e) => this.wheel(e), { passive: false });
    this.svg.addEventListener("contextmenu", (e) => e.preventDefault());
    this.svg.addEventListener("pointerleave", () => {
      this.cursor = null;
      this.onCursor(null);
      this.renderDraft();
    });
    new ResizeObserver(() => {
      const size = `${this.svg.clientWidth}x${this.svg.clientHeight}`;
      if (size === this.size) return;
      this.size = size;
      if (this.autoFit) this.fit();
      else this.renderScreen();
    }).observe(this.svg);
    store.on("doc", () => this.render());
    store.on("live", () => this.render());
    store.on("select", () => this.renderScreen());
    store.on("invalid", () => this.render());
  }

  // ---- view ----

  get scale(): number {
    return this.view.s;
  }

  toScreen(x: number, y: number): Pt {
    return [this.view.s * x + this.view.tx, -this.view.s * y + this.view.ty];
  }

  private toWorld(e: MouseEvent): Pt {
    const r = this.svg.getBoundingClientRect();
    const mx = e.clientX - r.left;
    const my = e.clientY - r.top;
    return [(mx - this.view.tx) / this.view.s, (this.view.ty - my) / this.view.s];
  }

  private snapPt(p: Pt): Pt {
    if (!this.snap || !(this.step > 0)) return p;
    const q = (v: number) => Number((Math.round(v / this.step) * this.step).toFixed(6));
    return [q(p[0]), q(p[1])];
  }

  fit(): void {
    this.autoFit = true;
    const [x0, y0, x1, y1] = D.bounds(this.store.doc);
    const w = this.svg.clientWidth || 800;
    const h = this.svg.clientHeight || 500;
    const m = 32;
    const bw = Math.max(x1 - x0, 1e-6);
    const bh = Math.max(y1 - y0, 1e-6);
    const sc = Math.max(1e-6, Math.min((w - 2 * m) / bw, (h - 2 * m) / bh));
    this.view = { s: sc, tx: m + (w - 2 * m - sc * bw) / 2 - sc * x0, ty: h - m - (h - 2 * m - sc * bh) / 2 + sc * y0 };
    this.applyView();
  }

  zoomBy(f: number, mx?: number, my?: number): void {
    this.autoFit = false;
    const cx = mx ?? (this.svg.clientWidth || 800) / 2;
    const cy = my ?? (this.svg.clientHeight || 500) / 2;
    const next = Math.min(1e5, Math.max(1e-3, this.view.s * f));
    const k = next / this.view.s;
    this.view = { s: next, tx: cx - (cx - this.view.tx) * k, ty: cy - (cy - this.view.ty) * k };
    this.applyView();
  }

  private applyView(): void {
    const { s: sc, tx, ty } = this.view;
    const m = `matrix(${sc} 0 0 ${-sc} ${tx} ${ty})`;
    this.gBack.setAttribute("transform", m);
    this.gWorld.setAttribute("transform", m);
    this.renderScreen();
  }

  setTool(t: Tool): void {
    if (this.draft) this.abortDraft();
    this.tool = t;
    this.svg.dataset.tool = t;
    this.onTool(t);
  }

  setSpace(down: boolean): void {
    this.spaceDown = down;
    this.svg.classList.toggle("panning", down);
  }

  // ---- rendering ----

  render(): void {
    this.renderWorld();
    this.renderScreen();
  }

  private cls(ref: D.Ref, base: string): string {
    let c = base;
    if (D.sameRef(ref, this.store.selected)) c += " selected";
    if (D.sameRef(ref, this.store.invalid)) c += " invalid";
    return c;
  }

  private renderWorld(): void {
    const doc = this.store.doc;
    this.gWs.replaceChildren();
    const ws = D.verts(doc.workspace);
    if (ws) {
      const ref: D.Ref = { kind: "workspace" };
      this.gWs.append(
        s("path", { d: pathD(ws), class: this.cls(ref, "ws"), testid: "shape-workspace" }),
        s("path", { d: pathD(ws), class: "ws-hit", "data-ref": "workspace" }),
      );
    }
    this.gRegions.replaceChildren();
    Object.entries(D.regions(doc)).forEach(([name, item], i) => {
      const vs = D.verts(item);
      if (!vs) return;
      const ref: D.Ref = { kind: "region", name };
      const color = regionColor(i);
      this.gRegions.append(
        s("path", {
          d: pathD(vs),
          class: this.cls(ref, "region"),
          style: `fill:${color};stroke:${color}`,
          "data-ref": D.refKey(ref),
          testid: `shape-region-${name}`,
        }),
      );
    });
    this.gObstacles.replaceChildren();
    D.obstacles(doc).forEach((item, index) => {
      const vs = D.verts(item);
      if (!vs) return;
      const ref: D.Ref = { kind: "obstacle", index };
      const partial = typeof item === "object" && item !== null && "blocks" in item;
      this.gObstacles.append(
        s("path", {
          d: pathD(vs),
          class: this.cls(ref, partial ? "obstacle partial" : "obstacle"),
          "data-ref": D.refKey(ref),
          testid: `shape-obstacle-${index}`,
        }),
      );
    });
  }

  renderScreen(): void {
    this.renderGrid();
    this.renderLabels();
    this.renderRobots();
    this.renderHandles();
    this.renderDraft();
    this.placeMarkers();
  }

  private renderGrid(): void {
    this.gGrid.replaceChildren();
    if (!this.snap || !(this.step > 0)) return;
    const w = this.svg.clientWidth;
    const h = this.svg.clientHeight;
    let step = this.step;
    while (step * this.view.s < 10) step *= step * this.view.s < 4 ? 5 : 2;
    const x0 = Math.ceil(-this.view.tx / this.view.s / step) * step;
    const x1 = (w - this.view.tx) / this.view.s;
    const yTop = this.view.ty / this.view.s;
    const y0 = Math.ceil((this.view.ty - h) / this.view.s / step) * step;
    let d = "";
    let n = 0;
    for (let x = x0; x <= x1 && n < 600; x += step, n++) {
      const sx = Math.round(this.view.s * x + this.view.tx) + 0.5;
      d += `M${sx} 0V${h}`;
    }
    for (let y = y0; y <= yTop && n < 1200; y += step, n++) {
      const sy = Math.round(-this.view.s * y + this.view.ty) + 0.5;
      d += `M0 ${sy}H${w}`;
    }
    this.gGrid.append(s("path", { d }));
  }

  private renderLabels(): void {
    this.gLabels.replaceChildren();
    for (const [name, item] of Object.entries(D.regions(this.store.doc))) {
      const vs = D.verts(item);
      if (!vs) continue;
      const [x, y] = this.toScreen(...centroid(vs));
      this.gLabels.append(s("text", { x, y, class: "region-label" }, name));
    }
  }

  private renderRobots(): void {
    this.gRobots.replaceChildren();
    const list = D.robots(this.store.doc);
    const animated = this.markers.length > 0;
    const labels = list.length <= 40;
    list.forEach((entry, index) => {
      const v = D.robotView(entry);
      if (!v) return;
      const ref: D.Ref = { kind: "robot", index };
      const [x, y] = this.toScreen(v.at[0], v.at[1]);
      const g = s("g", { transform: `translate(${x} ${y})`, class: this.cls(ref, animated ? "robot start" : "robot") });
      g.append(
        s("circle", { r: 7, style: `--c:${robotColor(index)}`, "data-ref": D.refKey(ref), testid: `robot-${index}` }),
      );
      if (labels) g.append(s("text", { x: 10, y: -8, class: "robot-label" }, v.name ?? `r${index}`));
      this.gRobots.append(g);
    });
  }

  private renderHandles(): void {
    this.gHandles.replaceChildren();
    const ref = this.store.selected;
    if (!ref || ref.kind === "robot") return;
    const vs = D.verts(D.getItem(this.store.doc, ref));
    if (!vs) return;
    vs.forEach((p, i) => {
      const [x, y] = this.toScreen(p[0], p[1]);
      this.gHandles.append(s("rect", { x: x - 4.5, y: y - 4.5, width: 9, height: 9, "data-vertex": i, testid: `vertex-${i}` }));
    });
  }

  private renderDraft(): void {
    this.gDraft.replaceChildren();
    if (this.drag?.kind === "rect") {
      const [a, b] = [this.toScreen(...this.drag.start), this.toScreen(...this.drag.cur)];
      this.gDraft.append(
        s("rect", {
          x: Math.min(a[0], b[0]),
          y: Math.min(a[1], b[1]),
          width: Math.abs(a[0] - b[0]),
          height: Math.abs(a[1] - b[1]),
          class: "draft-rect",
        }),
      );
      return;
    }
    if (!this.draft) {
      if (this.cursor && ["obstacle", "region", "robot"].includes(this.tool)) {
        const [x, y] = this.toScreen(...this.cursor);
        this.gDraft.append(s("circle", { cx: x, cy: y, r: 3, class: "cursor-dot" }));
      }
      return;
    }
    const pts = this.draft.map((p) => this.toScreen(p[0], p[1]));
    const live = this.cursor ? [...pts, this.toScreen(...this.cursor)] : pts;
    this.gDraft.append(
      s("path", { d: pathD(live, false), class: this.tool === "region" ? "draft-line region" : "draft-line", testid: "draft" }),
    );
    pts.forEach((p, i) =>
      this.gDraft.append(
        s("circle", { cx: p[0], cy: p[1], r: i === 0 ? 6 : 3.5, class: i === 0 ? "draft-first" : "draft-pt", testid: i === 0 ? "draft-first" : null }),
      ),
    );
  }

  // ---- results: cells, paths, markers ----

  setResult(result: PlanResult | null): void {
    this.result = result;
    this.gCells.replaceChildren();
    this.gPaths.replaceChildren();
    this.gConflict.replaceChildren();
    this.gMarkers.replaceChildren();
    this.markers = [];
    this.markerPos = [];
    this.conflictKey = "";
    if (!result) {
      this.renderScreen();
      return;
    }
    const order = new Map(Object.keys(D.regions(this.store.doc)).map((n, i) => [n, i]));
    for (const cell of result.cells ?? []) this.gCells.append(this.cellEl(cell, order));
    const robots = result.plan?.robots ?? [];
    robots.forEach((r, i) => {
      const pts: Pt[] = [];
      const rows = [...(r.timed ?? []), ...(r.timed_cycle ?? [])];
      if (rows.length) for (const row of rows) pts.push([row[1], row[2]]);
      else for (const p of r.path ?? []) pts.push([p[0], p[1]]);
      if (pts.some((q) => q[0] !== pts[0][0] || q[1] !== pts[0][1])) {
        this.gPaths.append(
          s("path", { d: pathD(pts, false), class: "path", style: `stroke:${robotColor(i)}`, testid: `path-${i}` }),
        );
      }
      const g = s("g", { class: "marker", testid: `marker-${i}` });
      g.append(s("circle", { r: MARKER_R, style: `fill:${robotColor(i)}` }));
      this.gMarkers.append(g);
      this.markers.push(g);
      this.markerPos.push(r.start ?? null);
    });
    this.svg.classList.toggle("hide-cells", !this.showCells);
    this.svg.classList.toggle("hide-paths", !this.showPaths);
    this.renderScreen();
  }

  private cellEl(cell: Cell, order: Map<string, number>): SVGPathElement {
    const pts = cell.polygon.map((p) => [p[0], p[1]] as Pt);
    const label = cell.labels.find((l) => order.has(l));
    const fill = label !== undefined ? regionColor(order.get(label) ?? 0) : "none";
    return s("path", { d: pathD(pts), class: label !== undefined ? "cell labelled" : "cell", style: `fill:${fill}`, testid: `cell-${cell.id}` });
  }

  setLayers(cells: boolean, paths: boolean): void {
    this.showCells = cells;
    this.showPaths = paths;
    this.svg.classList.toggle("hide-cells", !cells);
    this.svg.classList.toggle("hide-paths", !paths);
  }

  /** Animation frame: every marker's position (x, y[, z]) and the cells in conflict now. */
  setMarkers(pos: (number[] | null)[], conflictCells: number[], conflictRobots: Set<number>): void {
    this.markerPos = pos;
    this.placeMarkers();
    for (let i = 0; i < this.markers.length; i++) {
      const on = conflictRobots.has(i);
      if (this.markers[i].classList.contains("conflict") !== on) this.markers[i].classList.toggle("conflict", on);
    }
    const key = conflictCells.join(",");
    if (key !== this.conflictKey) {
      this.conflictKey = key;
      this.gConflict.replaceChildren();
      const byId = new Map((this.result?.cells ?? []).map((c) => [c.id, c]));
      for (const id of conflictCells) {
        const c = byId.get(id);
        if (c) this.gConflict.append(s("path", { d: pathD(c.polygon.map((p) => [p[0], p[1]] as Pt)), class: "conflict-cell", testid: `conflict-${id}` }));
      }
    }
  }

  private placeMarkers(): void {
    const { s: sc, tx, ty } = this.view;
    for (let i = 0; i < this.markers.length; i++) {
      const p = this.markerPos[i];
      if (!p) continue;
      this.markers[i].setAttribute("transform", `translate(${(sc * p[0] + tx).toFixed(1)},${(-sc * p[1] + ty).toFixed(1)})`);
    }
  }

  // ---- drawing ----

  finishDraft(): void {
    const pts = this.draft;
    if (!pts) return;
    const clean: Pt[] = [];
    for (const p of pts) {
      const last = clean[clean.length - 1];
      if (!last || Math.hypot(last[0] - p[0], last[1] - p[1]) > 1e-9) clean.push(p);
    }
    if (clean.length > 1) {
      const [a, b] = [clean[0], clean[clean.length - 1]];
      if (Math.hypot(a[0] - b[0], a[1] - b[1]) < 1e-9) clean.pop();
    }
    const tool = this.tool;
    this.draft = null;
    this.renderDraft();
    if (clean.length < 3) return;
    const poly = clean.map((p) => [p[0], p[1]]);
    const doc = this.store.doc;
    const ws = doc.workspace as number[];
    const shape = D.is3D(doc) ? { polygon: poly, z: [ws[2], ws[5]] } : poly;
    if (tool === "obstacle") {
      const index = D.obstacles(doc).length;
      this.store.edit((d) => {
        d.obstacles = [...D.obstacles(d), shape];
      });
      this.store.select({ kind: "obstacle", index });
    } else if (tool === "region") {
      const name = D.nextRegionName(doc);
      this.store.edit((d) => {
        d.regions = { ...D.regions(d), [name]: shape };
      });
      this.store.select({ kind: "region", name });
    }
  }

  abortDraft(): void {
    this.draft = null;
    this.renderDraft();
  }

  get drawing(): boolean {
    return this.draft !== null;
  }

  private addRobot(p: Pt): void {
    const doc = this.store.doc;
    const list = D.robots(doc);
    const last = list.length ? D.robotView(list[list.length - 1]) : null;
    const dict = list.some((r) => typeof r === "object" && r !== null && !Array.isArray(r));
    const ws = doc.workspace as number[];
    const at: number[] = D.is3D(doc) ? [p[0], p[1], last?.at[2] ?? (ws[2] + ws[5]) / 2] : [p[0], p[1]];
    let entry: unknown = at;
    if (dict) {
      const names = new Set(list.map((r) => D.robotView(r)?.name));
      let k = list.length;
      while (names.has(`r${k}`)) k++;
      entry = last?.type ? { name: `r${k}`, at, type: last.type } : { name: `r${k}`, at };
    }
    const index = list.length;
    this.store.edit((d) => {
      d.robots = [...D.robots(d), entry];
    });
    this.store.select({ kind: "robot", index });
  }

  deleteSelected(): void {
    const ref = this.store.selected;
    if (!ref || ref.kind === "workspace") return;
    this.store.edit((d) => D.deleteItem(d, ref));
    this.store.select(null);
  }

  // ---- pointer ----

  private down(e: PointerEvent): void {
    const target = e.target as Element;
    if (e.button === 1 || (e.button === 0 && (this.tool === "hand" || this.spaceDown))) {
      e.preventDefault();
      this.autoFit = false;
      this.drag = { kind: "pan", x0: e.clientX, y0: e.clientY, tx0: this.view.tx, ty0: this.view.ty };
      this.svg.setPointerCapture(e.pointerId);
      this.svg.classList.add("grabbing");
      return;
    }
    if (e.button !== 0) return;
    const p = this.toWorld(e);
    const sp = this.snapPt(p);
    const vertex = target.closest("[data-vertex]");
    const hit = target.closest("[data-ref]");
    const ref = hit ? refFromKey(hit.getAttribute("data-ref") ?? "") : null;
    if (this.tool === "select" || (this.tool === "robot" && ref?.kind === "robot")) {
      if (vertex && this.store.selected) {
        const sel = this.store.selected;
        this.drag = { kind: "vertex", ref: sel, index: Number(vertex.getAttribute("data-vertex")), orig: D.clone(D.getItem(this.store.doc, sel)) };
      } else if (ref) {
        this.store.select(ref);
        if (ref.kind !== "workspace") this.drag = { kind: "move", ref, start: p, orig: D.clone(D.getItem(this.store.doc, ref)) };
      } else {
        this.store.select(null);
      }
      if (this.drag) {
        this.store.begin();
        this.svg.setPointerCapture(e.pointerId);
      }
      return;
    }
    if (this.tool === "workspace") {
      this.drag = { kind: "rect", start: sp, cur: sp };
      this.svg.setPointerCapture(e.pointerId);
      return;
    }
    if (this.tool === "robot") {
      this.addRobot(sp);
      return;
    }
    if (this.tool === "obstacle" || this.tool === "region") {
      if (this.draft && this.draft.length >= 3) {
        const [fx, fy] = this.toScreen(...this.draft[0]);
        const r = this.svg.getBoundingClientRect();
        if (Math.hypot(fx - (e.clientX - r.left), fy - (e.clientY - r.top)) <= CLOSE_PX) {
          this.finishDraft();
          return;
        }
      }
      this.draft = [...(this.draft ?? []), sp];
      this.renderDraft();
    }
  }

  private move(e: PointerEvent): void {
    const p = this.toWorld(e);
    this.cursor = this.snapPt(p);
    this.onCursor(this.cursor);
    const drag = this.drag;
    if (!drag) {
      if (this.draft || ["obstacle", "region", "robot"].includes(this.tool)) this.renderDraft();
      return;
    }
    if (drag.kind === "pan") {
      this.view.tx = drag.tx0 + e.clientX - drag.x0;
      this.view.ty = drag.ty0 + e.clientY - drag.y0;
      this.applyView();
    } else if (drag.kind === "rect") {
      drag.cur = this.cursor;
      this.renderDraft();
    } else if (drag.kind === "vertex") {
      const q = this.cursor;
      this.store.live((d) =>
        D.setItem(d, drag.ref, drag.ref.kind === "robot" ? D.moveRobot(drag.orig, q) : D.moveVertex(drag.orig, drag.index, q)),
      );
    } else if (drag.kind === "move") {
      const [dx, dy] = this.snapDelta(p[0] - drag.start[0], p[1] - drag.start[1]);
      if (dx === 0 && dy === 0 && drag.ref.kind !== "robot") return;
      if (drag.ref.kind === "robot") {
        const q = this.cursor;
        this.store.live((d) => D.setItem(d, drag.ref, D.moveRobot(drag.orig, q)));
      } else {
        this.store.live((d) => D.setItem(d, drag.ref, D.translate(drag.orig, dx, dy)));
      }
    }
  }

  private snapDelta(dx: number, dy: number): Pt {
    if (!this.snap || !(this.step > 0)) return [dx, dy];
    return [Math.round(dx / this.step) * this.step, Math.round(dy / this.step) * this.step];
  }

  private up(e: PointerEvent): void {
    const drag = this.drag;
    this.drag = null;
    this.svg.classList.remove("grabbing");
    if (this.svg.hasPointerCapture(e.pointerId)) this.svg.releasePointerCapture(e.pointerId);
    if (!drag) return;
    if (drag.kind === "rect") {
      const [a, b] = [drag.start, drag.cur];
      this.renderDraft();
      if (Math.abs(a[0] - b[0]) < 1e-9 || Math.abs(a[1] - b[1]) < 1e-9) return;
      const box = [Math.min(a[0], b[0]), Math.min(a[1], b[1]), Math.max(a[0], b[0]), Math.max(a[1], b[1])];
      this.store.edit((d) => {
        const ws = d.workspace;
        d.workspace = D.is3D(d) && Array.isArray(ws) ? [box[0], box[1], ws[2], box[2], box[3], ws[5]] : box;
      });
      this.store.select({ kind: "workspace" });
      this.setTool("select");
    } else if (drag.kind === "move" || drag.kind === "vertex") {
      this.store.end();
    }
  }

  private cancelDrag(): void {
    if (this.drag?.kind === "move" || this.drag?.kind === "vertex") this.store.end();
    this.drag = null;
    this.renderDraft();
  }

  private dblclick(e: MouseEvent): void {
    if (!this.draft) return;
    e.preventDefault();
    this.finishDraft();
  }

  private wheel(e: WheelEvent): void {
    e.preventDefault();
    const r = this.svg.getBoundingClientRect();
    const f = Math.exp(-e.deltaY * (e.deltaMode === 1 ? 0.05 : 0.0015));
    this.zoomBy(f, e.clientX - r.left, e.clientY - r.top);
  }
}
