// The mission box: a formula input over an overlay that underlines the parser's error at its
// column, the message under it, and a dropdown completing region names at the caret.

import { postJson, type MissionCheck } from "./api";
import { debounce, h } from "./dom";

const HINTS: Record<string, string> = {
  boolean: "e.g.  !Y2 & Y1 & final(Y3)   ( & | ! final() count() >= )",
  ltl: "LTL (Spot): e.g.  F (A & F B) & G !C",
  regex: "regular expression: e.g.  .* ; A ; [!C]* ; B",
  omega: "omega-regular: e.g.  [!Y2]* ; Y1 ; ([Y3 | Y4] ; [!Y2]*)^w",
};

export class MissionBox {
  readonly root: HTMLElement;
  readonly kind: HTMLSelectElement;
  readonly input: HTMLInputElement;
  private readonly overlay: HTMLElement;
  private readonly message: HTMLElement;
  private readonly hint: HTMLElement;
  private readonly menu: HTMLElement;
  private readonly measure: HTMLSpanElement;
  private options: string[] = [];
  private active = 0;
  private seq = 0;
  regions: () => string[] = () => [];
  onChange: () => void = () => {};
  ok = true;

  constructor(kinds: string[], ltl: boolean) {
    this.kind = h("select", { testid: "mission-kind", "aria-label": "mission kind" });
    for (const k of kinds) {
      const label = k === "ltl" && !ltl ? "ltl (needs Spot)" : k;
      const opt = h("option", { value: k, disabled: k === "ltl" && !ltl }, label);
      this.kind.append(opt);
    }
    this.input = h("input", {
      type: "text",
      class: "formula-input",
      testid: "mission-input",
      spellcheck: "false",
      autocomplete: "off",
      placeholder: "the scenario's spec",
      "aria-label": "mission formula",
    });
    this.overlay = h("div", { class: "formula-overlay", "aria-hidden": "true" });
    this.measure = h("span", { class: "formula-measure" });
    this.menu = h("ul", { class: "complete", testid: "mission-complete", hidden: true });
    this.message = h("div", { class: "formula-message", testid: "mission-error" });
    this.hint = h("div", { class: "hint" });
    this.root = h(
      "div",
      { class: "mission" },
      h("label", { class: "field" }, h("span", {}, "Kind"), this.kind),
      h("div", { class: "formula" }, this.overlay, this.input, this.measure, this.menu),
      this.message,
      this.hint,
    );
    const check = debounce(() => void this.check(), 150);
    this.input.addEventListener("input", () => {
      this.paint(null);
      this.complete();
      check();
      this.onChange();
    });
    this.input.addEventListener("scroll", () => (this.overlay.scrollLeft = this.input.scrollLeft));
    this.input.addEventListener("keydown", (e) => this.key(e));
    this.input.addEventListener("blur", () => window.setTimeout(() => this.close(), 150));
    this.input.addEventListener("click", () => this.complete());
    this.kind.addEventListener("change", () => {
      this.updateHint();
      void this.check();
      this.onChange();
    });
    this.updateHint();
  }

  get value(): { kind: string; text: string } {
    return { kind: this.kind.value, text: this.input.value };
  }

  set(kind: string, text: string): void {
    this.kind.value = kind;
    this.input.value = text;
    this.updateHint();
    this.paint(null);
    void this.check();
  }

  private updateHint(): void {
    this.hint.textContent = HINTS[this.kind.value] ?? "";
    this.input.placeholder = this.kind.value === "boolean" ? "empty: the scenario's own spec" : HINTS[this.kind.value] ?? "";
  }

  async check(): Promise<void> {
    const seq = ++this.seq;
    const text = this.input.value;
    if (!text.trim()) {
      this.paint(null);
      this.setMessage("", true);
      return;
    }
    try {
      const ans = await postJson<MissionCheck>("/api/mission/check", { kind: this.kind.value, text, regions: this.regions() });
      if (seq !== this.seq || text !== this.input.value) return;
      if (ans.ok) {
        this.paint(null);
        this.setMessage("", true);
      } else {
        this.paint({ column: ans.column, length: ans.length });
        const first = ans.error.split("\n")[0].replace(/\s*\(column \d+\)\s*$/, "");
        this.setMessage(`column ${ans.column}: ${first}`, false);
      }
    } catch (e) {
      if (seq === this.seq) this.setMessage(e instanceof Error ? e.message : String(e), false);
    }
  }

  private setMessage(text: string, ok: boolean): void {
    this.ok = ok;
    this.message.textContent = text;
    this.message.classList.toggle("bad", !ok);
    this.input.classList.toggle("bad", !ok);
    this.root.dataset.ok = String(ok);
  }

  /** Mirror the text in the overlay, the error's columns (1-based) wrapped in a marked span. */
  private paint(err: { column: number; length: number } | null): void {
    const text = this.input.value;
    this.overlay.replaceChildren();
    if (!err) {
      this.overlay.append(text);
      return;
    }
    const start = Math.max(0, Math.min(text.length, err.column - 1));
    const end = Math.min(text.length, start + Math.max(1, err.length));
    const bad = text.slice(start, end) || " ";
    this.overlay.append(
      text.slice(0, start),
      h("span", { class: "err", testid: "mission-error-span", "data-column": err.column, "data-offset": start }, bad),
      text.slice(end),
    );
    this.overlay.scrollLeft = this.input.scrollLeft;
  }

  // ---- completion ----

  private word(): { start: number; prefix: string } | null {
    const caret = this.input.selectionStart ?? this.input.value.length;
    const before = this.input.value.slice(0, caret);
    const m = /[A-Za-z_][A-Za-z0-9_]*$/.exec(before);
    if (!m) return null;
    return { start: caret - m[0].length, prefix: m[0] };
  }

  private complete(): void {
    const w = this.word();
    const names = this.regions();
    const opts = w ? names.filter((n) => n.startsWith(w.prefix) && n !== w.prefix) : [];
    if (!w || !opts.length) {
      this.close();
      return;
    }
    this.options = opts.slice(0, 12);
    this.active = 0;
    this.menu.replaceChildren(
      ...this.options.map((n, i) =>
        h(
          "li",
          {
            class: i === 0 ? "active" : "",
            testid: `complete-${n}`,
            onmousedown: (e: MouseEvent) => {
              e.preventDefault();
              this.take(n);
            },
          },
          n,
        ),
      ),
    );
    this.measure.textContent = this.input.value.slice(0, w.start);
    const x = Math.min(this.measure.offsetWidth - this.input.scrollLeft, this.input.clientWidth - 80);
    this.menu.style.left = `${Math.max(0, x) + 8}px`;
    this.menu.hidden = false;
  }

  private close(): void {
    this.menu.hidden = true;
    this.options = [];
  }

  private take(name: string): void {
    const w = this.word();
    if (!w) return;
    const caret = w.start + w.prefix.length;
    const v = this.input.value;
    let end = caret;
    while (end < v.length && /[A-Za-z0-9_]/.test(v[end])) end++;
    this.input.value = v.slice(0, w.start) + name + v.slice(end);
    const pos = w.start + name.length;
    this.input.setSelectionRange(pos, pos);
    this.close();
    this.input.dispatchEvent(new Event("input"));
    this.close();
  }

  private key(e: KeyboardEvent): void {
    if (this.menu.hidden || !this.options.length) return;
    if (e.key === "ArrowDown" || e.key === "ArrowUp") {
      e.preventDefault();
      const n = this.options.length;
      this.active = (this.active + (e.key === "ArrowDown" ? 1 : n - 1)) % n;
      [...this.menu.children].forEach((li, i) => li.classList.toggle("active", i === this.active));
    } else if (e.key === "Tab" || e.key === "Enter") {
      e.preventDefault();
      this.take(this.options[this.active]);
    } else if (e.key === "Escape") {
      e.preventDefault();
      this.close();
    }
  }
}
