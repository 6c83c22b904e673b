// The Fly panel: fly the planned mission on the simulated Crazyflies (`petriplan fly`) through
// POST /api/fly, follow the job, and show the verdict, the tracking errors and the flight.
import type { View3D } from "./view3d";

export interface FlyContext {
  request(): {
    name: string;
    document: unknown;
    mission: { kind: string; text: string };
    options: Record<string, unknown>;
  };
  view(): View3D | null;
  onResult(result: unknown | null): void;
}

const POLL_MS = 150;

type Json = Record<string, unknown>;

function isObj(v: unknown): v is Json {
  return typeof v === "object" && v !== null && !Array.isArray(v);
}

function finite(v: unknown): number | null {
  return typeof v === "number" && Number.isFinite(v) ? v : null;
}

function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: Partial<HTMLElementTagNameMap[K]> = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  Object.assign(e, props);
  e.append(...children);
  return e;
}

function testid<T extends HTMLElement>(e: T, id: string): T {
  e.dataset.testid = id;
  return e;
}

/** The message of an error answer or a failed job ({"error", "field", ...}). */
function errorText(v: unknown, fallback: string): string {
  if (!isObj(v)) return fallback;
  const msg = typeof v.error === "string" ? v.error : fallback;
  return typeof v.field === "string" && !msg.includes(v.field) ? `${msg} (field ${v.field})` : msg;
}

function cm(v: number | null): string {
  return v === null ? "—" : (100 * v).toFixed(1);
}

function seconds(v: unknown): string {
  const s = finite(v);
  return s === null ? "" : `${s.toFixed(1)} s`;
}

/** "stage fly · simulated 12.0 of 30.5 s · 1.3 s" from a job's state (the simulated time if
 * the server reports one). */
function progressText(job: Json): string {
  const parts: string[] = [String(job.state ?? "queued")];
  if (typeof job.stage === "string") parts.push(`stage ${job.stage}`);
  const prog = isObj(job.progress) ? job.progress : null;
  const sim = finite(prog?.simulated ?? prog?.simulated_s ?? job.simulated);
  const total = finite(prog?.total ?? prog?.total_s ?? job.total);
  if (sim !== null) parts.push(total !== null ? `simulated ${sim.toFixed(1)} of ${total.toFixed(1)} s` : `simulated ${sim.toFixed(1)} s`);
  const solver = isObj(job.solver) ? job.solver : null;
  if (solver !== null && job.stage === "solve") {
    const inc = finite(solver.incumbent);
    const gap = finite(solver.gap);
    if (inc !== null) parts.push(`incumbent ${inc.toPrecision(5)}${gap !== null ? `, gap ${(100 * gap).toFixed(1)} %` : ""}`);
  }
  const t = seconds(job.elapsed);
  if (t) parts.push(`elapsed ${t}`);
  return parts.join(" · ");
}

function verdictBlock(result: Json): HTMLElement {
  const v = isObj(result.verdict) ? result.verdict : null;
  const ok = v !== null && v.ok === true;
  const head = ok ? "✓ flown and verified" : result.has_plan === false ? "✗ no plan" : "✗ the flight does not meet the mission";
  const badge = el("span", { className: `verdict ${ok ? "ok" : "bad"}` }, head);
  const box = testid(el("div", { className: "fly-verdict" }, badge), "fly-verdict");
  box.dataset.ok = String(ok);
  const summary = v !== null && typeof v.summary === "string" ? v.summary : typeof result.message === "string" ? result.message : "";
  if (summary) box.append(el("div", { className: "verdict-summary" }, summary));
  const problems = v !== null && Array.isArray(v.problems) ? v.problems : [];
  if (problems.length > 0) box.append(el("ul", { className: "verdict-reasons" }, ...problems.map((p) => el("li", {}, String(p)))));
  return box;
}

function cell(tag: "td" | "th", text: string, numeric: boolean): HTMLTableCellElement {
  const c = el(tag, {}, text);
  Object.assign(c.style, { textAlign: numeric ? "right" : "left", padding: "2px 8px", borderBottom: "1px solid #e3e6ea" });
  if (numeric) c.style.fontVariantNumeric = "tabular-nums";
  return c;
}

function errorTable(result: Json): HTMLTableElement {
  const drones = Array.isArray(result.drones) ? result.drones : [];
  const table = testid(el("table", { className: "fly-errors" }), "fly-errors");
  Object.assign(table.style, { borderCollapse: "collapse", width: "100%" });
  table.append(el("thead", {}, el("tr", {}, cell("th", "drone", false), cell("th", "RMS (cm)", true), cell("th", "max (cm)", true))));
  const body = el("tbody");
  drones.forEach((d: unknown, i: number) => {
    const o = isObj(d) ? d : {};
    const name = typeof o.name === "string" ? o.name : `d${i}`;
    const tr = el("tr", {}, cell("td", name, false), cell("td", cm(finite(o.rms_error)), true), cell("td", cm(finite(o.max_error)), true));
    tr.dataset.rms = String(finite(o.rms_error) ?? "");
    tr.dataset.max = String(finite(o.max_error) ?? "");
    body.append(tr);
  });
  table.append(body);
  const stats = isObj(result.stats) ? result.stats : null;
  if (stats !== null) {
    table.append(
      el("tfoot", {}, el("tr", {}, cell("th", "all drones", false), cell("th", cm(finite(stats.rms_error)), true), cell("th", cm(finite(stats.max_error)), true))),
    );
  }
  return table;
}

function statsLine(result: Json): HTMLElement {
  const s = isObj(result.stats) ? result.stats : {};
  const parts: string[] = [];
  const dur = finite(s.duration);
  if (dur !== null) parts.push(`flight ${dur.toFixed(1)} s`);
  const sep = finite(s.min_separation);
  if (sep !== null) parts.push(`min separation ${sep.toFixed(3)} m`);
  const obs = finite(s.min_obstacle_distance);
  if (obs !== null) parts.push(`min distance to an obstacle ${obs.toFixed(3)} m`);
  return testid(el("p", { className: "fly-stats hint" }, parts.join(" · ")), "fly-stats");
}

function summaryBlock(lines: string[]): HTMLPreElement {
  return testid(el("pre", { className: "fly-summary summary" }, lines.join("\n")), "fly-summary");
}

/** The flight's last sample time (s): the replay's length. */
function flightEnd(result: Json): number {
  let end = 0;
  for (const d of Array.isArray(result.drones) ? result.drones : []) {
    const rows = isObj(d) && Array.isArray(d.flown) ? d.flown : [];
    const last: unknown = rows[rows.length - 1];
    const t = Array.isArray(last) ? finite(last[0]) : null;
    if (t !== null) end = Math.max(end, t);
  }
  return end;
}

/** Replay of the flight in the 3D view on the flight's own clock: play/pause, a time slider
 * (frames only while playing). */
function replay(duration: number, view: () => View3D | null): HTMLElement {
  const play = testid(el("button", { type: "button", className: "btn icon", textContent: "▶", title: "Replay the flight" }), "fly-play");
  const slider = testid(el("input", { type: "range", min: "0", max: String(duration), step: "0.05", value: "0" }), "fly-slider");
  const time = testid(el("span", { className: "fly-time muted" }), "fly-time");
  time.style.fontVariantNumeric = "tabular-nums";
  slider.style.flex = "1";
  let playing = false;
  let last = 0;
  const show = (t: number): void => {
    slider.value = String(t);
    time.textContent = `${t.toFixed(1)} s / ${duration.toFixed(1)} s`;
    view()?.setTime(t);
  };
  const stop = (): void => {
    playing = false;
    play.textContent = "▶";
  };
  const tick = (now: number): void => {
    if (!playing || !slider.isConnected) return stop();
    const t = Math.min(Number(slider.value) + (now - last) / 1000, duration);
    last = now;
    show(t);
    if (t >= duration) stop();
    else requestAnimationFrame(tick);
  };
  play.addEventListener("click", () => {
    if (playing) return stop();
    if (Number(slider.value) >= duration) slider.value = "0";
    playing = true;
    play.textContent = "❚❚";
    last = performance.now();
    requestAnimationFrame(tick);
  });
  slider.addEventListener("input", () => show(Number(slider.value)));
  show(0);
  const box = el("div", { className: "fly-replay" }, play, slider, time);
  Object.assign(box.style, { display: "flex", alignItems: "center", gap: "8px" });
  return box;
}

function numberField(labelText: string, value: number, min: number, step: number, id: string): [HTMLLabelElement, HTMLInputElement] {
  const input = testid(el("input", { type: "number", className: "num", value: String(value), min: String(min), step: String(step) }), id);
  return [el("label", { className: "fly-field" }, labelText, " ", input), input];
}

/** What the Fly panel shows for a flown job ``id``. */
function resultBlock(id: string, result: Json, view: () => View3D | null): HTMLElement[] {
  const summary = Array.isArray(result.summary) ? result.summary.map(String) : [];
  const link = testid(el("a", { href: `/api/jobs/${encodeURIComponent(id)}/flight.json`, textContent: "Flight JSON" }), "fly-download");
  link.setAttribute("download", "flight.json");
  link.className = "btn small";
  return [
    verdictBlock(result),
    el("h3", {}, "Replay"),
    replay(flightEnd(result), view),
    el("h3", {}, "Tracking error (flown vs planned)"),
    errorTable(result),
    statsLine(result),
    el("h3", {}, "Downloads"),
    el("div", { className: "fly-downloads" }, link),
    el("h3", {}, "Summary"),
    summaryBlock(summary),
  ];
}

/** The body of POST /api/fly: the page's scenario and mission, the panel's speed and settle,
 * the page's decomposition (the CLI refuses the ones it cannot fly, with its message). */
function flyBody(ctx: FlyContext, speed: number, settle: number): string {
  const req = ctx.request();
  const options: Json = { speed, settle };
  const dec = req.options.decomposition;
  if (typeof dec === "string" && dec) options.decomposition = dec;
  return JSON.stringify({ name: req.name, document: req.document, mission: req.mission, options });
}

export function mountFly(panel: HTMLElement, ctx: FlyContext): void {
  const [speedLabel, speed] = numberField("speed (m/s)", 0.3, 0.01, 0.05, "fly-speed");
  const [settleLabel, settle] = numberField("settle (s)", 3, 0, 0.5, "fly-settle");
  const fly = testid(el("button", { type: "button", className: "btn primary", textContent: "Fly" }), "fly-button");
  const cancel = testid(el("button", { type: "button", className: "btn", textContent: "Cancel", disabled: true }), "fly-cancel");
  const progress = testid(el("div", { className: "fly-progress" }), "fly-progress");
  const out = testid(el("div", { className: "fly-result" }), "fly-result");
  const intro = el(
    "p",
    { className: "fly-intro hint" },
    "Plan the Boolean mission and fly it on simulated Crazyflie 2.0 drones (the firmware's ",
    "cascaded PID controller at 100 Hz), as petriplan fly does.",
  );
  const controls = el("div", { className: "fly-controls" }, speedLabel, settleLabel, fly, cancel);
  Object.assign(controls.style, { display: "flex", flexWrap: "wrap", alignItems: "center", gap: "6px 12px" });
  progress.classList.add("hint");
  panel.replaceChildren(el("h3", {}, "Fly (simulated Crazyflies)"), intro, controls, progress, out);

  let job: string | null = null;
  let timer = 0;

  const finish = (): void => {
    if (timer !== 0) clearTimeout(timer);
    timer = 0;
    job = null;
    fly.disabled = false;
    cancel.disabled = true;
  };

  const showError = (msg: string): void => {
    out.replaceChildren(testid(el("div", { className: "fly-error status-box bad" }, msg), "fly-error"));
  };

  const showResult = (id: string, result: Json): void => {
    ctx.view()?.setFlight(result);
    out.replaceChildren(...resultBlock(id, result, () => ctx.view()));
    ctx.onResult(result);
  };

  const poll = async (id: string): Promise<void> => {
    if (job !== id) return;
    let state: unknown;
    try {
      const res = await fetch(`/api/jobs/${encodeURIComponent(id)}`);
      state = await res.json();
      if (!res.ok) throw new Error(errorText(state, `HTTP ${res.status}`));
    } catch (err) {
      if (job !== id) return;
      finish();
      progress.textContent = "";
      showError(`lost the fly job: ${err instanceof Error ? err.message : String(err)}`);
      return;
    }
    if (job !== id || !isObj(state)) return;
    progress.textContent = progressText(state);
    if (state.state === "done" && isObj(state.result)) {
      finish();
      showResult(id, state.result);
    } else if (state.state === "failed") {
      finish();
      showError(errorText(state.error, "the flight failed"));
    } else if (state.state === "cancelled") {
      finish();
      showError("cancelled");
    } else {
      timer = window.setTimeout(() => void poll(id), POLL_MS);
    }
  };

  fly.addEventListener("click", async () => {
    if (job !== null) return;
    const body = flyBody(ctx, Number(speed.value), Number(settle.value));
    fly.disabled = true;
    out.replaceChildren();
    progress.textContent = "starting…";
    ctx.view()?.setFlight(null);
    ctx.onResult(null);
    try {
      const res = await fetch("/api/fly", {
        method: "POST",
        headers: { "Content-Type": "application/json" },
        body,
      });
      const answer: unknown = await res.json();
      if (!res.ok || !isObj(answer) || typeof answer.job !== "string") throw new Error(errorText(answer, `HTTP ${res.status}`));
      job = answer.job;
      cancel.disabled = false;
      void poll(answer.job);
    } catch (err) {
      finish();
      progress.textContent = "";
      showError(err instanceof Error ? err.message : String(err));
    }
  });

  cancel.addEventListener("click", async () => {
    const id = job;
    if (id === null) return;
    finish();
    progress.textContent = "cancelling…";
    try {
      await fetch(`/api/jobs/${encodeURIComponent(id)}/cancel`, { method: "POST" });
      progress.textContent = "cancelled";
    } catch (err) {
      progress.textContent = `cancel failed: ${String(err)}`;
    }
  });
}
