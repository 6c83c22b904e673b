// The studio's HTTP API (studio_api.md): typed fetch helpers and the shapes of the answers.

export interface ApiError {
  error: string;
  field: string | null;
  line: number | null;
  column: number | null;
}

export class HttpError extends Error {
  readonly status: number;
  readonly body: ApiError;

  constructor(status: number, body: ApiError) {
    super(body.error);
    this.status = status;
    this.body = body;
  }
}

export type Doc = Record<string, unknown>;

export interface Info {
  version: string;
  folder: string;
  scenario: string | null;
  defaults: Record<string, string | number>;
  choices: Record<string, string[]>;
  ltl: boolean;
}

export interface FileList {
  folder: string;
  files: { name: string; size: number }[];
}

export interface ScenarioAnswer {
  name: string;
  document: Doc;
  dim: 2 | 3;
  warnings: string[];
}

export type ScenarioCheck =
  | { ok: true; dim: 2 | 3; warnings: string[]; regions: string[]; robots: number }
  | { ok: false; error: string; field: string | null; line: number | null };

export type MissionCheck =
  | { ok: true; regions_used: string[] }
  | { ok: false; error: string; column: number; length: number };

export interface Stage {
  name: string;
  seconds: number;
}

export interface SolverReport {
  seconds: number;
  incumbent: number | null;
  bound: number | null;
  gap: number | null;
  label: string | null;
}

export type JobState = "queued" | "running" | "done" | "failed" | "cancelled";

export interface Job {
  job: string;
  kind: string;
  state: JobState;
  stage: string | null;
  stages: Stage[];
  solver: SolverReport | null;
  elapsed: number;
  error: ApiError | null;
  result: PlanResult | null;
}

/** One row of a timed trajectory: [t, x, y] or [t, x, y, z]. */
export type TimedRow = number[];

export interface PlanRobot {
  name: string;
  type?: string;
  start: number[];
  cells?: number[];
  path?: number[][];
  timed?: TimedRow[];
  timed_cycle?: TimedRow[];
}

export interface PlanFile {
  status?: string;
  robots: PlanRobot[];
  stats?: Record<string, unknown>;
  temporal?: { lasso?: boolean } & Record<string, unknown>;
  decomposition?: { method?: string; cells?: number };
  [key: string]: unknown;
}

export interface Cell {
  id: number;
  polygon: number[][];
  labels: string[];
  z: number[] | null;
}

export interface Verdict {
  ok: boolean;
  summary: string;
  problems: string[];
}

export interface PlanResult {
  status: string;
  has_plan: boolean;
  message: string;
  summary: string[];
  verdict: Verdict | null;
  dim: 2 | 3;
  cells: Cell[];
  conflicts: { step: number; cell: number; robots: number[] }[];
  collisions: string;
  plan: PlanFile | null;
}

async function answer<T>(resp: Response): Promise<T> {
  const text = await resp.text();
  let body: unknown = null;
  try {
    body = text ? JSON.parse(text) : null;
  } catch {
    body = null;
  }
  if (!resp.ok) {
    const err =
      body && typeof body === "object" && "error" in body
        ? (body as ApiError)
        : { error: `${resp.status} ${resp.statusText}: ${text.slice(0, 200)}`, field: null, line: null, column: null };
    throw new HttpError(resp.status, err);
  }
  return body as T;
}

export async function getJson<T>(url: string): Promise<T> {
  return answer<T>(await fetch(url, { headers: { accept: "application/json" } }));
}

export async function postJson<T>(url: string, body: unknown): Promise<T> {
  const resp = await fetch(url, {
    method: "POST",
    headers: { "content-type": "application/json", accept: "application/json" },
    body: JSON.stringify(body),
  });
  return answer<T>(resp);
}

export async function postForText(url: string, body: unknown): Promise<string> {
  const resp = await fetch(url, {
    method: "POST",
    headers: { "content-type": "application/json" },
    body: JSON.stringify(body),
  });
  if (!resp.ok) await answer<never>(resp);
  return resp.text();
}

export function errorText(e: unknown): string {
  if (e instanceof HttpError) return e.body.error;
  if (e instanceof Error) return e.message;
  return String(e);
}
