import { describe, expect, it } from "vitest";

import {
  DEFAULT_DRAFT,
  draftFieldOf,
  draftFromOptions,
  parseFitOptions,
} from "../../../src/workspaces/spin-decay/fit-options";

describe("parseFitOptions", () => {
  it("turns the paper's defaults into the paper's unweighted request", () => {
    expect(DEFAULT_DRAFT.weighted).toBe(false);
    expect(parseFitOptions(DEFAULT_DRAFT)).toEqual({
      ok: true,
      options: {
        sigma_deg_s: null,
        lambda: 0.056,
        omega0_deg_s: 0.067,
        threshold_deg_s: null,
        excluded_points: [],
      },
    });
  });

  it("keeps the paper's measurement accuracy one click away", () => {
    expect(parseFitOptions({ ...DEFAULT_DRAFT, weighted: true })).toEqual({
      ok: true,
      options: {
        sigma_deg_s: 0.005,
        lambda: 0.056,
        omega0_deg_s: 0.067,
        threshold_deg_s: null,
        excluded_points: [],
      },
    });
  });

  it("sends no sigma for an unweighted fit, whatever the sigma field holds", () => {
    const parsed = parseFitOptions({ ...DEFAULT_DRAFT, weighted: false, sigma: "junk" });
    expect(parsed.ok && parsed.options.sigma_deg_s).toBeNull();
  });

  it("accepts a decimal comma and exponents", () => {
    const parsed = parseFitOptions({
      ...DEFAULT_DRAFT,
      weighted: true,
      sigma: "0,01",
      threshold: "1.5e-1",
    });
    expect(parsed.ok && parsed.options).toMatchObject({ sigma_deg_s: 0.01, threshold_deg_s: 0.15 });
  });

  it("names every invalid field", () => {
    const parsed = parseFitOptions({
      weighted: true,
      sigma: "-1",
      lambda: "1.2",
      omega0: "fast",
      threshold: "0",
      excluded: [],
    });
    expect(parsed).toEqual({
      ok: false,
      errors: {
        sigma: "σ must be greater than 0",
        lambda: "λ must be less than 1",
        omega0: "ω₀ must be a number",
        threshold: "Threshold must be greater than 0",
      },
    });
  });
});

describe("server fields and stored options", () => {
  it("maps request fields back to form fields", () => {
    expect(draftFieldOf("sigma_deg_s")).toBe("sigma");
    expect(draftFieldOf("body.lambda")).toBe("lambda");
    expect(draftFieldOf("threshold_deg_s")).toBe("threshold");
    expect(draftFieldOf("file")).toBeNull();
    expect(draftFieldOf(null)).toBeNull();
  });

  it("restores the form from a stored fit's options", () => {
    expect(
      draftFromOptions({
        sigma_deg_s: null,
        lambda: 0.1,
        omega0_deg_s: 0.06,
        threshold_deg_s: 0.2,
      }),
    ).toEqual({
      weighted: false,
      sigma: "0.005",
      lambda: "0.1",
      omega0: "0.06",
      threshold: "0.2",
      excluded: [],
    });
  });

  it("keeps a stored fit's excluded points, so a refit from the form keeps them out", () => {
    const points = [{ interval: "interval 4", index: 5 }];
    const draft = draftFromOptions({ lambda: 0.056, omega0_deg_s: 0.067, excluded_points: points });
    expect(draft.excluded).toEqual(points);
    const parsed = parseFitOptions(draft);
    expect(parsed.ok && parsed.options.excluded_points).toEqual(points);
  });
});
