// What the Jobs workspace shows of a succeeded job: the headline numbers of each kind's result.
// The result is typed by the OpenAPI document, one schema per kind told apart by `kind`
// (`spinlab.schemas.job_results`). Results stored by earlier versions may lack a field added
// since: such a field reads as missing (null), never as a broken view.

import type { JobResult } from "../../job-tracking/jobs-api";

type ResultOf<K extends JobResult["kind"]> = Extract<JobResult, { readonly kind: K }>;

/** A number the result may lack (an older result) or hold as null (not estimable). */
function num(value: number | null | undefined): number | null {
  return typeof value === "number" && Number.isFinite(value) ? value : null;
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

/** The first and last of a grid axis. */
function ends(values: readonly number[]): readonly [number | null, number | null] {
  return [num(values[0]), num(values.at(-1))];
}

/** Smallest and largest finite value of a nested list (null cells are failed cells). */
export function extent(
  rows: readonly (readonly (number | null)[])[],
): readonly [number | null, number | null] {
  let lo = Infinity;
  let hi = -Infinity;
  for (const row of rows) {
    for (const value of row) {
      if (value !== null && Number.isFinite(value)) {
        if (value < lo) lo = value;
        if (value > hi) hi = value;
      }
    }
  }
  return lo <= hi ? [lo, hi] : [null, null];
}

function monteCarlo(result: ResultOf<"monte-carlo">): MonteCarloSummary {
  const percentiles = Object.entries(result.percentiles)
    .map(([p, value]) => ({ p: Number(p), value: num(value) }))
    .filter((entry) => Number.isFinite(entry.p))
    .sort((a, b) => a.p - b.p);
  return {
    kind: "monte-carlo",
    model: result.model,
    quantity: result.quantity,
    unit: result.unit,
    seed: num(result.seed),
    nSamples: result.n_samples,
    nValid: result.n_valid,
    nInvalid: result.n_invalid,
    mean: num(result.mean),
    std: num(result.std),
    min: num(result.min),
    max: num(result.max),
    percentiles,
    invalid: result.invalid,
  };
}

/** A design-map job's result has the shape of the synchronous `POST /coaxial/design-map`. */
function designMap(result: ResultOf<"design-map">): DesignMapSummary {
  const { grid, constant_inertia: reference } = result;
  const candidates = result.candidates.map((c) => ({
    rank: c.rank,
    label: c.label,
    deltaA: num(c.delta_a),
    deltaC: num(c.delta_c),
    region: c.region,
    metricFull: num(c.metric_full),
    metricAveraged: num(c.metric_averaged),
  }));
  return {
    kind: "design-map",
    metric: result.metric,
    unit: result.metric_unit,
    nA: grid.delta_a.length,
    nC: grid.delta_c.length,
    deltaARange: ends(grid.delta_a),
    deltaCRange: ends(grid.delta_c),
    k: num(result.k),
    metricRange: extent(grid.metric_full),
    nFailedCells: result.n_failed_cells,
    success: result.success,
    message: result.message,
    constantInertiaFull: num(reference.metric_full),
    constantInertiaAveraged: num(reference.metric_averaged),
    candidates: [...candidates].sort((a, b) => a.rank - b.rank),
  };
}

function refit(result: ResultOf<"refit">): RefitSummary {
  return {
    kind: "refit",
    nDatasets: result.n_datasets,
    nFitted: result.n_fitted,
    nRejected: result.n_rejected,
    items: result.items.map((item) => ({
      datasetId: item.dataset_id,
      // Absent from results stored before the names were kept.
      datasetName: item.dataset_name ?? null,
      fitId: item.fit_id,
      error: item.error,
      nIntervals: num(item.n_intervals),
      tauWeightedDays: num(item.tau_weighted_days),
      tauWeightedStderrDays: num(item.tau_weighted_stderr_days),
      tauMeanDays: num(item.tau_mean_days),
    })),
  };
}

function watchRefit(result: ResultOf<"watch-refit">): WatchRefitSummary {
  return {
    kind: "watch-refit",
    datasetId: result.dataset_id,
    revision: result.revision,
    nPoints: result.n_points,
    tauDays: num(result.tau_days),
    respinDueAfterLastDays: num(result.respin_due_after_last_days),
    stored: result.stored,
    reason: result.reason,
    warnings: result.warnings,
  };
}

/** A satellite-simulation job's result has the shape of `POST /orientation/simulate`. */
function satellite(result: ResultOf<"satellite-simulation">): SatelliteSummary {
  const t = result.t_days;
  return {
    kind: "satellite-simulation",
    segments: result.segments,
    durationDays: num(t.at(-1)),
    samples: t.length,
    tauFitDays: num(result.fitted_tau_days),
    tauFitAveragedDays: num(result.fitted_tau_averaged_days),
    invariantDrift: num(result.invariant_drift),
    finalOmega1DegS: num(result.omega1_deg_s.at(-1)),
    nfev: result.nfev,
    success: result.success,
    message: result.message,
    warnings: result.warnings,
  };
}

/** The summary of a succeeded job's result, by its kind. */
export function summarizeResult(result: JobResult): ResultSummary {
  switch (result.kind) {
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
