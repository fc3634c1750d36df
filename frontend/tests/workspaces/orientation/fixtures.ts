// Orientation response bodies shaped as the API's schema promises, for the unit tests.

import type { Preset, Simulation } from "../../../src/workspaces/orientation/orientation-api";

export function preset(): Preset {
  return {
    lambda: 0.056,
    omega0_deg_s: 0.067,
    omega_initial_deg_s: 0.45,
    duration_days: 10,
    damper: {
      type: "flywheel",
      j_over_a: 0.043,
      kappa1_per_s: 0.02,
      kappa2_per_s2: 0,
      axis: [0, 1, 0],
    },
    fluid_damper: { type: "fluid", r22_plus_r33_over_a: 2.0210939482460306 },
    rtol: 1e-10,
    n_points: 2001,
    notes: "the paper's values",
  };
}

const applicability = {
  omega_min_deg_s: 0.1332,
  omega_max_deg_s: 0.4585,
  omega_min_over_omega0: 1.99,
  omega_max_over_omega0: 6.84,
  limited_by: { min: "resonance l=1 (2.7)", max: "cos²β₀ ≥ 0.99" },
  is_empty: false,
  cos2_min: 0.99,
  existence_limit_deg_s: 4.58,
  p0_at_min_deg_s: 0.131,
  resonances: [],
  warnings: [],
  figures: null,
};

export function simulation(overrides: Partial<Simulation> = {}): Simulation {
  return {
    damper_type: "flywheel",
    t_days: [0, 0.5, 1],
    omega1_deg_s: [0.45, 0.4474, 0.1 + 0.2],
    omega1_trend_deg_s: [null, 0.4473, null],
    averaged_deg_s: [0.45, 0.4472, 0.4445],
    closed_form_deg_s: [0.45, 0.4471, 0.4443],
    residual_deg_s: [null, 1e-4, null],
    orientation_error_deg: [5.63, 5.6, 5.57],
    beta_deg: [5.63, 5.6, 5.57],
    delta_deg: [0, 0.01, -0.01],
    tau_local_days: [9.28, 9.27, 9.26],
    fitted_tau_days: 8.53,
    fitted_tau_averaged_days: 8.54,
    tau_exponential_days: 7.99,
    max_relative_deviation: 2.3e-4,
    invariant_drift: 3.6e-10,
    beta0_initial_deg: 5.633,
    p0_initial_deg_s: 0.443,
    synchronous_limit_days: 10.31,
    applicability,
    n_samples_run: 2001,
    nfev: 154346,
    nsteps: 11381,
    success: true,
    message: "ok",
    warnings: [],
    figures: null,
    ...overrides,
  };
}
