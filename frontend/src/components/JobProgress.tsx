import type { ApiError } from "../api/client";
import { formatTimeLeft, type TimeLeft } from "../job-tracking/eta";
import { isActive, type Job, type JobStatus } from "../job-tracking/jobs-api";
import { type UseJobOptions, useJob } from "../job-tracking/useJob";
import "../job-tracking/jobs.css";

const STATUS_TEXT: Readonly<Record<JobStatus, string>> = {
  queued: "Queued",
  running: "Running",
  succeeded: "Done",
  failed: "Failed",
  cancelled: "Cancelled",
};

/** "Cancelling…" for a job asked to stop, "Running (attempt 2)" after a recovery. */
export function statusText(job: Pick<Job, "status" | "cancel_requested" | "attempts">): string {
  if (isActive(job.status) && job.cancel_requested) return "Cancelling…";
  if (job.status === "running" && job.attempts > 1) return `Running (attempt ${job.attempts})`;
  return STATUS_TEXT[job.status];
}

/** Seconds between two ISO times, or null when either is missing. */
function elapsedSeconds(from: string | null, to: string | null): number | null {
  if (from === null || to === null) return null;
  const seconds = (Date.parse(to) - Date.parse(from)) / 1000;
  return Number.isFinite(seconds) && seconds >= 0 ? seconds : null;
}

function duration(seconds: number): string {
  if (seconds < 1) return "under a second";
  return formatTimeLeft(seconds).replace(/^about /, "");
}

interface TimeLeftTextProps {
  readonly job: Job;
  readonly timeLeft: TimeLeft | null;
  /** Say where the estimate comes from in the tooltip only. */
  readonly compact: boolean;
}

function TimeLeftText({ job, timeLeft, compact }: TimeLeftTextProps) {
  if (job.status === "queued") {
    return <span class="job-eta muted">waiting for a worker</span>;
  }
  if (job.status === "running") {
    if (timeLeft === null) {
      return (
        <span
          class="job-eta muted"
          data-testid="job-eta"
          data-eta-source="none"
          title="No estimate yet: it needs the first finished steps of this run."
        >
          estimating time left…
        </span>
      );
    }
    return (
      <span
        class="job-eta"
        data-testid="job-eta"
        data-eta-source={timeLeft.source}
        title={timeLeft.basis}
      >
        {formatTimeLeft(timeLeft.seconds)} left
        {!compact && (
          <span class="job-eta-source">
            {" "}
            ({timeLeft.source === "server" ? "server estimate" : "from the observed progress"})
          </span>
        )}
      </span>
    );
  }
  const took = elapsedSeconds(job.started_at, job.finished_at);
  return took === null ? null : <span class="job-eta muted">took {duration(took)}</span>;
}

export interface JobProgressViewProps {
  readonly job: Job;
  readonly timeLeft: TimeLeft | null;
  /** Shown as a Cancel button while the job is queued or running. */
  readonly onCancel?: () => void;
  readonly cancelling?: boolean;
  readonly cancelError?: ApiError | null;
  /** For a table row: no error text, the estimate's source in its tooltip only. */
  readonly compact?: boolean;
}

/** A job's progress bar with done/total steps, the time left, and its Cancel button. */
export function JobProgressView(props: JobProgressViewProps) {
  const {
    job,
    timeLeft,
    onCancel,
    cancelling = false,
    cancelError = null,
    compact = false,
  } = props;
  const { done, total } = job.progress;
  const active = isActive(job.status);
  return (
    <div
      class={`job-progress status-${job.status}`}
      data-testid="job-progress"
      data-job-id={job.id}
      data-status={job.status}
    >
      <div class="job-progress-line">
        <span class={`job-status status-${job.status}`} data-testid="job-status">
          {statusText(job)}
        </span>
        <progress
          class="job-progress-bar"
          max={Math.max(total, 1)}
          value={done}
          data-testid="job-progress-bar"
          data-done={done}
          data-total={total}
          aria-label={`${done} of ${total} steps done`}
        />
        <span class="job-steps" data-testid="job-steps">
          {done} / {total}
        </span>
        <TimeLeftText job={job} timeLeft={timeLeft} compact={compact} />
        {active && onCancel && (
          <button
            type="button"
            class="button secondary job-cancel"
            data-testid="job-cancel"
            disabled={cancelling || job.cancel_requested}
            onClick={(event) => {
              event.stopPropagation();
              onCancel();
            }}
          >
            {cancelling || job.cancel_requested ? "Cancelling…" : "Cancel"}
          </button>
        )}
      </div>
      {!compact && job.status === "failed" && job.error && (
        <p class="job-error" role="alert" data-testid="job-error">
          {job.error}
        </p>
      )}
      {cancelError && (
        <p class="job-error" role="alert">
          {cancelError.title}: {cancelError.detail}
        </p>
      )}
    </div>
  );
}

export interface JobProgressProps extends UseJobOptions {
  /** The job to follow; nothing is shown while null. */
  readonly jobId: string | null;
  /** Hide the Cancel button. */
  readonly readOnly?: boolean;
}

/**
 * Follows the job `jobId` (polling with backoff, paused while the tab is hidden) and shows its
 * progress, time left and Cancel button; `onSettled` hears when it is final.
 */
export function JobProgress({ jobId, readOnly = false, ...options }: JobProgressProps) {
  const view = useJob(jobId, options);
  if (jobId === null) return null;
  if (view.missing) {
    return (
      <p class="job-error" role="alert" data-testid="job-missing">
        The server no longer knows job {jobId.slice(0, 8)}.
      </p>
    );
  }
  if (view.job === null) {
    return view.error ? (
      <p class="job-error" role="alert">
        {view.error.title}: {view.error.detail}
      </p>
    ) : (
      <p class="muted small" data-testid="job-loading">
        Reading the job…
      </p>
    );
  }
  return (
    <JobProgressView
      job={view.job}
      timeLeft={view.timeLeft}
      cancelling={view.cancelling}
      cancelError={view.cancelError}
      {...(readOnly ? {} : { onCancel: view.cancel })}
    />
  );
}
