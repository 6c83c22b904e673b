// petriplan studio: the page. Draw a scenario, type a mission, plan, watch the team.
//
// Stable data-testid names (the browser tests and bench/studio.py use them):
//   top bar      file-list file-open file-load file-input new-scenario scenario-file save
//                download-yaml import-open status plan cancel
//   import       import-dialog import-map import-scen import-agents import-name import-run
//                import-cancel import-error
//   tools        tool-select tool-hand tool-workspace tool-obstacle tool-region tool-robot
//                undo redo delete snap snap-step zoom-fit cursor
//   drawing      canvas shape-workspace shape-obstacle-N shape-region-NAME robot-N vertex-N
//                draft draft-first cell-N path-N marker-N conflict-N view-2d view-3d view3d
//   progress     progress progress-stage stage-NAME progress-solver progress-elapsed
//   side tabs    tab-scenario tab-mission tab-options tab-results
//   scenario     scenario-status scenario-error entry-workspace entry-obstacle-N
//                entry-region-NAME entry-robot-N entry-error load-error doc-name region-name-N
//                robot-name-N robot-type-N robot-z-N workspace-z0/-z1 obstacle-N-z0/-z1
//                region-N-z0/-z1
//   mission      mission-kind mission-input mission-error mission-error-span
//                mission-complete complete-NAME
//   options      opt-decomposition opt-cell_size opt-smooth opt-collisions opt-planner opt-k
//                opt-time_limit opt-speed opt-radius opt-reset
//   results      verdict verdict-reasons result-message result-stale stats stat-cells
//                stat-places stat-transitions stat-variables stat-solve stat-conflicts
//                show-cells show-paths download-plan download-scenario download-png
//                download-svg download-gif download-mp4 summary job-error fly-panel
//   animation    anim-play anim-slider anim-time anim-speed
//   messages     toast
// window.studio = {frames, state(), timings, doc(), screen(x, y)} for the tests and the fps measurement.

import { Animation, type Frame } from "./anim";
import {
  errorText,
  getJson,
  postForText,
  postJson,
  type Doc,
  type FileList,
  type Info,
  type Job,
  type PlanResult,
  type ScenarioAnswer,
  type ScenarioCheck,
} from "./api";
import * as D from "./doc";
import { debounce, fmt, h } from "./dom";
import { Editor, type Tool } from "./editor";
import { mountFly } from "./fly";
import { MissionBox } from "./mission";
import { resultsPanel, scenarioPanel } from "./panels";
import { Store } from "./store";
import { View3D } from "./view3d";

const STAGES = ["decompose", "net", "solve", "paths", "verify"];
const TOOLS: { tool: Tool; label: string; key: string; title: string }[] = [
  { tool: "select", label: "Select", key: "v", title: "Select, move, edit vertices (V)" },
  { tool: "hand", label: "Pan", key: "h", title: "Pan the view (H, or Space+drag, or middle button)" },
  { tool: "workspace", label: "Workspace", key: "w", title: "Drag a rectangle: the workspace (W)" },
  { tool: "obstacle", label: "Obstacle", key: "o", title: "Click vertices; click the first, Enter or double-click to close; Esc aborts (O)" },
  { tool: "region", label: "Region", key: "r", title: "Click vertices of a named region (R)" },
  { tool: "robot", label: "Robot", key: "b", title: "Click to place a robot (B)" },
];
const OPTIONS: { key: string; label: string; kind: "choice" | "number"; placeholder?: string; step?: string }[] = [
  { key: "decomposition", label: "Decomposition", kind: "choice" },
  { key: "cell_size", label: "Cell size", kind: "number", placeholder: "auto", step: "any" },
  { key: "smooth", label: "Smoothing", kind: "choice" },
  { key: "collisions", label: "Collisions", kind: "choice" },
  { key: "planner", label: "Planner (temporal)", kind: "choice" },
  { key: "k", label: "Steps k", kind: "number", placeholder: "automatic", step: "1" },
  { key: "time_limit", label: "Time limit (s)", kind: "number", placeholder: "none", step: "any" },
  { key: "speed", label: "Speed (units/s)", kind: "number", placeholder: "1", step: "any" },
  { key: "radius", label: "Robot radius", kind: "number", placeholder: "scenario's, else 0", step: "any" },
];

interface StudioState {
  tool: Tool;
  dim: 2 | 3;
  robots: number;
  playing: boolean;
  time: number;
  duration: number;
  job: string | null;
  jobState: string | null;
  hasResult: boolean;
  valid: boolean | null;
  missionOk: boolean;
  markers: number[][];
}

declare global {
  interface Window {
    studio: {
      frames: number;
      state(): StudioState;
      timings: Record<string, number>;
      /** A copy of the edited scenario document. */
      doc(): Doc;
      /** The page (client) coordinates of the world point (x, y) in the 2D editor. */
      screen(x: number, y: number): [number, number];
    };
  }
}

function button(label: string, testid: string, onclick: () => void, title?: string, cls = "btn"): HTMLButtonElement {
  return h("button", { type: "button", class: cls, testid, title, onclick }, label);
}

function saveBlob(text: string, name: string, type: string): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = h("a", { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  window.setTimeout(() => URL.revokeObjectURL(url), 1000);
}

class App {
  readonly store = new Store();
  readonly anim = new Animation();
  readonly editor: Editor;
  readonly mission: MissionBox;
  private check: ScenarioCheck | null = null;
  private warnings: string[] = [];
  private result: PlanResult | null = null;
  private resultJob: string | null = null;
  private stale = false;
  private failure: string | null = null;
  private job: Job | null = null;
  private jobId: string | null = null;
  private pollTimer = 0;
  private view3d: View3D | null = null;
  private mode: "2d" | "3d" = "2d";
  private lastFrame: Frame | null = null;
  private checkSeq = 0;
  /** The message of the last file that failed to open, load or save (until the next success). */
  private loadError: string | null = null;
  readonly timings: Record<string, number> = {};
  private readonly optionEls = new Map<string, HTMLInputElement | HTMLSelectElement>();
  private readonly el = {
    files: h("select", { testid: "file-list", "aria-label": "scenario files" }),
    fileName: h("input", { type: "text", testid: "scenario-file", class: "file-name", "aria-label": "file name", spellcheck: "false" }),
    status: h("span", { class: "status-dot", testid: "status", title: "" }),
    plan: button("Plan", "plan", () => void this.plan(), "Run the planner (Ctrl+Enter)", "btn primary"),
    cancel: button("Cancel", "cancel", () => void this.cancel(), "Stop the solve", "btn"),
    progress: h("div", { class: "progress", testid: "progress", hidden: true }),
    scenario: h("div", { class: "tab-body", "data-tab": "scenario" }),
    missionTab: h("div", { class: "tab-body", "data-tab": "mission", hidden: true }),
    options: h("div", { class: "tab-body", "data-tab": "options", hidden: true }),
    results: h("div", { class: "tab-body", "data-tab": "results", hidden: true }),
    resultsBody: h("div"),
    layers: h("div", { class: "layers" }),
    fly: h("div", { class: "fly-panel", testid: "fly-panel", hidden: true }),
    play: button("▶", "anim-play", () => this.togglePlay(), "Play / pause (K)", "btn icon"),
    slider: h("input", { type: "range", min: "0", max: "0", step: "any", value: "0", testid: "anim-slider", "aria-label": "time" }),
    time: h("span", { class: "anim-time", testid: "anim-time" }, "0.0 s / 0.0 s"),
    speed: h("select", { testid: "anim-speed", "aria-label": "animation speed" }),
    undo: button("Undo", "undo", () => this.store.undo(), "Undo (Ctrl+Z)"),
    redo: button("Redo", "redo", () => this.store.redo(), "Redo (Ctrl+Shift+Z, Ctrl+Y)"),
    del: button("Delete", "delete", () => this.editor.deleteSelected(), "Delete the selection (Del)"),
    snap: h("input", { type: "checkbox", testid: "snap", checked: true, "aria-label": "snap to grid" }),
    step: h("input", { type: "number", testid: "snap-step", value: "0.5", min: "0", step: "any", class: "num", "aria-label": "grid step" }),
    cursor: h("span", { class: "cursor-pos", testid: "cursor" }),
    view2d: button("2D", "view-2d", () => this.setMode("2d"), "The editor", "seg active"),
    view3dBtn: button("3D", "view-3d", () => this.setMode("3d"), "The 3D view", "seg"),
    view3dBox: h("div", { id: "view3d", class: "view3d", testid: "view3d", hidden: true }),
    stage: h("div", { class: "stage" }),
    tabs: new Map<string, HTMLButtonElement>(),
    toolBtns: new Map<Tool, HTMLButtonElement>(),
    importDlg: h("dialog", { class: "dialog", testid: "import-dialog" }),
  };

  constructor(
    private readonly info: Info,
    root: HTMLElement,
  ) {
    this.mission = new MissionBox(info.choices.kind ?? ["boolean", "ltl", "regex", "omega"], info.ltl);
    this.mission.regions = () => Object.keys(D.regions(this.store.doc));
    root.append(this.topBar(), this.body(), this.el.importDlg);
    this.editor = new Editor(this.store, this.el.stage);
    this.el.stage.append(this.el.view3dBox);
    this.editor.onTool = (t) => this.el.toolBtns.forEach((b, k) => b.classList.toggle("active", k === t));
    this.editor.onCursor = (p) => (this.el.cursor.textContent = p ? `${fmt(p[0], 2)}, ${fmt(p[1], 2)}` : "");
    this.editor.setTool("select");
    this.anim.onFrame = (f) => this.frame(f);
    this.store.on("doc", () => this.docChanged());
    this.store.on("select", () => this.renderScenario());
    this.store.on("invalid", () => this.renderScenario());
    this.buildImport();
    this.keys();
    this.renderResults();
    this.renderProgress();
    window.studio = {
      frames: 0,
      state: () => this.state(),
      timings: this.timings,
      doc: () => D.clone(this.store.doc),
      screen: (x, y) => {
        const r = this.editor.svg.getBoundingClientRect();
        const [sx, sy] = this.editor.toScreen(x, y);
        return [r.left + sx, r.top + sy];
      },
    };
    Object.defineProperty(window.studio, "frames", { get: () => this.anim.frames });
  }

  // ---- layout ----

  private topBar(): HTMLElement {
    const load = h("input", { type: "file", accept: ".yaml,.yml,.json", testid: "file-input", hidden: true });
    load.addEventListener("change", () => void this.loadFile(load));
    return h(
      "header",
      { class: "topbar" },
      h("div", { class: "brand" }, h("span", { class: "logo" }, "◆"), "petriplan ", h("b", {}, "studio")),
      h(
        "div",
        { class: "group" },
        this.el.files,
        button("Open", "file-open", () => void this.openSelected(), "Open the scenario picked in the list"),
        button("Load file…", "file-load", () => load.click(), "Load a scenario file from this computer"),
        load,
        button("Import MovingAI…", "import-open", () => this.el.importDlg.showModal(), "Import a MovingAI .map (+ .scen)"),
        button("New", "new-scenario", () => this.newScenario(), "A blank scenario"),
      ),
      h(
        "div",
        { class: "group" },
        this.el.fileName,
        button("Save", "save", () => void this.save(), "Save into the studio's folder (Ctrl+S)"),
        button("YAML ↓", "download-yaml", () => void this.downloadYaml(), "Download the scenario as YAML"),
      ),
      h("div", { class: "spacer" }),
      this.el.status,
      this.el.cancel,
      this.el.plan,
    );
  }

  private toolbar(): HTMLElement {
    const tools = h("div", { class: "group tools", role: "toolbar" });
    for (const t of TOOLS) {
      const b = button(t.label, `tool-${t.tool}`, () => this.editor.setTool(t.tool), t.title, "btn tool");
      this.el.toolBtns.set(t.tool, b);
      tools.append(b);
    }
    this.el.snap.addEventListener("change", () => {
      this.editor.snap = this.el.snap.checked;
      this.editor.renderScreen();
    });
    this.el.step.addEventListener("change", () => {
      const v = Number(this.el.step.value);
      if (v > 0) this.editor.step = v;
      this.editor.renderScreen();
    });
    return h(
      "div",
      { class: "toolbar" },
      tools,
      h("div", { class: "group" }, this.el.undo, this.el.redo, this.el.del),
      h(
        "div",
        { class: "group" },
        h("label", { class: "snap", title: "Snap to a grid of this step" }, this.el.snap, "Snap", this.el.step),
        button("Fit", "zoom-fit", () => this.editor.fit(), "Zoom to fit (F)"),
      ),
      h("div", { class: "spacer" }),
      this.viewTabs,
    );
  }

  private readonly viewTabs = h("div", { class: "viewtabs", hidden: true });

  private body(): HTMLElement {
    for (const sp of [0.5, 1, 2, 4, 8]) this.el.speed.append(h("option", { value: sp, selected: sp === 1 }, `${sp}×`));
    this.el.speed.addEventListener("change", () => (this.anim.speed = Number(this.el.speed.value)));
    this.el.slider.addEventListener("input", () => {
      this.anim.pause();
      this.anim.seek(Number(this.el.slider.value));
    });
    const animBar = h(
      "div",
      { class: "animbar" },
      this.el.play,
      this.el.slider,
      this.el.time,
      h("label", { class: "muted" }, "speed ", this.el.speed),
      h("span", { class: "spacer" }),
      this.el.cursor,
    );
    this.viewTabs.append(this.el.view2d, this.el.view3dBtn);
    const centre = h("main", { class: "centre" }, this.toolbar(), this.el.progress, this.el.stage, animBar);
    const tabs = h("nav", { class: "tabs", role: "tablist" });
    for (const [key, label] of [
      ["scenario", "Scenario"],
      ["mission", "Mission"],
      ["options", "Options"],
      ["results", "Results"],
    ]) {
      const b = button(label, `tab-${key}`, () => this.showTab(key), undefined, key === "scenario" ? "tab active" : "tab");
      this.el.tabs.set(key, b);
      tabs.append(b);
    }
    this.el.missionTab.append(this.mission.root, h("p", { class: "hint" }, "Ctrl+Enter plans."));
    this.buildOptions();
    this.el.results.append(this.el.resultsBody, this.el.layers, this.el.fly);
    const side = h("aside", { class: "side" }, tabs, this.el.scenario, this.el.missionTab, this.el.options, this.el.results);
    return h("div", { class: "body" }, centre, side);
  }

  private buildOptions(): void {
    const box = this.el.options;
    const d = this.info.defaults;
    for (const o of OPTIONS) {
      let input: HTMLInputElement | HTMLSelectElement;
      if (o.kind === "choice") {
        input = h("select", { testid: `opt-${o.key}` });
        const def = d[o.key];
        input.append(h("option", { value: "" }, def !== undefined ? `default (${def})` : "default"));
        for (const c of this.info.choices[o.key] ?? []) input.append(h("option", { value: c }, c));
      } else {
        const def = d[o.key];
        input = h("input", { type: "number", step: o.step, min: "0", testid: `opt-${o.key}`, placeholder: def !== undefined ? String(def) : o.placeholder });
      }
      this.optionEls.set(o.key, input);
      box.append(h("label", { class: "field" }, h("span", {}, o.label), input));
    }
    box.append(
      h("p", { class: "hint" }, "Empty fields take the CLI's defaults (petriplan plan --help)."),
      button("Reset to defaults", "opt-reset", () => this.optionEls.forEach((el) => (el.value = ""))),
    );
  }

  private options(): Record<string, unknown> {
    const out: Record<string, unknown> = {};
    for (const [key, el] of this.optionEls) {
      const v = el.value.trim();
      if (!v) continue;
      out[key] = el instanceof HTMLInputElement ? Number(v) : v;
    }
    return out;
  }

  showTab(key: string): void {
    for (const [k, b] of this.el.tabs) b.classList.toggle("active", k === key);
    for (const body of [this.el.scenario, this.el.missionTab, this.el.options, this.el.results]) body.hidden = body.dataset.tab !== key;
  }

  // ---- scenario ----

  load(doc: Doc, name: string, warnings: string[] = []): void {
    this.warnings = warnings;
    this.loadError = null;
    this.el.fileName.value = name;
    this.setResult(null, null);
    this.store.load(doc, name);
    const spec = typeof doc.spec === "string" ? doc.spec : "";
    this.mission.set("boolean", spec);
    const dim = D.is3D(doc) ? 3 : 2;
    this.viewTabs.hidden = dim !== 3;
    this.el.fly.hidden = dim !== 3;
    if (dim !== 3 && this.mode === "3d") this.setMode("2d");
    if (dim === 3) this.ensure3d()?.setScenario(this.store.doc);
    this.setStep(D.niceStep(this.store.doc));
    requestAnimationFrame(() => this.editor.fit());
  }

  private setStep(step: number): void {
    this.editor.step = step;
    this.el.step.value = String(step);
    this.editor.renderScreen();
  }

  private docChanged(): void {
    this.check = null;
    this.checkSeq++; // an answer about the previous document is stale
    if (this.result) this.stale = true;
    this.renderScenario();
    this.validate();
    this.updateButtons();
    if (this.view3d && D.is3D(this.store.doc)) this.view3d.setScenario(this.store.doc);
  }

  private readonly validate = debounce(() => void this.runCheck(), 250);

  private async runCheck(): Promise<void> {
    const seq = ++this.checkSeq;
    try {
      const ans = await postJson<ScenarioCheck>("/api/scenario/check", { name: this.fileName(), document: this.store.doc });
      if (seq !== this.checkSeq) return;
      this.check = ans;
      if (ans.ok) this.warnings = ans.warnings ?? [];
      this.store.setInvalid(ans.ok ? null : D.refOfField(ans.field));
    } catch (e) {
      if (seq !== this.checkSeq) return;
      this.check = { ok: false, error: errorText(e), field: null, line: null };
      this.store.setInvalid(null);
    }
    this.updateButtons();
  }

  private renderScenario(): void {
    const scroll = this.el.scenario.scrollTop;
    this.el.scenario.replaceChildren(scenarioPanel(this.store, { check: this.check, warnings: this.warnings, loadError: this.loadError }));
    this.el.scenario.scrollTop = scroll;
    const sel = this.store.selected;
    if (sel) this.el.scenario.querySelector(`[data-testid="entry-${D.refKey(sel)}"]`)?.scrollIntoView({ block: "nearest" });
    const ok = this.check?.ok;
    this.el.status.className = `status-dot ${ok === undefined ? "pending" : ok ? "ok" : "bad"}`;
    this.el.status.title = ok === undefined ? "checking…" : ok ? "scenario valid" : this.check && !this.check.ok ? this.check.error : "";
    this.el.status.textContent = ok === undefined ? "checking" : ok ? "valid" : "invalid";
  }

  private fileName(): string {
    const v = this.el.fileName.value.trim() || "untitled.yaml";
    return /\.(ya?ml|json)$/i.test(v) ? v : `${v}.yaml`;
  }

  async refreshFiles(): Promise<void> {
    try {
      const list = await getJson<FileList>("/api/files");
      this.el.files.replaceChildren(
        h("option", { value: "" }, list.files.length ? `${list.files.length} file(s) in folder…` : "folder is empty"),
        ...list.files.map((f) => h("option", { value: f.name }, f.name)),
      );
      this.el.files.title = list.folder;
    } catch (e) {
      this.toast(errorText(e), true);
    }
  }

  async open(name: string): Promise<void> {
    try {
      const ans = await getJson<ScenarioAnswer>(`/api/scenario?name=${encodeURIComponent(name)}`);
      this.load(ans.document, ans.name, ans.warnings);
    } catch (e) {
      this.loadFailed(e);
    }
  }

  private async openSelected(): Promise<void> {
    if (this.el.files.value) await this.open(this.el.files.value);
  }

  private async loadFile(input: HTMLInputElement): Promise<void> {
    const file = input.files?.[0];
    input.value = "";
    if (!file) return;
    try {
      const ans = await postJson<ScenarioAnswer>("/api/scenario/parse", { name: file.name, text: await file.text() });
      this.load(ans.document, ans.name, ans.warnings);
    } catch (e) {
      this.loadFailed(e);
    }
  }

  private loadFailed(e: unknown): void {
    this.showTab("scenario");
    this.loadError = errorText(e);
    this.renderScenario();
    this.toast(errorText(e), true);
  }

  private newScenario(): void {
    this.load(D.blankDoc(), "untitled.yaml");
  }

  private withSpec(): Doc {
    const doc = D.clone(this.store.doc);
    const m = this.mission.value;
    if (m.kind === "boolean" && m.text.trim()) doc.spec = m.text.trim();
    return doc;
  }

  private async save(): Promise<void> {
    const name = this.fileName();
    try {
      const ans = await postJson<{ saved: string }>("/api/scenario/save", { name, document: this.withSpec() });
      this.el.fileName.value = ans.saved;
      this.loadError = null;
      this.renderScenario();
      this.toast(`saved ${ans.saved}`);
      void this.refreshFiles();
    } catch (e) {
      this.loadFailed(e);
    }
  }

  private async downloadYaml(): Promise<void> {
    try {
      const text = await postForText("/api/scenario/yaml", { document: this.withSpec(), name: this.fileName() });
      saveBlob(text, this.fileName().replace(/\.(json|yml)$/i, ".yaml"), "text/yaml");
    } catch (e) {
      this.toast(errorText(e), true);
    }
  }

  private buildImport(): void {
    const map = h("input", { type: "file", accept: ".map", testid: "import-map" });
    const scen = h("input", { type: "file", accept: ".scen", testid: "import-scen" });
    const agents = h("input", { type: "number", min: "1", value: "4", testid: "import-agents", class: "num" });
    const name = h("input", { type: "text", placeholder: "from the map", testid: "import-name" });
    const error = h("div", { class: "formula-message bad", testid: "import-error" });
    const run = async () => {
      const m = map.files?.[0];
      if (!m) {
        error.textContent = "pick a .map file";
        return;
      }
      try {
        const ans = await postJson<ScenarioAnswer>("/api/import/movingai", {
          map: await m.text(),
          scen: scen.files?.[0] ? await scen.files[0].text() : null,
          agents: Number(agents.value) || 1,
          name: name.value.trim() || m.name.replace(/\.map$/, ""),
        });
        this.el.importDlg.close();
        error.textContent = "";
        this.load(ans.document, /\.(ya?ml|json)$/i.test(ans.name) ? ans.name : `${ans.name}.yaml`, ans.warnings);
      } catch (e) {
        error.textContent = errorText(e);
      }
    };
    this.el.importDlg.append(
      h("h2", {}, "Import a MovingAI map"),
      h("label", { class: "field" }, h("span", {}, "Map (.map)"), map),
      h("label", { class: "field" }, h("span", {}, "Scenario (.scen, optional)"), scen),
      h("label", { class: "field" }, h("span", {}, "Agents"), agents),
      h("label", { class: "field" }, h("span", {}, "Name"), name),
      error,
      h(
        "div",
        { class: "dialog-buttons" },
        button("Cancel", "import-cancel", () => this.el.importDlg.close()),
        button("Import", "import-run", () => void run(), undefined, "btn primary"),
      ),
    );
  }

  // ---- plan ----

  private request(): { name: string; document: Doc; mission: { kind: string; text: string }; options: Record<string, unknown> } {
    return { name: this.fileName(), document: this.store.doc, mission: this.mission.value, options: this.options() };
  }

  private running(): boolean {
    return this.job !== null && (this.job.state === "queued" || this.job.state === "running");
  }

  private updateButtons(): void {
    this.el.plan.disabled = this.running();
    this.el.cancel.hidden = !this.running();
    this.el.undo.disabled = !this.store.canUndo();
    this.el.redo.disabled = !this.store.canRedo();
  }

  async plan(): Promise<void> {
    if (this.running()) return;
    this.timings.planClicked = performance.now();
    delete this.timings.pathsDrawn;
    this.failure = null;
    const req = this.request();
    this.job = { job: "", kind: "plan", state: "queued", stage: null, stages: [], solver: null, elapsed: 0, error: null, result: null };
    this.updateButtons();
    this.renderProgress();
    try {
      const ans = await postJson<{ job: string }>("/api/plan", req);
      if (!this.job || this.job.job !== "") return; // cancelled meanwhile
      this.jobId = ans.job;
      this.job.job = ans.job;
      this.poll(ans.job);
    } catch (e) {
      this.jobFailed(errorText(e));
    }
  }

  private poll(id: string): void {
    const tick = async () => {
      if (this.jobId !== id) return;
      try {
        const job = await getJson<Job>(`/api/jobs/${encodeURIComponent(id)}`);
        if (this.jobId !== id) return;
        this.job = job;
        this.renderProgress();
        if (job.state === "done") {
          this.jobId = null;
          this.setResult(job.result, id);
          this.showTab("results");
          this.timings.pathsDrawn = performance.now();
          this.timings.planMs = this.timings.pathsDrawn - (this.timings.planClicked ?? 0);
        } else if (job.state === "failed") {
          this.jobId = null;
          const e = job.error;
          this.jobFailed(e ? e.error : "the job failed");
          const ref = D.refOfField(e?.field ?? null);
          if (ref) this.store.setInvalid(ref);
        } else if (job.state === "cancelled") {
          this.jobId = null;
        } else {
          this.pollTimer = window.setTimeout(() => void tick(), 100);
        }
      } catch (e) {
        if (this.jobId === id) this.jobFailed(errorText(e));
      }
      this.updateButtons();
    };
    this.pollTimer = window.setTimeout(() => void tick(), 60);
  }

  private jobFailed(message: string): void {
    this.jobId = null;
    if (this.job) this.job.state = "failed";
    this.failure = message;
    this.renderProgress();
    this.renderResults();
    this.showTab("results");
    this.updateButtons();
  }

  async cancel(): Promise<void> {
    const id = this.job?.job;
    window.clearTimeout(this.pollTimer);
    this.jobId = null;
    if (this.job) this.job.state = "cancelled";
    this.renderProgress();
    this.updateButtons();
    if (id) {
      try {
        await postJson(`/api/jobs/${encodeURIComponent(id)}/cancel`, {});
      } catch (e) {
        this.toast(errorText(e), true);
      }
    }
  }

  private renderProgress(): void {
    const job = this.job;
    const box = this.el.progress;
    box.hidden = !job;
    if (!job) return;
    box.dataset.state = job.state;
    const done = new Set(job.stages.map((s) => s.name));
    const chips = STAGES.map((name) => {
      const st = job.stages.find((s) => s.name === name);
      const cls = done.has(name) ? "chip done" : job.stage === name ? "chip current" : "chip";
      return h("span", { class: cls, testid: `stage-${name}` }, name, st ? h("small", {}, ` ${fmt(st.seconds, 2)}s`) : null);
    });
    const sv = job.solver;
    const solver = sv
      ? [sv.label, sv.incumbent !== null ? `incumbent ${fmt(sv.incumbent, 4)}` : null, sv.bound !== null ? `bound ${fmt(sv.bound, 4)}` : null, sv.gap !== null ? `gap ${fmt(100 * sv.gap, 2)}%` : null]
          .filter(Boolean)
          .join(" · ")
      : "";
    const label =
      job.state === "running" || job.state === "queued"
        ? job.stage
          ? `${job.stage}…`
          : "starting…"
        : job.state === "done"
          ? "done"
          : job.state;
    box.replaceChildren(
      h("span", { class: `job-state ${job.state}`, testid: "progress-stage", "data-state": job.state }, label),
      ...chips,
      h("span", { class: "solver", testid: "progress-solver" }, solver),
      h("span", { class: "muted", testid: "progress-elapsed" }, `${fmt(job.elapsed, 1)} s`),
    );
  }

  private setResult(result: PlanResult | null, job: string | null): void {
    this.result = result;
    this.resultJob = job;
    this.stale = false;
    this.editor.setResult(result && result.dim === 2 ? result : result ? { ...result, cells: [] } : null);
    this.anim.setResult(result);
    this.el.slider.max = String(this.anim.duration);
    this.view3d?.setPlan(result);
    this.renderResults();
  }

  private renderResults(): void {
    this.el.resultsBody.replaceChildren(resultsPanel(this.result, this.resultJob ? { job: this.resultJob, stale: this.stale } : null, this.failure));
    this.el.layers.replaceChildren();
    if (this.result?.has_plan) {
      const toggle = (label: string, testid: string, on: boolean, set: (v: boolean) => void) => {
        const cb = h("input", { type: "checkbox", testid, checked: on });
        cb.addEventListener("change", () => set(cb.checked));
        return h("label", { class: "toggle" }, cb, label);
      };
      this.el.layers.append(
        h("h3", {}, "Layers"),
        toggle("cells", "show-cells", this.editor.showCells, (v) => this.editor.setLayers(v, this.editor.showPaths)),
        toggle("paths", "show-paths", this.editor.showPaths, (v) => this.editor.setLayers(this.editor.showCells, v)),
      );
    }
  }

  // ---- animation ----

  private frame(f: Frame): void {
    this.lastFrame = f;
    this.editor.setMarkers(f.positions, f.conflictCells, f.conflictRobots);
    this.el.slider.value = String(f.time);
    this.el.time.textContent = `${fmt(f.time, 1).padStart(4)} s / ${fmt(this.anim.duration, 1)} s${this.anim.lasso ? " ⟳" : ""}`;
    this.el.play.textContent = this.anim.playing ? "❚❚" : "▶";
    this.el.play.classList.toggle("active", this.anim.playing);
    this.view3d?.setTime(f.time);
  }

  private togglePlay(): void {
    if (this.anim.playing) this.anim.pause();
    else this.anim.play();
    if (this.lastFrame) this.frame(this.anim.frame(this.anim.time));
  }

  // ---- 3D ----

  private ensure3d(): View3D | null {
    if (!this.view3d) {
      try {
        this.view3d = new View3D(this.el.view3dBox);
        mountFly(this.el.fly, {
          request: () => this.request(),
          view: () => this.view3d,
          onResult: (r) => {
            this.view3d?.setFlight(r);
            this.playFlight(r);
          },
        });
      } catch (e) {
        this.toast(`3D view: ${errorText(e)}`, true);
        return null;
      }
    }
    return this.view3d;
  }

  /** A flight takes the animation bar: its clock is the flight's (longer than the plan's, with
   * take-off, the legs at the flight's speed and the settling), so the drones move as flown. */
  private playFlight(r: unknown): void {
    const drones = (r as { drones?: { flown?: number[][] }[] } | null)?.drones ?? [];
    if (!drones.length) return;
    const robots = drones.map((d) => ({ timed: d.flown ?? [] }));
    this.anim.setResult({ plan: { robots }, cells: [], conflicts: [] } as unknown as PlanResult);
    this.el.slider.max = String(this.anim.duration);
  }

  private setMode(mode: "2d" | "3d"): void {
    this.mode = mode;
    this.el.view2d.classList.toggle("active", mode === "2d");
    this.el.view3dBtn.classList.toggle("active", mode === "3d");
    this.editor.svg.style.display = mode === "3d" ? "none" : "";
    this.editor.overlay.style.display = mode === "3d" ? "none" : "";
    this.el.view3dBox.hidden = mode !== "3d";
    if (mode === "3d") {
      const v = this.ensure3d();
      v?.setScenario(this.store.doc);
      v?.setPlan(this.result);
      requestAnimationFrame(() => v?.resize());
    }
  }

  // ---- keys, toasts, state ----

  private keys(): void {
    window.addEventListener("keydown", (e) => {
      const t = e.target as HTMLElement;
      const typing = t.closest("input, select, textarea, dialog") !== null && (t as HTMLInputElement).type !== "checkbox";
      const mod = e.ctrlKey || e.metaKey;
      if (mod && e.key === "Enter") {
        e.preventDefault();
        void this.plan();
        return;
      }
      if (mod && e.key.toLowerCase() === "s") {
        e.preventDefault();
        void this.save();
        return;
      }
      if (typing) return;
      if (mod && (e.key.toLowerCase() === "y" || (e.key.toLowerCase() === "z" && e.shiftKey))) {
        e.preventDefault();
        this.store.redo();
      } else if (mod && e.key.toLowerCase() === "z") {
        e.preventDefault();
        this.store.undo();
      } else if (e.key === "Escape") {
        if (this.editor.drawing) this.editor.abortDraft();
        else this.store.select(null);
      } else if (e.key === "Enter" && this.editor.drawing) {
        e.preventDefault();
        this.editor.finishDraft();
      } else if (e.key === "Delete" || e.key === "Backspace") {
        e.preventDefault();
        this.editor.deleteSelected();
      } else if (e.key === " ") {
        e.preventDefault();
        this.editor.setSpace(true);
      } else if (!mod && !e.altKey) {
        const tool = TOOLS.find((x) => x.key === e.key.toLowerCase());
        if (tool) this.editor.setTool(tool.tool);
        else if (e.key.toLowerCase() === "f") this.editor.fit();
        else if (e.key.toLowerCase() === "k") this.togglePlay();
      }
    });
    window.addEventListener("keyup", (e) => {
      if (e.key === " ") this.editor.setSpace(false);
    });
  }

  toast(text: string, bad = false): void {
    const el = h("div", { class: bad ? "toast bad" : "toast", testid: "toast" }, text);
    document.body.append(el);
    window.setTimeout(() => el.remove(), bad ? 6000 : 2500);
  }

  private state(): StudioState {
    return {
      tool: this.editor.tool,
      dim: D.is3D(this.store.doc) ? 3 : 2,
      robots: D.robots(this.store.doc).length,
      playing: this.anim.playing,
      time: this.anim.time,
      duration: this.anim.duration,
      job: this.job?.job || null,
      jobState: this.job?.state ?? null,
      hasResult: this.result !== null,
      valid: this.check ? this.check.ok : null,
      missionOk: this.mission.ok,
      markers: (this.lastFrame?.positions ?? []).map((p) => (p ? p.slice() : [])),
    };
  }
}

async function start(): Promise<void> {
  const root = document.getElementById("app");
  if (!root) return;
  let info: Info;
  try {
    info = await getJson<Info>("/api/info");
  } catch (e) {
    root.append(h("div", { class: "fatal" }, `The studio's server does not answer: ${errorText(e)}`));
    return;
  }
  const app = new App(info, root);
  void app.refreshFiles();
  const wanted = new URLSearchParams(location.search).get("open") ?? info.scenario;
  if (wanted) await app.open(wanted);
  else app.load(D.blankDoc(), "untitled.yaml");
}

void start();
