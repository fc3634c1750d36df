import { describe, expect, it } from "vitest";

import {
  DEFAULT_PLANNER,
  parsePlanner,
  plannerFieldOf,
  reportQuery,
  respinRequest,
} from "../../../src/workspaces/spin-decay/respin-plan";

describe("parsePlanner", () => {
  it("reads the defaults as 90 days at 95 % with spin-ups to Ω_max", () => {
    expect(parsePlanner(DEFAULT_PLANNER)).toEqual({
      ok: true,
      horizonDays: 90,
      confidence: 0.95,
      restoredDegS: null,
    });
  });

  it("takes the confidence in percent and a decimal comma", () => {
    const parsed = parsePlanner({ horizon: "30", confidence: "90", restored: "0,44" });
    expect(parsed).toEqual({ ok: true, horizonDays: 30, confidence: 0.9, restoredDegS: 0.44 });
  });

  it("names every field out of the route's range", () => {
    expect(parsePlanner({ horizon: "4000", confidence: "100", restored: "-1" })).toEqual({
      ok: false,
      errors: {
        horizon: "Horizon must be in (0, 3650] days",
        confidence: "Confidence must be in (0, 100) %",
        restored: "Restored rate must be greater than 0",
      },
    });
    expect(parsePlanner({ horizon: "soon", confidence: "", restored: "" })).toMatchObject({
      ok: false,
      errors: { horizon: "Horizon must be a number of days" },
    });
  });
});

describe("requests", () => {
  const parsed = { ok: true, horizonDays: 30, confidence: 0.9, restoredDegS: 0.44 } as const;

  it("plans from the stored fit", () => {
    expect(respinRequest({ id: "f1", dataset_id: "d1" }, parsed)).toEqual({
      dataset_id: "d1",
      fit_id: "f1",
      horizon_days: 30,
      confidence: 0.9,
      omega_restored_deg_s: 0.44,
    });
  });

  it("asks the report for the same plan", () => {
    expect(reportQuery(parsed)).toBe(
      "respin=true&horizon_days=30&confidence=0.9&omega_restored_deg_s=0.44",
    );
    expect(reportQuery({ ...parsed, restoredDegS: null })).toBe(
      "respin=true&horizon_days=30&confidence=0.9",
    );
  });

  it("places the server's field errors on the form", () => {
    expect(plannerFieldOf("body.omega_restored_deg_s")).toBe("restored");
    expect(plannerFieldOf("horizon_days")).toBe("horizon");
    expect(plannerFieldOf("tau_std_days")).toBeNull();
    expect(plannerFieldOf(null)).toBeNull();
  });
});
