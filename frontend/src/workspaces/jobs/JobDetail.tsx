import { useEffect, useMemo, useState } from "preact/hooks";

import type { ApiError } from "../../api/client";
import { JobProgressView } from "../../components/JobProgress";
import { ProblemMessage } from "../../components/ProblemMessage";
import { formatDate } from "../../format/numbers";
import { isActive, type Job, type JobResult, jobsApi, KIND_TITLES } from "../../jobs/jobs-api";
import { asApiError } from "../../jobs/submit";
import { ResultSummary } from "./ResultSummary";
import { summarizeResult } from "./result-summary";
import type { JobListState } from "./useJobList";

type ResultState =
  | { readonly state: "idle" | "loading" }
  | { readonly state: "loaded"; readonly id: string; readonly result: JobResult }
  | { readonly state: "failed"; readonly error: ApiError };

/** The result of `job` once it succeeded, read once per job (it is not part of the list). */
function useResult(job: Job): ResultState {
  const [state, setState] = useState<ResultState>({ state: "idle" });
  const succeeded = job.status === "succeeded";
  useEffect(() => {
    if (!succeeded) {
      setState({ state: "idle" });
      return undefined;
    }
    const controller = new AbortController();
    setState({ state: "loading" });
    jobsApi.get(job.id, { result: true }, controller.signal).then(
      (full) => {
        if (full.result !== null) setState({ state: "loaded", id: job.id, result: full.result });
        else setState({ state: "idle" });
      },
      (cause: unknown) => {
        if (!controller.signal.aborted) {
          setState({ state: "failed", error: asApiError(cause, "The result could not be read") });
        }
      },
    );
    return () => controller.abort();
  }, [job.id, succeeded]);
  return state;
}

function Result({ job }: { readonly job: Job }) {
  const state = useResult(job);
  const summary = useMemo(
    () =>
      state.state === "loaded" && state.id === job.id
        ? summarizeResult(job.kind, state.result)
        : null,
    [state, job.id, job.kind],
  );
  if (state.state === "failed") return <ProblemMessage error={state.error} />;
  if (summary === null) return <p class="muted">Reading the result…</p>;
  return <ResultSummary summary={summary} />;
}

function Timeline({ job }: { readonly job: Job }) {
  return (
    <dl class="job-timeline">
      <div>
        <dt>Created</dt>
        <dd>{formatDate(job.created_at)} UTC</dd>
      </div>
      <div>
        <dt>Started</dt>
        <dd>{job.started_at ? `${formatDate(job.started_at)} UTC` : "not yet"}</dd>
      </div>
      <div>
        <dt>Finished</dt>
        <dd>{job.finished_at ? `${formatDate(job.finished_at)} UTC` : "not yet"}</dd>
      </div>
      <div>
        <dt>Submitted by</dt>
        <dd>{job.created_by ?? "—"}</dd>
      </div>
      {job.attempts > 1 && (
        <div>
          <dt>Attempts</dt>
          <dd title="The job was resumed after its runner stopped">{job.attempts}</dd>
        </div>
      )}
    </dl>
  );
}

/** The selected job: progress, timeline, error or result summary, parameters, resubmit. */
export function JobDetail({ job, state }: { readonly job: Job; readonly state: JobListState }) {
  const tracked = state.trackedById.get(job.id);
  const [resubmitting, setResubmitting] = useState(false);
  const params = useMemo(() => JSON.stringify(job.params, null, 2), [job.params]);
  return (
    <section
      class="card job-detail"
      aria-labelledby="job-detail-heading"
      data-testid="job-detail"
      data-job-id={job.id}
      data-status={job.status}
    >
      <div class="results-header">
        <div>
          <h1 class="results-title" id="job-detail-heading">
            {KIND_TITLES[job.kind]}
            {tracked?.label && <span class="muted"> · {tracked.label}</span>}
          </h1>
          <p class="muted small">
            Job <code>{job.id}</code>
          </p>
        </div>
        {!isActive(job.status) && (
          <button
            type="button"
            class="button secondary"
            data-testid="job-resubmit"
            disabled={resubmitting}
            onClick={() => {
              setResubmitting(true);
              void state.resubmit(job.id).finally(() => setResubmitting(false));
            }}
          >
            Run again
          </button>
        )}
      </div>
      <JobProgressView
        job={job}
        timeLeft={state.timeLeft(job.id)}
        onCancel={() => state.cancel(job.id)}
        cancelling={state.cancelling.has(job.id)}
        cancelError={state.cancelErrors.get(job.id) ?? null}
      />
      {state.resubmitError && <ProblemMessage error={state.resubmitError} />}
      <Timeline job={job} />
      {job.status === "succeeded" && <Result job={job} />}
      {job.status === "cancelled" && (
        <p class="muted" data-testid="job-cancelled-note">
          Cancelled after {job.progress.done} of {job.progress.total} steps: a cancelled job has no
          result. Run it again to start over.
        </p>
      )}
      <details class="advanced">
        <summary>Parameters as stored</summary>
        <pre class="job-params" data-testid="job-params">
          {params}
        </pre>
      </details>
    </section>
  );
}
