import { describe, expect, it } from "vitest";

import {
  FALLBACK_DRAFT,
  applicabilityRequest,
  decayLawRequest,
  draftFromPreset,
  draftFromRequest,
  paramFieldOf,
  simulates,
  simulationRequest,
} from "../../../src/workspaces/orientation/orientation-params";
import { preset } from "./fixtures";

describe("the parameter form", () => {
  it("is filled from the server's preset and gives back its request body", () => {
    const draft = draftFromPreset(preset());
    expect(draft.lambda).toBe("0.056");
    expect(draft.r22r33).toBe("2.02109");
    const parsed = simulationRequest(draft);
    expect(parsed).toEqual({
      ok: true,
      request: {
        lambda: 0.056,
        omega0_deg_s: 0.067,
        damper: {
          type: "flywheel",
          j_over_a: 0.043,
          kappa1_per_s: 0.02,
          kappa2_per_s2: 0,
          axis: [0, 1, 0],
        },
        omega_initial_deg_s: 0.45,
        duration_days: 10,
        n_points: 2001,
        rtol: 1e-10,
        gamma0_deg: 0,
        epsilon_b_over_c: 0,
      },
    });
  });

  it("falls back to the same paper values before the preset arrives", () => {
    expect(simulationRequest(FALLBACK_DRAFT)).toEqual(simulationRequest(draftFromPreset(preset())));
  });

  it("simulates the fluid damper with its whole tensor R/A", () => {
    const draft = { ...draftFromPreset(preset()), damperType: "fluid" as const, r12: "0.1" };
    expect(simulates(draft)).toBe(true);
    const parsed = simulationRequest(draft);
    // the preset's (R₂₂ + R₃₃)/A split evenly between R₂₂ and R₃₃, R₁₁ = 0
    expect(parsed.ok && parsed.request.damper).toEqual({
      type: "fluid",
      r_over_a_s: [0, 1.01055, 1.01055, 0.1, 0, 0],
    });
    expect(parsed.ok && "external_moment" in parsed.request).toBe(false);
  });

  it("sends the external moment only when one of its parts is not 0", () => {
    const draft = { ...FALLBACK_DRAFT, damperType: "fluid" as const, momentLinear: "0.05" };
    const parsed = simulationRequest(draft);
    expect(parsed.ok && parsed.request.external_moment).toEqual({
      constant_deg_s_per_day: 0,
      linear_per_day: 0.05,
    });
    const none = simulationRequest({ ...draft, momentLinear: "", momentConstant: "0" });
    expect(none.ok && none.request.external_moment).toBeUndefined();
    const bad = simulationRequest({ ...draft, momentLinear: "-1" });
    expect(bad.ok).toBe(false);
    expect(!bad.ok && bad.errors.momentLinear).toMatch(/at least 0/);
  });

  it("names the tensor entry that is not a number", () => {
    const parsed = simulationRequest({ ...FALLBACK_DRAFT, damperType: "fluid", r23: "x" });
    expect(!parsed.ok && parsed.errors.r23).toBe("R/A entry 6 must be a number");
  });

  it("builds the fluid damper's averaged-law body with the chosen law", () => {
    const draft = {
      ...FALLBACK_DRAFT,
      damperType: "fluid" as const,
      fluidModel: "averaged" as const,
      law: "closed-form" as const,
    };
    expect(simulates(draft)).toBe(false);
    const parsed = decayLawRequest(draft);
    expect(parsed.ok && parsed.request.damper).toEqual({
      type: "fluid",
      r22_plus_r33_over_a: 2.0211,
    });
    expect(parsed.ok && parsed.request.law).toBe("closed-form");
  });

  it("accepts a decimal comma", () => {
    const parsed = applicabilityRequest({ ...FALLBACK_DRAFT, lambda: "0,05" });
    expect(parsed.ok && parsed.request.lambda).toBe(0.05);
  });

  it.each([
    ["lambda", "1", "λ must be less than 1"],
    ["lambda", "0", "λ must be greater than 0"],
    ["omega0", "fast", "ω₀ must be a number"],
    ["jOverA", "-0.1", "J/A must be at least 0"],
    ["kappa1", "", "κ₁ must be a number"],
    ["axis2", "one", "n₂ must be a number"],
    ["duration", "0", "Duration must be greater than 0"],
    ["nPoints", "20.5", "Points must be a whole number"],
    ["rtol", "0.1", "rtol must be at most 0.001"],
  ] as const)("marks %s = %j: %s", (field, value, message) => {
    const parsed = simulationRequest({ ...FALLBACK_DRAFT, [field]: value });
    expect(parsed.ok).toBe(false);
    expect(!parsed.ok && parsed.errors[field]).toBe(message);
  });

  it("leaves the physics to the server: a non-unit axis is sent as typed", () => {
    const parsed = simulationRequest({ ...FALLBACK_DRAFT, axis3: "1" });
    expect(parsed.ok && parsed.request.damper).toMatchObject({ axis: [0, 1, 1] });
  });
});

describe("server fields on the form", () => {
  it.each([
    ["lambda", "lambda"],
    ["omega0_deg_s", "omega0"],
    ["damper.axis", "axis"],
    ["damper.flywheel.kappa1_per_s", "kappa1"],
    ["damper.fluid.r22_plus_r33_over_a", "r22r33"],
    ["damper.type", "damperType"],
    ["damper", "damperType"],
    ["omega_initial_deg_s", "omegaInitial"],
    ["duration_days", "duration"],
    ["body.n_points", "nPoints"],
    ["rtol", "rtol"],
    ["damper.r_over_a_s", "tensor"],
    ["damper.fluid.r_over_a_s[4]", "tensor"],
    ["external_moment", "moment"],
    ["body.external_moment.linear_per_day", "momentLinear"],
  ])("puts %s on %s", (requestField, formField) => {
    expect(paramFieldOf(requestField)).toBe(formField);
  });

  it("has no place for fields it does not show", () => {
    expect(paramFieldOf("gamma0_deg")).toBeNull();
    expect(paramFieldOf(null)).toBeNull();
  });
});

describe("a stored analysis's inputs", () => {
  it("restore the form of a fluid tensor with an external moment, which gives the same request", () => {
    const draft = {
      ...draftFromPreset(preset()),
      damperType: "fluid" as const,
      fluidModel: "full" as const,
      r11: "0.1",
      r22: "1.2",
      r33: "0.8",
      r12: "0.05",
      r13: "0",
      r23: "0.02",
      momentConstant: "-0.03",
      momentLinear: "0.1",
    };
    const parsed = simulationRequest(draft);
    if (!parsed.ok) throw new Error("the draft is valid");
    const restored = draftFromRequest(parsed.request, FALLBACK_DRAFT);
    expect(restored.fluidModel).toBe("full");
    expect(restored.r22r33).toBe("2");
    expect(restored.momentConstant).toBe("-0.03");
    expect(simulationRequest(restored)).toEqual(parsed);
  });

  it("restore the averaged law's trace of a fluid damper without a tensor", () => {
    const restored = draftFromRequest(
      {
        lambda: 0.056,
        omega0_deg_s: 0.067,
        omega_initial_deg_s: 0.45,
        duration_days: 10,
        n_points: 201,
        rtol: 1e-10,
        gamma0_deg: 0,
        epsilon_b_over_c: 0,
        damper: { type: "fluid", r22_plus_r33_over_a: 2.5 },
      },
      FALLBACK_DRAFT,
    );
    expect(restored.damperType).toBe("fluid");
    expect(restored.fluidModel).toBe("averaged");
    expect(restored.r22r33).toBe("2.5");
  });
});
