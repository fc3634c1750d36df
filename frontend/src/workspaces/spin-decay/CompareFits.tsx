import { useState } from "preact/hooks";

import { ApiError } from "../../api/client";
import type { DatasetSummary } from "../../api/datasets-api";
import { type Figure, parseFigure } from "../../charts/figure";
import type { PlotView } from "../../charts/plot";
import { PlotlyChart } from "../../charts/PlotlyChart";
import { ProblemMessage } from "../../components/ProblemMessage";
import { formatDate } from "../../format/numbers";
import {
  type FitComparison,
  MAX_COMPARED,
  comparedIds,
  comparisonCells,
  optionsSummary,
  summaryDifference,
} from "./compare";
import { type Fit, spinDecayApi } from "./spin-decay-api";
import { asApiError } from "../../app/api-error";

/** No legend group of the comparison figures is hidden from outside. */
const NO_HIDDEN: ReadonlySet<string> = new Set();

interface Candidate {
  readonly id: string;
  readonly text: string;
}

type CompareState =
  | { readonly state: "idle" | "loading" }
  | {
      readonly state: "ready";
      readonly comparison: FitComparison;
      readonly tau: Figure;
      readonly differences: Figure;
    }
  | { readonly state: "failed"; readonly error: ApiError };

/** The view of a chart of `comparison`: drawn again for another set of fits. */
function comparisonView(comparison: FitComparison, chart: string): PlotView {
  return {
    revision: comparison.fits.map((f) => f.fit_id).join(","),
    hiddenGroups: NO_HIDDEN,
    xRange: null,
    imageName: `spinlab-fit-comparison-${chart}`,
  };
}

function candidateOf(fit: Fit, index: number, datasetName: string): Candidate {
  return {
    id: fit.id,
    text: `${datasetName} #${index + 1} · ${formatDate(fit.created_at)} · ${optionsSummary(fit.options)}`,
  };
}

interface CompareFitsProps {
  readonly fit: Fit;
  readonly fits: readonly Fit[];
  readonly datasetName: string;
  readonly datasets: readonly DatasetSummary[];
}

/**
 * The shown fit (the reference) beside other stored fits: of this dataset with other options,
 * or of other datasets. τ with its interval per interval in one chart and one table, and the
 * differences from the reference with their uncertainty (`POST /fits/compare`).
 */
export function CompareFits({ fit, fits, datasetName, datasets }: CompareFitsProps) {
  const [chosen, setChosen] = useState<readonly string[]>([]);
  const [others, setOthers] = useState<readonly Candidate[]>([]);
  const [otherDataset, setOtherDataset] = useState<string>("");
  const [result, setResult] = useState<CompareState>({ state: "idle" });

  const own = fits
    .map((candidate, index) => candidateOf(candidate, index, datasetName))
    .filter((candidate) => candidate.id !== fit.id);
  const known = new Map([...own, ...others].map((c) => [c.id, c]));
  const toggle = (id: string) =>
    setChosen((previous) =>
      previous.includes(id)
        ? previous.filter((x) => x !== id)
        : [...previous, id].slice(0, MAX_COMPARED - 1),
    );

  const loadDataset = async (datasetId: string) => {
    setOtherDataset(datasetId);
    if (datasetId === "") return;
    const name = datasets.find((d) => d.id === datasetId)?.name ?? datasetId;
    try {
      const list = await spinDecayApi.listFits(datasetId);
      setOthers((previous) => [
        ...previous.filter((c) => !list.items.some((f) => f.id === c.id)),
        ...list.items.map((candidate, index) => candidateOf(candidate, index, name)),
      ]);
    } catch (error) {
      setResult({ state: "failed", error: asApiError(error, "Comparison failed") });
    }
  };

  const run = async () => {
    setResult({ state: "loading" });
    try {
      const comparison = await spinDecayApi.compareFits(comparedIds(fit.id, chosen));
      setResult({
        state: "ready",
        comparison,
        tau: parseFigure(comparison.figures?.["tau"], "figures.tau"),
        differences: parseFigure(comparison.figures?.["differences"], "figures.differences"),
      });
    } catch (error) {
      setResult({ state: "failed", error: asApiError(error, "Comparison failed") });
    }
  };

  const otherDatasets = datasets.filter((d) => d.id !== fit.dataset_id);
  const ready = result.state === "ready" ? result : null;
  return (
    <section class="card" aria-labelledby="compare-heading" data-testid="compare-fits">
      <h2 id="compare-heading">Compare fits</h2>
      <p class="hint">
        The shown fit (#1) beside other stored fits: τ per interval (matched by label) and the
        differences from #1, with the standard error of each difference.
      </p>
      <div class="compare-picker">
        <fieldset>
          <legend>Fits to compare with #1</legend>
          {own.length === 0 && others.length === 0 && (
            <p class="muted small">
              No other fit yet: refit this dataset with other options, or pick another dataset.
            </p>
          )}
          {[...own, ...others].map((candidate) => (
            <label key={candidate.id} class="checkbox">
              <input
                type="checkbox"
                checked={chosen.includes(candidate.id)}
                data-testid="compare-candidate"
                data-fit-id={candidate.id}
                onChange={() => toggle(candidate.id)}
              />
              {candidate.text}
            </label>
          ))}
        </fieldset>
        {otherDatasets.length > 0 && (
          <label class="inline-field">
            <span>Fits of another dataset</span>
            <select
              class="control"
              value={otherDataset}
              data-testid="compare-dataset"
              onChange={(event) => void loadDataset(event.currentTarget.value)}
            >
              <option value="">—</option>
              {otherDatasets.map((d) => (
                <option key={d.id} value={d.id}>
                  {d.name}
                </option>
              ))}
            </select>
          </label>
        )}
        <button
          type="button"
          class="button primary"
          disabled={chosen.length === 0 || result.state === "loading"}
          data-testid="compare-run"
          onClick={() => void run()}
        >
          {result.state === "loading"
            ? "Comparing…"
            : chosen.length === 0
              ? "Compare fits"
              : `Compare ${chosen.length + 1} fits`}
        </button>
      </div>
      {result.state === "failed" && (
        <ProblemMessage
          error={result.error}
          context="comparison"
          testId="compare-error"
          onDismiss={() => setResult({ state: "idle" })}
        />
      )}
      {ready && (
        <div data-testid="compare-result">
          {ready.comparison.warnings.map((warning) => (
            <p key={warning} class="warning">
              {warning}
            </p>
          ))}
          <div class="chart-grid">
            <PlotlyChart
              figure={ready.tau}
              testId="compare-tau-chart"
              label="τ with its 95% interval per interval, one colour per fit"
              view={comparisonView(ready.comparison, "tau")}
            />
            <PlotlyChart
              figure={ready.differences}
              testId="compare-differences-chart"
              label="Differences of τ from the reference fit with their 95% intervals"
              view={comparisonView(ready.comparison, "differences")}
            />
          </div>
          <div class="table-scroll">
            <table class="interval-table" data-testid="compare-table">
              <thead>
                <tr>
                  <th scope="col">Interval</th>
                  {ready.comparison.fits.map((f, k) => (
                    <th
                      key={f.fit_id}
                      scope="col"
                      class="num"
                      title={`${f.dataset_name}: ${f.options_text}`}
                    >
                      #{k + 1} τ <span class="unit">days, 95% CI</span>
                      <span class="sub">{known.get(f.fit_id)?.text ?? f.dataset_name}</span>
                    </th>
                  ))}
                  {ready.comparison.fits.slice(1).map((f, k) => (
                    <th key={`d-${f.fit_id}`} scope="col" class="num">
                      Δτ #{k + 2} − #1 <span class="unit">days, 95% CI, p</span>
                    </th>
                  ))}
                </tr>
              </thead>
              <tbody>
                {ready.comparison.intervals.map((interval) => {
                  const cells = comparisonCells(interval);
                  return (
                    <tr key={interval.label} data-testid="compare-row" data-label={interval.label}>
                      <th scope="row">{interval.label}</th>
                      {cells.taus.map((cell, k) => (
                        <td key={k} class="num">
                          {cell.tau}
                          <span class="sub">{cell.ci}</span>
                        </td>
                      ))}
                      {cells.differences.map((cell, k) => (
                        <td key={`d-${k}`} class="num" data-testid="compare-delta">
                          {cell.delta}
                          <span class="sub">
                            {cell.ci} · p {cell.p.startsWith("<") ? cell.p : `= ${cell.p}`}
                          </span>
                        </td>
                      ))}
                    </tr>
                  );
                })}
              </tbody>
            </table>
          </div>
          <p class="table-note">
            Weighted mean τ:{" "}
            {ready.comparison.fits.slice(1).map((f, k) => {
              const difference = ready.comparison.summary_differences[k];
              return (
                <span key={f.fit_id}>
                  {k > 0 && "; "}#{k + 2} − #1 = {difference ? summaryDifference(difference) : "—"}
                </span>
              );
            })}
            .
          </p>
        </div>
      )}
    </section>
  );
}
