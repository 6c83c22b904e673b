// Reading the studio's JSON (scenario documents, plan and fly job results) into the plain
// shapes the 3D view draws.  Every reader is defensive: the document is being edited in the
// page, so a malformed shape is skipped, never thrown on.

import { regionColor, robotColor } from "./colors";

export type Vec3 = [number, number, number];
/** A row of a timed trajectory: [t, x, y, z]. */
export type TimedRow = [number, number, number, number];

export interface PrismShape {
  footprint: [number, number][];
  z0: number;
  z1: number;
}

export interface SceneData {
  dim: 2 | 3;
  /** [x0, y0, z0, x1, y1, z1] */
  bounds: [number, number, number, number, number, number];
  obstacles: PrismShape[];
  regions: { name: string; prism: PrismShape }[];
  robots: { name: string; at: Vec3 }[];
  radius: number;
}

export interface DroneTrack {
  name: string;
  /** the path's points (plan) */
  path: Vec3[];
  /** planned trajectory over time */
  planned: TimedRow[];
  /** a lasso's cycle on the same clock (loops forever after `planned`), or null */
  cycle: TimedRow[] | null;
  /** flown trajectory over time (fly results), or null */
  flown: TimedRow[] | null;
  rms: number | null;
  max: number | null;
}

// the 2D editor's colours (colors.ts), so that a drone or a region looks the same in both views
// (three.js reads hsl() with commas only)
const commas = (css: string): string => css.replace(/^hsl\((\S+) (\S+) (\S+)\)$/, "hsl($1, $2, $3)");
export const droneColour = (i: number): string => commas(robotColor(i));
export const regionColour = (i: number): string => commas(regionColor(i));

function isObj(v: unknown): v is Record<string, unknown> {
  return typeof v === "object" && v !== null && !Array.isArray(v);
}

function num(v: unknown): number | null {
  return typeof v === "number" && Number.isFinite(v) ? v : null;
}

function nums(v: unknown, n?: number): number[] | null {
  if (!Array.isArray(v) || (n !== undefined && v.length !== n)) return null;
  const out: number[] = [];
  for (const x of v) {
    const y = num(x);
    if (y === null) return null;
    out.push(y);
  }
  return out;
}

function points2(v: unknown): [number, number][] | null {
  if (!Array.isArray(v) || v.length < 3) return null;
  const out: [number, number][] = [];
  for (const p of v) {
    const q = nums(p);
    if (q === null || q.length < 2) return null;
    out.push([q[0], q[1]]);
  }
  return out;
}

function boxFootprint(x0: number, y0: number, x1: number, y1: number): [number, number][] {
  return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]];
}

/** A 3D shape ({box: 6 numbers} or {polygon, z}), or a 2D one (polygon, {box: 4}, {polygon})
 * given the flat height ``flat``. */
function readPrism(v: unknown, flat: [number, number]): PrismShape | null {
  if (isObj(v)) {
    const box = nums(v.box);
    if (box !== null && box.length === 6) {
      const [x0, y0, z0, x1, y1, z1] = box;
      return { footprint: boxFootprint(x0, y0, x1, y1), z0, z1 };
    }
    if (box !== null && box.length === 4) {
      const [x0, y0, x1, y1] = box;
      return { footprint: boxFootprint(x0, y0, x1, y1), z0: flat[0], z1: flat[1] };
    }
    const fp = points2(v.polygon);
    if (fp === null) return null;
    const z = nums(v.z, 2);
    return z !== null ? { footprint: fp, z0: z[0], z1: z[1] } : { footprint: fp, z0: flat[0], z1: flat[1] };
  }
  const fp = points2(v);
  return fp === null ? null : { footprint: fp, z0: flat[0], z1: flat[1] };
}

function readRobot(v: unknown, i: number): { name: string; at: Vec3 } | null {
  let at: unknown = v;
  let name = `r${i}`;
  if (isObj(v)) {
    at = v.at;
    if (typeof v.name === "string") name = v.name;
  }
  const p = nums(at);
  if (p === null || p.length < 2) return null;
  return { name, at: [p[0], p[1], p.length >= 3 ? p[2] : 0] };
}

/** The drawable content of a scenario document (null when it has no usable workspace). */
export function readScenario(doc: unknown): SceneData | null {
  if (!isObj(doc)) return null;
  const ws = doc.workspace;
  let bounds: SceneData["bounds"];
  let dim: 2 | 3 = 3;
  const w = nums(ws);
  if (w !== null && w.length === 6) {
    bounds = [w[0], w[1], w[2], w[3], w[4], w[5]];
  } else {
    dim = 2;
    let xy: [number, number][] | null = null;
    if (w !== null && w.length === 4) xy = boxFootprint(w[0], w[1], w[2], w[3]);
    else xy = points2(ws);
    if (xy === null) return null;
    const xs = xy.map((p) => p[0]);
    const ys = xy.map((p) => p[1]);
    bounds = [Math.min(...xs), Math.min(...ys), 0, Math.max(...xs), Math.max(...ys), 0];
  }
  if (!(bounds[3] > bounds[0] && bounds[4] > bounds[1] && bounds[5] >= bounds[2])) return null;
  const size = Math.max(bounds[3] - bounds[0], bounds[4] - bounds[1]);
  const flat: [number, number] = [0, 0.03 * size];
  const obstacles: PrismShape[] = [];
  for (const o of Array.isArray(doc.obstacles) ? doc.obstacles : []) {
    const p = readPrism(o, flat);
    if (p !== null) obstacles.push(p);
  }
  const regions: SceneData["regions"] = [];
  if (isObj(doc.regions)) {
    for (const [name, r] of Object.entries(doc.regions)) {
      const p = readPrism(r, [0, 0.01 * size]);
      if (p !== null) regions.push({ name, prism: p });
    }
  }
  const robots: SceneData["robots"] = [];
  (Array.isArray(doc.robots) ? doc.robots : []).forEach((r: unknown, i: number) => {
    const robot = readRobot(r, i);
    if (robot !== null) robots.push(robot);
  });
  const radius = num(doc.robot_radius) ?? (dim === 3 ? 0.07 : 0.01 * size);
  return { dim, bounds, obstacles, regions, robots, radius };
}

/** Rows [t, x, y(, z)] -> [t, x, y, z] (rows with fewer than 3 numbers are skipped; times
 * kept non-decreasing). */
export function readTimed(v: unknown): TimedRow[] {
  const out: TimedRow[] = [];
  if (!Array.isArray(v)) return out;
  for (const row of v) {
    const q = nums(row);
    if (q === null || q.length < 3) continue;
    const t = out.length > 0 ? Math.max(q[0], out[out.length - 1][0]) : q[0];
    out.push([t, q[1], q[2], q.length >= 4 ? q[3] : 0]);
  }
  return out;
}

function readPath(v: unknown): Vec3[] {
  const out: Vec3[] = [];
  if (!Array.isArray(v)) return out;
  for (const p of v) {
    const q = nums(p);
    if (q !== null && q.length >= 2) out.push([q[0], q[1], q.length >= 3 ? q[2] : 0]);
  }
  return out;
}

/** The planned tracks of a plan job's result (`result.plan.robots`), empty without a plan. */
export function readPlanTracks(result: unknown): DroneTrack[] {
  if (!isObj(result) || !isObj(result.plan) || !Array.isArray(result.plan.robots)) return [];
  return result.plan.robots.map((r: unknown, i: number): DroneTrack => {
    const o = isObj(r) ? r : {};
    const planned = readTimed(o.timed);
    let path = readPath(o.path);
    if (path.length === 0) path = planned.map((row) => [row[1], row[2], row[3]]);
    const cycle = readTimed(o.timed_cycle);
    return {
      name: typeof o.name === "string" ? o.name : `r${i}`,
      path,
      planned,
      cycle: cycle.length >= 2 ? cycle : null,
      flown: null,
      rms: null,
      max: null,
    };
  });
}

/** The drones of a fly job's result (`result.drones`). */
export function readFlightTracks(result: unknown): DroneTrack[] {
  if (!isObj(result) || !Array.isArray(result.drones)) return [];
  return result.drones.map((d: unknown, i: number): DroneTrack => {
    const o = isObj(d) ? d : {};
    const planned = readTimed(o.planned);
    return {
      name: typeof o.name === "string" ? o.name : `d${i}`,
      path: planned.map((row) => [row[1], row[2], row[3]]),
      planned,
      cycle: null,
      flown: readTimed(o.flown),
      rms: num(o.rms_error),
      max: num(o.max_error),
    };
  });
}

/** Position at time ``t`` on piecewise-linear ``rows`` (clamped at both ends). */
export function sampleAt(rows: TimedRow[], t: number): Vec3 | null {
  const n = rows.length;
  if (n === 0) return null;
  if (t <= rows[0][0]) return [rows[0][1], rows[0][2], rows[0][3]];
  const last = rows[n - 1];
  if (t >= last[0]) return [last[1], last[2], last[3]];
  let lo = 0;
  let hi = n - 1; // rows[lo][0] <= t < rows[hi][0]
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (rows[mid][0] <= t) lo = mid;
    else hi = mid;
  }
  const a = rows[lo];
  const b = rows[hi];
  const span = b[0] - a[0];
  const u = span > 0 ? (t - a[0]) / span : 1;
  return [a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2]), a[3] + u * (b[3] - a[3])];
}

/** Where a track is at time ``t``: on the flown trajectory if there is one, else the planned
 * one, looping a lasso's cycle after the prefix. */
export function trackAt(track: DroneTrack, t: number): Vec3 | null {
  if (track.flown !== null && track.flown.length > 0) return sampleAt(track.flown, t);
  const cyc = track.cycle;
  if (cyc !== null) {
    const t0 = cyc[0][0];
    const period = cyc[cyc.length - 1][0] - t0;
    if (t > t0 && period > 0) return sampleAt(cyc, t0 + ((t - t0) % period));
  }
  if (track.planned.length > 0) return sampleAt(track.planned, t);
  return track.path.length > 0 ? track.path[0] : null;
}

/** A round tick step (1, 2 or 5 times a power of ten) giving about ``count`` ticks. */
export function niceStep(extent: number, count = 5): number {
  if (!(extent > 0)) return 1;
  const raw = extent / count;
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  const m = raw / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

export function ticks(lo: number, hi: number, step: number): number[] {
  const out: number[] = [];
  const eps = step * 1e-6;
  for (let v = Math.ceil((lo - eps) / step) * step; v <= hi + eps; v += step) {
    out.push(Math.abs(v) < eps ? 0 : v);
  }
  return out;
}

export function formatMetres(v: number, step: number): string {
  const digits = Math.max(0, Math.min(4, -Math.floor(Math.log10(step) + 1e-9)));
  return v.toFixed(digits);
}
