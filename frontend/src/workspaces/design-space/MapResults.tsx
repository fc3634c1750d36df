import { useMemo, useRef, useState } from "preact/hooks";

import { designSpaceHash } from "../../app/routing";
import { downloadText } from "../../browser/download";
import { CopyLink } from "../../components/CopyLink";
import { groupColours } from "../../charts/figure";
import type { Chart } from "../../charts/plot";
import { PlotlyChart } from "../../charts/PlotlyChart";
import { ProblemMessage } from "../../components/ProblemMessage";
import { formatFixed, formatSignificant } from "../../format/numbers";
import { rankedToCsv } from "./candidates-csv";
import type { CurvePoint, RankedCandidate } from "./coaxial-api";
import { coaxialApi, REGION_TEXT } from "./coaxial-api";
import { curvesToCsv, mapBaseName, mapToCsv } from "./design-export";
import { type DesignSpaceState, type ShownMap } from "./useDesignSpace";
import { ReportButton } from "../../components/ReportButton";
import { useAction } from "../../app/useAction";
import { Segmented } from "../../components/Segmented";
import { DownloadButton } from "../../components/DownloadButton";

const NO_GROUPS: ReadonlySet<string> = new Set();

function markerColours(shown: ShownMap): Map<string, string> {
  const colours = new Map<string, string>();
  for (const trace of shown.figure.data) {
    const meta = trace["meta"];
    const marker = trace["marker"];
    if (
      typeof meta === "object" &&
      meta !== null &&
      (meta as Record<string, unknown>)["role"] === "candidate" &&
      typeof marker === "object" &&
      marker !== null
    ) {
      const label = (meta as Record<string, unknown>)["label"];
      const colour = (marker as Record<string, unknown>)["color"];
      if (typeof label === "string" && typeof colour === "string") colours.set(label, colour);
    }
  }
  return colours;
}

interface RankedTableProps {
  readonly candidates: readonly RankedCandidate[];
  readonly colours: ReadonlyMap<string, string>;
  readonly selected: readonly CurvePoint[];
  readonly metricUnit: string;
  readonly reference: number | null | undefined;
  readonly onToggle: (label: string) => void;
}

/** The candidates by rank with their region and metric; a click shows or hides the curve. */
function RankedTable(props: RankedTableProps) {
  const { candidates, colours, selected, metricUnit, reference, onToggle } = props;
  const shown = new Set(selected.map((p) => p.label));
  if (candidates.length === 0) {
    return <p class="muted small">No candidates: add some to rank them by (4.9).</p>;
  }
  return (
    <div class="table-scroll">
      <table class="interval-table" data-testid="ranked-table">
        <thead>
          <tr>
            <th scope="col">#</th>
            <th scope="col">Candidate</th>
            <th scope="col" class="num">
              Δ_A <span class="unit">kg·m²</span>
            </th>
            <th scope="col" class="num">
              Δ_C <span class="unit">kg·m²</span>
            </th>
            <th scope="col" class="num">
              Δ_A/A − Δ_C/C₁
            </th>
            <th scope="col">Region</th>
            <th scope="col" class="num">
              Full equations <span class="unit">{metricUnit}</span>
            </th>
            <th scope="col" class="num">
              Averaged <span class="unit">{metricUnit}</span>
            </th>
            <th scope="col" class="num">
              vs. constant inertia
            </th>
          </tr>
        </thead>
        <tbody>
          {candidates.map((c) => (
            <tr
              key={c.label}
              class={`interval-row ds-ranked-row${shown.has(c.label) ? " highlighted" : ""}`}
              data-testid="ranked-row"
              data-label={c.label}
              data-rank={c.rank}
              data-region={c.region}
            >
              <td class="num">{c.rank}</td>
              <th scope="row">
                <button
                  type="button"
                  class="interval-toggle link-button"
                  aria-pressed={shown.has(c.label)}
                  title="Show or hide its θ(t) curve"
                  data-testid="ranked-toggle"
                  onClick={() => onToggle(c.label)}
                >
                  <span class="swatch" style={{ background: colours.get(c.label) }} />
                  {c.label}
                </button>
              </th>
              <td class="num">{formatSignificant(c.delta_a, 4)}</td>
              <td class="num">{formatSignificant(c.delta_c, 4)}</td>
              <td class="num">{formatFixed(c.criterion, 4)}</td>
              <td title={REGION_TEXT[c.region].title}>{REGION_TEXT[c.region].short}</td>
              <td class="num">{formatSignificant(c.metric_full, 4)}</td>
              <td class="num">{formatSignificant(c.metric_averaged, 4)}</td>
              <td class="num">
                {typeof reference === "number" && typeof c.metric_full === "number" && reference > 0
                  ? `${formatFixed((c.metric_full / reference - 1) * 100, 1)} %`
                  : "—"}
              </td>
            </tr>
          ))}
        </tbody>
      </table>
    </div>
  );
}

interface MapResultsProps {
  readonly state: DesignSpaceState;
  readonly shown: ShownMap;
}

/** The computed map, its ranked candidates and the θ(t) panel of the chosen points. */
export function MapResults({ state, shown }: MapResultsProps) {
  const mapChart = useRef<Chart | null>(null);
  const curvesChart = useRef<Chart | null>(null);
  // Many oscillating θ(t) hide one another: the envelope (a maximum a period) compares them.
  const [envelope, setEnvelope] = useState(false);
  const report = useAction();
  const image = useAction();
  const { result } = shown;
  const baseName = mapBaseName(result);
  const colours = useMemo(() => markerColours(shown), [shown]);
  const curves = state.curves;
  const curveColours = useMemo(
    () =>
      curves.state === "ready" ? groupColours(curves.value.figure) : new Map<string, string>(),
    [curves],
  );

  const downloadReport = () =>
    report.run(async () => {
      const request = state.reportRequest();
      if (request === null) return;
      const html = await coaxialApi.getDesignMapReport(request);
      downloadText(`${baseName}-report.html`, "text/html", html);
    });

  const savePng = (chart: Chart | null, name: string) =>
    image.run(async () => {
      if (chart === null) throw new Error("the chart is not drawn yet");
      await chart.downloadImage(name);
    });

  return (
    <div
      class={state.candidatesChanged ? "results stale" : "results"}
      data-testid="map-results"
      data-revision={shown.revision}
      data-stale={state.candidatesChanged}
    >
      <div class="results-header">
        <div>
          <h1 class="results-title">Design map</h1>
          <p class="muted small">
            {result.grid.delta_a.length} × {result.grid.delta_c.length} cells · k = A/C₁ ={" "}
            {formatSignificant(result.k, 4)} · constant inertia:{" "}
            {formatSignificant(result.constant_inertia.metric_full, 4)} {result.metric_unit}
            {result.n_failed_cells > 0 && ` · ${result.n_failed_cells} cells failed`}
          </p>
        </div>
        <div class="results-actions">
          {shown.address && <CopyLink hash={designSpaceHash(shown.address)} />}
          <ReportButton
            busy={report.action.state === "busy"}
            testId="download-report"
            onClick={() => void downloadReport()}
          />
          <DownloadButton
            label="Map CSV"
            fileName={`${baseName}.csv`}
            mimeType="text/csv"
            text={() => mapToCsv(result)}
            testId="map-export-csv"
          />
          <DownloadButton
            label="Candidates CSV"
            fileName={`${baseName}-candidates.csv`}
            mimeType="text/csv"
            text={() => rankedToCsv(result.candidates)}
            testId="ranked-export-csv"
          />
          <button
            type="button"
            class="button secondary"
            data-testid="map-export-png"
            onClick={() => void savePng(mapChart.current, baseName)}
          >
            Map PNG
          </button>
        </div>
      </div>
      {report.action.state === "failed" && (
        <ProblemMessage
          error={report.action.error}
          context="design-map report"
          testId="report-error"
          onDismiss={report.dismiss}
        />
      )}
      {image.action.state === "failed" && (
        <ProblemMessage
          error={image.action.error}
          context="image export"
          onDismiss={image.dismiss}
        />
      )}

      {state.candidatesChanged && (
        <p class="stale-note" role="status" data-testid="map-stale">
          Out of date: the candidates changed since this map was computed. The map and the ranking
          below show the earlier list; compute the map again to rank the new one.
        </p>
      )}
      <section class="card chart-card" aria-labelledby="ds-map-chart-heading">
        <h2 id="ds-map-chart-heading">Metric over the design plane</h2>
        <p class="hint">
          Click a numbered candidate or any cell to show its θ(t) below; click again to hide it.
        </p>
        <PlotlyChart
          figure={shown.figure}
          testId="map-chart"
          label="Design map: the metric over Δ_C and Δ_A, with the line Δ_A = k·Δ_C and the candidates"
          chartRef={mapChart}
          view={{
            revision: shown.revision,
            hiddenGroups: NO_GROUPS,
            xRange: null,
            imageName: baseName,
          }}
          events={{ onPointClick: state.onMapClick }}
        />
      </section>

      <section class="card" aria-labelledby="ds-ranked-heading">
        <h2 id="ds-ranked-heading">
          Candidates by rank <span class="count">{result.candidates.length}</span>
        </h2>
        <RankedTable
          candidates={result.candidates}
          colours={colours}
          selected={state.points}
          metricUnit={result.metric_unit}
          reference={result.constant_inertia.metric_full}
          onToggle={state.toggleCandidate}
        />
      </section>

      <section
        class="card chart-card"
        aria-labelledby="ds-curves-heading"
        data-testid="curve-panel"
      >
        <div class="ds-panel-header">
          <h2 id="ds-curves-heading">
            θ(t) of the chosen points <span class="count">{state.points.length}</span>
          </h2>
          <div class="results-actions">
            <button
              type="button"
              class="button secondary"
              disabled={curves.state !== "ready"}
              data-testid="curves-export-csv"
              onClick={() => {
                if (curves.state === "ready") {
                  downloadText(
                    `${baseName}-curves.csv`,
                    "text/csv",
                    curvesToCsv(curves.value.result.curves),
                  );
                }
              }}
            >
              Curves CSV
            </button>
            <button
              type="button"
              class="button secondary"
              disabled={curves.state !== "ready"}
              data-testid="curves-export-png"
              onClick={() => void savePng(curvesChart.current, `${baseName}-curves`)}
            >
              Curves PNG
            </button>
            <button
              type="button"
              class="button secondary"
              disabled={state.points.length === 0}
              data-testid="curves-clear"
              onClick={state.clearPoints}
            >
              Clear
            </button>
          </div>
        </div>
        {state.points.length > 0 && (
          <ul class="ds-chips" aria-label="Chosen points">
            {state.points.map((p) => (
              <li key={p.label} class="ds-chip" data-testid="curve-chip" data-label={p.label}>
                <span
                  class="swatch"
                  style={{
                    background:
                      curveColours.get(p.label) ?? colours.get(p.label) ?? "var(--border-strong)",
                  }}
                />
                {p.rank !== null && p.rank !== undefined ? `${p.rank}: ` : ""}
                {p.label}
                <button
                  type="button"
                  class="link-button"
                  aria-label={`Hide ${p.label}`}
                  onClick={() => state.removePoint(p.label)}
                >
                  ×
                </button>
              </li>
            ))}
          </ul>
        )}
        {curves.state === "failed" && (
          <ProblemMessage error={curves.error} context="θ(t) curves" testId="curves-error" />
        )}
        {curves.state === "ready" && curves.value.envelope !== null && (
          <Segmented<boolean>
            label="How θ(t) is drawn"
            value={envelope}
            segments={[
              { value: false, label: "Each curve", testId: "curves-view-curves" },
              { value: true, label: "Per-period envelope", testId: "curves-view-envelope" },
            ]}
            onChange={setEnvelope}
          />
        )}
        {curves.state === "ready" ? (
          <PlotlyChart
            figure={
              envelope && curves.value.envelope !== null
                ? curves.value.envelope
                : curves.value.figure
            }
            testId="curves-chart"
            label="Nutation angle θ(t) of the chosen points: full equations and approximations"
            chartRef={curvesChart}
            view={{
              revision: `${shown.revision}-curves${envelope ? "-envelope" : ""}`,
              hiddenGroups: NO_GROUPS,
              xRange: null,
              imageName: `${baseName}-curves`,
            }}
          />
        ) : (
          <p class="chart-placeholder muted" data-testid="curves-placeholder">
            {curves.state === "loading"
              ? "Integrating…"
              : "Click a candidate or a cell of the map to see θ(t) under the full equations, " +
                "with the averaged (4.4) and Fresnel (3.10) approximations."}
          </p>
        )}
      </section>
    </div>
  );
}
