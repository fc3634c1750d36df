// The orientation routes (`/api/v1/orientation/...`), typed from the generated schema. Errors
// are the ApiError of the shared client, built from the server's problem+json answer, and a
// 401 signs the session out exactly as the shared client does.

import { tokens } from "../../api/auth";
import { API_PREFIX, type ApiError, networkError, problemFromResponse } from "../../api/client";
import type { paths } from "../../api/schema";

type Post<P extends keyof paths> = NonNullable<paths[P]["post"]>;
type Body<P extends keyof paths> =
  Post<P> extends { requestBody: { content: { "application/json": infer B } } } ? B : never;
type Answer<P extends keyof paths> =
  Post<P> extends { responses: { 200: { content: { "application/json": infer R } } } } ? R : never;

export type Preset = NonNullable<
  paths["/api/v1/orientation/preset"]["get"]
>["responses"][200]["content"]["application/json"];
export type ApplicabilityRequest = Body<"/api/v1/orientation/applicability">;
export type Applicability = Answer<"/api/v1/orientation/applicability">;
export type DecayLawRequest = Body<"/api/v1/orientation/decay-law">;
export type DecayLaw = Answer<"/api/v1/orientation/decay-law">;
export type SimulationRequest = Body<"/api/v1/orientation/simulate">;
export type Simulation = Answer<"/api/v1/orientation/simulate">;
export type Damper = SimulationRequest["damper"];
export type FlywheelDamper = Extract<Damper, { type: "flywheel" }>;
export type FluidDamper = Extract<Damper, { type: "fluid" }>;

type FetchLike = (input: string, init?: RequestInit) => Promise<Response>;

export interface OrientationApiOptions {
  readonly fetch?: FetchLike;
  readonly token?: () => string | null;
  readonly onUnauthorized?: (error: ApiError) => void;
}

/** The orientation routes, bound to a fetch implementation (the browser's, or a test double). */
export class OrientationApi {
  readonly #fetch: FetchLike;
  readonly #token: () => string | null;
  readonly #onUnauthorized: (error: ApiError) => void;

  constructor(options: OrientationApiOptions = {}) {
    this.#fetch = options.fetch ?? ((input, init) => fetch(input, init));
    this.#token = options.token ?? (() => null);
    this.#onUnauthorized = options.onUnauthorized ?? (() => undefined);
  }

  async #send(method: "GET" | "POST", path: string, body?: unknown, accept?: string) {
    const headers: Record<string, string> = {
      Accept: accept ?? "application/json, application/problem+json",
    };
    const token = this.#token();
    if (token !== null) headers["Authorization"] = `Bearer ${token}`;
    const init: RequestInit = { method, headers };
    if (body !== undefined) {
      headers["Content-Type"] = "application/json";
      init.body = JSON.stringify(body);
    }
    let response: Response;
    try {
      response = await this.#fetch(`${API_PREFIX}/orientation${path}`, init);
    } catch (cause) {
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

  async #json<T>(method: "GET" | "POST", path: string, body?: unknown): Promise<T> {
    // The body's shape is the schema's promise; the generated types carry it from here on.
    return (await (await this.#send(method, path, body)).json()) as T;
  }

  preset(): Promise<Preset> {
    return this.#json("GET", "/preset");
  }

  applicability(request: ApplicabilityRequest): Promise<Applicability> {
    return this.#json("POST", "/applicability?figures=true", request);
  }

  decayLaw(request: DecayLawRequest): Promise<DecayLaw> {
    return this.#json("POST", "/decay-law?figures=true", request);
  }

  simulate(request: SimulationRequest): Promise<Simulation> {
    return this.#json("POST", "/simulate?figures=true", request);
  }

  /** The self-contained HTML report of the result of `request`, as text (to save as a file). */
  async report(
    kind: "simulate" | "decay-law",
    request: SimulationRequest | DecayLawRequest,
  ): Promise<string> {
    const response = await this.#send(
      "POST",
      `/${kind}/report.html`,
      request,
      "text/html, application/problem+json",
    );
    return response.text();
  }
}

/** The routes as the dashboard calls them: same origin, the session's token. */
export const orientationApi = new OrientationApi({
  token: () => tokens.token,
  onUnauthorized: (error) => tokens.reject({ title: error.title, detail: error.detail }),
});
