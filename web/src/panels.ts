// The side panel's Scenario list (entries of the workspace, obstacles, regions and robots, with
// the validation message next to the entry it names) and the Results view.

import type { PlanResult, ScenarioCheck } from "./api";
import { regionColor, robotColor } from "./colors";
import * as D from "./doc";
import { fmt, h } from "./dom";
import type { Store } from "./store";

function num(value: number, testid: string, onset: (v: number) => void, label: string): HTMLInputElement {
  const input = h("input", { type: "number", step: "any", value: fmt(value, 4), testid, class: "num", "aria-label": label });
  input.addEventListener("change", () => {
    const v = Number(input.value);
    if (input.value.trim() !== "" && Number.isFinite(v)) onset(v);
  });
  return input;
}

function zInputs(store: Store, ref: D.Ref, key: string): HTMLElement | null {
  const item = D.getItem(store.doc, ref);
  const z = D.zRange(item);
  if (!z) return null;
  const set = (i: 0 | 1) => (v: number) => {
    const next: [number, number] = [z[0], z[1]];
    next[i] = v;
    store.edit((d) => D.setItem(d, ref, D.setZRange(D.getItem(d, ref), next)));
  };
  return h(
    "span",
    { class: "zrange" },
    "z ",
    num(z[0], `${key}-z0`, set(0), "z min"),
    " – ",
    num(z[1], `${key}-z1`, set(1), "z max"),
  );
}

export interface ScenarioView {
  check: ScenarioCheck | null;
  warnings: string[];
  loadError: string | null;
}

export function scenarioPanel(store: Store, view: ScenarioView): HTMLElement {
  const doc = store.doc;
  const root = h("div", { class: "scenario-panel" });
  const invalid = store.invalid;
  const err = view.check && !view.check.ok ? view.check : null;

  const entry = (ref: D.Ref, ...children: (Node | string | null)[]): HTMLElement => {
    const key = D.refKey(ref);
    let cls = "entry";
    if (D.sameRef(ref, store.selected)) cls += " selected";
    if (D.sameRef(ref, invalid)) cls += " invalid";
    const el = h("div", { class: cls, testid: `entry-${key}` }, ...children);
    if (err && D.sameRef(ref, invalid)) el.append(h("div", { class: "entry-error", testid: "entry-error" }, err.error));
    el.addEventListener("click", (e) => {
      if ((e.target as HTMLElement).closest("input, select, button")) return;
      store.select(ref);
    });
    return el;
  };

  if (view.loadError) root.append(h("div", { class: "status-box bad load-error", testid: "load-error" }, view.loadError));
  // validation status
  const status = h("div", { class: "status-box", testid: "scenario-status" });
  if (!view.check) status.append(h("span", { class: "muted" }, "checking…"));
  else if (view.check.ok) {
    status.classList.add("ok");
    status.append(`Valid: ${view.check.robots} robot(s), ${view.check.regions.length} region(s)`);
  } else {
    status.classList.add("bad");
    status.append(h("div", { testid: "scenario-error" }, view.check.error));
  }
  for (const w of view.warnings) status.append(h("div", { class: "warning" }, w));
  root.append(status);

  // name
  const name = h("input", { type: "text", value: typeof doc.name === "string" ? doc.name : "", testid: "doc-name", "aria-label": "scenario name" });
  name.addEventListener("change", () => store.edit((d) => (name.value ? (d.name = name.value) : delete d.name)));
  root.append(h("label", { class: "field" }, h("span", {}, "Name"), name));

  // workspace
  const ws = D.verts(doc.workspace);
  const wsRef: D.Ref = { kind: "workspace" };
  const wsText = ws
    ? D.isBox(doc.workspace)
      ? `x ${fmt(ws[0][0])} – ${fmt(ws[2][0])}, y ${fmt(ws[0][1])} – ${fmt(ws[2][1])}`
      : `polygon, ${ws.length} vertices`
    : "none: draw one with the workspace tool";
  root.append(h("h3", {}, "Workspace"), entry(wsRef, h("span", { class: "entry-main" }, wsText), zInputs(store, wsRef, "workspace")));

  // obstacles
  const obs = D.obstacles(doc);
  root.append(h("h3", {}, `Obstacles (${obs.length})`));
  if (!obs.length) root.append(h("div", { class: "empty" }, "Draw one with the obstacle tool (O)."));
  obs.forEach((item, index) => {
    const ref: D.Ref = { kind: "obstacle", index };
    const vs = D.verts(item);
    const blocks = typeof item === "object" && item !== null && "blocks" in item ? (item as { blocks: unknown }).blocks : null;
    const what = vs ? (D.isBox(item) ? "box" : `${vs.length} vertices`) : "not editable here";
    root.append(
      entry(
        ref,
        h("span", { class: "swatch obstacle-swatch" }),
        h("span", { class: "entry-main" }, `Obstacle ${index + 1}`),
        h("span", { class: "muted" }, what + (Array.isArray(blocks) ? ` · blocks ${blocks.join(", ")}` : "")),
        zInputs(store, ref, `obstacle-${index}`),
      ),
    );
  });

  // regions
  const regs = Object.entries(D.regions(doc));
  root.append(h("h3", {}, `Regions (${regs.length})`));
  if (!regs.length) root.append(h("div", { class: "empty" }, "Draw one with the region tool (R)."));
  regs.forEach(([rname, item], i) => {
    const ref: D.Ref = { kind: "region", name: rname };
    const input = h("input", { type: "text", value: rname, class: "name", testid: `region-name-${i}`, "aria-label": "region name" });
    input.addEventListener("change", () => {
      const to = input.value.trim();
      if (to === rname) return;
      const taken = Object.keys(D.regions(store.doc)).includes(to);
      if (!D.NAME_RE.test(to) || taken) {
        input.classList.add("bad");
        input.title = taken ? `a region '${to}' exists already` : "a name is a letter or _ then letters, digits, _";
        input.value = rname;
        return;
      }
      store.edit((d) => D.renameRegion(d, rname, to));
      store.select({ kind: "region", name: to });
    });
    const vs = D.verts(item);
    root.append(
      entry(
        ref,
        h("span", { class: "swatch", style: `background:${regionColor(i)}` }),
        input,
        h("span", { class: "muted" }, vs ? (D.isBox(item) ? "box" : `${vs.length} vertices`) : ""),
        zInputs(store, ref, `region-${i}`),
      ),
    );
  });

  root.append(robotsSection(store, entry));
  const types = D.typeNames(doc);
  if (types.length) root.append(h("h3", {}, "Types"), h("div", { class: "muted" }, types.join(", ")));
  return root;
}

function robotsSection(store: Store, entry: (ref: D.Ref, ...c: (Node | string | null)[]) => HTMLElement): HTMLElement {
  const doc = store.doc;
  const list = D.robots(doc);
  const types = D.typeNames(doc);
  const box = h("div", {}, h("h3", {}, `Robots (${list.length})`));
  if (!list.length) box.append(h("div", { class: "empty" }, "Place robots with the robot tool (B)."));
  list.forEach((item, index) => {
    const v = D.robotView(item);
    if (!v) return;
    const ref: D.Ref = { kind: "robot", index };
    const name = h("input", { type: "text", value: v.name ?? "", placeholder: `r${index}`, class: "name", testid: `robot-name-${index}`, "aria-label": "robot name" });
    name.addEventListener("change", () => store.edit((d) => D.setItem(d, ref, D.editRobot(D.getItem(d, ref), { name: name.value.trim() }))));
    const type = h("select", { testid: `robot-type-${index}`, "aria-label": "robot type", class: "type" });
    type.append(h("option", { value: "" }, "default type"));
    for (const t of types) type.append(h("option", { value: t, selected: t === v.type }, t));
    if (v.type && !types.includes(v.type)) type.append(h("option", { value: v.type, selected: true }, v.type));
    type.disabled = !types.length && !v.type;
    type.addEventListener("change", () => store.edit((d) => D.setItem(d, ref, D.editRobot(D.getItem(d, ref), { type: type.value }))));
    const z =
      v.at.length === 3
        ? h(
            "span",
            { class: "zrange" },
            "z ",
            num(v.at[2], `robot-z-${index}`, (val) => store.edit((d) => D.setItem(d, ref, D.editRobot(D.getItem(d, ref), { z: val }))), "z"),
          )
        : null;
    box.append(
      entry(
        ref,
        h("span", { class: "dot", style: `background:${robotColor(index)}` }),
        name,
        type,
        h("span", { class: "muted coords" }, `(${fmt(v.at[0], 2)}, ${fmt(v.at[1], 2)})`),
        z,
      ),
    );
  });
  return box;
}

// ---- results ----

export interface ResultLinks {
  job: string;
  stale: boolean;
}

function stat(label: string, value: unknown, testid: string): HTMLElement {
  const text = value === undefined || value === null ? "—" : typeof value === "number" ? fmt(value, 3) : String(value);
  return h("div", { class: "stat" }, h("span", { class: "stat-value", testid }, text), h("span", { class: "stat-label" }, label));
}

export function resultsPanel(result: PlanResult | null, links: ResultLinks | null, failure: string | null): HTMLElement {
  const root = h("div", { class: "results-panel" });
  if (failure) root.append(h("div", { class: "status-box bad", testid: "job-error" }, failure));
  if (!result || !links) {
    if (!failure) root.append(h("div", { class: "empty" }, "No plan yet: draw a scenario, type a mission and press Plan."));
    return root;
  }
  const v = result.verdict;
  const badge = h(
    "div",
    { class: `verdict ${v?.ok ? "ok" : "bad"}`, testid: "verdict", "data-ok": String(Boolean(v?.ok)) },
    v?.ok ? "✓ verified" : result.has_plan ? "✗ not verified" : `✗ no plan (${result.status})`,
  );
  root.append(badge);
  if (links.stale) root.append(h("div", { class: "warning", testid: "result-stale" }, "The scenario changed since this plan."));
  if (v?.summary) root.append(h("div", { class: "verdict-summary" }, v.summary));
  if (v?.problems?.length) root.append(h("ul", { class: "reasons", testid: "verdict-reasons" }, ...v.problems.map((p) => h("li", {}, p))));
  root.append(h("div", { class: "muted message", testid: "result-message" }, result.message));

  const stats = result.plan?.stats ?? {};
  const cells = result.plan?.decomposition?.cells ?? result.cells?.length;
  const solve = typeof stats.solve_seconds === "number" ? `${fmt(stats.solve_seconds, 3)} s` : null;
  root.append(
    h(
      "div",
      { class: "stats", testid: "stats" },
      stat("cells", cells, "stat-cells"),
      stat("places", stats.places, "stat-places"),
      stat("transitions", stats.transitions, "stat-transitions"),
      stat("MILP variables", stats.variables, "stat-variables"),
      stat("solve time", solve, "stat-solve"),
      stat("conflicts", result.conflicts?.length ?? 0, "stat-conflicts"),
    ),
  );

  const base = `/api/jobs/${encodeURIComponent(links.job)}`;
  const link = (file: string, label: string, testid: string) =>
    h("a", { href: `${base}/${file}`, download: file, testid, class: "btn small" }, label);
  root.append(
    h("h3", {}, "Downloads"),
    h(
      "div",
      { class: "downloads" },
      result.has_plan ? link("plan.json", "Plan JSON", "download-plan") : null,
      link("scenario.yaml", "Scenario YAML", "download-scenario"),
      result.has_plan ? link("figure.png", "PNG", "download-png") : null,
      result.has_plan ? link("figure.svg", "SVG", "download-svg") : null,
      result.has_plan && result.dim === 2 ? link("animation.gif", "GIF", "download-gif") : null,
      result.has_plan && result.dim === 2 ? link("animation.mp4", "MP4", "download-mp4") : null,
    ),
  );
  root.append(h("h3", {}, "Summary"), h("pre", { class: "summary", testid: "summary" }, result.summary.join("\n")));
  return root;
}
