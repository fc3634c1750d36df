// The full statistics of an interval's fit (the API's IntervalFitOut), as the rows of the
// table's expandable details: the same quantities and units as the report's statistics table.

import type { IntervalFit } from "./spin-decay-api";
import {
  MISSING,
  formatFixed,
  formatPValue,
  formatRange,
  formatSignificant,
} from "../../format/numbers";
import { excludedIndices } from "./outliers";

export interface StatisticRow {
  readonly key: string;
  readonly label: string;
  readonly value: string;
  /** What the number means, for a title attribute. */
  readonly help?: string;
}

/** The point of highest leverage among the fitted ones (an excluded point's hᵢ is the curve's
 *  variance there, not a leverage of the fit). */
export function highestLeverage(interval: IntervalFit): { index: number; value: number } | null {
  const leverage = interval.leverage;
  if (!leverage) return null;
  const excluded = interval.excluded ?? [];
  let best: { index: number; value: number } | null = null;
  leverage.forEach((value, index) => {
    if (excluded[index] === true || !Number.isFinite(value)) return;
    if (best === null || value > best.value) best = { index, value };
  });
  return best;
}

/** Whether the API gave this interval its full statistics (fits stored before them did not). */
export function hasStatistics(interval: IntervalFit): boolean {
  return interval.n_fitted != null;
}

/** The rows of an interval's statistics, every value formatted with its unit. */
export function statisticRows(interval: IntervalFit): StatisticRow[] {
  const cov = interval.covariance_deg_s_days;
  const leverage = highestLeverage(interval);
  const excluded = excludedIndices(interval);
  const p = formatPValue(interval.runs_test_p_value);
  const runs =
    interval.runs_test_p_value == null
      ? MISSING
      : (p.startsWith("<") ? `p ${p}` : `p = ${p}`) +
        (interval.runs_test_n_runs == null ? "" : ` (${interval.runs_test_n_runs} runs)`);
  const wald = interval.wald_method ? ` (${interval.wald_method})` : "";
  return [
    {
      key: "n_fitted",
      label: "Points fitted",
      value: `${interval.n_fitted ?? interval.n_points} of ${interval.n_points}`,
    },
    {
      key: "excluded",
      label: "Excluded points",
      value: excluded.length === 0 ? "none" : excluded.map((i) => `#${i}`).join(", "),
    },
    {
      key: "correlation",
      label: "corr(Ω₀, τ)",
      value: formatFixed(interval.omega0_tau_correlation, 3),
      help: "Correlation coefficient of Ω₀ and τ from the fit's covariance",
    },
    {
      key: "covariance",
      label: "Covariance of (Ω₀, τ)",
      value: cov
        ? `Ω₀Ω₀ ${formatSignificant(cov[0]?.[0])} (deg/s)², Ω₀τ ${formatSignificant(cov[0]?.[1])} deg/s·d, ττ ${formatSignificant(cov[1]?.[1])} d²`
        : MISSING,
    },
    {
      key: "aic_bic",
      label: "AIC / BIC",
      value: `${formatFixed(interval.aic, 2)} / ${formatFixed(interval.bic, 2)}`,
      help: "N ln(χ²/N) + 2k and N ln(χ²/N) + k ln N, k = 2; compare only fits of the same data",
    },
    {
      key: "tau_profile",
      label: "95% CI of τ, profile (days)",
      value: formatRange(interval.tau_ci95_days, 3),
    },
    {
      key: "tau_wald",
      label: `95% CI of τ, Wald${wald} (days)`,
      value: formatRange(interval.tau_wald_ci95_days ?? [], 3),
    },
    {
      key: "omega0_wald",
      label: "95% CI of Ω₀, Wald (deg/s)",
      value: formatRange(interval.omega0_wald_ci95_deg_s ?? [], 4),
    },
    {
      key: "runs",
      label: "Runs test of the residuals' signs",
      value: runs,
      help: "Exact two-sided p-value (Wald–Wolfowitz): a small p says the residuals run in a pattern",
    },
    {
      key: "durbin_watson",
      label: "Durbin–Watson",
      value: formatFixed(interval.durbin_watson, 3),
      help: "Σ(eᵢ − eᵢ₋₁)²/Σeᵢ²: about 2 without autocorrelation",
    },
    {
      key: "leverage",
      label: "Highest leverage",
      value: leverage
        ? `h = ${formatFixed(leverage.value, 3)} at point #${leverage.index}`
        : MISSING,
      help: "Leverage hᵢ of the linearised model; the fitted points' leverages sum to 2",
    },
  ];
}
