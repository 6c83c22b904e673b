// The edited document, its undo/redo history (snapshots) and the selection.

import type { Doc } from "./api";
import { blankDoc, clone, type Ref } from "./doc";

export type Topic = "doc" | "live" | "select" | "invalid";

const LIMIT = 200;

export class Store {
  doc: Doc = blankDoc();
  name = "untitled.yaml";
  selected: Ref | null = null;
  invalid: Ref | null = null;
  private past: string[] = [];
  private future: string[] = [];
  private pending: string | null = null;
  private moved = false;
  private readonly listeners = new Map<Topic, (() => void)[]>();

  on(topic: Topic, fn: () => void): void {
    const list = this.listeners.get(topic) ?? [];
    list.push(fn);
    this.listeners.set(topic, list);
  }

  emit(topic: Topic): void {
    for (const fn of this.listeners.get(topic) ?? []) fn();
  }

  /** A new document (opened, loaded, imported): history cleared. */
  load(doc: Doc, name: string): void {
    this.doc = clone(doc);
    this.name = name;
    this.past = [];
    this.future = [];
    this.pending = null;
    this.selected = null;
    this.emit("select");
    this.emit("doc");
  }

  /** One undoable edit. */
  edit(mutate: (d: Doc) => void): void {
    this.record(JSON.stringify(this.doc));
    mutate(this.doc);
    this.emit("doc");
  }

  /** Start a gesture (a drag): the state before it is remembered, recorded on the first change. */
  begin(): void {
    this.pending = JSON.stringify(this.doc);
    this.moved = false;
  }

  /** A change inside a gesture: the drawing follows, the panel and the validation wait. */
  live(mutate: (d: Doc) => void): void {
    if (this.pending !== null) {
      this.record(this.pending);
      this.pending = null;
    }
    this.moved = true;
    mutate(this.doc);
    this.emit("live");
  }

  /** End of a gesture: emits "doc" when it changed anything. */
  end(): void {
    const changed = this.moved;
    this.pending = null;
    this.moved = false;
    if (changed) this.emit("doc");
  }

  private record(snapshot: string): void {
    this.past.push(snapshot);
    if (this.past.length > LIMIT) this.past.shift();
    this.future = [];
  }

  canUndo(): boolean {
    return this.past.length > 0;
  }

  canRedo(): boolean {
    return this.future.length > 0;
  }

  undo(): void {
    const prev = this.past.pop();
    if (prev === undefined) return;
    this.future.push(JSON.stringify(this.doc));
    this.doc = JSON.parse(prev) as Doc;
    this.selected = null;
    this.emit("select");
    this.emit("doc");
  }

  redo(): void {
    const next = this.future.pop();
    if (next === undefined) return;
    this.past.push(JSON.stringify(this.doc));
    this.doc = JSON.parse(next) as Doc;
    this.selected = null;
    this.emit("select");
    this.emit("doc");
  }

  select(ref: Ref | null): void {
    this.selected = ref;
    this.emit("select");
  }

  setInvalid(ref: Ref | null): void {
    this.invalid = ref;
    this.emit("invalid");
  }
}
