import { Fragment } from "preact";
import { useState } from "preact/hooks";

import type { IntervalFit } from "./spin-decay-api";
import {
  MISSING,
  formatDate,
  formatFixed,
  formatRange,
  formatWithError,
} from "../../format/numbers";
import { hasStatistics, statisticRows } from "./fit-statistics";
import { type ExcludedPoint, excludedIndices } from "./outliers";

interface IntervalTableProps {
  readonly intervals: readonly IntervalFit[];
  readonly colours: ReadonlyMap<string, string>;
  readonly hiddenGroups: ReadonlySet<string>;
  readonly highlighted: string | null;
  readonly onToggle: (label: string) => void;
  readonly onHighlight: (label: string | null) => void;
  /** Include an excluded point again (a refit); absent while a fit is running. */
  readonly onInclude?: (point: ExcludedPoint) => void;
}

interface DetailsProps {
  readonly interval: IntervalFit;
  readonly columns: number;
  readonly classes: string;
  readonly onInclude?: (point: ExcludedPoint) => void;
}

/** The interval's full statistics (as the report's table), and its excluded points. */
function StatisticsDetails({ interval, columns, classes, onInclude }: DetailsProps) {
  const excluded = excludedIndices(interval);
  return (
    <tr class={`${classes} details-row`} data-testid="interval-statistics">
      <td colSpan={columns}>
        <dl class="fit-statistics">
          {statisticRows(interval).map((row) => (
            <div key={row.key} data-stat={row.key} title={row.help}>
              <dt>{row.label}</dt>
              <dd>{row.value}</dd>
            </div>
          ))}
        </dl>
        {excluded.length > 0 && (
          <ul
            class="excluded-points"
            aria-label={`Excluded points of ${intervalName(interval.label)}`}
          >
            {excluded.map((index) => (
              <li key={index} data-testid="excluded-point" data-index={index}>
                #{index}: t − t₀ = {formatFixed(interval.t_days[index], 3)} d, ω₁ ={" "}
                {formatFixed(interval.omega1_deg_s[index], 4)} deg/s, residual{" "}
                {formatFixed(interval.residuals_deg_s[index], 4)} deg/s{" "}
                <button
                  type="button"
                  class="button link"
                  disabled={onInclude === undefined}
                  data-testid="include-point"
                  onClick={() => onInclude?.({ interval: interval.label, index })}
                >
                  Include again
                </button>
              </li>
            ))}
          </ul>
        )}
      </td>
    </tr>
  );
}

function outsideCount(interval: IntervalFit): string {
  const outside = interval.outside_domain.filter(Boolean).length;
  return outside === 0 ? "none" : `${outside} of ${interval.outside_domain.length}`;
}

function Respin({ interval }: { readonly interval: IntervalFit }) {
  const day = interval.respin_after_days;
  const dayText = day === null ? null : `day ${formatFixed(day, 1)}`;
  if (interval.respin_date) {
    return (
      <>
        <span title={formatDate(interval.respin_date)}>
          {formatDate(interval.respin_date, { time: false })}
        </span>
        {dayText && <span class="sub">{dayText}</span>}
      </>
    );
  }
  return <>{dayText ?? MISSING}</>;
}

function ciMethods(intervals: readonly IntervalFit[]): string {
  return [...new Set(intervals.map((interval) => interval.ci_method).filter(Boolean))].join(", ");
}

/** "interval 3" for a label "3"; a label that already says "interval" as it is. */
function intervalName(label: string): string {
  return /^interval/i.test(label) ? label : `interval ${label}`;
}

/** Per-interval results of the fit (4.2); the checkbox shows or hides the interval's traces. */
export function IntervalTable(props: IntervalTableProps) {
  const { intervals, colours, hiddenGroups, highlighted, onToggle, onHighlight, onInclude } = props;
  const [expanded, setExpanded] = useState<ReadonlySet<string>>(new Set());
  const toggleDetails = (label: string) =>
    setExpanded((previous) => {
      const next = new Set(previous);
      if (!next.delete(label)) next.add(label);
      return next;
    });
  const withStatistics = intervals.some(hasStatistics);
  const withPaper = intervals.some((interval) => interval.paper_tau_days != null);
  const withDates = intervals.some((interval) => interval.t0 !== null);
  const weighted = intervals.some((interval) => interval.chi2_reduced !== null);
  const methods = ciMethods(intervals);
  const columns =
    8 + Number(withDates) + Number(withPaper) + Number(weighted) + Number(withStatistics);

  return (
    <section class="card table-card" aria-labelledby="intervals-heading">
      <h2 id="intervals-heading">Intervals</h2>
      <div class="table-scroll">
        <table class="interval-table" data-testid="interval-table">
          <thead>
            <tr>
              <th
                scope="col"
                title="Tick to show an interval on the charts; hiding it does not take it out of the fit or the summary"
              >
                Interval <span class="unit">(shown on charts)</span>
              </th>
              {withDates && <th scope="col">t₀</th>}
              <th scope="col" class="num">
                N
              </th>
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
              <th scope="col" class="num">
                Outside domain
              </th>
              <th scope="col" title="When the fitted rate falls below the re-spin threshold">
                Re-spin
              </th>
              {withStatistics && (
                <th
                  scope="col"
                  title="Correlation, covariance, AIC/BIC, Wald and profile intervals, runs test, Durbin–Watson, leverage"
                >
                  Statistics
                </th>
              )}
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
              const notes = [
                ...(!interval.success && interval.message ? [interval.message] : []),
                ...interval.warnings,
              ];
              return (
                <Fragment key={interval.label}>
                  <tr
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
                          aria-label={`Show ${intervalName(interval.label)} on the charts (the summary still counts it)`}
                          title="Shows or hides the interval on the charts only: the fit and the summary count every interval"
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
                    {withDates && <td>{formatDate(interval.t0)}</td>}
                    <td class="num" data-testid="n-points">
                      {interval.n_fitted != null && interval.n_fitted !== interval.n_points ? (
                        <span title="Points fitted of the interval's points: the others are excluded">
                          {interval.n_fitted} of {interval.n_points}
                        </span>
                      ) : (
                        interval.n_points
                      )}
                    </td>
                    <td class="num">
                      {formatWithError(interval.omega0_deg_s, interval.omega0_stderr_deg_s, 3)}
                    </td>
                    <td class="num tau" data-testid="tau-value">
                      {formatWithError(interval.tau_days, interval.tau_stderr_days, 2)}
                    </td>
                    <td class="num">
                      {formatRange(interval.tau_ci95_days, 2)}
                      {interval.tau_ci95_scaled_days != null && (
                        <span
                          class="sub"
                          data-testid="tau-ci-scaled"
                          title="With the measurement σ scaled by √χ²ᵣ, i.e. estimated from the residuals"
                        >
                          σ·√χ²ᵣ: {formatRange(interval.tau_ci95_scaled_days, 2)}
                        </span>
                      )}
                    </td>
                    {withPaper && (
                      <td class="num paper" data-testid="paper-tau-value">
                        {formatFixed(interval.paper_tau_days, 2)}
                      </td>
                    )}
                    <td class="num">
                      {formatFixed(interval.sigma_deg_s, 3)}
                      {interval.paper_sigma_deg_s != null && (
                        <span class="paper-note">
                          paper {formatFixed(interval.paper_sigma_deg_s, 3)}
                        </span>
                      )}
                    </td>
                    {weighted && <td class="num">{formatFixed(interval.chi2_reduced, 2)}</td>}
                    <td class="num">{outsideCount(interval)}</td>
                    <td class="respin" data-testid="respin-value">
                      <Respin interval={interval} />
                    </td>
                    {withStatistics && (
                      <td>
                        {hasStatistics(interval) && (
                          <button
                            type="button"
                            class="button link"
                            aria-expanded={expanded.has(interval.label)}
                            data-testid="toggle-statistics"
                            onClick={() => toggleDetails(interval.label)}
                          >
                            {expanded.has(interval.label) ? "Hide" : "Show"}
                          </button>
                        )}
                      </td>
                    )}
                  </tr>
                  {expanded.has(interval.label) && (
                    <StatisticsDetails
                      interval={interval}
                      columns={columns}
                      classes={classes.join(" ")}
                      onInclude={onInclude}
                    />
                  )}
                  {notes.length > 0 && (
                    <tr class={`${classes.join(" ")} notes-row`} data-testid="interval-warnings">
                      <td colSpan={columns}>
                        {notes.map((note) => (
                          <span
                            key={note}
                            class={interval.success ? "warning" : "warning error-text"}
                          >
                            {note}
                          </span>
                        ))}
                      </td>
                    </tr>
                  )}
                </Fragment>
              );
            })}
          </tbody>
        </table>
      </div>
      {methods && <p class="table-note">95% CI of τ: {methods}.</p>}
    </section>
  );
}
