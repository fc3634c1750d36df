// The re-spin planner's form (horizon, confidence, restored rate) and its request to
// `POST /api/v1/planning/respin` from the shown fit; the answer's type from the schema.

import type { paths } from "../../api/schema";
import { parseDecimal } from "../../format/decimal-input";

type RespinOperation = paths["/api/v1/planning/respin"]["post"];
// Every field of the body has a default on the server; the schema lists them as required.
export type RespinRequest = Partial<RespinOperation["requestBody"]["content"]["application/json"]>;
export type RespinPlan = RespinOperation["responses"][200]["content"]["application/json"];

export interface PlannerDraft {
  readonly horizon: string;
  /** Percent, as analysts say it ("95"). */
  readonly confidence: string;
  /** Empty: Ω_max, the top of the applicability domain. */
  readonly restored: string;
}

export type PlannerField = keyof PlannerDraft;

/** The route's defaults: 90 days at 95 % confidence, spin-ups to Ω_max. */
export const DEFAULT_PLANNER: PlannerDraft = { horizon: "90", confidence: "95", restored: "" };

export type ParsedPlanner =
  | {
      readonly ok: true;
      readonly horizonDays: number;
      readonly confidence: number;
      readonly restoredDegS: number | null;
    }
  | { readonly ok: false; readonly errors: Partial<Record<PlannerField, string>> };

/** The draft's values in the request's units, or a message for every field out of range
 *  (the route's own limits: 0 < horizon ≤ 3650 days, 0 < confidence < 100 %). */
export function parsePlanner(draft: PlannerDraft): ParsedPlanner {
  const errors: Partial<Record<PlannerField, string>> = {};
  const horizon = parseDecimal(draft.horizon);
  if (horizon === null) errors.horizon = "Horizon must be a number of days";
  else if (horizon <= 0 || horizon > 3650) errors.horizon = "Horizon must be in (0, 3650] days";
  const percent = parseDecimal(draft.confidence);
  if (percent === null) errors.confidence = "Confidence must be a number (percent)";
  else if (percent <= 0 || percent >= 100) errors.confidence = "Confidence must be in (0, 100) %";
  let restored: number | null = null;
  if (draft.restored.trim() !== "") {
    restored = parseDecimal(draft.restored);
    if (restored === null) errors.restored = "Restored rate must be a number";
    else if (restored <= 0) errors.restored = "Restored rate must be greater than 0";
  }
  if (Object.keys(errors).length > 0 || horizon === null || percent === null) {
    return { ok: false, errors };
  }
  return { ok: true, horizonDays: horizon, confidence: percent / 100, restoredDegS: restored };
}

/** The planner's request for a stored fit (τ from the spread of its intervals' τ). */
export function respinRequest(
  fit: { readonly id: string; readonly dataset_id: string },
  parsed: Extract<ParsedPlanner, { ok: true }>,
): RespinRequest {
  return {
    dataset_id: fit.dataset_id,
    fit_id: fit.id,
    horizon_days: parsed.horizonDays,
    confidence: parsed.confidence,
    omega_restored_deg_s: parsed.restoredDegS,
  };
}

/** The query of the fit's report that includes the same plan. */
export function reportQuery(parsed: Extract<ParsedPlanner, { ok: true }>): string {
  const query = new URLSearchParams({
    respin: "true",
    horizon_days: String(parsed.horizonDays),
    confidence: String(parsed.confidence),
  });
  if (parsed.restoredDegS !== null) {
    query.set("omega_restored_deg_s", String(parsed.restoredDegS));
  }
  return query.toString();
}

/** The request field a server error names, as the form field that holds it. */
export function plannerFieldOf(field: string | null): PlannerField | null {
  const name = field?.replace(/^body\./, "") ?? "";
  if (name === "horizon_days") return "horizon";
  if (name === "confidence") return "confidence";
  if (name === "omega_restored_deg_s") return "restored";
  return null;
}
