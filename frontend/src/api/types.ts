// Names for the API's request and response bodies, derived from the generated schema by path
// and status code, so they follow the public routes rather than the backend's class names.

import type { paths } from "./schema";

type Method = "get" | "post" | "delete";

type Operation<P extends keyof paths, M extends Method> = NonNullable<paths[P][M]>;

type JsonContent<R> = R extends { content: { "application/json": infer Body } } ? Body : never;

type ResponseBody<
  P extends keyof paths,
  M extends Method,
  S extends keyof Operation<P, M>["responses"],
> = JsonContent<Operation<P, M>["responses"][S]>;

type RequestBody<P extends keyof paths, M extends Method> =
  Operation<P, M> extends { requestBody?: infer B } ? JsonContent<NonNullable<B>> : never;

export type Dataset = ResponseBody<"/api/v1/datasets", "post", 201>;
export type DatasetList = ResponseBody<"/api/v1/datasets", "get", 200>;
export type DatasetSummary = DatasetList["items"][number];
export type DatasetDetail = ResponseBody<"/api/v1/datasets/{dataset_id}", "get", 200>;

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

/** Optional form fields of an upload, besides the file itself. */
export interface UploadOptions {
  readonly name?: string;
  readonly spinupThresholdDegS?: number;
  readonly maxGapDays?: number;
}
