// Following one job from a view: poll its state with backoff (paused while the tab is hidden),
// estimate the time left, fetch the result once it succeeded, and cancel it.

import { useCallback, useEffect, useRef, useState } from "preact/hooks";

import type { ApiError } from "../api/client";
import { ProgressHistory, type TimeLeft } from "./eta";
import { isActive, type Job, type JobResult, type JobsApi, jobsApi } from "./jobs-api";
import { type BackoffOptions, type PollOutcome, Poller, type Visibility } from "./polling";
import { asApiError } from "../app/api-error";
import { type TrackedJob, type TrackedJobStore, trackedJobs } from "./tracked-jobs";

/** How a polled job compares with the previous answer (for the backoff). */
export function classifyJob(job: Job, previous: Job | undefined): PollOutcome {
  if (!isActive(job.status)) return "finished";
  if (
    previous?.status !== job.status ||
    previous.progress.done !== job.progress.done ||
    previous.progress.total !== job.progress.total ||
    previous.attempts !== job.attempts ||
    previous.cancel_requested !== job.cancel_requested
  ) {
    return "changed";
  }
  return "unchanged";
}

/** The current time in ms, refreshed every `intervalMs` while `running`. */
export function useClock(running: boolean, intervalMs = 1000): number {
  const [now, setNow] = useState(() => Date.now());
  useEffect(() => {
    if (!running) return undefined;
    setNow(Date.now());
    const timer = setInterval(() => setNow(Date.now()), intervalMs);
    return () => clearInterval(timer);
  }, [running, intervalMs]);
  return now;
}

export interface UseJobOptions {
  /** Fetch the result once the job succeeded (it can be large: only where it is shown). */
  readonly withResult?: boolean;
  /** Called once when the job reaches a final status (with its result, under `withResult`). */
  readonly onSettled?: (job: Job) => void;
  readonly api?: JobsApi;
  readonly store?: TrackedJobStore;
  readonly backoff?: BackoffOptions;
  readonly visibility?: Visibility;
}

export interface JobView {
  /** The latest answer (without the result); null until the first one. */
  readonly job: Job | null;
  /** The result of a succeeded job, under `withResult`. */
  readonly result: JobResult | null;
  /** The last failed poll (the view keeps showing the last answer). */
  readonly error: ApiError | null;
  /** The server does not know the id (404): the job is forgotten in this browser. */
  readonly missing: boolean;
  readonly timeLeft: TimeLeft | null;
  readonly cancelling: boolean;
  readonly cancelError: ApiError | null;
  readonly cancel: () => void;
}

/** Poll the job `jobId` (none when null) until it is final; see the module comment. */
export function useJob(jobId: string | null, options: UseJobOptions = {}): JobView {
  const { withResult = false, api = jobsApi, store = trackedJobs, backoff, visibility } = options;
  const [job, setJob] = useState<Job | null>(null);
  const [result, setResult] = useState<JobResult | null>(null);
  const [error, setError] = useState<ApiError | null>(null);
  const [missing, setMissing] = useState(false);
  const [cancelling, setCancelling] = useState(false);
  const [cancelError, setCancelError] = useState<ApiError | null>(null);
  const history = useRef(new ProgressHistory());
  const poller = useRef<Poller<Job> | null>(null);
  const onSettled = useRef(options.onSettled);
  onSettled.current = options.onSettled;

  useEffect(() => {
    setJob(null);
    setResult(null);
    setError(null);
    setMissing(false);
    setCancelling(false);
    setCancelError(null);
    history.current = new ProgressHistory();
    if (jobId === null) return undefined;
    let current = true;
    const settle = async (final: Job) => {
      let settled = final;
      if (withResult && final.status === "succeeded") {
        try {
          settled = await api.get(final.id, { result: true });
          if (!current) return;
          setResult(settled.result);
        } catch (cause) {
          if (current) setError(asApiError(cause, "The result could not be read"));
          return;
        }
      }
      if (current) onSettled.current?.(settled);
    };
    const instance = new Poller<Job>({
      poll: (signal) => api.get(jobId, { result: false }, signal),
      classify: classifyJob,
      onValue: (answer) => {
        history.current.observe(answer, Date.now());
        setJob(answer);
        setError(null);
        if (!isActive(answer.status)) void settle(answer);
      },
      onError: (cause) => {
        const apiError = asApiError(cause, "Request failed");
        if (apiError.status === 404) {
          instance.stop();
          store.forget(jobId);
          setMissing(true);
        }
        setError(apiError);
      },
      ...(backoff !== undefined ? { backoff } : {}),
      ...(visibility !== undefined ? { visibility } : {}),
    });
    poller.current = instance;
    instance.start();
    return () => {
      current = false;
      instance.stop();
      if (poller.current === instance) poller.current = null;
    };
  }, [jobId, withResult, api, store, backoff, visibility]);

  const cancel = useCallback(() => {
    if (jobId === null) return;
    setCancelling(true);
    setCancelError(null);
    api.cancel(jobId).then(
      (answer) => {
        history.current.observe(answer, Date.now());
        setJob(answer);
        setCancelling(false);
        poller.current?.refresh();
      },
      (cause: unknown) => {
        // 409: it finished meanwhile; the next poll shows how.
        setCancelError(asApiError(cause, "The job could not be cancelled"));
        setCancelling(false);
        poller.current?.refresh();
      },
    );
  }, [jobId, api]);

  const running = job?.status === "running";
  const now = useClock(running);
  const timeLeft = running ? history.current.timeLeft(now) : null;
  return { job, result, error, missing, timeLeft, cancelling, cancelError, cancel };
}

/** The jobs this browser submitted (of `origin`, when given), kept current. */
export function useTrackedJobs(
  origin?: string,
  store: TrackedJobStore = trackedJobs,
): readonly TrackedJob[] {
  const [entries, setEntries] = useState(() => store.list(origin));
  useEffect(() => {
    setEntries(store.list(origin));
    return store.subscribe(() => setEntries(store.list(origin)));
  }, [origin, store]);
  return entries;
}
