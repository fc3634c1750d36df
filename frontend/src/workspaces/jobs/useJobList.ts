// State of the Jobs workspace: the server's job list, polled with backoff while the tab is
// shown; the progress history of each running job for its time-left estimate; the jobs this
// browser submitted; the selected job (kept in the address, `#/jobs/<id>`, so a reload keeps
// it); cancelling, submitting and resubmitting.

import { useCallback, useEffect, useMemo, useRef, useState } from "preact/hooks";

import type { ApiError } from "../../api/client";
import { ProgressHistory, type TimeLeft } from "../../job-tracking/eta";
import {
  isActive,
  type Job,
  type JobAccepted,
  type JobCreate,
  type JobList,
  jobsApi,
} from "../../job-tracking/jobs-api";
import { Poller } from "../../job-tracking/polling";
import { asApiError } from "../../app/api-error";
import { submitTrackedJob } from "../../job-tracking/submit";
import { type TrackedJob, trackedJobs } from "../../job-tracking/tracked-jobs";
import { useClock, useTrackedJobs } from "../../job-tracking/useJob";

export const ORIGIN = "jobs";
/** Jobs listed (newest first). */
export const LIST_LIMIT = 100;
/** The list keeps being polled with nothing running (jobs of other analysts appear). */
const LIST_BACKOFF = { initialMs: 1000, maxMs: 10_000, factor: 1.5, errorMaxMs: 30_000 };

/** A signature of what the list shows, to tell a changed answer from the same one. */
export function listSignature(list: JobList): string {
  return list.items
    .map(
      (j) => `${j.id}:${j.status}:${j.progress.done}:${j.attempts}:${String(j.cancel_requested)}`,
    )
    .join("|");
}

const HASH_PREFIX = "#/jobs";

/** The job id of a location hash `#/jobs/<id>`, if any. */
export function jobIdFromHash(hash: string): string | null {
  if (!hash.startsWith(`${HASH_PREFIX}/`)) return null;
  const id = decodeURIComponent(hash.slice(HASH_PREFIX.length + 1).split(/[/?&]/)[0] ?? "");
  return id === "" ? null : id;
}

function useHashSelection(): [string | null, (id: string | null) => void] {
  const [selected, setSelected] = useState(() => jobIdFromHash(window.location.hash));
  useEffect(() => {
    const onChange = () => setSelected(jobIdFromHash(window.location.hash));
    window.addEventListener("hashchange", onChange);
    return () => window.removeEventListener("hashchange", onChange);
  }, []);
  const select = useCallback((id: string | null) => {
    const hash = id === null ? HASH_PREFIX : `${HASH_PREFIX}/${encodeURIComponent(id)}`;
    // replaceState: choosing a row is not a navigation step of the browser's Back button.
    window.history.replaceState(null, "", hash);
    setSelected(id);
  }, []);
  return [selected, select];
}

export interface JobListState {
  readonly jobs: readonly Job[];
  readonly total: number;
  readonly loaded: boolean;
  readonly error: ApiError | null;
  readonly tracked: readonly TrackedJob[];
  readonly trackedById: ReadonlyMap<string, TrackedJob>;
  readonly selectedId: string | null;
  readonly select: (id: string | null) => void;
  readonly timeLeft: (id: string) => TimeLeft | null;
  readonly cancelling: ReadonlySet<string>;
  readonly cancelErrors: ReadonlyMap<string, ApiError>;
  readonly cancel: (id: string) => void;
  readonly submit: (body: JobCreate, label: string) => Promise<JobAccepted>;
  readonly resubmit: (id: string) => Promise<void>;
  readonly resubmitError: ApiError | null;
  /** Poll the list now (e.g. when a job shown elsewhere changed). */
  readonly refresh: () => void;
}

export function useJobList(): JobListState {
  const [list, setList] = useState<JobList | null>(null);
  const [error, setError] = useState<ApiError | null>(null);
  const [cancelling, setCancelling] = useState<ReadonlySet<string>>(new Set());
  const [cancelErrors, setCancelErrors] = useState<ReadonlyMap<string, ApiError>>(new Map());
  const [resubmitError, setResubmitError] = useState<ApiError | null>(null);
  const histories = useRef(new Map<string, ProgressHistory>());
  const poller = useRef<Poller<JobList> | null>(null);
  const tracked = useTrackedJobs();
  const [selectedId, select] = useHashSelection();

  useEffect(() => {
    const instance = new Poller<JobList>({
      poll: (signal) => jobsApi.list({ limit: LIST_LIMIT }, signal),
      classify: (value, previous) =>
        previous !== undefined && listSignature(previous) === listSignature(value)
          ? "unchanged"
          : "changed",
      onValue: (value) => {
        const at = Date.now();
        for (const job of value.items) {
          let history = histories.current.get(job.id);
          if (history === undefined) {
            history = new ProgressHistory();
            histories.current.set(job.id, history);
          }
          history.observe(job, at);
        }
        setList(value);
        setError(null);
      },
      onError: (cause) => setError(asApiError(cause, "The job list could not be read")),
      backoff: LIST_BACKOFF,
    });
    poller.current = instance;
    instance.start();
    return () => {
      instance.stop();
      poller.current = null;
    };
  }, []);

  const jobs = list?.items ?? [];
  const trackedById = useMemo(() => new Map(tracked.map((t) => [t.id, t])), [tracked]);

  // Reopened with nothing chosen: show the newest running job this browser submitted.
  const autoSelected = useRef(false);
  useEffect(() => {
    if (autoSelected.current || list === null) return;
    autoSelected.current = true;
    if (selectedId !== null) return;
    const mine = list.items.find((j) => isActive(j.status) && trackedById.has(j.id));
    if (mine) select(mine.id);
  }, [list, selectedId, trackedById, select]);

  const anyRunning = jobs.some((j) => j.status === "running");
  const now = useClock(anyRunning);
  const timeLeft = useCallback(
    (id: string) => histories.current.get(id)?.timeLeft(now) ?? null,
    [now],
  );

  const cancel = useCallback((id: string) => {
    setCancelling((current) => new Set(current).add(id));
    const done = () =>
      setCancelling((current) => {
        const next = new Set(current);
        next.delete(id);
        return next;
      });
    jobsApi.cancel(id).then(
      () => {
        done();
        setCancelErrors((current) => {
          const next = new Map(current);
          next.delete(id);
          return next;
        });
        poller.current?.refresh();
      },
      (cause: unknown) => {
        done();
        setCancelErrors((current) =>
          new Map(current).set(id, asApiError(cause, "The job could not be cancelled")),
        );
        poller.current?.refresh();
      },
    );
  }, []);

  const refresh = useCallback(() => poller.current?.refresh(), []);

  const submit = useCallback(
    async (body: JobCreate, label: string) => {
      const accepted = await submitTrackedJob(body, { origin: ORIGIN, label });
      select(accepted.id);
      poller.current?.refresh();
      return accepted;
    },
    [select],
  );

  const resubmit = useCallback(
    async (id: string) => {
      setResubmitError(null);
      const original = trackedById.get(id);
      try {
        const accepted = await jobsApi.resubmit(id);
        trackedJobs.track({
          id: accepted.id,
          kind: accepted.kind,
          origin: original?.origin ?? ORIGIN,
          submittedAt: new Date().toISOString(),
          ...(original?.label !== undefined ? { label: original.label } : {}),
        });
        select(accepted.id);
        poller.current?.refresh();
      } catch (cause) {
        setResubmitError(asApiError(cause, "The job could not be resubmitted"));
      }
    },
    [select, trackedById],
  );

  return {
    jobs,
    total: list?.total ?? 0,
    loaded: list !== null,
    error,
    tracked,
    trackedById,
    selectedId,
    select,
    timeLeft,
    cancelling,
    cancelErrors,
    cancel,
    submit,
    resubmit,
    resubmitError,
    refresh,
  };
}
