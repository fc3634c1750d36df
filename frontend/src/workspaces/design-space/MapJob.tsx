// A design map too large for one synchronous answer, computed as a design-map job: its progress
// with the time left and Cancel while it runs, then the map drawn from the figure the server
// built for the job's result (GET /jobs/{id}/figures → "map"), exactly as the synchronous map.

import { useMemo, useRef, useState } from "preact/hooks";

import type { ApiError } from "../../api/client";
import { type Figure, parseFigure } from "../../charts/figure";
import { JobProgressView } from "../../components/JobProgress";
import { ProblemMessage } from "../../components/ProblemMessage";
import { type JobResult, jobsApi } from "../../job-tracking/jobs-api";
import { asApiError } from "../../app/api-error";
import { useJob } from "../../job-tracking/useJob";
import { ResultSummary } from "../jobs/ResultSummary";
import { summarizeResult } from "../jobs/result-summary";
import type { DesignMapJobParams, DesignMapRequest, DesignMapResult } from "./coaxial-api";
import { requestOfJobInputs } from "./design-form";

export interface MapJobProps {
  readonly jobId: string;
  /** Called once the job succeeded and its map figure arrived. */
  readonly onMap: (
    jobId: string,
    request: DesignMapRequest,
    result: DesignMapResult,
    figure: Figure,
  ) => void;
  /** Forget the job in this browser (it stays on the server, in the Jobs workspace). */
  readonly onDismiss: () => void;
}

type FigureState =
  | { readonly state: "idle" | "loading" | "ready" }
  | { readonly state: "failed"; readonly error: ApiError };

function FallbackSummary({ result }: { readonly result: JobResult }) {
  const summary = useMemo(() => summarizeResult(result), [result]);
  return <ResultSummary summary={summary} />;
}

/** The progress of the workspace's design-map job and, once it succeeded, its map. */
export function MapJob({ jobId, onMap, onDismiss }: MapJobProps) {
  const [figure, setFigure] = useState<FigureState>({ state: "idle" });
  const onMapRef = useRef(onMap);
  onMapRef.current = onMap;
  const view = useJob(jobId, {
    withResult: true,
    onSettled: (settled) => {
      if (settled.status !== "succeeded" || settled.result?.kind !== "design-map") return;
      const result = settled.result;
      setFigure({ state: "loading" });
      jobsApi.figures(settled.id).then(
        (answer) => {
          try {
            const map = parseFigure(answer.figures["map"], "figures.map");
            // The job's result has the shape of the synchronous answer (its schema extends
            // DesignMapOut), and its stored params are the synchronous body without curves.
            onMapRef.current(
              settled.id,
              requestOfJobInputs(settled.params as DesignMapJobParams),
              result,
              map,
            );
            setFigure({ state: "ready" });
          } catch (error) {
            setFigure({
              state: "failed",
              error: asApiError(error, "The map figure is unreadable"),
            });
          }
        },
        (error: unknown) =>
          setFigure({ state: "failed", error: asApiError(error, "The map figure is unreadable") }),
      );
    },
  });
  const { job } = view;

  return (
    <section class="card ds-map-job" data-testid="map-job" data-job-id={jobId}>
      <div class="ds-panel-header">
        <h2>Design map as a job</h2>
        {job !== null && job.status !== "queued" && job.status !== "running" && (
          <button
            type="button"
            class="link-button"
            data-testid="map-job-dismiss"
            title="Forget this job here; it stays listed in the Jobs workspace"
            onClick={onDismiss}
          >
            Dismiss
          </button>
        )}
      </div>
      {view.missing ? (
        <p class="muted" data-testid="job-missing">
          The server no longer knows job {jobId.slice(0, 8)}.
        </p>
      ) : job === null ? (
        view.error ? (
          <ProblemMessage error={view.error} context="reading the job" />
        ) : (
          <p class="muted small">Reading the job…</p>
        )
      ) : (
        <>
          <p class="muted small">
            Job <code>{job.id.slice(0, 8)}</code>: it keeps running on the server when this page is
            closed, and shows here again when it is opened.
          </p>
          <JobProgressView
            job={job}
            timeLeft={view.timeLeft}
            onCancel={view.cancel}
            cancelling={view.cancelling}
            cancelError={view.cancelError}
          />
          {view.error && <ProblemMessage error={view.error} context="following the job" />}
          {figure.state === "loading" && (
            <p class="muted small" data-testid="map-job-figure-loading">
              Reading the map…
            </p>
          )}
          {figure.state === "failed" && (
            <>
              <ProblemMessage error={figure.error} context="map figure" testId="map-job-error" />
              {view.result && <FallbackSummary result={view.result} />}
            </>
          )}
        </>
      )}
    </section>
  );
}
