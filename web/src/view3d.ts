// The studio's 3D view (three.js): a scenario's workspace, obstacle and region prisms, the
// planned paths and the flown trajectories, and the drones at a time t.  z is up; orbit with a
// drag, zoom with the wheel, pan with a right drag (OrbitControls); double-click resets the
// camera.  Frames are drawn on demand (a change, a resize, setTime), never in an idle loop.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { CSS2DObject, CSS2DRenderer } from "three/examples/jsm/renderers/CSS2DRenderer.js";
import { Line2 } from "three/examples/jsm/lines/Line2.js";
import { LineGeometry } from "three/examples/jsm/lines/LineGeometry.js";
import { LineMaterial } from "three/examples/jsm/lines/LineMaterial.js";
import {
  type DroneTrack,
  type PrismShape,
  type SceneData,
  type Vec3,
  regionColour,
  droneColour,
  formatMetres,
  niceStep,
  readFlightTracks,
  readPlanTracks,
  readScenario,
  ticks,
  trackAt,
} from "./three-data";
import { buildLegend, controlsHint } from "./three-legend";

const OBSTACLE_COLOUR = 0x8a9099;
const BOX_COLOUR = 0x3b4350;
const GRID_COLOUR = 0xc9ced6;

function label(text: string, style: Partial<CSSStyleDeclaration>): CSS2DObject {
  const el = document.createElement("div");
  el.textContent = text;
  el.className = "view3d-label";
  Object.assign(el.style, {
    font: "11px system-ui, sans-serif",
    color: "#39424e",
    whiteSpace: "nowrap",
    pointerEvents: "none",
    userSelect: "none",
    ...style,
  });
  return new CSS2DObject(el);
}

/** Dispose of every geometry and material under ``root`` and empty it. */
function clearGroup(root: THREE.Object3D): void {
  root.traverse((o) => {
    // CSS2DObject takes its element out of the page only when it is removed itself, not
    // when a parent is
    if (o instanceof CSS2DObject) o.element.remove();
    const mesh = o as Partial<THREE.Mesh>;
    mesh.geometry?.dispose();
    const m = mesh.material;
    if (Array.isArray(m)) m.forEach((x) => x.dispose());
    else m?.dispose();
  });
  for (const child of [...root.children]) root.remove(child);
}

function prismGeometry(p: PrismShape): THREE.ExtrudeGeometry {
  const shape = new THREE.Shape(p.footprint.map(([x, y]) => new THREE.Vector2(x, y)));
  const geom = new THREE.ExtrudeGeometry(shape, { depth: Math.max(p.z1 - p.z0, 1e-4), bevelEnabled: false });
  geom.translate(0, 0, p.z0);
  return geom;
}

export class View3D {
  private readonly container: HTMLElement;
  private readonly renderer: THREE.WebGLRenderer | null = null;
  private readonly labels: CSS2DRenderer | null = null;
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.PerspectiveCamera(30, 1, 0.01, 1000);
  private readonly controls: OrbitControls | null = null;
  private readonly world = new THREE.Group();
  private readonly paths = new THREE.Group();
  private readonly markers = new THREE.Group();
  private readonly legend: HTMLElement;
  private readonly hint: HTMLElement | null = null;
  private readonly observer: ResizeObserver | null = null;
  private lineMaterials: LineMaterial[] = [];
  private data: SceneData | null = null;
  private boundsKey = "";
  private planResult: unknown = null;
  private planTracks: DroneTrack[] = [];
  private flightTracks: DroneTrack[] = [];
  private time = 0;
  private frame = 0;
  private frames = 0;
  /** the user moved the camera since the last fit (a resize then keeps the view) */
  private moved = false;
  private readonly resetView = (): void => this.fitCamera();

  constructor(container: HTMLElement) {
    this.container = container;
    if (getComputedStyle(container).position === "static") container.style.position = "relative";
    container.style.overflow = "hidden";
    this.legend = document.createElement("div");
    this.legend.className = "view3d-legend";
    this.legend.dataset.testid = "view3d-legend";
    Object.assign(this.legend.style, {
      position: "absolute", left: "8px", top: "8px", padding: "6px 8px", zIndex: "2",
      background: "rgba(255,255,255,0.88)", border: "1px solid #d5d9e0", borderRadius: "4px",
      font: "12px system-ui, sans-serif", color: "#222", pointerEvents: "none", maxWidth: "45%",
    });
    try {
      this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    } catch (err) {
      const msg = document.createElement("div");
      msg.className = "view3d-error";
      msg.textContent = `The 3D view needs WebGL, which this browser does not offer (${String(err)}).`;
      container.replaceChildren(msg);
      return;
    }
    const r = this.renderer;
    r.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    r.setClearColor(0xf7f8fa, 1);
    r.domElement.dataset.testid = "view3d-canvas";
    r.domElement.style.display = "block";
    this.labels = new CSS2DRenderer();
    Object.assign(this.labels.domElement.style, { position: "absolute", left: "0", top: "0", pointerEvents: "none" });
    this.hint = controlsHint();
    container.append(r.domElement, this.labels.domElement, this.legend, this.hint);

    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, r.domElement);
    this.controls.addEventListener("change", () => this.requestRender());
    this.controls.addEventListener("start", () => {
      this.moved = true;
    });
    r.domElement.addEventListener("dblclick", this.resetView);

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f99, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.4);
    sun.position.set(-0.4, -0.7, 1.0);
    this.scene.add(sun, this.world, this.paths, this.markers);
    if (typeof ResizeObserver !== "undefined") {
      this.observer = new ResizeObserver(() => this.resize());
      this.observer.observe(container);
    }
    this.updateDataset();
    this.resize();
  }

  /** Show a scenario document (3D; a 2D one is drawn flat).  The camera is kept while the
   * workspace stays the same, so that edits do not move the view. */
  setScenario(doc: unknown): void {
    this.data = readScenario(doc);
    clearGroup(this.world);
    const d = this.data;
    if (d !== null) this.buildWorld(d);
    const key = d === null ? "" : d.bounds.join(",");
    if (key !== this.boundsKey) {
      this.boundsKey = key;
      this.fitCamera();
    }
    this.rebuildTracks();
  }

  /** Show a plan job's result: the planned paths (null: none).  A different result than the
   * last one also takes the flight away (it flew the old plan). */
  setPlan(result: unknown | null): void {
    // a new plan replaces the flight of the previous one (the same plan shown again keeps it)
    if (result !== this.planResult) this.flightTracks = [];
    this.planResult = result;
    this.planTracks = result === null ? [] : readPlanTracks(result);
    this.rebuildTracks();
  }

  /** Show a fly job's result: the flown trajectories against the planned ones (null: none). */
  setFlight(result: unknown | null): void {
    this.flightTracks = result === null ? [] : readFlightTracks(result);
    this.time = 0;
    this.rebuildTracks();
  }

  /** Put the drone markers at time ``t`` (s) of the flight (else of the plan). */
  setTime(t: number): void {
    if (!Number.isFinite(t)) return;
    this.time = t;
    this.placeMarkers();
    this.requestRender();
  }

  /** The container's size changed. */
  resize(): void {
    const r = this.renderer;
    if (r === null) return;
    const w = Math.max(this.container.clientWidth, 1);
    const h = Math.max(this.container.clientHeight, 1);
    r.setSize(w, h);
    this.labels?.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    for (const m of this.lineMaterials) m.resolution.set(w, h);
    if (!this.moved) this.fitCamera();
    this.requestRender();
  }

  dispose(): void {
    if (this.frame !== 0) cancelAnimationFrame(this.frame);
    this.frame = 0;
    this.observer?.disconnect();
    this.renderer?.domElement.removeEventListener("dblclick", this.resetView);
    this.controls?.dispose();
    clearGroup(this.world);
    clearGroup(this.paths);
    clearGroup(this.markers);
    this.renderer?.dispose();
    this.renderer?.domElement.remove();
    this.labels?.domElement.remove();
    this.legend.remove();
    this.hint?.remove();
  }

  // ---- drawing -------------------------------------------------------------------------

  private requestRender(): void {
    if (this.frame !== 0 || this.renderer === null) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      const r = this.renderer;
      if (r === null) return;
      r.render(this.scene, this.camera);
      this.labels?.render(this.scene, this.camera);
      this.frames += 1;
      r.domElement.dataset.frames = String(this.frames);
    });
  }

  private get tracks(): DroneTrack[] {
    return this.flightTracks.length > 0 ? this.flightTracks : this.planTracks;
  }

  private updateDataset(): void {
    const ds = this.renderer?.domElement.dataset;
    if (ds === undefined) return;
    ds.regions = String(this.data?.regions.length ?? 0);
    ds.obstacles = String(this.data?.obstacles.length ?? 0);
    ds.planned = String(this.tracks.filter((t) => t.path.length > 1).length);
    ds.flown = String(this.flightTracks.filter((t) => (t.flown?.length ?? 0) > 1).length);
  }

  private fitCamera(): void {
    const d = this.data;
    const b = d?.bounds ?? [0, 0, 0, 1, 1, 1];
    const centre = new THREE.Vector3((b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2);
    const diag = Math.hypot(b[3] - b[0], b[4] - b[1], b[5] - b[2]) || 1;
    const dir = new THREE.Vector3(-0.55, -1.0, 0.55).normalize();
    // the bounding sphere fits the narrower field of view
    const vfov = THREE.MathUtils.degToRad(this.camera.fov);
    const hfov = 2 * Math.atan(Math.tan(vfov / 2) * this.camera.aspect);
    const dist = (0.5 * diag) / Math.sin(Math.min(vfov, hfov) / 2);
    this.camera.position.copy(centre).addScaledVector(dir, 1.02 * dist);
    this.camera.near = diag / 200;
    this.camera.far = diag * 50;
    this.camera.updateProjectionMatrix();
    if (this.controls !== null) {
      this.controls.target.copy(centre);
      this.controls.minDistance = diag / 20;
      this.controls.maxDistance = diag * 10;
      this.controls.update();
    }
    this.moved = false;
    this.requestRender();
  }

  private buildWorld(d: SceneData): void {
    const [x0, y0, z0, x1, y1, z1] = d.bounds;
    const size = Math.max(x1 - x0, y1 - y0, z1 - z0);
    const step = niceStep(Math.max(x1 - x0, y1 - y0), 6);
    // floor grid and the workspace's bounds
    const grid: number[] = [];
    for (const x of ticks(x0, x1, step)) grid.push(x, y0, z0, x, y1, z0);
    for (const y of ticks(y0, y1, step)) grid.push(x0, y, z0, x1, y, z0);
    const gridGeom = new THREE.BufferGeometry();
    gridGeom.setAttribute("position", new THREE.Float32BufferAttribute(grid, 3));
    this.world.add(new THREE.LineSegments(gridGeom, new THREE.LineBasicMaterial({ color: GRID_COLOUR })));
    const floor = new THREE.Mesh(
      new THREE.PlaneGeometry(x1 - x0, y1 - y0),
      new THREE.MeshBasicMaterial({ color: 0xeef0f3, side: THREE.DoubleSide, depthWrite: false }),
    );
    floor.position.set((x0 + x1) / 2, (y0 + y1) / 2, z0 - 1e-4 * size);
    floor.renderOrder = -1;
    this.world.add(floor);
    if (z1 > z0) {
      const box = new THREE.BoxGeometry(x1 - x0, y1 - y0, z1 - z0);
      box.translate((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2);
      this.world.add(new THREE.LineSegments(new THREE.EdgesGeometry(box), new THREE.LineBasicMaterial({ color: BOX_COLOUR })));
      box.dispose();
    }
    this.buildAxes(d, step);
    for (const o of d.obstacles) this.addPrism(o, OBSTACLE_COLOUR, 0.72, 0x4a5059);
    d.regions.forEach((reg, i) => {
      const colour = new THREE.Color(regionColour(i));
      this.addPrism(reg.prism, colour.getHex(), 0.2, colour.getHex());
      const fp = reg.prism.footprint;
      const cx = fp.reduce((s, p) => s + p[0], 0) / fp.length;
      const cy = fp.reduce((s, p) => s + p[1], 0) / fp.length;
      const tag = label(reg.name, {
        font: "bold 13px system-ui, sans-serif", color: `#${colour.getHexString()}`,
        textShadow: "0 0 3px #fff, 0 0 3px #fff",
      });
      tag.element.dataset.testid = "view3d-region-label";
      tag.position.set(cx, cy, reg.prism.z1);
      tag.center.set(0.5, 1.1);
      this.world.add(tag);
    });
  }

  private buildAxes(d: SceneData, step: number): void {
    const [x0, y0, z0, x1, y1, z1] = d.bounds;
    const off = 0.04 * Math.max(x1 - x0, y1 - y0);
    const tick = (text: string, p: Vec3): void => {
      const t = label(text, { color: "#5b6470" });
      t.position.set(...p);
      this.world.add(t);
    };
    for (const x of ticks(x0, x1, step)) tick(formatMetres(x, step), [x, y0 - off, z0]);
    // (not at y0, where the x axis' last tick is)
    for (const y of ticks(y0, y1, step)) if (y > y0) tick(formatMetres(y, step), [x1 + off, y, z0]);
    const title = { font: "italic 12px system-ui, sans-serif", color: "#2d333b" };
    const xt = label("x (m)", title);
    xt.position.set((x0 + x1) / 2, y0 - 3 * off, z0);
    const yt = label("y (m)", title);
    yt.position.set(x1 + 5 * off, (y0 + y1) / 2, z0);
    this.world.add(xt, yt);
    if (z1 > z0) {
      const zstep = niceStep(z1 - z0, 4);
      for (const z of ticks(z0, z1, zstep)) {
        if (z > z0) tick(formatMetres(z, zstep), [x0 - off, y1, z]);
      }
      const zt = label("z (m)", title);
      zt.position.set(x0 - off, y1, z1 + 1.5 * off);
      this.world.add(zt);
    }
  }

  private addPrism(p: PrismShape, colour: number, opacity: number, edge: number): void {
    const geom = prismGeometry(p);
    const mesh = new THREE.Mesh(
      geom,
      new THREE.MeshLambertMaterial({ color: colour, transparent: true, opacity, depthWrite: opacity > 0.5 }),
    );
    mesh.renderOrder = opacity > 0.5 ? 0 : 1;
    const edges = new THREE.LineSegments(
      new THREE.EdgesGeometry(geom, 20),
      new THREE.LineBasicMaterial({ color: edge, transparent: true, opacity: Math.min(1, opacity + 0.45) }),
    );
    this.world.add(mesh, edges);
  }

  private fatLine(points: Vec3[], colour: string, width: number, dashed: boolean, opacity = 1): Line2 | null {
    if (points.length < 2) return null;
    const geom = new LineGeometry();
    geom.setPositions(points.flat());
    const scale = this.data === null ? 1 : Math.max(this.data.bounds[3] - this.data.bounds[0], this.data.bounds[4] - this.data.bounds[1]);
    const mat = new LineMaterial({
      color: new THREE.Color(colour).getHex(),
      linewidth: width,
      dashed,
      dashSize: 0.025 * scale,
      gapSize: 0.018 * scale,
      transparent: opacity < 1,
      opacity,
    });
    mat.resolution.set(Math.max(this.container.clientWidth, 1), Math.max(this.container.clientHeight, 1));
    this.lineMaterials.push(mat);
    const line = new Line2(geom, mat);
    if (dashed) line.computeLineDistances();
    return line;
  }

  /** Paths (planned, flown) and drone markers for the current plan / flight / scenario. */
  private rebuildTracks(): void {
    clearGroup(this.paths);
    clearGroup(this.markers);
    this.lineMaterials = [];
    const flying = this.flightTracks.length > 0;
    const tracks = this.tracks;
    const n = tracks.length > 0 ? tracks.length : (this.data?.robots.length ?? 0);
    tracks.forEach((tr, i) => {
      const colour = droneColour(i);
      if (tr.flown !== null) {
        const flown = this.fatLine(tr.flown.map((r) => [r[1], r[2], r[3]] as Vec3), colour, 3.2, false, 0.7);
        if (flown !== null) this.paths.add(flown);
      }
      // over a flight, the plan is dashed in a darker shade, drawn on top of the flown line
      const planColour = flying ? `#${new THREE.Color(colour).multiplyScalar(0.6).getHexString()}` : colour;
      const planned = this.fatLine(tr.path, planColour, flying ? 1.5 : 2.6, flying);
      if (planned !== null) {
        planned.renderOrder = 2;
        this.paths.add(planned);
      }
      if (tr.cycle !== null) {
        const cyc = this.fatLine(tr.cycle.map((r) => [r[1], r[2], r[3]] as Vec3), colour, 2.0, true);
        if (cyc !== null) this.paths.add(cyc);
      }
      if (tr.path.length > 0) {
        this.addStartMarker(tr.path[0], colour);
        this.addEndMarker(tr.path[tr.path.length - 1], colour);
      }
    });
    this.buildMarkers(n);
    this.placeMarkers();
    this.legend.replaceChildren(...buildLegend(this.data, tracks, flying));
    this.legend.style.display = this.data === null && tracks.length === 0 ? "none" : "";
    this.updateDataset();
    this.requestRender();
  }

  private markerRadius(): number {
    const d = this.data;
    if (d === null) return 0.05;
    const size = Math.max(d.bounds[3] - d.bounds[0], d.bounds[4] - d.bounds[1], d.bounds[5] - d.bounds[2]);
    return Math.max(Math.min(d.radius, 0.04 * size), 0.012 * size);
  }

  private addStartMarker(p: Vec3, colour: string): void {
    const r = this.markerRadius();
    const m = new THREE.Mesh(new THREE.TorusGeometry(r * 0.8, r * 0.16, 8, 28), new THREE.MeshLambertMaterial({ color: colour }));
    m.position.set(...p);
    this.paths.add(m);
  }

  private addEndMarker(p: Vec3, colour: string): void {
    const s = this.markerRadius() * 0.55;
    const m = new THREE.Mesh(new THREE.OctahedronGeometry(s), new THREE.MeshLambertMaterial({ color: colour }));
    m.position.set(...p);
    this.paths.add(m);
  }

  private buildMarkers(n: number): void {
    const rad = this.markerRadius();
    const names = this.tracks.length > 0 ? this.tracks.map((t) => t.name) : (this.data?.robots.map((r) => r.name) ?? []);
    const floorZ = this.data?.bounds[2] ?? 0;
    for (let i = 0; i < n; i++) {
      const colour = droneColour(i);
      const drone = new THREE.Group();
      drone.name = names[i] ?? `r${i}`;
      const body = new THREE.Mesh(
        new THREE.SphereGeometry(rad, 20, 14),
        new THREE.MeshLambertMaterial({ color: colour, emissive: new THREE.Color(colour).multiplyScalar(0.25) }),
      );
      const shadow = new THREE.Mesh(
        new THREE.CircleGeometry(rad, 20),
        new THREE.MeshBasicMaterial({ color: 0x000000, transparent: true, opacity: 0.18, depthWrite: false }),
      );
      shadow.name = "shadow";
      const dropGeom = new THREE.BufferGeometry();
      dropGeom.setAttribute("position", new THREE.Float32BufferAttribute([0, 0, 0, 0, 0, -1], 3));
      const drop = new THREE.Line(dropGeom, new THREE.LineBasicMaterial({ color: colour, transparent: true, opacity: 0.45 }));
      drop.name = "drop";
      drone.add(body, shadow, drop);
      if (n <= 12) {
        const tag = label(drone.name, { color: colour, font: "bold 11px system-ui, sans-serif", textShadow: "0 0 3px #fff, 0 0 3px #fff" });
        tag.position.set(0, 0, rad * 1.9);
        tag.center.set(0.5, 1);
        drone.add(tag);
      }
      drone.userData.floorZ = floorZ;
      this.markers.add(drone);
    }
  }

  private placeMarkers(): void {
    const tracks = this.tracks;
    const robots = this.data?.robots ?? [];
    this.markers.children.forEach((drone, i) => {
      const p = i < tracks.length ? trackAt(tracks[i], this.time) : (robots[i]?.at ?? null);
      drone.visible = p !== null;
      if (p === null) return;
      drone.position.set(...p);
      const h = Math.max(p[2] - (drone.userData.floorZ as number), 0);
      const shadow = drone.getObjectByName("shadow");
      shadow?.position.set(0, 0, -h + 1e-3);
      const drop = drone.getObjectByName("drop");
      drop?.scale.set(1, 1, Math.max(h, 1e-6));
    });
  }
}
