import { describe, expect, it } from "vitest";

import {
  DEFAULT_REQUIRED_MOMENTS,
  requiredMomentsRequest,
} from "../../../src/workspaces/orientation/required-moments-form";

describe("requiredMomentsRequest", () => {
  it("sends §4's defaults without A", () => {
    expect(requiredMomentsRequest(DEFAULT_REQUIRED_MOMENTS)).toEqual({
      ok: true,
      request: { tau_days: 5.9, omega_initial_deg_s: 0.45, interval_days: 10, a_kg_m2: null },
    });
  });

  it("reads A, a comma decimal and a negative spin", () => {
    const parsed = requiredMomentsRequest({
      tau: "8,33",
      omegaInitial: "-0.44",
      interval: "5",
      a: "2e5",
    });
    expect(parsed).toEqual({
      ok: true,
      request: { tau_days: 8.33, omega_initial_deg_s: -0.44, interval_days: 5, a_kg_m2: 2e5 },
    });
  });

  it("names every field that is wrong", () => {
    const parsed = requiredMomentsRequest({ tau: "0", omegaInitial: "0", interval: "x", a: "-1" });
    expect(parsed).toEqual({
      ok: false,
      errors: {
        tau: "τ must be positive",
        omegaInitial: "Ω₀ = 0 has nothing to brake",
        interval: "The interval must be a number",
        a: "A must be positive",
      },
    });
  });

  it("refuses an empty τ but not an empty A", () => {
    const parsed = requiredMomentsRequest({ ...DEFAULT_REQUIRED_MOMENTS, tau: " " });
    expect(parsed).toEqual({ ok: false, errors: { tau: "τ must be a number" } });
  });
});
