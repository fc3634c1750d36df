// Stored analyses (`/api/v1/analyses`): a result computed once and kept with its inputs, so
// that the dashboard's address can name it and a reload or a shared link shows it again.

import type { components } from "./schema";
import { type ApiClient, api } from "./client";

export type Analysis = components["schemas"]["AnalysisOut"];
export type AnalysisKind = Analysis["kind"];
export type AnalysisList = components["schemas"]["AnalysisList"];

/** The analyses routes, on a client (the dashboard's, or a test double's). */
export class AnalysesApi {
  readonly #client: ApiClient;

  constructor(client: ApiClient) {
    this.#client = client;
  }

  /** Computes `inputs` as the kind's synchronous route does, stores it, answers with figures. */
  create(kind: AnalysisKind, name: string, inputs: object): Promise<Analysis> {
    return this.#client.request("POST", "/analyses?figures=true", { kind, name, inputs });
  }

  /** A stored analysis with its figures (built again from its inputs). */
  get(id: string, signal?: AbortSignal): Promise<Analysis> {
    return this.#client.request(
      "GET",
      `/analyses/${encodeURIComponent(id)}?figures=true`,
      undefined,
      signal,
    );
  }
}

export const analysesApi = new AnalysesApi(api);
