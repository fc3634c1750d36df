import { JobProgressView } from "../../components/JobProgress";
import { ProblemMessage } from "../../components/ProblemMessage";
import { formatDate } from "../../format/numbers";
import { KIND_TITLES } from "../../job-tracking/jobs-api";
import type { JobListState } from "./useJobList";

/** Every job on the server, newest first: kind, progress with time left and Cancel, created. */
export function JobTable({ state }: { readonly state: JobListState }) {
  const { jobs, trackedById, selectedId } = state;
  return (
    <section class="card" aria-labelledby="job-list-heading">
      <h2 id="job-list-heading">
        Jobs <span class="count">{state.total}</span>
      </h2>
      {state.error && <ProblemMessage error={state.error} testId="job-list-error" />}
      {!state.loaded && !state.error && <p class="muted">Reading the jobs…</p>}
      {state.loaded && jobs.length === 0 && (
        <p class="muted" data-testid="no-jobs">
          No jobs yet. Submit a Monte Carlo study or a refit on the left, or run a large design map
          from the Design space.
        </p>
      )}
      {jobs.length > 0 && (
        <div class="table-scroll">
          <table class="interval-table job-table" data-testid="job-table">
            <thead>
              <tr>
                <th scope="col">Job</th>
                <th scope="col" class="job-table-progress">
                  Progress
                </th>
                <th scope="col">Created (UTC)</th>
              </tr>
            </thead>
            <tbody>
              {jobs.map((job) => {
                const tracked = trackedById.get(job.id);
                const selected = job.id === selectedId;
                return (
                  <tr
                    key={job.id}
                    class={selected ? "job-row selected" : "job-row"}
                    data-testid="job-row"
                    data-job-id={job.id}
                    data-status={job.status}
                    aria-selected={selected}
                    onClick={() => state.select(job.id)}
                  >
                    <th scope="row">
                      <button
                        type="button"
                        class="job-select"
                        onClick={(event) => {
                          event.stopPropagation();
                          state.select(job.id);
                        }}
                      >
                        <span class="job-kind">{KIND_TITLES[job.kind]}</span>
                        <span class="job-label" data-testid="job-name" title={job.id}>
                          {job.name ?? tracked?.label ?? job.id.slice(0, 8)}
                        </span>
                      </button>
                      {tracked && (
                        <span
                          class="job-here"
                          data-testid="job-submitted-here"
                          title="Submitted from this browser"
                        >
                          this browser
                        </span>
                      )}
                    </th>
                    <td class="job-table-progress">
                      <JobProgressView
                        job={job}
                        timeLeft={state.timeLeft(job.id)}
                        onCancel={() => state.cancel(job.id)}
                        cancelling={state.cancelling.has(job.id)}
                        cancelError={state.cancelErrors.get(job.id) ?? null}
                        compact
                      />
                    </td>
                    <td class="nowrap">
                      {formatDate(job.created_at)}
                      {job.created_by && <span class="sub">{job.created_by}</span>}
                    </td>
                  </tr>
                );
              })}
            </tbody>
          </table>
        </div>
      )}
      {state.total > jobs.length && (
        <p class="table-note">
          The newest {jobs.length} of {state.total} jobs.
        </p>
      )}
    </section>
  );
}
