// The damper identification form: a fitted τ with its interval and the rates it was fitted at
// (typed, or those of a stored fit named by the address), the damper model and the parameter
// left free. The known damper constants, λ and ω₀ are the simulation form's. The physics — is
// τ reachable, which branch — is the server's (`POST /api/v1/orientation/identify`).

import type { IdentifyFrom } from "../../app/routing";
import type { Damper, IdentifyRequest } from "./orientation-api";
import type { Law, ParamsDraft } from "./orientation-params";
import { parseDecimal } from "../../format/decimal-input";

export type FreeParameter = IdentifyRequest["free_parameter"];

export interface IdentifyDraft {
  /** From a stored fit (the address named it), or typed. */
  readonly source: "fit" | "given";
  readonly tau: string;
  readonly tauLo: string;
  readonly tauHi: string;
  readonly rateLo: string;
  readonly rateHi: string;
  readonly free: FreeParameter;
  readonly law: Law;
}

export type IdentifyField = "tau" | "tauLo" | "tauHi" | "rateLo" | "rateHi";
export type IdentifyErrors = Partial<Record<IdentifyField | "form", string>>;

/** The free parameters of each model, as the form offers them (the first is the default). */
export const FREE_PARAMETERS: Readonly<
  Record<"fluid" | "flywheel", readonly [FreeParameter, ...FreeParameter[]]>
> = {
  fluid: ["r22_plus_r33_over_a"],
  flywheel: ["kappa1_per_s", "kappa2_per_s2", "j_over_a"],
};

export const FREE_LABELS: Readonly<Record<FreeParameter, string>> = {
  r22_plus_r33_over_a: "(R₂₂ + R₃₃)/A, s",
  kappa1_per_s: "κ₁, 1/s",
  kappa2_per_s2: "κ₂, 1/s²",
  j_over_a: "J/A",
};

/** The paper's Salyut-7 figures (§4): τ of about 9 days between 0.45 and 0.2 deg/s. */
export const DEFAULT_IDENTIFY: IdentifyDraft = {
  source: "given",
  tau: "9",
  tauLo: "8.5",
  tauHi: "9.5",
  rateLo: "0.2",
  rateHi: "0.45",
  free: "kappa1_per_s",
  law: "exact-average",
};

function damperModel(params: ParamsDraft, free: FreeParameter): IdentifyRequest["damper"] {
  if (params.damperType === "fluid") return { type: "fluid" };
  const known = (field: FreeParameter, raw: string) =>
    field === free ? null : (parseDecimal(raw) ?? null);
  return {
    type: "flywheel",
    j_over_a: known("j_over_a", params.jOverA),
    kappa1_per_s: known("kappa1_per_s", params.kappa1),
    kappa2_per_s2: known("kappa2_per_s2", params.kappa2),
    axis: [params.axis1, params.axis2, params.axis3].map((raw) => parseDecimal(raw) ?? 0),
  };
}

/**
 * The body of `POST /orientation/identify`: from the stored fit `from` (τ, its interval, the
 * rates, λ and ω₀ are the fit's), or from the typed τ, interval and rates with the simulation
 * form's λ and ω₀.
 */
export function identifyRequest(
  draft: IdentifyDraft,
  params: ParamsDraft,
  from: IdentifyFrom | null,
):
  | { readonly ok: true; readonly request: IdentifyRequest }
  | { readonly ok: false; readonly errors: IdentifyErrors } {
  const free = FREE_PARAMETERS[params.damperType].includes(draft.free)
    ? draft.free
    : FREE_PARAMETERS[params.damperType][0];
  const base = { damper: damperModel(params, free), free_parameter: free, law: draft.law };
  if (draft.source === "fit") {
    if (from === null) return { ok: false, errors: { form: "No stored fit is named." } };
    return {
      ok: true,
      request: { ...base, dataset_id: from.dataset, fit_id: from.fit, interval: from.interval },
    };
  }
  const errors: IdentifyErrors = {};
  const read = (field: IdentifyField, what: string, optional = false): number | null => {
    const value = parseDecimal(draft[field]);
    if (value === null && !(optional && draft[field].trim() === "")) {
      errors[field] = `${what} must be a number`;
    } else if (value !== null && value <= 0) errors[field] = `${what} must be positive`;
    return value;
  };
  const tau = read("tau", "τ");
  const lo = read("tauLo", "The lower end", true);
  const hi = read("tauHi", "The upper end", true);
  const rateLo = read("rateLo", "The lowest rate");
  const rateHi = read("rateHi", "The highest rate");
  if (tau !== null && lo !== null && lo > tau) errors.tauLo = "The lower end must be at most τ";
  if (tau !== null && hi !== null && hi < tau) errors.tauHi = "The upper end must be at least τ";
  if (rateLo !== null && rateHi !== null && rateHi <= rateLo)
    errors.rateHi = "The highest rate must exceed the lowest";
  const lambda = parseDecimal(params.lambda);
  const omega0 = parseDecimal(params.omega0);
  if (lambda === null || omega0 === null) errors.form = "λ and ω₀ of the form must be numbers";
  if (Object.keys(errors).length > 0 || tau === null || rateLo === null || rateHi === null) {
    return { ok: false, errors };
  }
  return {
    ok: true,
    request: {
      ...base,
      tau_days: tau,
      tau_ci95_days: [lo, hi],
      omega_range_deg_s: [rateLo, rateHi],
      lambda: lambda ?? 0,
      omega0_deg_s: omega0 ?? 0,
    },
  };
}

/** The damper of an identified solution, in the shape the simulation form takes. */
export function identifiedDamper(raw: Readonly<Record<string, unknown>>): Damper | null {
  if (raw["type"] === "fluid" && typeof raw["r22_plus_r33_over_a"] === "number") {
    return { type: "fluid", r22_plus_r33_over_a: raw["r22_plus_r33_over_a"] };
  }
  const { j_over_a, kappa1_per_s, kappa2_per_s2, axis } = raw;
  if (
    raw["type"] === "flywheel" &&
    typeof j_over_a === "number" &&
    typeof kappa1_per_s === "number" &&
    typeof kappa2_per_s2 === "number" &&
    Array.isArray(axis) &&
    axis.length === 3 &&
    axis.every((n) => typeof n === "number")
  ) {
    return { type: "flywheel", j_over_a, kappa1_per_s, kappa2_per_s2, axis };
  }
  return null;
}
