// Typed calls of the coaxial routes (/api/v1/coaxial/...). Requests and answers are the
// generated schema types; failures reject with the same ApiError as every other call, built
// from the server's problem+json answer, and a 401 signs the analyst out as elsewhere.

import { tokens } from "../../api/auth";
import {
  API_PREFIX,
  type ApiClientOptions,
  networkError,
  problemFromResponse,
} from "../../api/client";
import type { components } from "../../api/schema";

type Schemas = components["schemas"];

export type CoaxialInputs = Schemas["CoaxialInputs"];
export type Candidate = Schemas["CandidateIn"];
export type CurvePoint = Schemas["CurvePointIn"];
export type DesignMapRequest = Schemas["DesignMapRequest"];
export type DesignMapResult = Schemas["DesignMapOut"];
export type RankedCandidate = Schemas["RankedCandidateOut"];
export type CurvesRequest = Schemas["CurvesRequest"];
export type CurvesResult = Schemas["CurvesOut"];
export type CurveResult = Schemas["CurveOut"];
export type Preset = Schemas["PresetOut"];
export type Metric = DesignMapResult["metric"];
/** `params` of a design-map job: the synchronous body without curves, and its chunk size. */
export type DesignMapJobParams = Omit<DesignMapRequest, "curve_labels" | "curve_samples"> & {
  cells_per_chunk: number;
};

type FetchLike = NonNullable<ApiClientOptions["fetch"]>;

interface Call {
  readonly method: "GET" | "POST";
  readonly path: string;
  readonly json?: unknown;
  readonly accept?: string;
  readonly signal?: AbortSignal | undefined;
}

/** The coaxial operations, bound to a fetch implementation (the browser's, or a test double). */
export class CoaxialApi {
  readonly #fetch: FetchLike;
  readonly #base: string;
  readonly #token: () => string | null;
  readonly #onUnauthorized: NonNullable<ApiClientOptions["onUnauthorized"]>;

  constructor(options: ApiClientOptions = {}) {
    this.#fetch = options.fetch ?? ((input, init) => fetch(input, init));
    this.#base = options.baseUrl ?? "";
    this.#token = options.token ?? (() => null);
    this.#onUnauthorized = options.onUnauthorized ?? (() => undefined);
  }

  async #send(call: Call): Promise<Response> {
    const headers: Record<string, string> = {
      Accept: call.accept ?? "application/json, application/problem+json",
    };
    const token = this.#token();
    if (token !== null) headers["Authorization"] = `Bearer ${token}`;
    const init: RequestInit = { method: call.method, headers };
    if (call.json !== undefined) {
      headers["Content-Type"] = "application/json";
      init.body = JSON.stringify(call.json);
    }
    if (call.signal !== undefined) init.signal = call.signal;
    let response: Response;
    try {
      response = await this.#fetch(`${this.#base}${API_PREFIX}${call.path}`, init);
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

  async #json<T>(call: Call): Promise<T> {
    // The body's shape is the schema's promise; the generated types carry it from here on.
    return (await (await this.#send(call)).json()) as T;
  }

  /** The §4 example of the paper with its map ranges and illustrative candidates. */
  getPreset(signal?: AbortSignal): Promise<Preset> {
    return this.#json({ method: "GET", path: "/coaxial/preset", signal });
  }

  /** The Fig. 3 map with its server-built figure (`figures.map`). */
  computeDesignMap(body: DesignMapRequest, signal?: AbortSignal): Promise<DesignMapResult> {
    return this.#json({
      method: "POST",
      path: "/coaxial/design-map?figures=true",
      json: body,
      signal,
    });
  }

  /** θ(t) of the given points with the server-built figure (`figures.theta`). */
  computeCurves(body: CurvesRequest, signal?: AbortSignal): Promise<CurvesResult> {
    return this.#json({ method: "POST", path: "/coaxial/curves?figures=true", json: body, signal });
  }

  /** The self-contained HTML report of the map computed from `body`, as text. */
  async getDesignMapReport(body: DesignMapRequest): Promise<string> {
    const response = await this.#send({
      method: "POST",
      path: "/coaxial/design-map/report.html",
      json: body,
      accept: "text/html, application/problem+json",
    });
    return response.text();
  }
}

/** The client the workspace uses: same origin as the page, the session's token. */
export const coaxialApi = new CoaxialApi({
  token: () => tokens.token,
  onUnauthorized: (error) => tokens.reject({ title: error.title, detail: error.detail }),
});
