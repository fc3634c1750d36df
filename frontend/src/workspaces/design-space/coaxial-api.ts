// Typed calls of the coaxial routes (/api/v1/coaxial/...). Requests and answers are the
// generated schema types; failures reject with the same ApiError as every other call, built
// from the server's problem+json answer, and a 401 signs the analyst out as elsewhere.

import { ApiClient, type ApiClientOptions, SESSION } from "../../api/client";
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
export type ApproximationErrorsRequest = Schemas["ApproximationErrorsRequest"];
export type ApproximationErrorsResult = Schemas["ApproximationErrorScanOut"];
export type ClosedFormErrors = Schemas["ClosedFormErrorsOut"];
export type Metric = DesignMapResult["metric"];
export type Region = RankedCandidate["region"];

/** What each region of the map means, as the ranking table shows it (the API's description of
 * `region` says the same, with the tolerance of "on the line"). */
export const REGION_TEXT: Readonly<
  Record<Region, { readonly short: string; readonly title: string }>
> = {
  D: { short: "D — decreases", title: "Above the line (4.10): condition (4.8) holds" },
  N: { short: "N — grows", title: "Below the line (4.10): condition (4.8) does not hold" },
  L: {
    short: "L — on the line",
    title:
      "On the line Δ_A = k·Δ_C (4.10), to within rounding (a relative 1e-9): τ̄ = 0, " +
      "neither D nor N",
  },
};
/** `params` of a design-map job: the synchronous body without curves, and its chunk size. */
export type DesignMapJobParams = Omit<DesignMapRequest, "curve_labels" | "curve_samples"> & {
  cells_per_chunk: number;
};

/** The coaxial operations, bound to a fetch implementation (the browser's, or a test double). */
export class CoaxialApi {
  readonly #client: ApiClient;

  constructor(options: ApiClientOptions = {}) {
    this.#client = new ApiClient(options);
  }

  /** The §4 example of the paper with its map ranges and illustrative candidates. */
  getPreset(signal?: AbortSignal): Promise<Preset> {
    return this.#client.request("GET", "/coaxial/preset", undefined, signal);
  }

  /** The Fig. 3 map with its server-built figure (`figures.map`). */
  computeDesignMap(body: DesignMapRequest, signal?: AbortSignal): Promise<DesignMapResult> {
    return this.#client.request("POST", "/coaxial/design-map?figures=true", body, signal);
  }

  /** θ(t) of the given points with the server-built figure (`figures.theta`). */
  computeCurves(body: CurvesRequest, signal?: AbortSignal): Promise<CurvesResult> {
    return this.#client.request("POST", "/coaxial/curves?figures=true", body, signal);
  }

  /** Each closed form's error against the full equations along |G| or μ, with its figure. */
  computeApproximationErrors(
    body: ApproximationErrorsRequest,
    signal?: AbortSignal,
  ): Promise<ApproximationErrorsResult> {
    return this.#client.request("POST", "/coaxial/approximation-errors?figures=true", body, signal);
  }

  /** The self-contained HTML report of an approximation-error scan, as text. */
  getApproximationErrorsReport(body: ApproximationErrorsRequest): Promise<string> {
    return this.#client.requestText("POST", "/coaxial/approximation-errors/report.html", body);
  }

  /** The self-contained HTML report of the map computed from `body`, as text. */
  getDesignMapReport(body: DesignMapRequest): Promise<string> {
    return this.#client.requestText("POST", "/coaxial/design-map/report.html", body);
  }
}

/** The client the workspace uses: same origin as the page, the session's token. */
export const coaxialApi = new CoaxialApi(SESSION);
