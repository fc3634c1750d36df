// Response bodies shaped as the API's schema promises, for the unit tests.

import type { Fit, IntervalFit } from "../src/workspaces/spin-decay/spin-decay-api";

export function intervalFit(overrides: Partial<IntervalFit> = {}): IntervalFit {
  return {
    label: "1",
    t0: "1986-10-01T00:00:00",
    n_points: 3,
    t_days: [0, 1, 3],
    omega1_deg_s: [0.42, 0.35, 0.242],
    omega0_deg_s: 0.418,
    omega0_stderr_deg_s: 0.004,
    tau_days: 5.92,
    tau_stderr_days: 0.31,
    tau_ci95_days: [5.3, 6.6],
    ci_method: "profile likelihood",
    sigma_deg_s: 0.011,
    chi2_reduced: null,
    fitted_deg_s: [0.418, 0.353, 0.252],
    residuals_deg_s: [0.002, -0.003, -0.01],
    outside_domain: [false, false, false],
    respin_after_days: 7.3,
    respin_date: "1986-10-08T07:12:00",
    warnings: [],
    success: true,
    message: "converged",
    paper_tau_days: null,
    paper_sigma_deg_s: null,
    ...overrides,
  };
}

export function fit(overrides: Partial<Fit> = {}): Fit {
  return {
    id: "0f6c2d1e9a8b47c5b3a2",
    dataset_id: "d41d8cd98f00",
    created_at: "2024-05-01T12:00:00Z",
    spinlab_version: "0.1.0",
    revision: 1,
    options: { sigma_deg_s: 0.005, lambda: 0.056, omega0_deg_s: 0.067, threshold_deg_s: null },
    domain: {
      omega_min_deg_s: 0.13,
      omega_max_deg_s: 0.46,
      limited_by_min: "resonance (2.7)",
      limited_by_max: "cos²β₀ ≥ 0.99",
    },
    intervals: [intervalFit()],
    summary: {
      n_intervals: 1,
      tau_mean_days: 5.92,
      tau_std_days: null,
      tau_weighted_days: 5.92,
      tau_weighted_stderr_days: 0.31,
      chi2: null,
      dof: null,
      p_value: null,
      warnings: [],
    },
    ...overrides,
  };
}
