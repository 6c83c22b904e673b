// The scenario document as the editor sees it: shapes (workspace, obstacles, regions) as lists of
// vertices, robots as points, read from and written back to the document in its own form
// (polygon list, {box}, {polygon, blocks}, 3D {box: six numbers} or {polygon, z}); every key the
// editor does not know is kept.

import type { Doc } from "./api";

export type Pt = [number, number];

export type Ref =
  | { kind: "workspace" }
  | { kind: "obstacle"; index: number }
  | { kind: "region"; name: string }
  | { kind: "robot"; index: number };

export function refKey(r: Ref): string {
  switch (r.kind) {
    case "workspace":
      return "workspace";
    case "obstacle":
      return `obstacle-${r.index}`;
    case "region":
      return `region-${r.name}`;
    case "robot":
      return `robot-${r.index}`;
  }
}

export function sameRef(a: Ref | null, b: Ref | null): boolean {
  return a !== null && b !== null && refKey(a) === refKey(b);
}

function isNum(v: unknown): v is number {
  return typeof v === "number" && Number.isFinite(v);
}

function isPointList(v: unknown): v is number[][] {
  return Array.isArray(v) && v.every((p) => Array.isArray(p) && p.length >= 2 && p.every(isNum));
}

function isRecord(v: unknown): v is Record<string, unknown> {
  return typeof v === "object" && v !== null && !Array.isArray(v);
}

export function clone<T>(v: T): T {
  return JSON.parse(JSON.stringify(v)) as T;
}

export function is3D(doc: Doc): boolean {
  const ws = doc.workspace;
  return Array.isArray(ws) && ws.length === 6 && ws.every(isNum);
}

/** A box [x0, y0, x1, y1] or [x0, y0, z0, x1, y1, z1] as its footprint's corners. */
function boxCorners(box: number[]): Pt[] {
  const [x0, y0, x1, y1] = box.length === 6 ? [box[0], box[1], box[3], box[4]] : box;
  return [
    [x0, y0],
    [x1, y0],
    [x1, y1],
    [x0, y1],
  ];
}

/** The footprint's vertices of a shape entry (workspace, obstacle or region), or null. */
export function verts(item: unknown): Pt[] | null {
  if (Array.isArray(item) && (item.length === 4 || item.length === 6) && item.every(isNum)) {
    return boxCorners(item as number[]);
  }
  if (isPointList(item)) return item.map((p) => [p[0], p[1]] as Pt);
  if (isRecord(item)) {
    const box = item.box;
    if (Array.isArray(box) && (box.length === 4 || box.length === 6) && box.every(isNum)) return boxCorners(box);
    if (isPointList(item.polygon)) return item.polygon.map((p) => [p[0], p[1]] as Pt);
  }
  return null;
}

/** The z range of a 3D shape entry, or null for a 2D one. */
export function zRange(item: unknown): [number, number] | null {
  const six = (v: unknown): v is number[] => Array.isArray(v) && v.length === 6 && v.every(isNum);
  if (six(item)) return [item[2], item[5]];
  if (isRecord(item)) {
    if (six(item.box)) return [item.box[2], item.box[5]];
    const z = item.z;
    if (Array.isArray(z) && z.length === 2 && z.every(isNum)) return [z[0], z[1]];
  }
  return null;
}

export function setZRange(item: unknown, z: [number, number]): unknown {
  const out = clone(item);
  if (Array.isArray(out) && out.length === 6) {
    out[2] = z[0];
    out[5] = z[1];
    return out;
  }
  if (isRecord(out)) {
    if (Array.isArray(out.box) && out.box.length === 6) {
      out.box[2] = z[0];
      out.box[5] = z[1];
    } else {
      out.z = [z[0], z[1]];
    }
  }
  return out;
}

type BoxLike = { box: number[]; write(box: number[]): unknown };

function boxOf(item: unknown): BoxLike | null {
  if (Array.isArray(item) && (item.length === 4 || item.length === 6) && item.every(isNum)) {
    return { box: item as number[], write: (b) => b };
  }
  if (isRecord(item) && Array.isArray(item.box) && (item.box.length === 4 || item.box.length === 6)) {
    return { box: item.box as number[], write: (b) => ({ ...clone(item), box: b }) };
  }
  return null;
}

function writeBox(like: BoxLike, x0: number, y0: number, x1: number, y1: number): unknown {
  const b = like.box;
  const [ax, bx] = [Math.min(x0, x1), Math.max(x0, x1)];
  const [ay, by] = [Math.min(y0, y1), Math.max(y0, y1)];
  if (b.length === 6) return like.write([ax, ay, b[2], bx, by, b[5]]);
  return like.write([ax, ay, bx, by]);
}

function writePolygon(item: unknown, pts: Pt[]): unknown {
  const poly = pts.map((p) => [p[0], p[1]]);
  if (isRecord(item)) return { ...clone(item), polygon: poly };
  return poly;
}

/** The entry with vertex i moved to p (a box stays a box: the opposite corner stays put). */
export function moveVertex(item: unknown, i: number, p: Pt): unknown {
  const like = boxOf(item);
  const vs = verts(item);
  if (!vs) return item;
  if (like) {
    const opp = vs[(i + 2) % 4];
    return writeBox(like, opp[0], opp[1], p[0], p[1]);
  }
  vs[i] = p;
  return writePolygon(item, vs);
}

export function translate(item: unknown, dx: number, dy: number): unknown {
  const like = boxOf(item);
  const vs = verts(item);
  if (!vs) return item;
  if (like) {
    const [a, , c] = [vs[0], vs[1], vs[2]];
    return writeBox(like, a[0] + dx, a[1] + dy, c[0] + dx, c[1] + dy);
  }
  return writePolygon(
    item,
    vs.map((v) => [v[0] + dx, v[1] + dy] as Pt),
  );
}

export function isBox(item: unknown): boolean {
  return boxOf(item) !== null;
}

// ---- robots ----

export interface RobotView {
  at: number[];
  name: string | null;
  type: string | null;
}

export function robotView(entry: unknown): RobotView | null {
  if (Array.isArray(entry) && entry.length >= 2 && entry.every(isNum)) return { at: entry as number[], name: null, type: null };
  if (isRecord(entry) && Array.isArray(entry.at) && entry.at.every(isNum)) {
    return {
      at: entry.at as number[],
      name: typeof entry.name === "string" ? entry.name : null,
      type: typeof entry.type === "string" ? entry.type : null,
    };
  }
  return null;
}

export function moveRobot(entry: unknown, p: Pt): unknown {
  if (Array.isArray(entry)) return entry.length === 3 ? [p[0], p[1], entry[2]] : [p[0], p[1]];
  if (isRecord(entry) && Array.isArray(entry.at)) {
    const at = entry.at as number[];
    return { ...clone(entry), at: at.length === 3 ? [p[0], p[1], at[2]] : [p[0], p[1]] };
  }
  return entry;
}

/** The robot entry with its name / type / z changed (a plain point becomes {name, at, type}). */
export function editRobot(entry: unknown, change: { name?: string; type?: string; z?: number }): unknown {
  const view = robotView(entry);
  if (!view) return entry;
  const out: Record<string, unknown> = isRecord(entry) ? clone(entry) : { at: clone(view.at) };
  if (change.name !== undefined) {
    if (change.name) out.name = change.name;
    else delete out.name;
  }
  if (change.type !== undefined) {
    if (change.type) out.type = change.type;
    else delete out.type;
  }
  if (change.z !== undefined) {
    const at = (out.at as number[]).slice();
    at[2] = change.z;
    out.at = at;
  }
  if (out.name === undefined && out.type === undefined && Object.keys(out).length === 1) return out.at;
  // keep the usual key order: name, at, type
  const ordered: Record<string, unknown> = {};
  for (const k of ["name", "at", "type"]) if (k in out) ordered[k] = out[k];
  for (const k of Object.keys(out)) if (!(k in ordered)) ordered[k] = out[k];
  return ordered;
}

// ---- document access ----

export function obstacles(doc: Doc): unknown[] {
  return Array.isArray(doc.obstacles) ? doc.obstacles : [];
}

export function regions(doc: Doc): Record<string, unknown> {
  return isRecord(doc.regions) ? doc.regions : {};
}

export function robots(doc: Doc): unknown[] {
  return Array.isArray(doc.robots) ? doc.robots : [];
}

export function typeNames(doc: Doc): string[] {
  return isRecord(doc.types) ? Object.keys(doc.types) : [];
}

export function getItem(doc: Doc, r: Ref): unknown {
  switch (r.kind) {
    case "workspace":
      return doc.workspace;
    case "obstacle":
      return obstacles(doc)[r.index];
    case "region":
      return regions(doc)[r.name];
    case "robot":
      return robots(doc)[r.index];
  }
}

export function setItem(doc: Doc, r: Ref, value: unknown): void {
  switch (r.kind) {
    case "workspace":
      doc.workspace = value;
      return;
    case "obstacle":
      doc.obstacles = obstacles(doc).slice();
      (doc.obstacles as unknown[])[r.index] = value;
      return;
    case "region":
      doc.regions = { ...regions(doc), [r.name]: value };
      return;
    case "robot":
      doc.robots = robots(doc).slice();
      (doc.robots as unknown[])[r.index] = value;
      return;
  }
}

export function deleteItem(doc: Doc, r: Ref): void {
  switch (r.kind) {
    case "workspace":
      return; // a scenario needs its workspace
    case "obstacle":
      doc.obstacles = obstacles(doc).filter((_, i) => i !== r.index);
      return;
    case "region": {
      const next = { ...regions(doc) };
      delete next[r.name];
      doc.regions = next;
      return;
    }
    case "robot":
      doc.robots = robots(doc).filter((_, i) => i !== r.index);
      return;
  }
}

/** Rename a region in place (its order in the mapping kept). */
export function renameRegion(doc: Doc, from: string, to: string): void {
  const next: Record<string, unknown> = {};
  for (const [k, v] of Object.entries(regions(doc))) next[k === from ? to : k] = v;
  doc.regions = next;
}

export const NAME_RE = /^[A-Za-z_][A-Za-z0-9_]*$/;

export function nextRegionName(doc: Doc): string {
  const taken = new Set(Object.keys(regions(doc)));
  for (let i = 1; ; i++) if (!taken.has(`R${i}`)) return `R${i}`;
}

/** Which entry a CLI error's field names: robots[1], regions.Y1[2], obstacles[0].box, workspace. */
export function refOfField(field: string | null): Ref | null {
  if (!field) return null;
  let m = /^robots\[(\d+)\]/.exec(field);
  if (m) return { kind: "robot", index: Number(m[1]) };
  m = /^obstacles\[(\d+)\]/.exec(field);
  if (m) return { kind: "obstacle", index: Number(m[1]) };
  m = /^regions\.([^.[\]]+)/.exec(field);
  if (m) return { kind: "region", name: m[1] };
  if (field.startsWith("workspace")) return { kind: "workspace" };
  return null;
}

export function blankDoc(): Doc {
  return { name: "untitled", workspace: [0, 0, 20, 10], obstacles: [], regions: {}, robots: [] };
}

/** The bounding box [x0, y0, x1, y1] of everything drawn. */
export function bounds(doc: Doc): [number, number, number, number] {
  const pts: Pt[] = [];
  const ws = verts(doc.workspace);
  if (ws) pts.push(...ws);
  for (const o of obstacles(doc)) pts.push(...(verts(o) ?? []));
  for (const r of Object.values(regions(doc))) pts.push(...(verts(r) ?? []));
  for (const r of robots(doc)) {
    const v = robotView(r);
    if (v) pts.push([v.at[0], v.at[1]]);
  }
  if (!pts.length) return [0, 0, 10, 10];
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  for (const [x, y] of pts) {
    x0 = Math.min(x0, x);
    y0 = Math.min(y0, y);
    x1 = Math.max(x1, x);
    y1 = Math.max(y1, y);
  }
  return [x0, y0, x1, y1];
}

/** A grid step for the drawing: about a fortieth of its extent, rounded to 1, 2 or 5 x 10^k. */
export function niceStep(doc: Doc): number {
  const [x0, y0, x1, y1] = bounds(doc);
  const raw = Math.max(x1 - x0, y1 - y0, 1e-9) / 40;
  const p = 10 ** Math.floor(Math.log10(raw));
  const m = raw / p;
  const nice = m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10;
  return Number((nice * p).toPrecision(3));
}
