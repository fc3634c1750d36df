import { describe, expect, it } from "vitest";

import type { JobResult } from "../../../src/job-tracking/jobs-api";
import { extent, summarizeResult } from "../../../src/workspaces/jobs/result-summary";

/** A result as the server sends it: partial fixtures stand for results stored by earlier
 * versions, which may lack fields added since. */
function stored(kind: JobResult["kind"], body: Record<string, unknown>): JobResult {
  return { kind, ...body } as unknown as JobResult;
}

describe("summarizeResult", () => {
  it("orders the percentiles of a Monte Carlo study by their level", () => {
    const summary = summarizeResult(
      stored("monte-carlo", {
        model: "coaxial",
        quantity: "max_theta",
        unit: "rad",
        seed: 7,
        n_samples: 100,
        n_valid: 98,
        n_invalid: 2,
        invalid: [
          { sample: 4, reason: "a1: must be > 0" },
          { sample: 9, reason: "a1: must be > 0" },
        ],
        mean: 0.1,
        std: 0.01,
        min: 0.07,
        max: 0.13,
        percentiles: { "95": 0.12, "5": 0.08, "50": 0.1, "25": 0.09, "75": 0.11, "2.5": 0.075 },
        histogram: { edges: [0, 1], counts: [98] },
        values: [],
      }),
    );
    expect(summary.kind).toBe("monte-carlo");
    if (summary.kind !== "monte-carlo") return;
    expect(summary.percentiles.map((p) => p.p)).toEqual([2.5, 5, 25, 50, 75, 95]);
    expect(summary.percentiles[3]).toEqual({ p: 50, value: 0.1 });
    expect(summary.invalid).toEqual([
      { sample: 4, reason: "a1: must be > 0" },
      { sample: 9, reason: "a1: must be > 0" },
    ]);
    expect([summary.nValid, summary.nInvalid, summary.seed]).toEqual([98, 2, 7]);
  });

  it("reads a study without valid samples as missing numbers", () => {
    const summary = summarizeResult(
      stored("monte-carlo", {
        n_samples: 3,
        n_valid: 0,
        n_invalid: 3,
        percentiles: {},
        mean: null,
        std: null,
      }),
    );
    expect(summary).toMatchObject({ mean: null, std: null, min: null, percentiles: [] });
  });

  it("gives a design map's extent over the cells that succeeded and ranks its candidates", () => {
    const summary = summarizeResult(
      stored("design-map", {
        metric: "mean_theta2",
        metric_unit: "rad^2",
        k: 1.4,
        line: { delta_c: [-5, 5], delta_a: [-7, 7] },
        grid: {
          delta_a: [-10, 20],
          delta_c: [-5, 0, 5],
          metric_full: [
            [0.3, null, 0.1],
            [0.7, 0.2, null],
          ],
          metric_averaged: [
            [0.3, 0.3, 0.1],
            [0.7, 0.2, 0.1],
          ],
        },
        n_failed_cells: 2,
        success: false,
        message: "2 cells failed",
        constant_inertia: { metric_full: 0.25, metric_averaged: 0.24 },
        candidates: [
          { label: "B", rank: 2, delta_a: 1, delta_c: 2, region: "N", metric_full: 0.4 },
          { label: "A", rank: 1, delta_a: 3, delta_c: -1, region: "D", metric_full: null },
        ],
        curves: null,
      }),
    );
    expect(summary).toMatchObject({
      kind: "design-map",
      nA: 2,
      nC: 3,
      deltaARange: [-10, 20],
      deltaCRange: [-5, 5],
      metricRange: [0.1, 0.7],
      nFailedCells: 2,
      success: false,
      k: 1.4,
      constantInertiaFull: 0.25,
      constantInertiaAveraged: 0.24,
    });
    if (summary.kind !== "design-map") return;
    expect(summary.candidates.map((c) => [c.rank, c.label, c.metricFull])).toEqual([
      [1, "A", null],
      [2, "B", 0.4],
    ]);
  });

  it("lists every refitted dataset with its fit or why it was rejected", () => {
    const summary = summarizeResult(
      stored("refit", {
        n_datasets: 2,
        n_fitted: 1,
        n_rejected: 1,
        items: [
          { dataset_id: "d1", fit_id: "f1", error: null, tau_weighted_days: 8.5, n_intervals: 3 },
          { dataset_id: "d2", fit_id: null, error: "too few points" },
        ],
      }),
    );
    expect(summary).toMatchObject({ kind: "refit", nFitted: 1, nRejected: 1 });
    if (summary.kind !== "refit") return;
    expect(summary.items.map((i) => [i.datasetId, i.fitId, i.error, i.tauWeightedDays])).toEqual([
      ["d1", "f1", null, 8.5],
      ["d2", null, "too few points", null],
    ]);
  });

  it("names refitted datasets by the name stored with the result", () => {
    const summary = summarizeResult(
      stored("refit", {
        n_datasets: 2,
        n_fitted: 2,
        n_rejected: 0,
        items: [
          { dataset_id: "d1", dataset_name: "Salyut-7 log", fit_id: "f1", error: null },
          { dataset_id: "d2", fit_id: "f2", error: null },
        ],
      }),
    );
    if (summary.kind !== "refit") throw new Error(summary.kind);
    expect(summary.items.map((i) => i.datasetName)).toEqual(["Salyut-7 log", null]);
  });

  it("reads the run of a satellite simulation in the units of the simulate answer", () => {
    const summary = summarizeResult(
      stored("satellite-simulation", {
        t_days: [0, 0.5, 1],
        omega1_deg_s: [0.42, 0.4, 0.38],
        segments: 4,
        fitted_tau_days: 8.4,
        fitted_tau_averaged_days: 8.5,
        invariant_drift: 1e-9,
        nfev: 1234,
        success: true,
        message: "ok",
        warnings: ["weak fit"],
        figures: null,
      }),
    );
    expect(summary).toEqual({
      kind: "satellite-simulation",
      segments: 4,
      durationDays: 1,
      samples: 3,
      tauFitDays: 8.4,
      tauFitAveragedDays: 8.5,
      invariantDrift: 1e-9,
      finalOmega1DegS: 0.38,
      nfev: 1234,
      success: true,
      message: "ok",
      warnings: ["weak fit"],
    });
  });
});

describe("extent", () => {
  it("skips nulls and non-finite values", () => {
    expect(extent([[null, 2, Number.NaN], [-1], [Infinity]])).toEqual([-1, 2]);
    expect(extent([[null]])).toEqual([null, null]);
  });
});
