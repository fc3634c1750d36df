import { describe, expect, it } from "vitest";

import {
  estimateTimeLeft,
  formatTimeLeft,
  observedRate,
  ProgressHistory,
  RATE_WINDOW_MS,
} from "../../src/job-tracking/eta";
import { at, job } from "./job-fixtures";

describe("estimateTimeLeft", () => {
  it("takes the server's estimate and counts it down between polls", () => {
    const answer = at(10, 64, { eta_s: 30 });
    const left = estimateTimeLeft(answer, 1_000, [], 11_000);
    expect(left?.source).toBe("server");
    expect(left?.seconds).toBeCloseTo(20, 12);
    expect(left?.basis).toMatch(/server/);
  });

  it("never counts the server's estimate below zero", () => {
    expect(estimateTimeLeft(at(60, 64, { eta_s: 2 }), 0, [], 60_000)?.seconds).toBe(0);
  });

  it("prefers the server's estimate over the observed rate", () => {
    const observations = [
      { atMs: 0, done: 0, total: 64 },
      { atMs: 1000, done: 32, total: 64 },
    ];
    expect(estimateTimeLeft(at(32, 64, { eta_s: 100 }), 1000, observations, 1000)?.seconds).toBe(
      100,
    );
  });

  it("measures the rate between polls when the server gives no estimate", () => {
    const observations = [
      { atMs: 0, done: 0, total: 20 },
      { atMs: 2000, done: 4, total: 20 },
      { atMs: 4000, done: 8, total: 20 },
    ];
    // 8 steps in 4 s: 2 steps/s, 12 steps left = 6 s at the last poll, 5 s one second later.
    const left = estimateTimeLeft(at(8, 20), 4000, observations, 5000);
    expect(left?.source).toBe("observed");
    expect(left?.seconds).toBeCloseTo(5, 12);
    expect(left?.basis).toBe(
      "Estimated in this browser from the progress seen between polls (8 steps in 4.0 s).",
    );
  });

  it("has no estimate before the first step is seen to finish", () => {
    const observations = [
      { atMs: 0, done: 0, total: 20 },
      { atMs: 3000, done: 0, total: 20 },
    ];
    expect(estimateTimeLeft(at(0, 20), 3000, observations, 3000)).toBeNull();
    expect(estimateTimeLeft(at(0, 20), 0, [], 0)).toBeNull();
  });

  it("has no estimate for a queued or finished job, whatever the server says", () => {
    for (const status of ["queued", "succeeded", "failed", "cancelled"] as const) {
      expect(estimateTimeLeft(job({ status, eta_s: 12 }), 0, [], 0)).toBeNull();
    }
  });

  it("ignores a non-finite server estimate", () => {
    const observations = [
      { atMs: 0, done: 0, total: 10 },
      { atMs: 1000, done: 5, total: 10 },
    ];
    const left = estimateTimeLeft(at(5, 10, { eta_s: Number.NaN }), 1000, observations, 1000);
    expect(left?.source).toBe("observed");
    expect(left?.seconds).toBeCloseTo(1, 12);
  });
});

describe("observedRate", () => {
  it("uses only the observations of the recent window", () => {
    const observations = [
      { atMs: 0, done: 0, total: 100 },
      { atMs: 300_000, done: 10, total: 100 },
      { atMs: 300_000 + RATE_WINDOW_MS / 2, done: 70, total: 100 },
    ];
    const rate = observedRate(observations);
    expect(rate?.chunks).toBe(60);
    expect(rate?.chunksPerSecond).toBeCloseTo(60 / (RATE_WINDOW_MS / 2000), 12);
  });

  it("is null without progress or without elapsed time", () => {
    expect(observedRate([])).toBeNull();
    expect(observedRate([{ atMs: 5, done: 3, total: 9 }])).toBeNull();
  });
});

describe("ProgressHistory", () => {
  it("estimates from the polls it observed", () => {
    const history = new ProgressHistory();
    history.observe(at(0, 10), 0);
    history.observe(at(2, 10), 1000);
    history.observe(at(4, 10), 2000);
    expect(history.timeLeft(2000)?.seconds).toBeCloseTo(3, 12);
    expect(history.timeLeft(2500)?.seconds).toBeCloseTo(2.5, 12);
  });

  it("starts over for a new attempt, whose pace the old one does not tell", () => {
    const history = new ProgressHistory();
    history.observe(at(0, 10), 0);
    history.observe(at(6, 10), 1000);
    history.observe(at(6, 10, { attempts: 2 }), 60_000);
    expect(history.observations).toHaveLength(1);
    expect(history.timeLeft(60_000)).toBeNull();
    history.observe(at(8, 10, { attempts: 2 }), 62_000);
    expect(history.timeLeft(62_000)?.seconds).toBeCloseTo(2, 12);
  });

  it("starts over when the progress goes backwards", () => {
    const history = new ProgressHistory();
    history.observe(at(5, 10), 0);
    history.observe(at(7, 10), 1000);
    history.observe(at(3, 10), 2000);
    expect(history.observations).toEqual([{ atMs: 2000, done: 3, total: 10 }]);
  });

  it("keeps no rate across a queued spell", () => {
    const history = new ProgressHistory();
    history.observe(at(2, 10), 0);
    history.observe(at(4, 10), 1000);
    history.observe(job({ status: "queued", progress: { done: 4, total: 10 } }), 2000);
    expect(history.observations).toHaveLength(0);
    expect(history.timeLeft(2000)).toBeNull();
    expect(history.latest?.job.status).toBe("queued");
  });

  it("keeps a bounded number of observations", () => {
    const history = new ProgressHistory();
    for (let i = 0; i < 500; i += 1) history.observe(at(i, 1000), i * 100);
    expect(history.observations.length).toBeLessThanOrEqual(64);
    expect(history.observations.at(-1)).toEqual({ atMs: 49_900, done: 499, total: 1000 });
  });
});

describe("formatTimeLeft", () => {
  it.each([
    [0, "a few seconds"],
    [4.9, "a few seconds"],
    [12, "about 10 s"],
    [43, "about 45 s"],
    [58, "about 1 min"],
    [125, "about 2 min 10 s"],
    [180, "about 3 min"],
    [599, "about 10 min"],
    [1500, "about 25 min"],
    [3600, "about 1 h"],
    [5000, "about 1 h 23 min"],
    [3 * 86_400, "about 3 days"],
  ])("%s s reads %s", (seconds, text) => {
    expect(formatTimeLeft(seconds)).toBe(text);
  });

  it("shows a missing value for a negative or infinite time", () => {
    expect(formatTimeLeft(-1)).toBe("—");
    expect(formatTimeLeft(Number.POSITIVE_INFINITY)).toBe("—");
  });
});
