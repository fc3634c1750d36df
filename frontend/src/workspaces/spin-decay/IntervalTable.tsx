import type { IntervalFit } from "../../api/types";
import {
  MISSING,
  formatDate,
  formatFixed,
  formatRange,
  formatWithError,
} from "../../format/numbers";

interface IntervalTableProps {
  readonly intervals: readonly IntervalFit[];
  readonly colours: ReadonlyMap<string, string>;
  readonly hiddenGroups: ReadonlySet<string>;
  readonly highlighted: string | null;
  readonly onToggle: (label: string) => void;
  readonly onHighlight: (label: string | null) => void;
}

function outsideCount(interval: IntervalFit): string {
  const outside = interval.outside_domain.filter(Boolean).length;
  return outside === 0 ? "none" : `${outside} of ${interval.outside_domain.length}`;
}

function respin(interval: IntervalFit): string {
  if (interval.respin_date) return formatDate(interval.respin_date);
  if (interval.respin_after_days !== null) {
    return `day ${formatFixed(interval.respin_after_days, 1)}`;
  }
  return MISSING;
}

function ciMethods(intervals: readonly IntervalFit[]): string {
  return [...new Set(intervals.map((interval) => interval.ci_method).filter(Boolean))].join(", ");
}

/** Per-interval results of the fit (4.2); the checkbox shows or hides the interval's traces. */
export function IntervalTable(props: IntervalTableProps) {
  const { intervals, colours, hiddenGroups, highlighted, onToggle, onHighlight } = props;
  const withPaper = intervals.some((interval) => interval.paper_tau_days != null);
  const weighted = intervals.some((interval) => interval.chi2_reduced !== null);
  const methods = ciMethods(intervals);

  return (
    <section class="card table-card" aria-labelledby="intervals-heading">
      <h2 id="intervals-heading">Intervals</h2>
      <div class="table-scroll">
        <table class="interval-table" data-testid="interval-table">
          <thead>
            <tr>
              <th scope="col">Interval</th>
              <th scope="col">t₀</th>
              <th scope="col" class="num">N</th>
              <th scope="col" class="num">
                Ω₀ <span class="unit">deg/s</span>
              </th>
              <th scope="col" class="num">
                τ <span class="unit">days</span>
              </th>
              <th scope="col" class="num" title={methods ? `Method: ${methods}` : undefined}>
                95% CI of τ
              </th>
              {withPaper && (
                <th scope="col" class="num">
                  Paper τ <span class="unit">days</span>
                </th>
              )}
              <th scope="col" class="num" title="√(L/N), the paper's quality measure">
                σ <span class="unit">deg/s</span>
              </th>
              {weighted && (
                <th scope="col" class="num">
                  χ²/dof
                </th>
              )}
              <th scope="col" class="num">Outside domain</th>
              <th scope="col">Re-spin</th>
              <th scope="col">Warnings</th>
            </tr>
          </thead>
          <tbody>
            {intervals.map((interval) => {
              const visible = !hiddenGroups.has(interval.label);
              const colour = colours.get(interval.label);
              const classes = [
                "interval-row",
                highlighted === interval.label ? "highlighted" : "",
                visible ? "" : "hidden-interval",
                interval.success ? "" : "failed",
              ].filter(Boolean);
              return (
                <tr
                  key={interval.label}
                  class={classes.join(" ")}
                  data-testid="interval-row"
                  data-label={interval.label}
                  onMouseEnter={() => onHighlight(interval.label)}
                  onMouseLeave={() => onHighlight(null)}
                >
                  <th scope="row">
                    <label class="interval-toggle">
                      <input
                        type="checkbox"
                        checked={visible}
                        aria-label={`Show interval ${interval.label} in the charts`}
                        data-testid="interval-visible"
                        onChange={() => onToggle(interval.label)}
                      />
                      <span
                        class="swatch"
                        style={colour ? { backgroundColor: colour } : undefined}
                        aria-hidden="true"
                      />
                      {interval.label}
                    </label>
                  </th>
                  <td>{formatDate(interval.t0)}</td>
                  <td class="num">{interval.n_points}</td>
                  <td class="num">
                    {formatWithError(interval.omega0_deg_s, interval.omega0_stderr_deg_s, 3)}
                  </td>
                  <td class="num tau" data-testid="tau-value">
                    {formatWithError(interval.tau_days, interval.tau_stderr_days, 2)}
                  </td>
                  <td class="num">{formatRange(interval.tau_ci95_days, 2)}</td>
                  {withPaper && (
                    <td class="num paper" data-testid="paper-tau-value">
                      {formatFixed(interval.paper_tau_days, 2)}
                    </td>
                  )}
                  <td class="num">
                    {formatFixed(interval.sigma_deg_s, 3)}
                    {interval.paper_sigma_deg_s != null && (
                      <span class="paper-note"> (paper {formatFixed(interval.paper_sigma_deg_s, 3)})</span>
                    )}
                  </td>
                  {weighted && <td class="num">{formatFixed(interval.chi2_reduced, 2)}</td>}
                  <td class="num">{outsideCount(interval)}</td>
                  <td data-testid="respin-value">{respin(interval)}</td>
                  <td class="warnings">
                    {!interval.success && interval.message && (
                      <span class="warning error-text">{interval.message}</span>
                    )}
                    {interval.warnings.map((warning) => (
                      <span key={warning} class="warning">
                        {warning}
                      </span>
                    ))}
                  </td>
                </tr>
              );
            })}
          </tbody>
        </table>
      </div>
      {methods && <p class="table-note">95% CI of τ: {methods}.</p>}
    </section>
  );
}
