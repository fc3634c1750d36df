import { describe, expect, it } from "vitest";

import {
  COAXIAL_PARAMETERS,
  defaultMonteCarloDraft,
  formFieldOf,
  type MonteCarloDraft,
  type OrientationPreset,
  parseMonteCarlo,
  parseRefit,
  DEFAULT_REFIT_DRAFT,
  SATELLITE_PARAMETERS,
  satelliteBaseFromPreset,
} from "../../../src/workspaces/jobs/job-forms";

const PRESET: OrientationPreset = {
  lambda: 0.056,
  omega0_deg_s: 0.067,
  omega_initial_deg_s: 0.42,
  duration_days: 10,
  damper: {
    type: "flywheel",
    j_over_a: 0.02,
    kappa1_per_s: 0.008,
    kappa2_per_s2: 2e-5,
    axis: [0, 0.6, 0.8],
  },
  fluid_damper: { type: "fluid", r22_plus_r33_over_a: 1.2e5 },
  rtol: 1e-10,
  n_points: 2001,
  notes: "paper",
};

describe("parseMonteCarlo", () => {
  it("turns the coaxial defaults into the params of a monte-carlo job", () => {
    const parsed = parseMonteCarlo(defaultMonteCarloDraft("coaxial"), null);
    expect(parsed).toEqual({
      ok: true,
      value: {
        kind: "monte-carlo",
        params: {
          model: "coaxial",
          n_samples: 1000,
          metric: "max_theta",
          dispersions: [
            { parameter: "a1", distribution: "normal", scale: 0.02, relative: true },
            { parameter: "c1", distribution: "normal", scale: 0.02, relative: true },
            {
              parameter: "transverse_rate_rad_s",
              distribution: "normal",
              scale: 0.1,
              relative: true,
            },
          ],
        },
      },
    });
  });

  it("sends an absolute scale as typed, and a seed when one is given", () => {
    const draft: MonteCarloDraft = {
      ...defaultMonteCarloDraft("coaxial"),
      seed: "42",
      dispersions: [{ parameter: "c2", distribution: "uniform", scale: "0,5", relative: false }],
    };
    const parsed = parseMonteCarlo(draft, null);
    expect(parsed.ok && parsed.value.params).toMatchObject({
      seed: 42,
      dispersions: [{ parameter: "c2", distribution: "uniform", scale: 0.5, relative: false }],
    });
  });

  it("names every field out of range", () => {
    const draft: MonteCarloDraft = {
      ...defaultMonteCarloDraft("coaxial"),
      nSamples: "20001",
      seed: "-3",
      dispersions: [
        { parameter: "a1", distribution: "normal", scale: "0", relative: true },
        { parameter: "a1", distribution: "normal", scale: "abc", relative: true },
        { parameter: "lambda", distribution: "normal", scale: "1", relative: true },
      ],
    };
    const parsed = parseMonteCarlo(draft, null);
    expect(parsed.ok).toBe(false);
    if (parsed.ok) return;
    expect(parsed.errors).toEqual({
      nSamples: "Samples must be between 2 and 20,000",
      seed: "Seed must be a whole number",
      "dispersions[0].scale": "Scale must be a number greater than 0",
      "dispersions[1].parameter": "Dispersed twice",
      "dispersions[1].scale": "Scale must be a number greater than 0",
      "dispersions[2].parameter": "Not a parameter of the coaxial model",
    });
  });

  it("needs at least one dispersed parameter", () => {
    const parsed = parseMonteCarlo({ ...defaultMonteCarloDraft(), dispersions: [] }, null);
    expect(!parsed.ok && parsed.errors["dispersions"]).toBe("Disperse at least one parameter");
  });

  it("needs the nominal satellite for the satellite model, and sends it as base", () => {
    const draft = defaultMonteCarloDraft("satellite");
    const missing = parseMonteCarlo(draft, null);
    expect(!missing.ok && Object.keys(missing.errors)).toEqual(["base"]);
    const base = satelliteBaseFromPreset(PRESET);
    const parsed = parseMonteCarlo({ ...draft, tauMethod: "full" }, base);
    expect(parsed.ok && parsed.value.params).toEqual({
      model: "satellite",
      base,
      tau_method: "full",
      n_samples: 200,
      dispersions: [
        { parameter: "damper.kappa1_per_s", distribution: "normal", scale: 0.1, relative: true },
        { parameter: "damper.kappa2_per_s2", distribution: "normal", scale: 0.1, relative: true },
        { parameter: "omega_initial_deg_s", distribution: "normal", scale: 0.02, relative: true },
      ],
    });
  });

  it("offers only parameters the server disperses, each once", () => {
    for (const list of [COAXIAL_PARAMETERS, SATELLITE_PARAMETERS]) {
      expect(new Set(list.map((p) => p.name)).size).toBe(list.length);
    }
    const satellite = satelliteBaseFromPreset(PRESET) as unknown as Record<string, unknown>;
    for (const p of SATELLITE_PARAMETERS) {
      const value = p.name
        .split(".")
        .reduce<unknown>((v, key) => (v as Record<string, unknown>)[key], satellite);
      expect(typeof value, p.name).toBe("number");
    }
  });
});

describe("satelliteBaseFromPreset", () => {
  it("is the simulate body of the preset, with the τ-fit sample count", () => {
    const base = satelliteBaseFromPreset(PRESET);
    expect(base).toEqual({
      lambda: 0.056,
      omega0_deg_s: 0.067,
      omega_initial_deg_s: 0.42,
      duration_days: 10,
      damper: PRESET.damper,
      rtol: 1e-10,
      n_points: 201,
      gamma0_deg: 0,
      epsilon_b_over_c: 0,
    });
    expect(base.damper).not.toBe(PRESET.damper);
  });
});

describe("parseRefit", () => {
  it("refits the chosen datasets with the options of the synchronous fit", () => {
    const parsed = parseRefit({ ...DEFAULT_REFIT_DRAFT, datasetIds: ["d1", "d2"] });
    expect(parsed).toEqual({
      ok: true,
      value: {
        kind: "refit",
        params: {
          dataset_ids: ["d1", "d2"],
          options: {
            sigma_deg_s: null,
            lambda: 0.056,
            omega0_deg_s: 0.067,
            threshold_deg_s: null,
          },
        },
      },
    });
  });

  it("names the missing datasets and every bad option", () => {
    const parsed = parseRefit({
      datasetIds: [],
      options: { ...DEFAULT_REFIT_DRAFT.options, lambda: "1.5", omega0: "x" },
    });
    expect(!parsed.ok && parsed.errors).toEqual({
      datasets: "Choose at least one dataset",
      "options.lambda": "λ must be less than 1",
      "options.omega0": "ω₀ must be a number",
    });
  });
});

describe("formFieldOf", () => {
  it.each([
    ["params.n_samples", "nSamples"],
    ["params.dispersions[2].scale", "dispersions[2].scale"],
    ["params.dispersions[0].parameter", "dispersions[0].parameter"],
    ["params.dispersions[1].distribution", "dispersions[1].parameter"],
    ["params.dispersions", "dispersions"],
    ["params.base.omega_initial_deg_s", "base"],
    ["params.dataset_ids[3]", "datasets"],
    ["params.options.lambda", "options.lambda"],
    ["params.percentiles", null],
    [null, null],
  ])("%s is shown at %s", (server, form) => {
    expect(formFieldOf(server)).toBe(form);
  });
});
