// What the Jobs workspace shows of a succeeded job: the headline numbers of each kind's result.
// The result arrives as untyped JSON (its shape is the kind's, not part of the OpenAPI schema),
// so every member is read through a guard: a missing or malformed member shows as missing
// rather than breaking the view.

import type { JobKindName, JobResult } from "../../job-tracking/jobs-api";

type Json = Readonly<Record<string, unknown>>;

function record(value: unknown): Json | null {
  return typeof value === "object" && value !== null && !Array.isArray(value)
    ? (value as Json)
    : null;
}

function num(value: unknown): number | null {
  return typeof value === "number" && Number.isFinite(value) ? value : null;
}

function int(value: unknown): number {
  return typeof value === "number" && Number.isInteger(value) ? value : 0;
}

function text(value: unknown): string | null {
  return typeof value === "string" ? value : null;
}

function list(value: unknown): readonly unknown[] {
  return Array.isArray(value) ? value : [];
}

export interface Percentile {
  readonly p: number;
  readonly value: number | null;
}

export interface MonteCarloSummary {
  readonly kind: "monte-carlo";
  readonly model: string;
  /** "tau" (satellite) or the coaxial nutation metric. */
  readonly quantity: string;
  readonly unit: string;
  readonly seed: number | null;
  readonly nSamples: number;
  readonly nValid: number;
  readonly nInvalid: number;
  readonly mean: number | null;
  readonly std: number | null;
  readonly min: number | null;
  readonly max: number | null;
  readonly percentiles: readonly Percentile[];
  /** The first invalid samples with the reason (the count above is complete). */
  readonly invalid: readonly { readonly sample: number; readonly reason: string }[];
}

export interface MapCandidate {
  readonly rank: number;
  readonly label: string;
  readonly deltaA: number | null;
  readonly deltaC: number | null;
  readonly region: string;
  readonly metricFull: number | null;
  readonly metricAveraged: number | null;
}

export interface DesignMapSummary {
  readonly kind: "design-map";
  readonly metric: string;
  readonly unit: string;
  readonly nA: number;
  readonly nC: number;
  readonly deltaARange: readonly [number | null, number | null];
  readonly deltaCRange: readonly [number | null, number | null];
  /** Slope A/C₁ of the line (4.10). */
  readonly k: number | null;
  /** Smallest and largest metric of the full equations over the cells that succeeded. */
  readonly metricRange: readonly [number | null, number | null];
  readonly nFailedCells: number;
  readonly success: boolean;
  readonly message: string;
  readonly constantInertiaFull: number | null;
  readonly constantInertiaAveraged: number | null;
  readonly candidates: readonly MapCandidate[];
}

export interface RefitItem {
  readonly datasetId: string;
  /** The dataset's name when the job ran (null in results stored before names were kept). */
  readonly datasetName: string | null;
  readonly fitId: string | null;
  readonly error: string | null;
  readonly nIntervals: number | null;
  readonly tauWeightedDays: number | null;
  readonly tauWeightedStderrDays: number | null;
  readonly tauMeanDays: number | null;
}

export interface RefitSummary {
  readonly kind: "refit";
  readonly nDatasets: number;
  readonly nFitted: number;
  readonly nRejected: number;
  readonly items: readonly RefitItem[];
}

export interface SatelliteSummary {
  readonly kind: "satellite-simulation";
  readonly segments: number;
  readonly durationDays: number | null;
  readonly samples: number;
  /** τ fitted by (4.2) to ω₁(t) of the full equations, and to the averaged law. */
  readonly tauFitDays: number | null;
  readonly tauFitAveragedDays: number | null;
  /** Largest drift of h + E_d over the run, relative. */
  readonly invariantDrift: number | null;
  readonly finalOmega1DegS: number | null;
  readonly nfev: number;
  readonly success: boolean;
  readonly message: string;
  readonly warnings: readonly string[];
}

/** A watch-refit job (queued by an append): the refit of one dataset's current interval. */
export interface WatchRefitSummary {
  readonly kind: "watch-refit";
  readonly datasetId: string;
  readonly revision: number;
  readonly nPoints: number;
  readonly tauDays: number | null;
  readonly respinDueAfterLastDays: number | null;
  /** Whether the forecast was stored; `reason` says why not. */
  readonly stored: boolean;
  readonly reason: string | null;
  readonly warnings: readonly string[];
}

export type ResultSummary =
  MonteCarloSummary | DesignMapSummary | RefitSummary | SatelliteSummary | WatchRefitSummary;

function range(values: unknown): readonly [number | null, number | null] {
  const items = list(values);
  return [num(items[0]), num(items.at(-1))];
}

/** Smallest and largest finite value of a nested list (null cells are failed cells). */
export function extent(rows: unknown): readonly [number | null, number | null] {
  let lo = Infinity;
  let hi = -Infinity;
  for (const row of list(rows)) {
    for (const value of list(row)) {
      if (typeof value === "number" && Number.isFinite(value)) {
        if (value < lo) lo = value;
        if (value > hi) hi = value;
      }
    }
  }
  return lo <= hi ? [lo, hi] : [null, null];
}

function monteCarlo(result: Json): MonteCarloSummary {
  const percentiles = Object.entries(record(result["percentiles"]) ?? {})
    .map(([p, value]) => ({ p: Number(p), value: num(value) }))
    .filter((entry) => Number.isFinite(entry.p))
    .sort((a, b) => a.p - b.p);
  const invalid = list(result["invalid"]).flatMap((entry) => {
    const item = record(entry);
    const reason = item ? text(item["reason"]) : null;
    return item && reason !== null ? [{ sample: int(item["sample"]), reason }] : [];
  });
  return {
    kind: "monte-carlo",
    model: text(result["model"]) ?? "",
    quantity: text(result["quantity"]) ?? "",
    unit: text(result["unit"]) ?? "",
    seed: num(result["seed"]),
    nSamples: int(result["n_samples"]),
    nValid: int(result["n_valid"]),
    nInvalid: int(result["n_invalid"]),
    mean: num(result["mean"]),
    std: num(result["std"]),
    min: num(result["min"]),
    max: num(result["max"]),
    percentiles,
    invalid,
  };
}

/** A design-map job's result has the shape of the synchronous `POST /coaxial/design-map`. */
function designMap(result: Json): DesignMapSummary {
  const grid = record(result["grid"]) ?? {};
  const reference = record(result["constant_inertia"]) ?? {};
  const candidates = list(result["candidates"]).flatMap((entry) => {
    const c = record(entry);
    if (c === null) return [];
    return [
      {
        rank: int(c["rank"]),
        label: text(c["label"]) ?? "",
        deltaA: num(c["delta_a"]),
        deltaC: num(c["delta_c"]),
        region: text(c["region"]) ?? "",
        metricFull: num(c["metric_full"]),
        metricAveraged: num(c["metric_averaged"]),
      },
    ];
  });
  return {
    kind: "design-map",
    metric: text(result["metric"]) ?? "",
    unit: text(result["metric_unit"]) ?? "",
    nA: list(grid["delta_a"]).length,
    nC: list(grid["delta_c"]).length,
    deltaARange: range(grid["delta_a"]),
    deltaCRange: range(grid["delta_c"]),
    k: num(result["k"]),
    metricRange: extent(grid["metric_full"]),
    nFailedCells: int(result["n_failed_cells"]),
    success: result["success"] === true,
    message: text(result["message"]) ?? "",
    constantInertiaFull: num(reference["metric_full"]),
    constantInertiaAveraged: num(reference["metric_averaged"]),
    candidates: [...candidates].sort((a, b) => a.rank - b.rank),
  };
}

function refit(result: Json): RefitSummary {
  const items = list(result["items"]).flatMap((entry) => {
    const item = record(entry);
    if (item === null) return [];
    return [
      {
        datasetId: text(item["dataset_id"]) ?? "",
        datasetName: text(item["dataset_name"]),
        fitId: text(item["fit_id"]),
        error: text(item["error"]),
        nIntervals: num(item["n_intervals"]),
        tauWeightedDays: num(item["tau_weighted_days"]),
        tauWeightedStderrDays: num(item["tau_weighted_stderr_days"]),
        tauMeanDays: num(item["tau_mean_days"]),
      },
    ];
  });
  return {
    kind: "refit",
    nDatasets: int(result["n_datasets"]),
    nFitted: int(result["n_fitted"]),
    nRejected: int(result["n_rejected"]),
    items,
  };
}

function watchRefit(result: Json): WatchRefitSummary {
  return {
    kind: "watch-refit",
    datasetId: text(result["dataset_id"]) ?? "",
    revision: int(result["revision"]),
    nPoints: int(result["n_points"]),
    tauDays: num(result["tau_days"]),
    respinDueAfterLastDays: num(result["respin_due_after_last_days"]),
    stored: result["stored"] === true,
    reason: text(result["reason"]),
    warnings: list(result["warnings"]).flatMap((w) => (typeof w === "string" ? [w] : [])),
  };
}

/** A satellite-simulation job's result has the shape of `POST /orientation/simulate`. */
function satellite(result: Json): SatelliteSummary {
  const t = list(result["t_days"]);
  return {
    kind: "satellite-simulation",
    segments: int(result["segments"]),
    durationDays: num(t.at(-1)),
    samples: t.length,
    tauFitDays: num(result["fitted_tau_days"]),
    tauFitAveragedDays: num(result["fitted_tau_averaged_days"]),
    invariantDrift: num(result["invariant_drift"]),
    finalOmega1DegS: num(list(result["omega1_deg_s"]).at(-1)),
    nfev: int(result["nfev"]),
    success: result["success"] !== false,
    message: text(result["message"]) ?? "",
    warnings: list(result["warnings"]).flatMap((w) => (typeof w === "string" ? [w] : [])),
  };
}

/** The summary of a succeeded job's result, by its kind. */
export function summarizeResult(kind: JobKindName, result: JobResult): ResultSummary {
  switch (kind) {
    case "monte-carlo":
      return monteCarlo(result);
    case "design-map":
      return designMap(result);
    case "refit":
      return refit(result);
    case "satellite-simulation":
      return satellite(result);
    case "watch-refit":
      return watchRefit(result);
  }
}
