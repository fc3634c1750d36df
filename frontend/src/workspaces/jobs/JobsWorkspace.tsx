import { isActive } from "../../job-tracking/jobs-api";
import { JobDetail } from "./JobDetail";
import { JobTable } from "./JobTable";
import { SubmitPanel } from "./SubmitPanel";
import { useJobList } from "./useJobList";
import "./jobs-workspace.css";

/** The Jobs workspace: long computations submitted, followed, cancelled and read back. */
export default function JobsWorkspace() {
  const state = useJobList();
  const selected = state.jobs.find((job) => job.id === state.selectedId) ?? null;
  const runningHere = state.jobs.filter(
    (job) => isActive(job.status) && state.trackedById.has(job.id),
  ).length;
  return (
    <div class="workspace jobs" data-testid="jobs-workspace">
      <aside class="sidebar">
        <SubmitPanel submit={state.submit} />
      </aside>
      <div class="workspace-main" aria-live="polite">
        {runningHere > 0 && (
          <p class="jobs-banner" data-testid="jobs-running-here">
            {runningHere === 1
              ? "1 job submitted from this browser is still running: it keeps running on the server when this page is closed."
              : `${runningHere} jobs submitted from this browser are still running: they keep running on the server when this page is closed.`}
          </p>
        )}
        {state.selectedId !== null && state.loaded && (
          <JobDetail
            key={state.selectedId}
            jobId={state.selectedId}
            listed={selected}
            state={state}
          />
        )}
        <JobTable state={state} />
      </div>
    </div>
  );
}
