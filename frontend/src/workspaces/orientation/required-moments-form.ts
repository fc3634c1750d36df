// §4's check of the ⟨m₁⟩ term of (2.9): the observed τ over one interval (its start rate and
// length) and, optionally, the axial moment of inertia A to answer in N·m·s and N·m. The
// physics is the server's (`POST /api/v1/orientation/required-moments`); this form only says
// which typed value is not a number or out of the route's range.

import { parseDecimal } from "../../format/decimal-input";
import type { RequiredMomentsRequest } from "./orientation-api";

export interface RequiredMomentsDraft {
  readonly tau: string;
  readonly omegaInitial: string;
  readonly interval: string;
  readonly a: string;
}

export type RequiredMomentsField = keyof RequiredMomentsDraft;
export type RequiredMomentsErrors = Partial<Record<RequiredMomentsField, string>>;

export type ParsedRequiredMoments =
  | { readonly ok: true; readonly request: RequiredMomentsRequest }
  | { readonly ok: false; readonly errors: RequiredMomentsErrors };

/** §4's shortest observed decay: τ ≈ 5.9 days over about 10 days from Ω₀ ≈ 0.45 deg/s. */
export const DEFAULT_REQUIRED_MOMENTS: RequiredMomentsDraft = {
  tau: "5.9",
  omegaInitial: "0.45",
  interval: "10",
  a: "",
};

/**
 * The body of the route, or what is wrong with each field. Only what physics says is checked
 * here (a decay time, an interval and A are positive; Ω₀ = 0 has nothing to brake): the
 * route's numeric ranges are its own, and its 422 names the field.
 */
export function requiredMomentsRequest(draft: RequiredMomentsDraft): ParsedRequiredMoments {
  const errors: RequiredMomentsErrors = {};
  const read = (field: RequiredMomentsField, what: string): number | null => {
    const value = parseDecimal(draft[field]);
    if (value === null) errors[field] = `${what} must be a number`;
    return value;
  };
  const positive = (field: RequiredMomentsField, what: string): number | null => {
    const value = read(field, what);
    if (value !== null && value <= 0) errors[field] = `${what} must be positive`;
    return value;
  };
  const tau = positive("tau", "τ");
  const omega = read("omegaInitial", "Ω₀");
  if (omega === 0) errors.omegaInitial = "Ω₀ = 0 has nothing to brake";
  const interval = positive("interval", "The interval");
  const a = draft.a.trim() === "" ? null : positive("a", "A");
  if (Object.keys(errors).length > 0 || tau === null || omega === null || interval === null) {
    return { ok: false, errors };
  }
  return {
    ok: true,
    request: {
      tau_days: tau,
      omega_initial_deg_s: omega,
      interval_days: interval,
      a_kg_m2: a,
    },
  };
}
