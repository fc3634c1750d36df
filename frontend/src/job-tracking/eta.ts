// The time left of a running job. The server's estimate (`eta_s`, from the rate of the current
// attempt) is preferred; until it gives one, the rate is measured here from the progress seen
// between polls. Either way the estimate counts down between polls, so the display does not
// stand still for the seconds in between.

import { MISSING } from "../format/numbers";
import type { Job } from "./jobs-api";

/** What one poll saw of a job's progress, and when (ms on the page's clock). */
export interface ProgressObservation {
  readonly atMs: number;
  readonly done: number;
  readonly total: number;
}

/** The poll fields an estimate needs. */
export type JobSnapshot = Pick<Job, "status" | "progress" | "attempts" | "eta_s">;

export type EtaSource = "server" | "observed";

export interface TimeLeft {
  /** Seconds left, counted from `nowMs` of the call that built the estimate. */
  readonly seconds: number;
  readonly source: EtaSource;
  /** One sentence on how the estimate was made (the tooltip of the display). */
  readonly basis: string;
}

/** Observations older than this are not used for the rate: the recent pace counts. */
export const RATE_WINDOW_MS = 120_000;
const MAX_OBSERVATIONS = 64;

/**
 * The progress of one job's current attempt, as seen by successive polls. A new attempt (the
 * runner restarted the job) or progress going backwards starts the record over, since the
 * rate of the old attempt says nothing about the new one.
 */
export class ProgressHistory {
  #observations: ProgressObservation[] = [];
  #attempts: number | null = null;
  #latest: { readonly job: JobSnapshot; readonly atMs: number } | null = null;

  /** Record a poll's answer received at `atMs`. */
  observe(job: JobSnapshot, atMs: number): void {
    this.#latest = { job, atMs };
    if (job.status !== "running") {
      this.#observations = [];
      this.#attempts = job.attempts;
      return;
    }
    const last = this.#observations.at(-1);
    if (
      this.#attempts !== job.attempts ||
      (last !== undefined && (job.progress.done < last.done || job.progress.total !== last.total))
    ) {
      this.#observations = [];
    }
    this.#attempts = job.attempts;
    this.#observations.push({ atMs, done: job.progress.done, total: job.progress.total });
    if (this.#observations.length > MAX_OBSERVATIONS) this.#observations.shift();
  }

  get observations(): readonly ProgressObservation[] {
    return this.#observations;
  }

  /** The latest answer and when it arrived. */
  get latest(): { readonly job: JobSnapshot; readonly atMs: number } | null {
    return this.#latest;
  }

  /** The estimate at `nowMs` (see {@link estimateTimeLeft}). */
  timeLeft(nowMs: number): TimeLeft | null {
    const latest = this.#latest;
    if (latest === null) return null;
    return estimateTimeLeft(latest.job, latest.atMs, this.#observations, nowMs);
  }
}

export interface ObservedRate {
  readonly chunksPerSecond: number;
  /** Chunks finished and seconds elapsed between the two observations the rate is from. */
  readonly chunks: number;
  readonly seconds: number;
}

/**
 * Chunks per second between the oldest observation within `windowMs` of the newest one and
 * the newest; null while no progress has been seen.
 */
export function observedRate(
  observations: readonly ProgressObservation[],
  windowMs: number = RATE_WINDOW_MS,
): ObservedRate | null {
  const newest = observations.at(-1);
  if (newest === undefined) return null;
  const oldest = observations.find((o) => newest.atMs - o.atMs <= windowMs) ?? newest;
  const chunks = newest.done - oldest.done;
  const seconds = (newest.atMs - oldest.atMs) / 1000;
  if (chunks <= 0 || seconds <= 0) return null;
  return { chunksPerSecond: chunks / seconds, chunks, seconds };
}

/**
 * Seconds left of `job` at `nowMs`, given the answer received at `receivedAtMs` and the
 * observations of the current attempt. Null when the job is not running, or when neither the
 * server nor the observed progress gives a rate yet.
 */
export function estimateTimeLeft(
  job: JobSnapshot,
  receivedAtMs: number,
  observations: readonly ProgressObservation[],
  nowMs: number,
): TimeLeft | null {
  if (job.status !== "running") return null;
  const sincePoll = Math.max(0, nowMs - receivedAtMs) / 1000;
  if (job.eta_s !== null && Number.isFinite(job.eta_s)) {
    return {
      seconds: Math.max(0, job.eta_s - sincePoll),
      source: "server",
      basis: "Estimated by the server from the pace of the current run of the job.",
    };
  }
  const rate = observedRate(observations);
  if (rate === null) return null;
  const remaining = Math.max(0, job.progress.total - job.progress.done);
  return {
    seconds: Math.max(0, remaining / rate.chunksPerSecond - sincePoll),
    source: "observed",
    basis:
      `Estimated in this browser from the progress seen between polls ` +
      `(${rate.chunks} ${rate.chunks === 1 ? "step" : "steps"} in ${formatSeconds(rate.seconds)}).`,
  };
}

function formatSeconds(seconds: number): string {
  return seconds < 10 ? `${seconds.toFixed(1)} s` : `${Math.round(seconds)} s`;
}

/** "about 3 min 20 s": a time left as the analyst reads it, rounded to what matters. */
export function formatTimeLeft(seconds: number): string {
  if (!Number.isFinite(seconds) || seconds < 0) return MISSING;
  if (seconds < 5) return "a few seconds";
  const fives = Math.round(seconds / 5) * 5;
  if (fives < 60) return `about ${fives} s`;
  const tens = Math.round(seconds / 10);
  if (tens < 60) {
    const whole = Math.floor(tens / 6);
    const rest = (tens % 6) * 10;
    return rest === 0 ? `about ${whole} min` : `about ${whole} min ${rest} s`;
  }
  const totalMinutes = Math.round(seconds / 60);
  if (totalMinutes < 60) return `about ${totalMinutes} min`;
  const hours = Math.floor(totalMinutes / 60);
  const rest = totalMinutes % 60;
  if (hours >= 48) return `about ${Math.round(totalMinutes / 1440)} days`;
  return rest === 0 ? `about ${hours} h` : `about ${hours} h ${rest} min`;
}
