import { formatFixed, formatSignificant, formatWithError, MISSING } from "../../format/numbers";
import type {
  DesignMapSummary,
  MonteCarloSummary,
  RefitSummary,
  ResultSummary as Summary,
  SatelliteSummary,
  WatchRefitSummary,
} from "./result-summary";
import { quantityHelp } from "../../components/help-texts";

const QUANTITY_NAMES: Readonly<Record<string, string>> = {
  tau: "Decay time τ",
  max_theta: "Largest nutation angle θ over the burn",
  final_theta: "Nutation angle θ(T) at burn-out",
  mean_theta2: "Mean of θ² over the burn",
};

function Stat({ label, value, testId }: { label: string; value: string; testId?: string }) {
  return (
    <div class="stat">
      <dt title={quantityHelp(label)} class="has-help">
        {label}
      </dt>
      <dd data-testid={testId}>{value}</dd>
    </div>
  );
}

function withUnit(value: string, unit: string): string {
  return value === MISSING || unit === "" ? value : `${value} ${unit}`;
}

function MonteCarlo({ summary }: { readonly summary: MonteCarloSummary }) {
  const { unit } = summary;
  return (
    <div data-testid="monte-carlo-summary">
      <p class="result-quantity">
        {QUANTITY_NAMES[summary.quantity] ?? summary.quantity}{" "}
        <span class="muted">
          ({summary.model} model, {summary.nSamples.toLocaleString("en-US")} samples, seed{" "}
          {summary.seed ?? MISSING})
        </span>
      </p>
      <dl class="stats">
        <Stat
          label="Mean ± standard deviation"
          value={withUnit(
            summary.std === null
              ? formatSignificant(summary.mean, 4)
              : `${formatSignificant(summary.mean, 4)} ± ${formatSignificant(summary.std, 3)}`,
            unit,
          )}
          testId="mc-mean"
        />
        <Stat
          label="Range"
          value={withUnit(
            `${formatSignificant(summary.min, 4)} – ${formatSignificant(summary.max, 4)}`,
            unit,
          )}
        />
        <Stat
          label="Valid samples"
          value={`${summary.nValid.toLocaleString("en-US")} of ${summary.nSamples.toLocaleString("en-US")}`}
          testId="mc-valid"
        />
      </dl>
      {summary.percentiles.length > 0 && (
        <div class="table-scroll">
          <table class="interval-table percentile-table" data-testid="percentile-table">
            <thead>
              <tr>
                <th scope="col">Percentile</th>
                {summary.percentiles.map((p) => (
                  <th scope="col" class="num" key={p.p}>
                    {p.p} %
                  </th>
                ))}
              </tr>
            </thead>
            <tbody>
              <tr>
                <th scope="row">{unit || "value"}</th>
                {summary.percentiles.map((p) => (
                  <td class="num" key={p.p} data-testid="percentile-value" data-p={p.p}>
                    {formatSignificant(p.value, 4)}
                  </td>
                ))}
              </tr>
            </tbody>
          </table>
        </div>
      )}
      {summary.nInvalid > 0 && (
        <details class="advanced">
          <summary>
            {summary.nInvalid} invalid {summary.nInvalid === 1 ? "sample" : "samples"} (outside the
            physical range)
          </summary>
          <ul class="invalid-list">
            {summary.invalid.map((entry) => (
              <li key={entry.sample}>
                Sample {entry.sample}: {entry.reason}
              </li>
            ))}
          </ul>
        </details>
      )}
    </div>
  );
}

function DesignMap({ summary }: { readonly summary: DesignMapSummary }) {
  const { unit } = summary;
  const [lo, hi] = summary.metricRange;
  return (
    <div data-testid="design-map-summary">
      <p class="result-quantity">
        {QUANTITY_NAMES[summary.metric] ?? summary.metric}{" "}
        <span class="muted">
          over a {summary.nA} × {summary.nC} grid: Δ_A {formatSignificant(summary.deltaARange[0])} …{" "}
          {formatSignificant(summary.deltaARange[1])} kg·m², Δ_C{" "}
          {formatSignificant(summary.deltaCRange[0])} … {formatSignificant(summary.deltaCRange[1])}{" "}
          kg·m²
        </span>
      </p>
      <dl class="stats">
        <Stat
          label="Metric over the map (full equations)"
          value={withUnit(`${formatSignificant(lo, 4)} – ${formatSignificant(hi, 4)}`, unit)}
        />
        <Stat
          label="Constant inertia (Δ_A = Δ_C = 0)"
          value={withUnit(formatSignificant(summary.constantInertiaFull, 4), unit)}
        />
        <Stat label="Slope k = A/C₁ of (4.10)" value={formatSignificant(summary.k, 4)} />
        <Stat
          label="Cells that failed"
          value={`${summary.nFailedCells} of ${(summary.nA * summary.nC).toLocaleString("en-US")}`}
          testId="map-failed-cells"
        />
      </dl>
      {!summary.success && summary.message && <p class="warning">{summary.message}</p>}
      {summary.candidates.length > 0 && (
        <div class="table-scroll">
          <table class="interval-table job-result-table" data-testid="map-candidates">
            <thead>
              <tr>
                <th scope="col">Rank</th>
                <th scope="col">Candidate</th>
                <th scope="col" class="num">
                  Δ_A (kg·m²)
                </th>
                <th scope="col" class="num">
                  Δ_C (kg·m²)
                </th>
                <th scope="col">Region</th>
                <th scope="col" class="num">
                  Full ({unit})
                </th>
                <th scope="col" class="num">
                  Averaged ({unit})
                </th>
              </tr>
            </thead>
            <tbody>
              {summary.candidates.map((c) => (
                <tr key={c.label}>
                  <td>{c.rank}</td>
                  <th scope="row">{c.label}</th>
                  <td class="num">{formatSignificant(c.deltaA, 4)}</td>
                  <td class="num">{formatSignificant(c.deltaC, 4)}</td>
                  <td>{c.region}</td>
                  <td class="num">{formatSignificant(c.metricFull, 4)}</td>
                  <td class="num">{formatSignificant(c.metricAveraged, 4)}</td>
                </tr>
              ))}
            </tbody>
          </table>
        </div>
      )}
    </div>
  );
}

function Refit({ summary }: { readonly summary: RefitSummary }) {
  return (
    <div data-testid="refit-summary">
      <p class="result-quantity">
        {summary.nFitted} of {summary.nDatasets} datasets fitted
        {summary.nRejected > 0 && `, ${summary.nRejected} rejected`}
      </p>
      <div class="table-scroll">
        <table class="interval-table job-result-table" data-testid="refit-items">
          <thead>
            <tr>
              <th scope="col">Dataset</th>
              <th scope="col" class="num">
                Intervals
              </th>
              <th scope="col" class="num">
                Weighted τ (days)
              </th>
              <th scope="col" class="num">
                Mean τ (days)
              </th>
              <th scope="col">Fit</th>
            </tr>
          </thead>
          <tbody>
            {summary.items.map((item) => (
              <tr key={item.datasetId} class={item.error ? "interval-row failed" : "interval-row"}>
                <th scope="row" class="dataset-name" title={`dataset ${item.datasetId}`}>
                  {item.datasetName ?? item.datasetId.slice(0, 8)}
                  {item.datasetName !== null && (
                    <span class="sub muted">{item.datasetId.slice(0, 8)}</span>
                  )}
                </th>
                <td class="num">{item.nIntervals ?? MISSING}</td>
                <td class="num">
                  {formatWithError(item.tauWeightedDays, item.tauWeightedStderrDays, 2)}
                </td>
                <td class="num">{formatFixed(item.tauMeanDays, 2)}</td>
                <td>
                  {item.fitId ? (
                    <span class="muted small">{item.fitId.slice(0, 8)}</span>
                  ) : (
                    <span class="error-text">{item.error ?? "rejected"}</span>
                  )}
                </td>
              </tr>
            ))}
          </tbody>
        </table>
      </div>
      <p class="table-note">
        Each fit is stored with its dataset: the Spin decay workspace lists it under the
        dataset&apos;s stored fits.
      </p>
    </div>
  );
}

function Satellite({ summary }: { readonly summary: SatelliteSummary }) {
  return (
    <div data-testid="satellite-summary">
      <dl class="stats">
        <Stat
          label="τ fitted to ω₁(t), full equations"
          value={withUnit(formatFixed(summary.tauFitDays, 2), "days")}
        />
        <Stat
          label="τ fitted to the averaged law"
          value={withUnit(formatFixed(summary.tauFitAveragedDays, 2), "days")}
        />
        <Stat
          label="Duration"
          value={withUnit(formatSignificant(summary.durationDays, 4), "days")}
        />
        <Stat
          label="Final ω₁"
          value={withUnit(formatSignificant(summary.finalOmega1DegS, 4), "deg/s")}
        />
        <Stat
          label="Drift of h + E_d (relative)"
          value={formatSignificant(summary.invariantDrift, 2)}
        />
        <Stat
          label="Segments · samples · evaluations"
          value={`${summary.segments} · ${summary.samples.toLocaleString("en-US")} · ${summary.nfev.toLocaleString("en-US")}`}
        />
      </dl>
      {!summary.success && summary.message && <p class="warning">{summary.message}</p>}
      {summary.warnings.length > 0 && (
        <ul class="warning-list">
          {summary.warnings.map((w) => (
            <li key={w}>{w}</li>
          ))}
        </ul>
      )}
    </div>
  );
}

function WatchRefit({ summary }: { readonly summary: WatchRefitSummary }) {
  return (
    <div data-testid="watch-refit-summary">
      <dl class="stats">
        <Stat label="Revision refitted" value={String(summary.revision)} />
        <Stat
          label="Points of the current interval"
          value={summary.nPoints.toLocaleString("en-US")}
        />
        <Stat label="τ" value={withUnit(formatFixed(summary.tauDays, 2), "days")} />
        <Stat
          label="Re-spin due after the last measurement"
          value={withUnit(formatFixed(summary.respinDueAfterLastDays, 2), "days")}
        />
      </dl>
      <p class="table-note">
        {summary.stored
          ? "The forecast is stored with the dataset's watch (the Watch workspace shows it)."
          : `The forecast was not stored: ${summary.reason ?? "no reason given"}.`}
      </p>
      {summary.warnings.length > 0 && (
        <ul class="warning-list">
          {summary.warnings.map((w) => (
            <li key={w}>{w}</li>
          ))}
        </ul>
      )}
    </div>
  );
}

/** The headline numbers of a succeeded job's result. */
export function ResultSummary({ summary }: { readonly summary: Summary }) {
  switch (summary.kind) {
    case "monte-carlo":
      return <MonteCarlo summary={summary} />;
    case "design-map":
      return <DesignMap summary={summary} />;
    case "refit":
      return <Refit summary={summary} />;
    case "satellite-simulation":
      return <Satellite summary={summary} />;
    case "watch-refit":
      return <WatchRefit summary={summary} />;
  }
}
