import { describe, expect, it } from "vitest";

import {
  hasStatistics,
  highestLeverage,
  statisticRows,
} from "../../../src/workspaces/spin-decay/fit-statistics";
import { intervalFit } from "../../fixtures";

const withStats = intervalFit({
  n_points: 3,
  n_fitted: 2,
  excluded: [false, false, true],
  omega0_tau_correlation: -0.81249,
  covariance_deg_s_days: [
    [1.6e-5, -0.001],
    [-0.001, 0.0961],
  ],
  aic: -41.254,
  bic: -43.061,
  wald_method: "student-t",
  tau_wald_ci95_days: [5.1, 6.74],
  omega0_wald_ci95_deg_s: [0.41, 0.426],
  runs_test_p_value: 0.0004,
  runs_test_n_runs: 2,
  durbin_watson: 1.9183,
  leverage: [0.9, 1.1, 2.5],
});

function value(key: string): string | undefined {
  return statisticRows(withStats).find((row) => row.key === key)?.value;
}

describe("statisticRows", () => {
  it("formats every statistic with its unit", () => {
    expect(value("n_fitted")).toBe("2 of 3");
    expect(value("excluded")).toBe("#2");
    expect(value("correlation")).toBe("\u22120.812");
    expect(value("covariance")).toBe(
      "Ω₀Ω₀ 1.60e-5 (deg/s)², Ω₀τ \u22120.001 deg/s·d, ττ 0.0961 d²",
    );
    expect(value("aic_bic")).toBe("\u221241.25 / \u221243.06");
    expect(value("tau_profile")).toBe("5.300 – 6.600");
    expect(value("tau_wald")).toBe("5.100 – 6.740");
    expect(value("omega0_wald")).toBe("0.4100 – 0.4260");
    expect(value("runs")).toBe("p < 0.001 (2 runs)");
    expect(value("durbin_watson")).toBe("1.918");
  });

  it("names the Wald method beside the profile interval", () => {
    const row = statisticRows(withStats).find((r) => r.key === "tau_wald");
    expect(row?.label).toBe("95% CI of τ, Wald (student-t) (days)");
  });

  it("takes the highest leverage among the fitted points only", () => {
    expect(highestLeverage(withStats)).toEqual({ index: 1, value: 1.1 });
    expect(value("leverage")).toBe("h = 1.100 at point #1");
  });

  it("shows dashes, not zeros, for a fit stored before the statistics", () => {
    const old = intervalFit();
    expect(hasStatistics(old)).toBe(false);
    expect(hasStatistics(withStats)).toBe(true);
    const rows = statisticRows(old);
    expect(rows.find((r) => r.key === "correlation")?.value).toBe("—");
    expect(rows.find((r) => r.key === "runs")?.value).toBe("—");
    expect(rows.find((r) => r.key === "excluded")?.value).toBe("none");
    expect(highestLeverage(old)).toBeNull();
  });
});
