// Polling of a job (or of the job list) with backoff. While the answers change, the page asks
// again after the shortest interval; while they do not, it waits longer and longer (a job
// whose chunks take minutes needs no poll every second); after a failed request it backs off
// faster, up to half a minute, so a server that is down is not hammered. A hidden tab does
// not poll at all: polling stops when the page is hidden and resumes, at once and from the
// shortest interval, when it is shown again.

export interface BackoffOptions {
  /** Delay after an answer that changed, ms. */
  readonly initialMs: number;
  /** Longest delay between answers that did not change, ms. */
  readonly maxMs: number;
  /** Growth of the delay per unchanged answer. */
  readonly factor: number;
  /** Longest delay after failed requests, ms (doubling from the current delay). */
  readonly errorMaxMs: number;
}

export const DEFAULT_BACKOFF: BackoffOptions = {
  initialMs: 1000,
  maxMs: 8000,
  factor: 1.5,
  errorMaxMs: 30_000,
};

/** What a poll's answer means for the next one. */
export type PollOutcome = "changed" | "unchanged" | "finished";

/** The delay before each poll, from the outcome of the one before. */
export class Backoff {
  readonly options: BackoffOptions;
  #delayMs: number;

  constructor(options: BackoffOptions = DEFAULT_BACKOFF) {
    if (!(options.initialMs > 0 && options.maxMs >= options.initialMs && options.factor >= 1)) {
      throw new RangeError("backoff needs 0 < initialMs <= maxMs and factor >= 1");
    }
    this.options = options;
    this.#delayMs = options.initialMs;
  }

  get delayMs(): number {
    return this.#delayMs;
  }

  /** The delay after an answer that changed, did not change, or a failed request. */
  next(outcome: "changed" | "unchanged" | "error"): number {
    const { initialMs, maxMs, factor, errorMaxMs } = this.options;
    if (outcome === "changed") {
      this.#delayMs = initialMs;
    } else if (outcome === "unchanged") {
      this.#delayMs = Math.min(maxMs, this.#delayMs * factor);
    } else {
      this.#delayMs = Math.min(Math.max(errorMaxMs, initialMs), this.#delayMs * 2);
    }
    return this.#delayMs;
  }

  reset(): void {
    this.#delayMs = this.options.initialMs;
  }
}

/** Whether the page is shown, and a way to hear when that changes. */
export interface Visibility {
  readonly hidden: boolean;
  subscribe(listener: () => void): () => void;
}

/** The document's Page Visibility state (always visible where there is no document). */
export const documentVisibility: Visibility = {
  get hidden() {
    return typeof document !== "undefined" && document.visibilityState === "hidden";
  },
  subscribe(listener) {
    if (typeof document === "undefined") return () => undefined;
    document.addEventListener("visibilitychange", listener);
    return () => document.removeEventListener("visibilitychange", listener);
  },
};

export interface PollerOptions<T> {
  /** One request; it should give up when `signal` aborts. */
  readonly poll: (signal: AbortSignal) => Promise<T>;
  /** How an answer compares with the previous one; "finished" ends the polling. */
  readonly classify: (value: T, previous: T | undefined) => PollOutcome;
  readonly onValue: (value: T) => void;
  readonly onError?: (error: unknown) => void;
  readonly backoff?: BackoffOptions;
  readonly visibility?: Visibility;
}

export type PollerState = "idle" | "polling" | "waiting" | "paused" | "finished" | "stopped";

function isAbort(error: unknown): boolean {
  return error instanceof DOMException && error.name === "AbortError";
}

/** Polls until the answer is final or `stop()` is called; see the module comment. */
export class Poller<T> {
  readonly #options: PollerOptions<T>;
  readonly #backoff: Backoff;
  readonly #visibility: Visibility;
  #state: PollerState = "idle";
  #timer: ReturnType<typeof setTimeout> | null = null;
  #controller: AbortController | null = null;
  #previous: T | undefined = undefined;
  #again = false;
  #unsubscribe: (() => void) | null = null;

  constructor(options: PollerOptions<T>) {
    this.#options = options;
    this.#backoff = new Backoff(options.backoff);
    this.#visibility = options.visibility ?? documentVisibility;
  }

  get state(): PollerState {
    return this.#state;
  }

  /** The delay the next wait will use (after the answers so far). */
  get delayMs(): number {
    return this.#backoff.delayMs;
  }

  /** Poll at once (or as soon as the page is shown), then on the backoff schedule. */
  start(): void {
    if (this.#state !== "idle") return;
    this.#unsubscribe = this.#visibility.subscribe(() => this.#visibilityChanged());
    if (this.#visibility.hidden) this.#state = "paused";
    else void this.#pollNow();
  }

  /** Poll now and from the shortest interval again, e.g. after the analyst cancelled. */
  refresh(): void {
    if (this.#state === "stopped" || this.#state === "idle") return;
    this.#backoff.reset();
    if (this.#state === "polling") {
      this.#again = true;
      return;
    }
    if (this.#state === "finished") {
      this.#unsubscribe ??= this.#visibility.subscribe(() => this.#visibilityChanged());
    }
    if (this.#visibility.hidden) {
      this.#clearTimer();
      this.#state = "paused";
      return;
    }
    void this.#pollNow();
  }

  /** Stop for good: no more requests, the one in flight is aborted. */
  stop(): void {
    this.#state = "stopped";
    this.#clearTimer();
    this.#controller?.abort();
    this.#controller = null;
    this.#unsubscribe?.();
    this.#unsubscribe = null;
  }

  // A method, not an inline comparison: the state changes across the awaits of #pollNow.
  #stopped(): boolean {
    return this.#state === "stopped";
  }

  #clearTimer(): void {
    if (this.#timer !== null) clearTimeout(this.#timer);
    this.#timer = null;
  }

  #visibilityChanged(): void {
    if (this.#state === "stopped" || this.#state === "finished") return;
    if (this.#visibility.hidden) {
      // A request in flight may finish; the next one waits until the page is shown.
      if (this.#state === "waiting") {
        this.#clearTimer();
        this.#state = "paused";
      }
      return;
    }
    if (this.#state === "paused" || this.#state === "waiting") {
      this.#backoff.reset();
      void this.#pollNow();
    }
  }

  async #pollNow(): Promise<void> {
    this.#clearTimer();
    this.#state = "polling";
    this.#again = false;
    const controller = new AbortController();
    this.#controller = controller;
    let outcome: PollOutcome | "error";
    try {
      const value = await this.#options.poll(controller.signal);
      if (this.#stopped()) return;
      outcome = this.#options.classify(value, this.#previous);
      this.#previous = value;
      this.#options.onValue(value);
    } catch (error) {
      if (this.#stopped() || isAbort(error)) return;
      outcome = "error";
      this.#options.onError?.(error);
    } finally {
      if (this.#controller === controller) this.#controller = null;
    }
    // onValue/onError may have stopped the poller, and refresh() may have asked for another
    // poll while this one was in flight: TypeScript keeps its narrowing of #again across the
    // await.
    if (this.#stopped()) return;
    // eslint-disable-next-line @typescript-eslint/no-unnecessary-condition -- set by refresh()
    if (outcome === "finished" && !this.#again) {
      this.#state = "finished";
      this.#unsubscribe?.();
      this.#unsubscribe = null;
      return;
    }
    // eslint-disable-next-line @typescript-eslint/no-unnecessary-condition -- set by refresh()
    const delay = this.#again
      ? 0
      : this.#backoff.next(outcome === "finished" ? "changed" : outcome);
    if (this.#visibility.hidden) {
      this.#state = "paused";
      return;
    }
    this.#state = "waiting";
    this.#timer = setTimeout(() => void this.#pollNow(), delay);
  }
}
