import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";

import { Backoff, DEFAULT_BACKOFF, Poller, type Visibility } from "../../src/job-tracking/polling";
import { classifyJob } from "../../src/job-tracking/useJob";
import { at, job } from "./job-fixtures";

describe("Backoff", () => {
  it("waits the shortest interval after an answer that changed", () => {
    const backoff = new Backoff();
    backoff.next("unchanged");
    backoff.next("unchanged");
    expect(backoff.next("changed")).toBe(DEFAULT_BACKOFF.initialMs);
  });

  it("waits longer after each unchanged answer, up to the longest interval", () => {
    const backoff = new Backoff({ initialMs: 1000, maxMs: 5000, factor: 1.5, errorMaxMs: 30_000 });
    const delays = Array.from({ length: 6 }, () => backoff.next("unchanged"));
    expect(delays).toEqual([1500, 2250, 3375, 5000, 5000, 5000]);
  });

  it("doubles after failed requests, up to its own longest interval", () => {
    const backoff = new Backoff({ initialMs: 1000, maxMs: 5000, factor: 1.5, errorMaxMs: 12_000 });
    const delays = Array.from({ length: 5 }, () => backoff.next("error"));
    expect(delays).toEqual([2000, 4000, 8000, 12_000, 12_000]);
    expect(backoff.next("changed")).toBe(1000);
  });

  it("refuses a schedule that cannot work", () => {
    expect(() => new Backoff({ initialMs: 0, maxMs: 10, factor: 2, errorMaxMs: 10 })).toThrow(
      RangeError,
    );
    expect(() => new Backoff({ initialMs: 10, maxMs: 5, factor: 2, errorMaxMs: 10 })).toThrow(
      RangeError,
    );
  });
});

describe("classifyJob", () => {
  it("calls a final status finished", () => {
    for (const status of ["succeeded", "failed", "cancelled"] as const) {
      expect(classifyJob(job({ status }), at(3))).toBe("finished");
    }
  });

  it("tells progress, a new status, attempt or cancel request from the same answer", () => {
    expect(classifyJob(at(3), undefined)).toBe("changed");
    expect(classifyJob(at(3), at(3))).toBe("unchanged");
    expect(classifyJob(at(4), at(3))).toBe("changed");
    expect(classifyJob(at(3), at(3, 64, { status: "queued" }))).toBe("changed");
    expect(classifyJob(at(3, 64, { attempts: 2 }), at(3))).toBe("changed");
    expect(classifyJob(at(3, 64, { cancel_requested: true }), at(3))).toBe("changed");
  });
});

class FakeVisibility implements Visibility {
  hidden = false;
  readonly listeners = new Set<() => void>();

  subscribe(listener: () => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  set(hidden: boolean): void {
    this.hidden = hidden;
    for (const listener of this.listeners) listener();
  }
}

interface Script {
  /** Times (fake ms) at which the poll was called. */
  readonly calls: number[];
  readonly values: string[];
  readonly errors: unknown[];
  readonly signals: AbortSignal[];
}

const BACKOFF = { initialMs: 1000, maxMs: 4000, factor: 2, errorMaxMs: 16_000 };

/** A poller over `answers` (one per call; the last repeats), classified by equality. */
function scripted(
  answers: readonly (string | Error)[],
  visibility: Visibility = new FakeVisibility(),
): { poller: Poller<string>; script: Script } {
  const script: Script = { calls: [], values: [], errors: [], signals: [] };
  const poller = new Poller<string>({
    poll: (signal) => {
      script.signals.push(signal);
      const answer = answers[Math.min(script.calls.length, answers.length - 1)];
      script.calls.push(Date.now());
      if (answer instanceof Error) return Promise.reject(answer);
      return Promise.resolve(answer ?? "");
    },
    classify: (value, previous) =>
      value === "done" ? "finished" : value === previous ? "unchanged" : "changed",
    onValue: (value) => script.values.push(value),
    onError: (error) => script.errors.push(error),
    backoff: BACKOFF,
    visibility,
  });
  return { poller, script };
}

describe("Poller", () => {
  beforeEach(() => {
    vi.useFakeTimers();
    vi.setSystemTime(0);
  });

  afterEach(() => {
    vi.useRealTimers();
  });

  it("polls at once, then backs off while the answer does not change", async () => {
    const { poller, script } = scripted(["a"]);
    poller.start();
    await vi.advanceTimersByTimeAsync(0);
    expect(script.calls).toEqual([0]);
    await vi.advanceTimersByTimeAsync(20_000);
    // 1 s after the first (changed) answer, then 2, 4 and 4 s (the longest) after unchanged ones.
    expect(script.calls.slice(0, 6)).toEqual([0, 1000, 3000, 7000, 11_000, 15_000]);
    poller.stop();
  });

  it("returns to the shortest interval when the answer changes", async () => {
    const { poller, script } = scripted(["a", "a", "a", "b", "b"]);
    poller.start();
    await vi.advanceTimersByTimeAsync(8000);
    // a@0 → 1 s, a@1000 → 2 s, a@3000 → 4 s, b@7000 changed → 1 s, b@8000.
    expect(script.calls).toEqual([0, 1000, 3000, 7000, 8000]);
    poller.stop();
  });

  it("stops by itself once the answer is final", async () => {
    const { poller, script } = scripted(["a", "b", "done"]);
    poller.start();
    await vi.advanceTimersByTimeAsync(60_000);
    expect(script.values).toEqual(["a", "b", "done"]);
    expect(poller.state).toBe("finished");
  });

  it("backs off faster after failed requests and recovers after an answer", async () => {
    const { poller, script } = scripted([
      new Error("down"),
      new Error("down"),
      new Error("down"),
      "a",
      "b",
    ]);
    poller.start();
    await vi.advanceTimersByTimeAsync(15_500);
    // Errors at 0, 2 and 6 s back off by 2, 4 and 8 s; the answer at 14 s brings back 1 s.
    expect(script.calls).toEqual([0, 2000, 6000, 14_000, 15_000]);
    expect(script.errors).toHaveLength(3);
    expect(script.values).toEqual(["a", "b"]);
    poller.stop();
  });

  it("does not poll while the page is hidden, and polls at once when it is shown", async () => {
    const visibility = new FakeVisibility();
    const { poller, script } = scripted(["a"], visibility);
    poller.start();
    await vi.advanceTimersByTimeAsync(3000);
    expect(script.calls).toEqual([0, 1000, 3000]);
    visibility.set(true);
    expect(poller.state).toBe("paused");
    await vi.advanceTimersByTimeAsync(600_000);
    expect(script.calls).toHaveLength(3);
    visibility.set(false);
    await vi.advanceTimersByTimeAsync(0);
    expect(script.calls).toEqual([0, 1000, 3000, 603_000]);
    // The backoff started over: the next poll comes after the shortest wait.
    await vi.advanceTimersByTimeAsync(2000);
    expect(script.calls.at(-1)).toBe(605_000);
    poller.stop();
  });

  it("waits for the page to be shown before the first poll", async () => {
    const visibility = new FakeVisibility();
    visibility.hidden = true;
    const { poller, script } = scripted(["a"], visibility);
    poller.start();
    await vi.advanceTimersByTimeAsync(10_000);
    expect(script.calls).toEqual([]);
    visibility.set(false);
    await vi.advanceTimersByTimeAsync(0);
    expect(script.calls).toEqual([10_000]);
    poller.stop();
  });

  it("pauses after the answer of a request that was in flight when the page was hidden", async () => {
    const visibility = new FakeVisibility();
    let release: (value: string) => void = () => undefined;
    const calls: number[] = [];
    const poller = new Poller<string>({
      poll: () => {
        calls.push(Date.now());
        return new Promise<string>((resolve) => {
          release = resolve;
        });
      },
      classify: () => "changed",
      onValue: () => undefined,
      backoff: BACKOFF,
      visibility,
    });
    poller.start();
    visibility.set(true);
    release("a");
    await vi.advanceTimersByTimeAsync(60_000);
    expect(calls).toEqual([0]);
    expect(poller.state).toBe("paused");
    poller.stop();
  });

  it("polls at once and from the shortest interval again on refresh", async () => {
    const { poller, script } = scripted(["a"]);
    poller.start();
    await vi.advanceTimersByTimeAsync(7000);
    expect(script.calls).toEqual([0, 1000, 3000, 7000]);
    await vi.advanceTimersByTimeAsync(500);
    poller.refresh();
    await vi.advanceTimersByTimeAsync(0);
    expect(script.calls.at(-1)).toBe(7500);
    await vi.advanceTimersByTimeAsync(2000);
    expect(script.calls.at(-1)).toBe(9500);
    poller.stop();
  });

  it("aborts the request in flight and reports nothing after stop", async () => {
    let release: (value: string) => void = () => undefined;
    const signals: AbortSignal[] = [];
    const values: string[] = [];
    const poller = new Poller<string>({
      poll: (signal) => {
        signals.push(signal);
        return new Promise<string>((resolve) => {
          release = resolve;
        });
      },
      classify: () => "changed",
      onValue: (value) => values.push(value),
      backoff: BACKOFF,
      visibility: new FakeVisibility(),
    });
    poller.start();
    poller.stop();
    expect(signals[0]?.aborted).toBe(true);
    release("late");
    await vi.advanceTimersByTimeAsync(10_000);
    expect(values).toEqual([]);
    expect(signals).toHaveLength(1);
  });

  it("stops listening to the page's visibility once stopped or finished", async () => {
    const visibility = new FakeVisibility();
    const { poller } = scripted(["done"], visibility);
    poller.start();
    expect(visibility.listeners.size).toBe(1);
    await vi.advanceTimersByTimeAsync(0);
    expect(visibility.listeners.size).toBe(0);
    const second = scripted(["a"], visibility).poller;
    second.start();
    second.stop();
    expect(visibility.listeners.size).toBe(0);
  });
});
