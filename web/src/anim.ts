// The animation clock over plan.robots[i].timed (piecewise linear), a lasso's timed_cycle looped
// forever after the prefix; conflicts (robots sharing a cell) found at each frame.

import type { Cell, PlanResult, TimedRow } from "./api";

interface Track {
  rows: TimedRow[];
  cycle: TimedRow[] | null;
  hint: number;
}

function at(rows: TimedRow[], t: number, track: Track): number[] {
  const n = rows.length;
  if (t <= rows[0][0]) return rows[0].slice(1);
  if (t >= rows[n - 1][0]) return rows[n - 1].slice(1);
  let i = track.hint;
  if (i < 0 || i >= n - 1 || rows[i][0] > t || rows[i + 1][0] < t) {
    let lo = 0;
    let hi = n - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (rows[mid][0] <= t) lo = mid;
      else hi = mid;
    }
    i = lo;
  }
  track.hint = i;
  const a = rows[i];
  const b = rows[i + 1];
  const span = b[0] - a[0];
  const u = span > 0 ? (t - a[0]) / span : 1;
  const out: number[] = [];
  for (let k = 1; k < a.length; k++) out.push(a[k] + (b[k] - a[k]) * u);
  return out;
}

function inside(poly: number[][], x: number, y: number): boolean {
  let hit = false;
  for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
    const [xi, yi] = poly[i];
    const [xj, yj] = poly[j];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) hit = !hit;
  }
  return hit;
}

export interface Frame {
  time: number;
  positions: (number[] | null)[];
  conflictCells: number[];
  conflictRobots: Set<number>;
}

export class Animation {
  time = 0;
  playing = false;
  speed = 1;
  frames = 0;
  duration = 0;
  lasso = false;
  private loopStart = 0;
  private tracks: (Track | null)[] = [];
  private conflicts: { cell: Cell; robots: number[] }[] = [];
  private last = 0;
  private raf = 0;
  onFrame: (f: Frame) => void = () => {};

  setResult(result: PlanResult | null): void {
    this.pause();
    this.time = 0;
    this.tracks = [];
    this.conflicts = [];
    this.duration = 0;
    this.lasso = false;
    const robots = result?.plan?.robots ?? [];
    let prefixEnd = 0;
    for (const r of robots) {
      const rows = r.timed && r.timed.length ? r.timed : null;
      if (!rows) {
        this.tracks.push(null);
        continue;
      }
      const cycle = r.timed_cycle && r.timed_cycle.length > 1 ? r.timed_cycle : null;
      this.tracks.push({ rows, cycle, hint: 0 });
      prefixEnd = Math.max(prefixEnd, rows[rows.length - 1][0]);
      this.duration = Math.max(this.duration, rows[rows.length - 1][0], cycle ? cycle[cycle.length - 1][0] : 0);
      if (cycle) this.lasso = true;
    }
    this.loopStart = this.lasso ? Math.min(prefixEnd, this.duration) : 0;
    const cells = new Map((result?.cells ?? []).map((c) => [c.id, c]));
    const seen = new Set<string>();
    for (const c of result?.conflicts ?? []) {
      const cell = cells.get(c.cell);
      const key = `${c.cell}:${c.robots.join(",")}`;
      if (cell && !seen.has(key)) {
        seen.add(key);
        this.conflicts.push({ cell, robots: c.robots });
      }
    }
    this.emit();
  }

  get robots(): number {
    return this.tracks.length;
  }

  /** Position of robot i at clock time t (a lasso's cycle repeats after the prefix). */
  position(i: number, t: number): number[] | null {
    const tr = this.tracks[i];
    if (!tr) return null;
    const end = tr.rows[tr.rows.length - 1][0];
    if (!tr.cycle || t <= end) return at(tr.rows, t, tr);
    const c0 = tr.cycle[0][0];
    const period = tr.cycle[tr.cycle.length - 1][0] - c0;
    if (!(period > 0)) return at(tr.cycle, c0, tr);
    const u = c0 + ((((t - c0) % period) + period) % period);
    return at(tr.cycle, u, tr);
  }

  frame(t: number): Frame {
    const positions = this.tracks.map((_, i) => this.position(i, t));
    const cellsOn = new Set<number>();
    const robotsOn = new Set<number>();
    for (const c of this.conflicts) {
      const inCell = c.robots.filter((r) => {
        const p = positions[r];
        return p !== null && p !== undefined && inside(c.cell.polygon, p[0], p[1]);
      });
      if (inCell.length >= 2) {
        cellsOn.add(c.cell.id);
        for (const r of inCell) robotsOn.add(r);
      }
    }
    return { time: t, positions, conflictCells: [...cellsOn].sort((a, b) => a - b), conflictRobots: robotsOn };
  }

  seek(t: number): void {
    this.time = Math.max(0, Math.min(t, this.duration));
    this.emit();
  }

  play(): void {
    if (this.playing || !this.tracks.length) return;
    if (!this.lasso && this.time >= this.duration) this.time = 0;
    this.playing = true;
    this.last = performance.now();
    const tick = (now: number) => {
      if (!this.playing) return;
      const dt = Math.min(0.25, (now - this.last) / 1000);
      this.last = now;
      this.time += dt * this.speed;
      if (this.time >= this.duration) {
        if (this.lasso && this.duration > this.loopStart) {
          this.time = this.loopStart + ((this.time - this.loopStart) % (this.duration - this.loopStart));
        } else {
          this.time = this.duration;
          this.playing = false;
        }
      }
      this.frames++;
      this.emit();
      if (this.playing) this.raf = requestAnimationFrame(tick);
    };
    this.raf = requestAnimationFrame(tick);
    this.emit();
  }

  pause(): void {
    this.playing = false;
    cancelAnimationFrame(this.raf);
  }

  private emit(): void {
    this.onFrame(this.frame(this.time));
  }
}
