// The submission forms of the Jobs workspace: what the analyst typed (strings), sensible
// defaults, and the conversion into the `params` of a `monte-carlo` or `refit` job, with a
// message for every field that is not a number in its range. The server checks everything
// again (physical ranges included) and names the field it refuses; `formFieldOf` places that
// message next to the field.

import type { components } from "../../api/schema";
import type { JobCreate } from "../../job-tracking/jobs-api";
import { DEFAULT_DRAFT, type FitOptionsDraft, parseFitOptions } from "../spin-decay/fit-options";
import { parseDecimal } from "../../format/decimal-input";

export type Model = "coaxial" | "satellite";
export type CoaxialMetric = "max_theta" | "final_theta" | "mean_theta2";
export type TauMethod = "averaged" | "full";
export type Distribution = "normal" | "uniform";

export interface DispersibleParameter {
  /** The field of `base` (dotted for the damper's). */
  readonly name: string;
  readonly label: string;
  /** Unit of an absolute scale. */
  readonly unit: string;
}

/** Parameters of the coaxial bodies the server disperses (inertias, burn, initial state). */
export const COAXIAL_PARAMETERS: readonly DispersibleParameter[] = [
  { name: "a1", label: "A₁ of body 1", unit: "kg·m²" },
  { name: "a2", label: "A₂ of body 2", unit: "kg·m²" },
  { name: "c1", label: "C₁ of body 1", unit: "kg·m²" },
  { name: "c2", label: "C₂ of body 2", unit: "kg·m²" },
  { name: "delta_a", label: "Δ_A over the burn", unit: "kg·m²" },
  { name: "delta_c", label: "Δ_C over the burn", unit: "kg·m²" },
  { name: "burn_time_s", label: "Burn time T", unit: "s" },
  { name: "sigma0_rad_s", label: "σ₀", unit: "rad/s" },
  { name: "r0_rad_s", label: "r₂(0)", unit: "rad/s" },
  { name: "gamma0_rad", label: "γ(0)", unit: "rad" },
  { name: "psi0_rad", label: "ψ(0)", unit: "rad" },
  { name: "transverse_rate_rad_s", label: "Transverse rate at t = 0", unit: "rad/s" },
  { name: "s0_rad", label: "s₀", unit: "rad" },
  { name: "m_delta_n_m", label: "Internal torque M_δ", unit: "N·m" },
];

/** Parameters of the satellite with the flywheel damper the server disperses (API units). */
export const SATELLITE_PARAMETERS: readonly DispersibleParameter[] = [
  { name: "lambda", label: "λ = A/C", unit: "" },
  { name: "omega0_deg_s", label: "Orbital rate ω₀", unit: "deg/s" },
  { name: "omega_initial_deg_s", label: "Initial spin rate Ω", unit: "deg/s" },
  { name: "gamma0_deg", label: "Initial spin angle γ", unit: "deg" },
  { name: "epsilon_b_over_c", label: "Asymmetry εB/C", unit: "" },
  { name: "damper.j_over_a", label: "Damper ε = J/A", unit: "" },
  { name: "damper.kappa1_per_s", label: "Damper κ₁", unit: "1/s" },
  { name: "damper.kappa2_per_s2", label: "Damper κ₂", unit: "1/s²" },
];

export function parametersOf(model: Model): readonly DispersibleParameter[] {
  return model === "coaxial" ? COAXIAL_PARAMETERS : SATELLITE_PARAMETERS;
}

export interface DispersionDraft {
  readonly parameter: string;
  readonly distribution: Distribution;
  /** σ (normal) or half-width (uniform): percent of the nominal when `relative`. */
  readonly scale: string;
  readonly relative: boolean;
}

export interface MonteCarloDraft {
  readonly model: Model;
  readonly nSamples: string;
  readonly metric: CoaxialMetric;
  readonly tauMethod: TauMethod;
  /** Empty: drawn by the server (and stored with the job, so the study can be repeated). */
  readonly seed: string;
  readonly dispersions: readonly DispersionDraft[];
}

export const MAX_SAMPLES = 20_000;
export const MAX_DISPERSIONS = 30;

/** Inertias to 2 % and the initial transverse rate to 10 % (coaxial); damper gains to 10 %. */
export function defaultMonteCarloDraft(model: Model = "coaxial"): MonteCarloDraft {
  const relative = (parameter: string, percent: number): DispersionDraft => ({
    parameter,
    distribution: "normal",
    scale: String(percent),
    relative: true,
  });
  return {
    model,
    nSamples: model === "coaxial" ? "1000" : "200",
    metric: "max_theta",
    tauMethod: "averaged",
    seed: "",
    dispersions:
      model === "coaxial"
        ? [relative("a1", 2), relative("c1", 2), relative("transverse_rate_rad_s", 10)]
        : [
            relative("damper.kappa1_per_s", 10),
            relative("damper.kappa2_per_s2", 10),
            relative("omega_initial_deg_s", 2),
          ],
  };
}

/** Form errors by field: "nSamples", "seed", "dispersions", "dispersions[2].scale", "base", … */
export type FormErrors = Readonly<Record<string, string>>;

export type Parsed<T> =
  { readonly ok: true; readonly value: T } | { readonly ok: false; readonly errors: FormErrors };

function parseInteger(text: string, min: number, max: number): number | string {
  const trimmed = text.trim();
  if (!/^\d+$/.test(trimmed)) return "must be a whole number";
  const value = Number(trimmed);
  if (!Number.isSafeInteger(value) || value < min || value > max) {
    return `must be between ${min} and ${max.toLocaleString("en-US")}`;
  }
  return value;
}

/**
 * The params of a `monte-carlo` job for `draft`. `satelliteBase` is the nominal satellite
 * (required for that model); the coaxial nominal is the server's default, the paper's §4
 * example.
 */
export function parseMonteCarlo(
  draft: MonteCarloDraft,
  satelliteBase: SatelliteBase | null,
): Parsed<JobCreate> {
  const errors: Record<string, string> = {};
  const nSamples = parseInteger(draft.nSamples, 2, MAX_SAMPLES);
  if (typeof nSamples === "string") errors["nSamples"] = `Samples ${nSamples}`;
  let seed: number | null = null;
  if (draft.seed.trim() !== "") {
    const parsed = parseInteger(draft.seed, 0, Number.MAX_SAFE_INTEGER);
    if (typeof parsed === "string") errors["seed"] = `Seed ${parsed}`;
    else seed = parsed;
  }
  if (draft.dispersions.length === 0) errors["dispersions"] = "Disperse at least one parameter";
  if (draft.dispersions.length > MAX_DISPERSIONS) {
    errors["dispersions"] = `At most ${MAX_DISPERSIONS} parameters`;
  }
  const allowed = new Set(parametersOf(draft.model).map((p) => p.name));
  const seen = new Set<string>();
  const dispersions = draft.dispersions.map((d, i) => {
    if (!allowed.has(d.parameter)) {
      errors[`dispersions[${i}].parameter`] = `Not a parameter of the ${draft.model} model`;
    } else if (seen.has(d.parameter)) {
      errors[`dispersions[${i}].parameter`] = "Dispersed twice";
    }
    seen.add(d.parameter);
    const scale = parseDecimal(d.scale);
    if (scale === null || scale <= 0) {
      errors[`dispersions[${i}].scale`] = "Scale must be a number greater than 0";
    }
    return {
      parameter: d.parameter,
      distribution: d.distribution,
      // The form speaks percent; the API a fraction of |nominal|.
      scale: scale !== null && d.relative ? scale / 100 : (scale ?? 0),
      relative: d.relative,
    };
  });
  if (draft.model === "satellite" && satelliteBase === null) {
    errors["base"] = "The nominal satellite parameters have not been read yet";
  }
  if (Object.keys(errors).length > 0 || typeof nSamples === "string") {
    return { ok: false, errors };
  }
  const params: Record<string, unknown> = {
    model: draft.model,
    dispersions,
    n_samples: nSamples,
    ...(draft.model === "coaxial"
      ? { metric: draft.metric }
      : { base: satelliteBase, tau_method: draft.tauMethod }),
    ...(seed !== null ? { seed } : {}),
  };
  return { ok: true, value: { kind: "monte-carlo", params } };
}

export type OrientationPreset = components["schemas"]["OrientationPresetOut"];
export type SatelliteBase = components["schemas"]["SimulationRequest"];

/** Samples of ω₁(t) in each sample's τ fit (the server's default for a decay law). */
export const TAU_FIT_POINTS = 201;

/**
 * The nominal satellite of a `monte-carlo` job (the body of `POST /orientation/simulate`) from
 * the paper's preset: λ, ω₀, Ω(0), the run's length and the flywheel damper of τ ≈ 8.5 days.
 */
export function satelliteBaseFromPreset(preset: OrientationPreset): SatelliteBase {
  return {
    lambda: preset.lambda,
    omega0_deg_s: preset.omega0_deg_s,
    omega_initial_deg_s: preset.omega_initial_deg_s,
    duration_days: preset.duration_days,
    damper: { ...preset.damper, axis: [...preset.damper.axis] },
    rtol: preset.rtol,
    n_points: TAU_FIT_POINTS,
    gamma0_deg: 0,
    epsilon_b_over_c: 0,
  };
}

export interface RefitDraft {
  readonly datasetIds: readonly string[];
  readonly options: FitOptionsDraft;
}

/** The options of the synchronous fit, weighted with the paper's 0.005 deg/s. */
export const DEFAULT_REFIT_DRAFT: RefitDraft = { datasetIds: [], options: DEFAULT_DRAFT };

/** The params of a `refit` job: the chosen datasets, fitted with one set of options. */
export function parseRefit(draft: RefitDraft): Parsed<JobCreate> {
  const errors: Record<string, string> = {};
  if (draft.datasetIds.length === 0) errors["datasets"] = "Choose at least one dataset";
  const options = parseFitOptions(draft.options);
  if (!options.ok) {
    for (const [field, message] of Object.entries(options.errors)) {
      errors[`options.${field}`] = message;
    }
  }
  if (!options.ok || Object.keys(errors).length > 0) return { ok: false, errors };
  return {
    ok: true,
    value: {
      kind: "refit",
      // Point exclusions name one dataset's intervals; a refit of several datasets fits
      // every point of each.
      params: {
        dataset_ids: [...draft.datasetIds],
        options: {
          sigma_deg_s: options.options.sigma_deg_s,
          lambda: options.options.lambda,
          omega0_deg_s: options.options.omega0_deg_s,
          threshold_deg_s: options.options.threshold_deg_s,
        },
      },
    },
  };
}

const SERVER_FIELDS: Readonly<Record<string, string>> = {
  "params.n_samples": "nSamples",
  "params.seed": "seed",
  "params.dispersions": "dispersions",
  "params.metric": "metric",
  "params.tau_method": "tauMethod",
  "params.dataset_ids": "datasets",
  "params.options.sigma_deg_s": "options.sigma",
  "params.options.lambda": "options.lambda",
  "params.options.omega0_deg_s": "options.omega0",
  "params.options.threshold_deg_s": "options.threshold",
};

/** The form field a server `field` (e.g. `params.dispersions[1].scale`) refers to, if any. */
export function formFieldOf(field: string | null): string | null {
  if (field === null) return null;
  const exact = SERVER_FIELDS[field];
  if (exact !== undefined) return exact;
  const [, index, member] =
    /^params\.dispersions\[(\d+)\]\.(parameter|scale|distribution)$/.exec(field) ?? [];
  if (index !== undefined && member !== undefined) {
    return `dispersions[${index}].${member === "distribution" ? "parameter" : member}`;
  }
  if (/^params\.dataset_ids\[\d+\]$/.test(field)) return "datasets";
  if (field.startsWith("params.base")) return "base";
  return null;
}
