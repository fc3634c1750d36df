import { describe, expect, it } from "vitest";

import {
  type IntervalComparison,
  comparedIds,
  comparisonCells,
  optionsSummary,
  summaryDifference,
} from "../../../src/workspaces/spin-decay/compare";

describe("optionsSummary", () => {
  it("says what sets a fit of one log apart", () => {
    expect(optionsSummary({ sigma_deg_s: null, lambda: 0.056, omega0_deg_s: 0.067 })).toBe(
      "unweighted",
    );
    expect(
      optionsSummary({
        sigma_deg_s: 0.005,
        lambda: 0.1,
        omega0_deg_s: 0.067,
        excluded_points: [{ interval: "4", index: 5 }],
      }),
    ).toBe("weighted σ 0.005, λ 0.1, 1 point excluded");
  });
});

describe("comparedIds", () => {
  it("puts the reference first and every other fit once", () => {
    expect(comparedIds("a", ["b", "a", "c", "b"])).toEqual(["a", "b", "c"]);
  });
});

describe("comparisonCells", () => {
  const interval: IntervalComparison = {
    label: "interval 4",
    fits: [
      {
        fit_id: "a",
        present: true,
        tau_days: 9.58,
        tau_stderr_days: 0.85,
        tau_ci95_days: [7.65, 12.52],
        n_fitted: 6,
      },
      {
        fit_id: "b",
        present: true,
        tau_days: 10.42,
        tau_stderr_days: 1.05,
        tau_ci95_days: [7.82, null],
        n_fitted: 5,
      },
      { fit_id: "c", present: false },
    ],
    differences: [
      {
        fit_id: "b",
        delta_tau_days: 0.84,
        delta_tau_stderr_days: 1.351,
        delta_tau_ci95_days: [-1.808, 3.488],
        z: 0.62,
        p_value: 0.534,
      },
      {
        fit_id: "c",
        delta_tau_days: null,
        delta_tau_stderr_days: null,
        delta_tau_ci95_days: null,
        z: null,
        p_value: null,
      },
    ],
  };

  it("writes τ with its interval per fit and the difference with its uncertainty", () => {
    const cells = comparisonCells(interval);
    expect(cells.taus).toEqual([
      { tau: "9.58 ± 0.85", ci: "7.65 – 12.52" },
      { tau: "10.42 ± 1.05", ci: "7.82 – open" },
      { tau: "not in this fit", ci: "—" },
    ]);
    expect(cells.differences).toEqual([
      { delta: "0.84 ± 1.35", ci: "\u22121.81 – 3.49", p: "0.534" },
      { delta: "—", ci: "—", p: "—" },
    ]);
  });

  it("writes the weighted means' difference", () => {
    expect(
      summaryDifference({
        fit_id: "b",
        delta_tau_weighted_days: -0.25,
        delta_tau_weighted_stderr_days: 0.212,
        delta_tau_mean_days: 0.1,
        delta_tau_mean_stderr_days: 0.9,
      }),
    ).toBe("\u22120.25 ± 0.21 d");
  });
});
