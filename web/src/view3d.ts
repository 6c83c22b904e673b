// Stub: the "3D" helper replaces this module (three.js view of a 3D scenario, its plan and flight).
export class View3D {
  private readonly container: HTMLElement;

  constructor(container: HTMLElement) {
    this.container = container;
  }

  setScenario(doc: unknown): void {
    void doc;
  }

  setPlan(result: unknown | null): void {
    void result;
  }

  setFlight(result: unknown | null): void {
    void result;
  }

  setTime(t: number): void {
    void t;
  }

  resize(): void {
    void this.container;
  }

  dispose(): void {
    this.container.replaceChildren();
  }
}
