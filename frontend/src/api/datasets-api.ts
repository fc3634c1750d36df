// The dataset routes (`/api/v1/datasets`): the measurement logs that several workspaces read
// (spin decay fits them, the Jobs workspace refits them, orientation stores a simulated series
// as one), and that the sign-in form reads once to check a token.

import { ApiClient, type ApiClientOptions, SESSION } from "./client";
import type { ResponseBody } from "./types";

export type Dataset = ResponseBody<"/api/v1/datasets", "post", 201>;
export type DatasetList = ResponseBody<"/api/v1/datasets", "get", 200>;
export type DatasetSummary = DatasetList["items"][number];

/** Optional form fields of an upload, besides the file itself. */
export interface UploadOptions {
  readonly name?: string;
  readonly spinupThresholdDegS?: number;
  readonly maxGapDays?: number;
}

function segment(id: string): string {
  return encodeURIComponent(id);
}

/** The dataset routes, bound to a fetch implementation (the browser's, or a test double). */
export class DatasetsApi {
  // Protected, not private: the spin-decay workspace's API adds the fit routes on the same
  // client (see workspaces/spin-decay/spin-decay-api.ts).
  protected readonly client: ApiClient;

  constructor(options: ApiClientOptions = {}) {
    this.client = new ApiClient(options);
  }

  listDatasets(signal?: AbortSignal): Promise<DatasetList> {
    return this.client.request("GET", "/datasets", undefined, signal);
  }

  uploadDataset(file: Blob, fileName: string, options: UploadOptions = {}): Promise<Dataset> {
    const form = new FormData();
    form.append("file", file, fileName);
    if (options.name) form.append("name", options.name);
    if (options.spinupThresholdDegS !== undefined) {
      form.append("spinup_threshold_deg_s", String(options.spinupThresholdDegS));
    }
    if (options.maxGapDays !== undefined) form.append("max_gap_days", String(options.maxGapDays));
    return this.client.requestForm("POST", "/datasets", form);
  }

  createExampleDataset(): Promise<Dataset> {
    return this.client.request("POST", "/datasets/examples/salyut7");
  }

  deleteDataset(id: string): Promise<void> {
    return this.client.requestNoContent("DELETE", `/datasets/${segment(id)}`);
  }
}

/** The dataset routes as the dashboard calls them: same origin, the session's token. */
export const datasetsApi = new DatasetsApi(SESSION);
