import { useEffect, useMemo, useState } from "preact/hooks";

import type { ApiError } from "../../api/client";
import { designSpaceHash, jobHash } from "../../app/routing";
import { CopyLink } from "../../components/CopyLink";
import { downloadText } from "../../browser/download";
import { type Figure, parseFigure } from "../../charts/figure";
import { PlotlyChart } from "../../charts/PlotlyChart";
import { JobProgressView } from "../../components/JobProgress";
import { ProblemMessage } from "../../components/ProblemMessage";
import { formatDate } from "../../format/numbers";
import {
  isActive,
  type Job,
  type JobResult,
  jobsApi,
  KIND_TITLES,
} from "../../job-tracking/jobs-api";
import { asApiError } from "../../app/api-error";
import { useAction } from "../../app/useAction";
import { type JobView, useJob } from "../../job-tracking/useJob";
import { ResultSummary } from "./ResultSummary";
import { summarizeResult } from "./result-summary";
import type { JobListState } from "./useJobList";
import { ReportButton } from "../../components/ReportButton";

const NO_HIDDEN_GROUPS: ReadonlySet<string> = new Set();

interface NamedFigure {
  readonly name: string;
  readonly figure: Figure;
}

type Figures =
  | { readonly state: "loading" }
  | { readonly state: "ready"; readonly figures: readonly NamedFigure[] }
  | { readonly state: "failed"; readonly error: ApiError };

/** The figures the server builds for a succeeded job (GET /jobs/{id}/figures). */
function useJobFigures(jobId: string): Figures {
  const [figures, setFigures] = useState<Figures>({ state: "loading" });
  useEffect(() => {
    const controller = new AbortController();
    setFigures({ state: "loading" });
    jobsApi.figures(jobId, controller.signal).then(
      (answer) => {
        try {
          const named = Object.entries(answer.figures).map(([name, value]) => ({
            name,
            figure: parseFigure(value, `figures.${name}`),
          }));
          setFigures({ state: "ready", figures: named });
        } catch (error) {
          setFigures({ state: "failed", error: asApiError(error, "A figure is unreadable") });
        }
      },
      (error: unknown) => {
        if (!controller.signal.aborted) {
          setFigures({
            state: "failed",
            error: asApiError(error, "The figures could not be read"),
          });
        }
      },
    );
    return () => controller.abort();
  }, [jobId]);
  return figures;
}

function Result({ job, result }: { readonly job: Job; readonly result: JobResult }) {
  const summary = useMemo(() => summarizeResult(result), [result]);
  const figures = useJobFigures(job.id);
  return (
    <>
      <ResultSummary summary={summary} />
      {figures.state === "loading" && (
        <p class="muted small" data-testid="job-figures-loading">
          Reading the figures…
        </p>
      )}
      {figures.state === "failed" && (
        <ProblemMessage error={figures.error} context="job figures" testId="job-figures-error" />
      )}
      {figures.state === "ready" &&
        figures.figures.map(({ name, figure }) => (
          <PlotlyChart
            key={name}
            figure={figure}
            testId={`job-figure-${name}`}
            label={`Figure ${name} of the job's result`}
            view={{
              revision: `${job.id}-${name}`,
              hiddenGroups: NO_HIDDEN_GROUPS,
              xRange: null,
              imageName: `${job.kind}-${job.id.slice(0, 8)}-${name}`,
            }}
          />
        ))}
    </>
  );
}

/** "Download report": the server's self-contained HTML report of a succeeded job. */
function JobReport({ job }: { readonly job: Job }) {
  const { action: report, run, dismiss } = useAction("The report could not be read");
  const download = () =>
    run(async () => {
      const html = await jobsApi.report(job.id);
      downloadText(`spinlab-${job.kind}-${job.id.slice(0, 8)}-report.html`, "text/html", html);
    });
  return (
    <>
      <ReportButton
        busy={report.state === "busy"}
        testId="job-report"
        onClick={() => void download()}
      />
      {report.state === "failed" && (
        <ProblemMessage
          error={report.error}
          context="job report"
          testId="job-report-error"
          onDismiss={dismiss}
        />
      )}
    </>
  );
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

/**
 * The selected job: progress, timeline, error or result summary, parameters, resubmit. It
 * follows the job itself (`useJob`, which also reads the result once it succeeded); the list's
 * answer shows until the first poll of its own.
 */
export function JobDetail({
  jobId,
  listed,
  state,
}: {
  readonly jobId: string;
  /** The job as the list shows it; null for one older than the listed ones. */
  readonly listed: Job | null;
  readonly state: JobListState;
}) {
  const { refresh } = state;
  const view = useJob(jobId, { withResult: true, onSettled: refresh });
  const job = view.job ?? listed;
  if (job === null) {
    return view.missing ? (
      <p class="muted" data-testid="job-missing">
        The server knows no job {jobId.slice(0, 8)}.
      </p>
    ) : view.error ? (
      <ProblemMessage error={view.error} context="reading the job" />
    ) : (
      <p class="muted">Reading the job…</p>
    );
  }
  return <JobCard job={job} view={view} state={state} />;
}

function JobCard({
  job,
  view,
  state,
}: {
  readonly job: Job;
  readonly view: JobView;
  readonly state: JobListState;
}) {
  const { refresh } = state;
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
            {(job.name ?? tracked?.label) && (
              <span class="muted" data-testid="job-detail-name">
                {" "}
                · {job.name ?? tracked?.label}
              </span>
            )}
          </h1>
          <p class="muted small">
            Job <code>{job.id}</code>
          </p>
        </div>
        <div class="results-actions">
          <CopyLink hash={jobHash(job.id)} />
          {job.status === "succeeded" && job.kind === "design-map" && (
            <a
              class="button secondary"
              data-testid="job-open-design-space"
              title="Show this map in Design space, with cell clicks and θ(t)"
              href={designSpaceHash({ view: "job", job: job.id })}
            >
              Open in Design space
            </a>
          )}
          {job.status === "succeeded" && <JobReport job={job} />}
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
      </div>
      <JobProgressView
        job={job}
        timeLeft={view.job !== null ? view.timeLeft : state.timeLeft(job.id)}
        onCancel={() => {
          view.cancel();
          refresh();
        }}
        cancelling={view.cancelling}
        cancelError={view.cancelError}
      />
      {view.error && view.job !== null && (
        <ProblemMessage error={view.error} context="following the job" />
      )}
      {state.resubmitError && <ProblemMessage error={state.resubmitError} />}
      <Timeline job={job} />
      {job.status === "succeeded" &&
        (view.result ? (
          <Result job={job} result={view.result} />
        ) : (
          !view.error && <p class="muted">Reading the result…</p>
        ))}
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
