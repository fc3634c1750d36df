// The jobs this browser submitted, kept in localStorage so that a page closed and opened again
// (or reloaded, or opened in another tab) finds its running jobs: the job keeps running on the
// server, and the page re-attaches to it by id. Each entry names the workspace that submitted
// it (`origin`), so a workspace finds its own job again and the Jobs workspace can list them
// all. Only ids and labels are stored; the state is always read from the server.

import type { JobKindName } from "./jobs-api";

export const STORAGE_KEY = "spinlab.jobs.submitted";
/** Entries kept; the oldest are dropped first. */
export const MAX_TRACKED = 50;

export interface TrackedJob {
  readonly id: string;
  readonly kind: JobKindName;
  /** The workspace that submitted the job, e.g. "jobs" or "design-space". */
  readonly origin: string;
  /** ISO 8601 time of the submission (this browser's clock). */
  readonly submittedAt: string;
  /** What the analyst would call the job, e.g. "Design map 256 × 256". */
  readonly label?: string;
}

export type StorageLike = Pick<Storage, "getItem" | "setItem" | "removeItem">;

const KINDS: ReadonlySet<string> = new Set<JobKindName>([
  "design-map",
  "satellite-simulation",
  "monte-carlo",
  "refit",
  "watch-refit",
]);

function isTrackedJob(value: unknown): value is TrackedJob {
  if (typeof value !== "object" || value === null) return false;
  const entry = value as Record<string, unknown>;
  return (
    typeof entry["id"] === "string" &&
    entry["id"] !== "" &&
    typeof entry["kind"] === "string" &&
    KINDS.has(entry["kind"]) &&
    typeof entry["origin"] === "string" &&
    typeof entry["submittedAt"] === "string" &&
    (entry["label"] === undefined || typeof entry["label"] === "string")
  );
}

/** The entries of a stored value; anything unreadable (edited by hand, older format) is skipped. */
export function parseTracked(text: string | null): TrackedJob[] {
  if (text === null || text === "") return [];
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    return [];
  }
  if (!Array.isArray(value)) return [];
  const seen = new Set<string>();
  const out: TrackedJob[] = [];
  for (const entry of value) {
    if (isTrackedJob(entry) && !seen.has(entry.id)) {
      seen.add(entry.id);
      out.push(entry);
    }
  }
  return out;
}

type Listener = () => void;

/** The submitted jobs, newest first, persisted in a Storage (or in memory without one). */
export class TrackedJobStore {
  readonly #storage: StorageLike | null;
  readonly #key: string;
  readonly #listeners = new Set<Listener>();
  #entries: TrackedJob[];

  constructor(storage: StorageLike | null, key: string = STORAGE_KEY) {
    this.#storage = storage;
    this.#key = key;
    this.#entries = this.#read();
  }

  #read(): TrackedJob[] {
    try {
      return parseTracked(this.#storage?.getItem(this.#key) ?? null);
    } catch {
      return []; // storage refused (privacy mode): work from memory
    }
  }

  #write(): void {
    try {
      if (this.#entries.length === 0) this.#storage?.removeItem(this.#key);
      else this.#storage?.setItem(this.#key, JSON.stringify(this.#entries));
    } catch {
      // Full or refused storage: the entries still live for this page.
    }
    for (const listener of this.#listeners) listener();
  }

  /** Newest first; only those of `origin` when given. */
  list(origin?: string): readonly TrackedJob[] {
    return origin === undefined ? this.#entries : this.#entries.filter((e) => e.origin === origin);
  }

  has(id: string): boolean {
    return this.#entries.some((e) => e.id === id);
  }

  /** The newest job `origin` submitted. */
  latest(origin: string): TrackedJob | undefined {
    return this.#entries.find((e) => e.origin === origin);
  }

  /** Remember a submitted job (again: it moves to the front). */
  track(job: TrackedJob): void {
    this.#entries = [job, ...this.#entries.filter((e) => e.id !== job.id)].slice(0, MAX_TRACKED);
    this.#write();
  }

  /** Forget a job (the analyst dismissed it, or the server no longer knows it). */
  forget(id: string): void {
    if (!this.has(id)) return;
    this.#entries = this.#entries.filter((e) => e.id !== id);
    this.#write();
  }

  /** Re-read the storage, e.g. when another tab changed it (`storage` event). */
  reload(): void {
    this.#entries = this.#read();
    for (const listener of this.#listeners) listener();
  }

  subscribe(listener: Listener): () => void {
    this.#listeners.add(listener);
    return () => this.#listeners.delete(listener);
  }
}

function browserStorage(): StorageLike | null {
  try {
    return typeof window !== "undefined" ? window.localStorage : null;
  } catch {
    return null;
  }
}

/** The page's store; other tabs' submissions arrive through the `storage` event. */
export const trackedJobs = new TrackedJobStore(browserStorage());

if (typeof window !== "undefined") {
  window.addEventListener("storage", (event) => {
    if (event.key === STORAGE_KEY || event.key === null) trackedJobs.reload();
  });
}
