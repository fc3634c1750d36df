// Typed calls of the job routes (/api/v1/jobs...). Requests and answers are the generated
// schema types; failures reject with the same ApiError as every other call, built from the
// server's problem+json answer, and a 401 signs the analyst out as elsewhere.

import { ApiClient, type ApiClientOptions, type HttpMethod, SESSION } from "../api/client";
import type { components } from "../api/schema";

type Schemas = components["schemas"];

export type Job = Schemas["JobOut"];
export type JobAccepted = Schemas["JobAccepted"];
export type JobCreate = Schemas["JobCreate"];
export type JobList = Schemas["JobList"];
export type JobStatus = Job["status"];
/** `GET /jobs/{id}/figures`: plotly figure JSON by name. */
export type JobFigures = Schemas["FigureSet"];
export type JobKindName = Job["kind"];
/** The result of a succeeded job: its shape is the kind's (see `GET /api/v1/jobs/kinds`). */
export type JobResult = NonNullable<Job["result"]>;

/** Statuses from which a job still moves; the others are final. */
const ACTIVE: ReadonlySet<JobStatus> = new Set<JobStatus>(["queued", "running"]);

export function isActive(status: JobStatus): boolean {
  return ACTIVE.has(status);
}

export const KIND_TITLES: Readonly<Record<JobKindName, string>> = {
  "design-map": "Design map",
  "satellite-simulation": "Satellite simulation",
  "monte-carlo": "Monte Carlo",
  refit: "Refit",
  "watch-refit": "Watch refit",
};

export interface JobListQuery {
  readonly status?: JobStatus;
  readonly kind?: JobKindName;
  readonly limit?: number;
  readonly offset?: number;
}

interface Call {
  readonly method: HttpMethod;
  readonly path: string;
  readonly json?: unknown;
  readonly signal?: AbortSignal | undefined;
}

function segment(id: string): string {
  return encodeURIComponent(id);
}

function queryString(query: JobListQuery): string {
  const params = new URLSearchParams();
  for (const [key, value] of Object.entries(query)) {
    if (value !== undefined) params.set(key, String(value));
  }
  const text = params.toString();
  return text === "" ? "" : `?${text}`;
}

/** The job operations, bound to a fetch implementation (the browser's, or a test double). */
export class JobsApi {
  readonly #client: ApiClient;

  constructor(options: ApiClientOptions = {}) {
    this.#client = new ApiClient(options);
  }

  #json<T>(call: Call): Promise<T> {
    return this.#client.request<T>(call.method, call.path, call.json, call.signal);
  }

  /** Queue a job; the answer (202) carries its id to poll. */
  submit(body: JobCreate): Promise<JobAccepted> {
    return this.#json({ method: "POST", path: "/jobs", json: body });
  }

  /**
   * A job's status and progress; with `result: true` also the result of a succeeded job
   * (possibly megabytes: poll without it).
   */
  get(id: string, options: { readonly result: boolean }, signal?: AbortSignal): Promise<Job> {
    return this.#json({
      method: "GET",
      path: `/jobs/${segment(id)}?result=${options.result ? "true" : "false"}`,
      signal,
    });
  }

  /** Jobs, newest first, without their results. */
  list(query: JobListQuery = {}, signal?: AbortSignal): Promise<JobList> {
    return this.#json({ method: "GET", path: `/jobs${queryString(query)}`, signal });
  }

  /** Cancel a queued job at once, or ask the runner to stop a running one (409 when final). */
  cancel(id: string): Promise<Job> {
    return this.#json({ method: "DELETE", path: `/jobs/${segment(id)}` });
  }

  /**
   * The server-built plotly figures of a succeeded job's result, by name (a design map's is
   * `map`, as in the synchronous answer); 409 while the job is not succeeded.
   */
  figures(id: string, signal?: AbortSignal): Promise<JobFigures> {
    return this.#json({ method: "GET", path: `/jobs/${segment(id)}/figures`, signal });
  }

  /** The self-contained HTML report of a succeeded job, as text (409 while it is not). */
  report(id: string): Promise<string> {
    return this.#client.requestText("GET", `/jobs/${segment(id)}/report.html`);
  }

  /** Queue a new job with the kind and parameters of a finished one. */
  resubmit(id: string): Promise<JobAccepted> {
    return this.#json({ method: "POST", path: `/jobs/${segment(id)}/resubmit` });
  }
}

/** The job routes as the dashboard calls them: same origin, the session's token. */
export const jobsApi = new JobsApi(SESSION);
