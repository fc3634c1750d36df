// The routes the Spin decay workspace calls: the datasets (shared, see api/datasets-api.ts),
// the fits of a dataset with their figures and reports, the comparison of fits and the
// re-spin plan. Errors are the shared client's ApiError, built from the problem+json answer.

import { SESSION } from "../../api/client";
import { DatasetsApi } from "../../api/datasets-api";
import type { RequestBody, ResponseBody } from "../../api/types";
import type { FitComparison } from "./compare";
import type { RespinPlan, RespinRequest } from "./respin-plan";

export type Fit = ResponseBody<"/api/v1/datasets/{dataset_id}/fits", "post", 201>;
export type FitList = ResponseBody<"/api/v1/datasets/{dataset_id}/fits", "get", 200>;
export type FitOptions = NonNullable<RequestBody<"/api/v1/datasets/{dataset_id}/fits", "post">>;
export type IntervalFit = Fit["intervals"][number];
export type FitSummary = Fit["summary"];
export type ApplicabilityDomain = Fit["domain"];

export type FigureSet = ResponseBody<
  "/api/v1/datasets/{dataset_id}/fits/{fit_id}/figures",
  "get",
  200
>;

function fitsPath(datasetId: string): string {
  return `/datasets/${encodeURIComponent(datasetId)}/fits`;
}

function fitPath(datasetId: string, fitId: string): string {
  return `${fitsPath(datasetId)}/${encodeURIComponent(fitId)}`;
}

/** The dataset routes and the fit routes, bound to a fetch implementation. */
export class SpinDecayApi extends DatasetsApi {
  createFit(datasetId: string, options: FitOptions): Promise<Fit> {
    return this.client.request("POST", fitsPath(datasetId), options);
  }

  listFits(datasetId: string, signal?: AbortSignal): Promise<FitList> {
    return this.client.request("GET", fitsPath(datasetId), undefined, signal);
  }

  /**
   * The self-contained HTML report of a stored fit, as text (to save as a file); `query`
   * (a URL query without its `?`) adds sections, such as the re-spin plan.
   */
  getFitReport(datasetId: string, fitId: string, query?: string): Promise<string> {
    const suffix = query === undefined ? "" : `?${query}`;
    return this.client.requestText("GET", `${fitPath(datasetId, fitId)}/report.html${suffix}`);
  }

  getFitFigures(datasetId: string, fitId: string, signal?: AbortSignal): Promise<FigureSet> {
    return this.client.request("GET", `${fitPath(datasetId, fitId)}/figures`, undefined, signal);
  }

  /** Two or more stored fits side by side, with the comparison figures. */
  compareFits(fitIds: readonly string[]): Promise<FitComparison> {
    return this.client.request("POST", "/fits/compare?figures=true", { fit_ids: fitIds });
  }

  /** When a fitted decay falls below the threshold, with the forecast figure. */
  planRespin(request: RespinRequest): Promise<RespinPlan> {
    return this.client.request("POST", "/planning/respin?figures=true", request);
  }
}

/** The workspace's routes as the dashboard calls them: same origin, the session's token. */
export const spinDecayApi = new SpinDecayApi(SESSION);
