// Job bodies shaped as GET /api/v1/jobs/{id} answers them, for the unit tests of the job views.

import type { Job } from "../../src/job-tracking/jobs-api";

export function job(overrides: Partial<Job> = {}): Job {
  return {
    id: "6f1c2d3e4a5b46c7",
    kind: "monte-carlo",
    name: null,
    status: "running",
    progress: { done: 0, total: 64 },
    eta_s: null,
    error: null,
    result: null,
    params: { model: "coaxial", n_samples: 1000 },
    cancel_requested: false,
    attempts: 1,
    created_by: "analyst",
    created_at: "2026-05-01T12:00:00Z",
    started_at: "2026-05-01T12:00:01Z",
    finished_at: null,
    ...overrides,
  };
}

/** `job()` with `done` of `total` chunks finished. */
export function at(done: number, total = 64, overrides: Partial<Job> = {}): Job {
  return job({ progress: { done, total }, ...overrides });
}
