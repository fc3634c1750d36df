import { useMemo } from "preact/hooks";

import "./spin-decay.css";

import { orientationHash, spinDecayHash } from "../../app/routing";
import { CopyLink } from "../../components/CopyLink";
import { ProblemMessage } from "../../components/ProblemMessage";
import { downloadText } from "../../browser/download";
import { type Figure, groupColours } from "../../charts/figure";
import type { PlotEvents } from "../../charts/plot";
import { PlotlyChart } from "../../charts/PlotlyChart";
import { formatDate } from "../../format/numbers";
import { DatasetList } from "./DatasetList";
import { exportBaseName, fitToCsv, fitToJson } from "./fit-export";
import { FitOptionsForm } from "./FitOptionsForm";
import { IntervalTable } from "./IntervalTable";
import { optionsSummary } from "./compare";
import { CompareFits } from "./CompareFits";
import { RespinPlanner } from "./RespinPlanner";
import { spinDecayApi } from "./spin-decay-api";
import { type ExcludedPoint, clickedMeasurement, exclusionsOf } from "./outliers";
import { SummaryCard } from "./SummaryCard";
import { UploadPanel } from "./UploadPanel";
import { type ShownFit, type SpinDecayState, useSpinDecay } from "./useSpinDecay";
import { ReportButton } from "../../components/ReportButton";
import { useAction } from "../../app/useAction";
import { DownloadButton } from "../../components/DownloadButton";

function EmptyState() {
  return (
    <section class="card empty-state" data-testid="empty-state">
      <h2>Spin decay</h2>
      <p>
        Upload a log of ω₁ measurements, or load the Salyut-7 example, to fit Ω(t) =
        Ω₀·exp(−(t−t₀)/τ) to every free-motion interval.
      </p>
      <p class="muted">
        CSV with a header row (<code>t_days</code>, <code>t_s</code> or <code>date</code>;{" "}
        <code>omega1_deg_s</code> or <code>omega1_rad_s</code>; optional <code>interval</code>), or
        JSON <code>{'{"name", "intervals": [{"label", "t0", "t_days", "omega1_deg_s"}]}'}</code>.
      </p>
    </section>
  );
}

interface ExclusionBarProps {
  readonly excluded: readonly ExcludedPoint[];
  readonly disabled: boolean;
  readonly onIncludeAll: () => void;
}

/** The shown fit's excluded points, and a refit with all of them back in. */
function ExclusionBar({ excluded, disabled, onIncludeAll }: ExclusionBarProps) {
  return (
    <div class="exclusion-bar" data-testid="exclusion-bar">
      <span>
        {excluded.length === 1 ? "1 point" : `${excluded.length} points`} left out of this fit:{" "}
        <span data-testid="excluded-list">
          {excluded.map((p) => `${p.interval} #${p.index}`).join(", ")}
        </span>
      </span>
      <button
        type="button"
        class="button secondary"
        disabled={disabled}
        data-testid="include-all"
        onClick={onIncludeAll}
      >
        Refit with every point
      </button>
    </div>
  );
}

interface ResultsProps {
  readonly state: SpinDecayState;
  readonly shown: ShownFit;
  readonly datasetName: string;
}

function Results({ state, shown, datasetName }: ResultsProps) {
  const { fit, figures, figuresError } = shown;
  const colours = useMemo(
    () => (figures ? groupColours(figures.decay) : new Map<string, string>()),
    [figures],
  );
  const baseName = exportBaseName(datasetName, fit);
  const refitting = state.busy !== null;
  // A click on a measurement excludes it (or includes it again) and refits; a click on a
  // curve highlights its interval.
  const eventsOf = (figure: Figure | undefined): PlotEvents => ({
    onLegendClick: state.toggleGroup,
    onLegendDoubleClick: state.isolateGroup,
    onXRangeChange: state.setXRange,
    onPointClick: (point) => {
      const measurement = figure ? clickedMeasurement(figure, point) : null;
      if (measurement !== null && !refitting) void state.toggleExcluded(measurement);
      else state.setHighlighted(point.group);
    },
  });
  // The decay and the residuals share the legend's hidden intervals and the x range.
  const linkedChart = (figure: Figure | undefined, testId: string, label: string, name: string) =>
    figure ? (
      <PlotlyChart
        figure={figure}
        testId={testId}
        label={label}
        view={{
          revision: fit.id,
          hiddenGroups: state.hiddenGroups,
          xRange: state.xRange,
          imageName: `${baseName}-${name}`,
        }}
        events={eventsOf(figure)}
      />
    ) : (
      <p class="chart-placeholder muted">{figuresError ?? "Loading chart…"}</p>
    );
  const excluded = exclusionsOf(fit.options);
  const weighted = typeof fit.options["sigma_deg_s"] === "number";
  const { action: report, run: runReport, dismiss: dismissReport } = useAction("Report failed");

  const downloadReport = () =>
    runReport(async () => {
      const html = await spinDecayApi.getFitReport(fit.dataset_id, fit.id);
      downloadText(`${baseName}-report.html`, "text/html", html);
    });

  return (
    <div
      class="results"
      data-testid="fit-results"
      data-fit-id={fit.id}
      data-dataset-id={fit.dataset_id}
    >
      <div class="results-header">
        <div>
          <h1 class="results-title">{datasetName}</h1>
          <p class="muted small">
            Fit {fit.id.slice(0, 8)} · {formatDate(fit.created_at)} · Spinlab {fit.spinlab_version}
          </p>
        </div>
        <div class="results-actions">
          {state.fits.length > 1 && (
            <label class="inline-field">
              <span>Stored fit</span>
              <select
                class="control"
                value={fit.id}
                data-testid="fit-history"
                onChange={(event) => void state.showStoredFit(event.currentTarget.value)}
              >
                {state.fits.map((candidate, index) => (
                  <option key={candidate.id} value={candidate.id}>
                    #{index + 1} · {formatDate(candidate.created_at)} ·{" "}
                    {optionsSummary(candidate.options)}
                  </option>
                ))}
              </select>
            </label>
          )}
          <CopyLink hash={spinDecayHash(fit.dataset_id, fit.id)} />
          <a
            class="button secondary"
            data-testid="identify-damper-link"
            title="Find the damper parameter that reproduces this fit's τ"
            href={orientationHash({
              view: "identify",
              from: { dataset: fit.dataset_id, fit: fit.id, interval: null },
            })}
          >
            Identify damper
          </a>
          <ReportButton
            busy={report.state === "busy"}
            testId="download-report"
            onClick={() => void downloadReport()}
          />
          <DownloadButton
            label="Export CSV"
            fileName={`${baseName}.csv`}
            mimeType="text/csv"
            text={() => fitToCsv(fit)}
            testId="export-csv"
          />
          <DownloadButton
            label="Export JSON"
            fileName={`${baseName}.json`}
            mimeType="application/json"
            text={() => fitToJson(fit)}
            testId="export-json"
          />
        </div>
      </div>

      {report.state === "failed" && (
        <ProblemMessage
          error={report.error}
          context="fit report"
          testId="report-error"
          onDismiss={dismissReport}
        />
      )}

      <SummaryCard
        summary={fit.summary}
        domain={fit.domain}
        weighted={weighted}
        hiddenCount={fit.intervals.filter((iv) => state.hiddenGroups.has(iv.label)).length}
      />

      <div class="chart-grid">
        <section class="card chart-card" aria-labelledby="decay-heading">
          <h2 id="decay-heading">Decay of ω₁</h2>
          {linkedChart(
            figures?.decay,
            "decay-chart",
            "Measured ω₁ and fitted decay curves of every interval",
            "decay",
          )}
          <p class="chart-hint">
            Click a measured point to leave it out and refit (a new fit; this one is kept); a cross
            is an excluded point, click it to include it again.
          </p>
        </section>
        <section class="card chart-card" aria-labelledby="residuals-heading">
          <h2 id="residuals-heading">Residuals</h2>
          {linkedChart(
            figures?.residuals,
            "residuals-chart",
            "Residuals of the fit, per interval",
            "residuals",
          )}
        </section>
      </div>

      {figures?.calendar && (
        <section class="card chart-card" aria-labelledby="calendar-heading">
          <h2 id="calendar-heading">Calendar</h2>
          <PlotlyChart
            figure={figures.calendar}
            testId="calendar-chart"
            label="The log on absolute dates, with the spin-ups and the fitted curves"
            view={{
              revision: fit.id,
              hiddenGroups: state.hiddenGroups,
              xRange: null,
              imageName: `${baseName}-calendar`,
            }}
            events={{
              onLegendClick: state.toggleGroup,
              onLegendDoubleClick: state.isolateGroup,
              onPointClick: (point) => {
                if (point.group === null) return;
                state.isolateGroup(point.group);
                state.setHighlighted(point.group);
              },
            }}
          />
          <p class="chart-hint">
            Click an interval to show only it in the charts above (click again to show every
            interval); the legend hides and shows intervals in every chart.
          </p>
        </section>
      )}

      {excluded.length > 0 && (
        <ExclusionBar
          excluded={excluded}
          disabled={refitting}
          onIncludeAll={() => void state.toggleExcluded("all")}
        />
      )}

      <IntervalTable
        onInclude={refitting ? undefined : (point) => void state.toggleExcluded(point)}
        intervals={fit.intervals}
        colours={colours}
        hiddenGroups={state.hiddenGroups}
        highlighted={state.highlighted}
        onToggle={state.toggleGroup}
        onHighlight={state.setHighlighted}
      />

      <RespinPlanner key={fit.id} fit={fit} baseName={baseName} />

      <CompareFits
        key={`compare-${fit.id}`}
        fit={fit}
        fits={state.fits}
        datasetName={datasetName}
        datasets={state.datasets}
      />
    </div>
  );
}

/** The Spin decay workspace: logs in, τ of every free-motion interval out. */
export default function SpinDecayWorkspace() {
  const state = useSpinDecay();
  const { shown, selectedDataset, busy } = state;

  return (
    <div class="workspace spin-decay" data-testid="spin-decay-workspace">
      <aside class="sidebar">
        <UploadPanel
          busy={busy}
          failures={state.uploadFailures}
          onUpload={(files, options) => void state.upload(files, options)}
          onExample={() => void state.loadExample()}
          onDismissFailure={state.dismissUploadFailure}
        />
        <DatasetList
          datasets={state.datasets}
          state={state.datasetsState}
          error={state.datasetsError}
          selectedId={state.selectedId}
          deleting={busy === "delete"}
          onSelect={(id) => void state.select(id)}
          onDelete={(id) => void state.remove(id)}
        />
        <FitOptionsForm
          draft={state.draft}
          errors={state.fieldErrors}
          domain={shown?.fit.domain ?? null}
          disabled={state.selectedId === null || busy !== null}
          fitting={busy === "fit"}
          onChange={state.updateDraft}
          onSubmit={() => void state.runFit()}
          onReset={state.resetDraft}
        />
      </aside>
      <div class="workspace-main" aria-live="polite" aria-busy={busy === "fit" || busy === "load"}>
        {state.resultsError && <ProblemMessage error={state.resultsError} testId="fit-error" />}
        {shown && selectedDataset ? (
          <Results state={state} shown={shown} datasetName={selectedDataset.name} />
        ) : state.selectedId !== null && busy !== null ? (
          <p class="workspace-status" data-testid="fit-loading">
            Fitting…
          </p>
        ) : (
          state.selectedId === null && <EmptyState />
        )}
      </div>
    </div>
  );
}
