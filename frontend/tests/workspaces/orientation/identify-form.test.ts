import { describe, expect, it } from "vitest";

import {
  DEFAULT_IDENTIFY,
  identifiedDamper,
  identifyRequest,
} from "../../../src/workspaces/orientation/identify-form";
import { FALLBACK_DRAFT } from "../../../src/workspaces/orientation/orientation-params";

describe("damper identification form", () => {
  it("sends the typed τ, its interval and rates with the form's λ, ω₀ and known constants", () => {
    const parsed = identifyRequest(DEFAULT_IDENTIFY, FALLBACK_DRAFT, null);
    expect(parsed).toEqual({
      ok: true,
      request: {
        damper: {
          type: "flywheel",
          j_over_a: 0.043,
          kappa1_per_s: null,
          kappa2_per_s2: 0,
          axis: [0, 1, 0],
        },
        free_parameter: "kappa1_per_s",
        law: "exact-average",
        tau_days: 9,
        tau_ci95_days: [8.5, 9.5],
        omega_range_deg_s: [0.2, 0.45],
        lambda: 0.056,
        omega0_deg_s: 0.067,
      },
    });
  });

  it("leaves an open end of the interval open, and frees the fluid damper's R", () => {
    const draft = { ...DEFAULT_IDENTIFY, tauHi: " " };
    const parsed = identifyRequest(draft, { ...FALLBACK_DRAFT, damperType: "fluid" }, null);
    expect(parsed.ok && parsed.request.tau_ci95_days).toEqual([8.5, null]);
    expect(parsed.ok && parsed.request.free_parameter).toBe("r22_plus_r33_over_a");
    expect(parsed.ok && parsed.request.damper).toEqual({ type: "fluid" });
  });

  it("names the fit a link asked for, and nothing of the typed values", () => {
    const from = { dataset: "d1", fit: "f1", interval: "I2" };
    const parsed = identifyRequest({ ...DEFAULT_IDENTIFY, source: "fit" }, FALLBACK_DRAFT, from);
    expect(parsed.ok && parsed.request).toMatchObject({
      dataset_id: "d1",
      fit_id: "f1",
      interval: "I2",
    });
    expect(parsed.ok && "tau_days" in parsed.request).toBe(false);
    expect(identifyRequest({ ...DEFAULT_IDENTIFY, source: "fit" }, FALLBACK_DRAFT, null).ok).toBe(
      false,
    );
  });

  it.each([
    [{ tau: "x" }, "tau"],
    [{ tau: "-1" }, "tau"],
    [{ tauLo: "9.5" }, "tauLo"],
    [{ tauHi: "8" }, "tauHi"],
    [{ rateHi: "0.1" }, "rateHi"],
  ])("refuses %j naming %s", (patch, field) => {
    const parsed = identifyRequest({ ...DEFAULT_IDENTIFY, ...patch }, FALLBACK_DRAFT, null);
    expect(parsed.ok).toBe(false);
    expect(!parsed.ok && Object.keys(parsed.errors)).toContain(field);
  });

  it("reads the identified damper in the shape of the simulation form", () => {
    const flywheel = {
      type: "flywheel",
      j_over_a: 0.04,
      kappa1_per_s: 0.02,
      kappa2_per_s2: 0,
      axis: [0, 1, 0],
    };
    expect(identifiedDamper(flywheel)).toEqual(flywheel);
    expect(identifiedDamper({ type: "fluid", r22_plus_r33_over_a: 2 })).toEqual({
      type: "fluid",
      r22_plus_r33_over_a: 2,
    });
    expect(identifiedDamper({ type: "flywheel", j_over_a: 0.04 })).toBeNull();
  });
});
