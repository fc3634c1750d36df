import type { ApplicabilityDomain, FitSummary } from "./spin-decay-api";
import { quantityHelp } from "../../components/help-texts";
import {
  formatCount,
  formatFixed,
  formatPValue,
  formatSignificant,
  formatWithError,
} from "../../format/numbers";

interface SummaryCardProps {
  readonly summary: FitSummary;
  readonly domain: ApplicabilityDomain;
  readonly weighted: boolean;
  /** Intervals hidden on the charts (they still count in this summary). */
  readonly hiddenCount?: number;
}

function pText(formatted: string): string {
  return formatted.startsWith("<") ? `p ${formatted}` : `p = ${formatted}`;
}

/** The χ² test's reading: is one τ enough for all intervals? */
function consistency(summary: FitSummary): string | null {
  if (summary.p_value === null) return null;
  return summary.p_value < 0.05
    ? "τ differs between intervals (one τ rejected at 5%)"
    : "one τ is consistent with all intervals at 5%";
}

/** Across-interval statistics of τ and the applicability domain of the law (4.1). */
export function SummaryCard({ summary, domain, weighted, hiddenCount = 0 }: SummaryCardProps) {
  const verdict = consistency(summary);
  const withPaper = summary.paper_tau_mean_days != null;
  return (
    <section class="card summary-card" aria-labelledby="summary-heading" data-testid="summary-card">
      <h2 id="summary-heading">Summary</h2>
      <dl class="stats">
        <div class="stat">
          <dt title={quantityHelp("Mean τ ± sd")} class="has-help">
            Mean τ ± sd
          </dt>
          <dd data-testid="summary-tau-mean">
            {formatWithError(summary.tau_mean_days, summary.tau_std_days, 2)}{" "}
            <span class="unit">days</span>
          </dd>
          {withPaper && (
            <dd class="paper-note">
              paper: {formatWithError(summary.paper_tau_mean_days, summary.paper_tau_std_days, 2)}{" "}
              days
            </dd>
          )}
        </div>
        <div class="stat">
          <dt title={quantityHelp("Weighted mean τ")} class="has-help">
            Weighted mean τ
          </dt>
          <dd data-testid="summary-tau-weighted">
            {formatWithError(summary.tau_weighted_days, summary.tau_weighted_stderr_days, 2)}{" "}
            <span class="unit">days</span>
          </dd>
        </div>
        <div class="stat">
          <dt title={quantityHelp("χ² / dof (one τ)")} class="has-help">
            χ² / dof (one τ)
          </dt>
          <dd>
            {formatSignificant(summary.chi2, 3)} / {summary.dof ?? "—"}
          </dd>
          <dd class="muted">{pText(formatPValue(summary.p_value))}</dd>
        </div>
        <div class="stat">
          <dt title={quantityHelp("Applicability domain")} class="has-help">
            Applicability domain
          </dt>
          <dd>
            {formatFixed(domain.omega_min_deg_s, 3)} ≤ |Ω| ≤{" "}
            {formatFixed(domain.omega_max_deg_s, 3)} <span class="unit">deg/s</span>
          </dd>
          <dd class="muted">
            {domain.limited_by_min}; {domain.limited_by_max}
          </dd>
        </div>
      </dl>
      {verdict && <p class="verdict">{verdict}.</p>}
      <p class="muted small">
        {formatCount(summary.n_intervals, "interval")} · {weighted ? "weighted" : "unweighted"}{" "}
        least squares
      </p>
      {hiddenCount > 0 && (
        <p class="hidden-note" data-testid="summary-hidden-note">
          {formatCount(hiddenCount, "interval")} hidden on the charts only: this summary still
          counts all {formatCount(summary.n_intervals, "interval")}.
        </p>
      )}
      {summary.warnings.length > 0 && (
        <ul class="warning-list" data-testid="summary-warnings">
          {summary.warnings.map((warning) => (
            <li key={warning}>{warning}</li>
          ))}
        </ul>
      )}
    </section>
  );
}
