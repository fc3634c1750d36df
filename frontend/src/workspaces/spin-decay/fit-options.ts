// The fit-options form: what the analyst typed (strings), the defaults of the paper, and the
// conversion into the API's request body with a message for every field that is not a number
// in its range.

import type { FitOptions } from "./spin-decay-api";
import { type ExcludedPoint, exclusionsOf } from "./outliers";
import { parseDecimal } from "../../format/decimal-input";

export interface FitOptionsDraft {
  /** Weighted least squares with a per-point sigma; unweighted as in the paper otherwise. */
  readonly weighted: boolean;
  readonly sigma: string;
  readonly lambda: string;
  readonly omega0: string;
  /** Empty: the applicability domain's lower bound. */
  readonly threshold: string;
  /** Points left out of the fit: chosen by clicking them on the charts, not typed. */
  readonly excluded: readonly ExcludedPoint[];
}

export type DraftField = Exclude<keyof FitOptionsDraft, "weighted" | "excluded">;

export type FieldErrors = Partial<Record<DraftField, string>>;

/**
 * Paper §4: the unweighted least squares of the paper, λ = 0.056, ω₀ = 0.067 deg/s. The sigma
 * field holds the paper's measurement accuracy, 0.005 deg/s, for a weighted fit one click away;
 * weighted with it, the χ² test rejects that sigma in five of the six example intervals
 * (reduced χ² 4–23), so it is not the default.
 */
export const DEFAULT_DRAFT: FitOptionsDraft = {
  weighted: false,
  sigma: "0.005",
  lambda: "0.056",
  omega0: "0.067",
  threshold: "",
  excluded: [],
};

/** The request field each form field fills, to place the server's `field` errors. */
export const REQUEST_FIELD: Readonly<Record<DraftField, string>> = {
  sigma: "sigma_deg_s",
  lambda: "lambda",
  omega0: "omega0_deg_s",
  threshold: "threshold_deg_s",
};

/** The form field a server `field` member refers to, if any. */
export function draftFieldOf(requestField: string | null): DraftField | null {
  if (requestField === null) return null;
  const name = requestField.replace(/^body\./, "");
  for (const [draft, request] of Object.entries(REQUEST_FIELD)) {
    if (request === name) return draft as DraftField;
  }
  return null;
}

type Check = { ok: true; value: number } | { ok: false; message: string };

function positive(text: string, what: string, below?: number): Check {
  const value = parseDecimal(text);
  if (value === null) return { ok: false, message: `${what} must be a number` };
  if (value <= 0) return { ok: false, message: `${what} must be greater than 0` };
  if (below !== undefined && value >= below) {
    return { ok: false, message: `${what} must be less than ${below}` };
  }
  return { ok: true, value };
}

export type ParsedOptions =
  | { readonly ok: true; readonly options: FitOptions }
  | { readonly ok: false; readonly errors: FieldErrors };

/** The request body for `draft`, or the message of every invalid field. */
export function parseFitOptions(draft: FitOptionsDraft): ParsedOptions {
  const errors: FieldErrors = {};
  const take = (field: DraftField, check: Check): number | null => {
    if (check.ok) return check.value;
    errors[field] = check.message;
    return null;
  };
  const sigma = draft.weighted ? take("sigma", positive(draft.sigma, "σ")) : null;
  const lambda = take("lambda", positive(draft.lambda, "λ", 1));
  const omega0 = take("omega0", positive(draft.omega0, "ω₀"));
  const threshold =
    draft.threshold.trim() === ""
      ? null
      : take("threshold", positive(draft.threshold, "Threshold"));
  if (Object.keys(errors).length > 0 || lambda === null || omega0 === null) {
    return { ok: false, errors };
  }
  return {
    ok: true,
    options: {
      sigma_deg_s: sigma,
      lambda,
      omega0_deg_s: omega0,
      threshold_deg_s: threshold,
      excluded_points: [...draft.excluded],
    },
  };
}

/** The form state that reproduces a stored fit's options (for re-running or comparing). */
export function draftFromOptions(options: Readonly<Record<string, unknown>>): FitOptionsDraft {
  const text = (key: string, fallback: string): string => {
    const value = options[key];
    return typeof value === "number" && Number.isFinite(value) ? String(value) : fallback;
  };
  const sigma = options["sigma_deg_s"];
  return {
    weighted: typeof sigma === "number",
    sigma: text("sigma_deg_s", DEFAULT_DRAFT.sigma),
    lambda: text("lambda", DEFAULT_DRAFT.lambda),
    omega0: text("omega0_deg_s", DEFAULT_DRAFT.omega0),
    threshold: text("threshold_deg_s", ""),
    excluded: exclusionsOf(options),
  };
}
