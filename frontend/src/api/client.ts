// Typed access to the Spinlab HTTP API. Every call resolves to the body the schema promises or
// rejects with an ApiError built from the server's application/problem+json answer, so the
// views only ever handle one error type.

import { tokens } from "./auth";

export const API_PREFIX = "/api/v1";

/** Where an error points in the request, as named by the server. */
export interface ProblemLocation {
  readonly line: number | null;
  readonly column: string | null;
  readonly field: string | null;
}

/** A failed request: the problem+json members that the views show to the analyst. */
export class ApiError extends Error implements ProblemLocation {
  readonly status: number;
  readonly type: string;
  readonly title: string;
  readonly detail: string;
  readonly line: number | null;
  readonly column: string | null;
  readonly field: string | null;
  readonly limit: string | null;

  constructor(init: {
    status: number;
    title: string;
    detail: string;
    type?: string;
    line?: number | null;
    column?: string | null;
    field?: string | null;
    limit?: string | null;
  }) {
    super(init.detail ? `${init.title}: ${init.detail}` : init.title);
    this.name = "ApiError";
    this.status = init.status;
    this.type = init.type ?? "about:blank";
    this.title = init.title;
    this.detail = init.detail;
    this.line = init.line ?? null;
    this.column = init.column ?? null;
    this.field = init.field ?? null;
    this.limit = init.limit ?? null;
  }
}

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === "object" && value !== null && !Array.isArray(value);
}

function stringMember(body: Record<string, unknown>, key: string): string | null {
  const value = body[key];
  if (typeof value === "string" && value !== "") return value;
  if (typeof value === "number" && Number.isFinite(value)) return String(value);
  return null;
}

function lineMember(body: Record<string, unknown>): number | null {
  const value = body["line"];
  if (typeof value === "number" && Number.isInteger(value)) return value;
  if (typeof value === "string" && /^\d+$/.test(value)) return Number(value);
  return null;
}

function fallbackTitle(status: number, statusText: string): string {
  if (status === 413) return "File too large";
  if (status === 404) return "Not found";
  if (status >= 500) return "Server error";
  return statusText || `HTTP ${status}`;
}

/**
 * Builds the ApiError for a non-2xx answer from its status and body text. A problem+json body
 * gives title, detail and location; FastAPI's plain validation body (`{"detail": [...]}`) and
 * non-JSON bodies (a proxy's HTML page) still give a readable message.
 */
export function problemFromResponse(
  status: number,
  statusText: string,
  bodyText: string,
): ApiError {
  let body: unknown = null;
  try {
    body = bodyText ? JSON.parse(bodyText) : null;
  } catch {
    body = null;
  }
  const title = fallbackTitle(status, statusText);
  if (!isRecord(body)) {
    const detail =
      status === 413
        ? "The upload is larger than the server accepts."
        : `The server answered ${status}${statusText ? ` ${statusText}` : ""}.`;
    return new ApiError({ status, title, detail });
  }
  const rawDetail = body["detail"];
  if (Array.isArray(rawDetail)) {
    const first: unknown = rawDetail[0];
    const message = isRecord(first) && typeof first["msg"] === "string" ? first["msg"] : "";
    const loc = isRecord(first) && Array.isArray(first["loc"]) ? first["loc"] : [];
    const field = loc.filter((part) => part !== "body").join(".") || null;
    return new ApiError({
      status,
      title: "Invalid request",
      detail: field ? `${field}: ${message}` : message,
      field,
    });
  }
  return new ApiError({
    status: typeof body["status"] === "number" ? body["status"] : status,
    type: stringMember(body, "type") ?? "about:blank",
    title: stringMember(body, "title") ?? title,
    detail: stringMember(body, "detail") ?? "",
    line: lineMember(body),
    column: stringMember(body, "column"),
    field: stringMember(body, "field"),
    limit: stringMember(body, "limit"),
  });
}

/** The error for a request that never got an answer (server down, connection reset). */
export function networkError(cause: unknown): ApiError {
  const reason = cause instanceof Error ? cause.message : String(cause);
  return new ApiError({
    status: 0,
    title: "Server unreachable",
    detail: `The request did not reach the Spinlab server (${reason}).`,
  });
}

type FetchLike = (input: string, init?: RequestInit) => Promise<Response>;

export interface ApiClientOptions {
  /** The fetch to use; the browser's by default. */
  readonly fetch?: FetchLike;
  /** Prefix of every URL; empty for the page's own origin. */
  readonly baseUrl?: string;
  /** The bearer token to send, read at each request. */
  readonly token?: () => string | null;
  /** Called with the error of every 401 answer, before the call rejects with it. */
  readonly onUnauthorized?: (error: ApiError) => void;
}

export type HttpMethod = "GET" | "POST" | "DELETE";

interface RequestSpec {
  readonly method: HttpMethod;
  readonly path: string;
  readonly json?: unknown;
  readonly form?: FormData;
  readonly signal?: AbortSignal | undefined;
  readonly accept?: string;
}

/** The API's operations, bound to a fetch implementation (the browser's, or a test double). */
export class ApiClient {
  readonly #fetch: FetchLike;
  readonly #base: string;
  readonly #token: () => string | null;
  readonly #onUnauthorized: (error: ApiError) => void;

  constructor(options: ApiClientOptions = {}) {
    this.#fetch = options.fetch ?? ((input, init) => fetch(input, init));
    this.#base = options.baseUrl ?? "";
    this.#token = options.token ?? (() => null);
    this.#onUnauthorized = options.onUnauthorized ?? (() => undefined);
  }

  async #send(spec: RequestSpec): Promise<Response> {
    const headers: Record<string, string> = {
      Accept: spec.accept ?? "application/json, application/problem+json",
    };
    const token = this.#token();
    if (token !== null) headers["Authorization"] = `Bearer ${token}`;
    let body: BodyInit | undefined;
    if (spec.form !== undefined) {
      body = spec.form;
    } else if (spec.json !== undefined) {
      headers["Content-Type"] = "application/json";
      body = JSON.stringify(spec.json);
    }
    const init: RequestInit = { method: spec.method, headers };
    if (body !== undefined) init.body = body;
    if (spec.signal !== undefined) init.signal = spec.signal;
    let response: Response;
    try {
      response = await this.#fetch(`${this.#base}${API_PREFIX}${spec.path}`, init);
    } catch (cause) {
      if (cause instanceof DOMException && cause.name === "AbortError") throw cause;
      throw networkError(cause);
    }
    if (!response.ok) {
      const error = problemFromResponse(
        response.status,
        response.statusText,
        await response.text(),
      );
      if (error.status === 401) this.#onUnauthorized(error);
      throw error;
    }
    return response;
  }

  async #json<T>(spec: RequestSpec): Promise<T> {
    const response = await this.#send(spec);
    // The body's shape is the schema's promise; the generated types carry it from here on.
    return (await response.json()) as T;
  }

  /**
   * Any route of the API: `body` (when given) sent as JSON, the JSON answer typed as `T` (the
   * schema's promise); a failure rejects with the ApiError of its problem+json answer.
   */
  request<T>(method: HttpMethod, path: string, body?: unknown, signal?: AbortSignal): Promise<T> {
    return this.#json({ method, path, json: body, signal });
  }

  /** Any route that answers HTML (a self-contained report), as text to save as a file. */
  async requestText(
    method: HttpMethod,
    path: string,
    body?: unknown,
    signal?: AbortSignal,
  ): Promise<string> {
    const response = await this.#send({
      method,
      path,
      json: body,
      signal,
      accept: "text/html, application/problem+json",
    });
    return response.text();
  }

  /** Any route that takes a multipart form (a file upload), the JSON answer typed as `T`. */
  requestForm<T>(method: HttpMethod, path: string, form: FormData): Promise<T> {
    return this.#json({ method, path, form });
  }

  /** Any route that answers without a body (a delete's 204). */
  async requestNoContent(method: HttpMethod, path: string): Promise<void> {
    await this.#send({ method, path });
  }
}

/**
 * How the dashboard's clients call the API: same origin as the page, the session's token, and
 * a 401 signs the session out with the server's reason. Every workspace's API binds to these.
 */
export const SESSION: Pick<ApiClientOptions, "token" | "onUnauthorized"> = {
  token: () => tokens.token,
  onUnauthorized: (error) => tokens.reject({ title: error.title, detail: error.detail }),
};

/** The client the dashboard uses for the routes no workspace owns. */
export const api = new ApiClient(SESSION);
