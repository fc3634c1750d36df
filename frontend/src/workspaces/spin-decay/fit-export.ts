// Export of a stored fit as CSV (one row per measurement, the interval's fitted parameters
// and statistics repeated on each row, so the file loads as one tidy table) and as JSON (the
// API's own body, statistics included).

import type { Fit } from "./spin-decay-api";
import { csvRow } from "../../format/csv";

export const CSV_COLUMNS = [
  "interval",
  "t0",
  "t_days",
  "omega1_deg_s",
  "fitted_deg_s",
  "residual_deg_s",
  "outside_domain",
  "omega0_deg_s",
  "omega0_stderr_deg_s",
  "tau_days",
  "tau_stderr_days",
  "tau_ci95_lo_days",
  "tau_ci95_hi_days",
  "ci_method",
  "sigma_deg_s",
  "chi2_reduced",
  "respin_after_days",
  "respin_date",
  // Per point: left out of the fit, its leverage and standardized residual.
  "excluded",
  "leverage",
  "standardized_residual",
  // Per interval: the full statistics (empty for a fit stored before them).
  "n_fitted",
  "omega0_tau_correlation",
  "cov_omega0_omega0_deg2_s2",
  "cov_omega0_tau_deg_s_days",
  "cov_tau_tau_days2",
  "aic",
  "bic",
  "wald_method",
  "tau_wald_ci95_lo_days",
  "tau_wald_ci95_hi_days",
  "omega0_wald_ci95_lo_deg_s",
  "omega0_wald_ci95_hi_deg_s",
  "runs_test_p_value",
  "runs_test_n_runs",
  "durbin_watson",
] as const;

/**
 * The fit as CSV text: a header row of `CSV_COLUMNS`, then every measurement of every interval.
 * Numbers and text follow `format/csv` (15 significant digits, labels that start like a formula
 * neutralised); missing values are empty.
 */
export function fitToCsv(fit: Fit): string {
  const lines = [csvRow(CSV_COLUMNS)];
  for (const interval of fit.intervals) {
    const [ciLo, ciHi] = interval.tau_ci95_days;
    const cov = interval.covariance_deg_s_days;
    const [tauWaldLo, tauWaldHi] = interval.tau_wald_ci95_days ?? [];
    const [omegaWaldLo, omegaWaldHi] = interval.omega0_wald_ci95_deg_s ?? [];
    interval.t_days.forEach((t, index) => {
      lines.push(
        csvRow([
          interval.label,
          interval.t0,
          t,
          interval.omega1_deg_s[index],
          interval.fitted_deg_s[index],
          interval.residuals_deg_s[index],
          interval.outside_domain[index],
          interval.omega0_deg_s,
          interval.omega0_stderr_deg_s,
          interval.tau_days,
          interval.tau_stderr_days,
          ciLo,
          ciHi,
          interval.ci_method,
          interval.sigma_deg_s,
          interval.chi2_reduced,
          interval.respin_after_days,
          interval.respin_date,
          interval.excluded?.[index],
          interval.leverage?.[index],
          interval.standardized_residuals?.[index],
          interval.n_fitted,
          interval.omega0_tau_correlation,
          cov?.[0]?.[0],
          cov?.[0]?.[1],
          cov?.[1]?.[1],
          interval.aic,
          interval.bic,
          interval.wald_method,
          tauWaldLo,
          tauWaldHi,
          omegaWaldLo,
          omegaWaldHi,
          interval.runs_test_p_value,
          interval.runs_test_n_runs,
          interval.durbin_watson,
        ]),
      );
    });
  }
  return `${lines.join("\r\n")}\r\n`;
}

/** The fit as indented JSON, without the figures (they are rebuilt by the server on demand). */
export function fitToJson(fit: Fit): string {
  const { figures: _figures, ...rest } = fit;
  return `${JSON.stringify(rest, null, 2)}\n`;
}

/** A file-system-safe base name for the exports of `fit` of dataset `datasetName`. */
export function exportBaseName(datasetName: string, fit: Pick<Fit, "id">): string {
  const slug = datasetName
    .normalize("NFKD")
    .replace(/[^\w.-]+/g, "-")
    .replace(/^-+|-+$/g, "")
    .slice(0, 60);
  return `${slug || "dataset"}-fit-${fit.id.slice(0, 12)}`;
}
