// Stub: the "3D" helper replaces this module (the Fly panel: POST /api/fly, poll, show the flight).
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

export function mountFly(panel: HTMLElement, ctx: FlyContext): void {
  void ctx;
  panel.replaceChildren();
}
