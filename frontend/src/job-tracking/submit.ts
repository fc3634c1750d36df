// Submitting a job from a workspace: queue it, and remember it in this browser so that the page
// finds it again after a reload or a visit elsewhere.

import { type JobAccepted, type JobCreate, type JobsApi, jobsApi } from "./jobs-api";
import { type TrackedJobStore, trackedJobs } from "./tracked-jobs";

export interface SubmitOptions {
  /** The workspace submitting the job (its id in the registry). */
  readonly origin: string;
  /** What the analyst would call the job, shown in the job list. */
  readonly label?: string;
  readonly api?: JobsApi;
  readonly store?: TrackedJobStore;
  /** The clock of `submittedAt`; the browser's by default. */
  readonly now?: () => Date;
}

/** Queue `body` as a job and track its id; rejects with the server's ApiError (422 names the field). */
export async function submitTrackedJob(
  body: JobCreate,
  options: SubmitOptions,
): Promise<JobAccepted> {
  const api = options.api ?? jobsApi;
  const store = options.store ?? trackedJobs;
  // The name is stored with the job, so every browser and the reports show it; the label of
  // the submitting form is the name when the analyst gave none.
  const name = body.name ?? options.label;
  const accepted = await api.submit(name !== undefined ? { ...body, name } : body);
  store.track({
    id: accepted.id,
    kind: accepted.kind,
    origin: options.origin,
    submittedAt: (options.now ?? (() => new Date()))().toISOString(),
    ...(options.label !== undefined ? { label: options.label } : {}),
  });
  return accepted;
}
