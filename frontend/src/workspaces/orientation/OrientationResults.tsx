import type { XRange } from "../../charts/figure";
import type { Figure } from "../../charts/figure";
import type { PlotEvents } from "../../charts/plot";
import { PlotlyChart } from "../../charts/PlotlyChart";
import { orientationHash } from "../../app/routing";
import { CopyLink } from "../../components/CopyLink";
import { ProblemMessage } from "../../components/ProblemMessage";
import { formatFixed, formatSignificant } from "../../format/numbers";
import type { DecayLaw, Simulation } from "./orientation-api";
import type { OrientationState, Shown, SimulationFigures } from "./useOrientation";
import { Stat } from "./Stat";
import { ReportButton } from "../../components/ReportButton";

const NO_GROUPS: ReadonlySet<string> = new Set();

interface ChartProps {
  readonly title: string;
  readonly figure: Figure;
  readonly testId: string;
  readonly label: string;
  readonly revision: string;
  readonly xRange: XRange | null;
  readonly events?: PlotEvents;
}

function ChartCard({ title, figure, testId, label, revision, xRange, events }: ChartProps) {
  return (
    <section class="card chart-card" aria-label={title}>
      <h2>{title}</h2>
      <PlotlyChart
        figure={figure}
        testId={testId}
        label={label}
        view={{ revision, hiddenGroups: NO_GROUPS, xRange, imageName: testId }}
        events={events ?? {}}
      />
    </section>
  );
}

type ChartOfRun = Pick<ChartProps, "title" | "figure" | "testId" | "label">;

/** The time charts of a simulation, their x ranges linked. */
function simulationCharts(figures: SimulationFigures): readonly ChartOfRun[] {
  const charts: ChartOfRun[] = [
    {
      title: "Spin rate",
      figure: figures.omega,
      testId: "omega-chart",
      label: "ω₁ of the full equations and its trend over the averaged and closed-form laws",
    },
    {
      title: "Orientation error",
      figure: figures.orientationError,
      testId: "orientation-error-chart",
      label: "Angle between the symmetry axis and the local vertical over time",
    },
    {
      title: "Residuals",
      figure: figures.residuals,
      testId: "residuals-chart",
      label: "Full solution minus the averaged law",
    },
  ];
  if (figures.acrossResonance)
    charts.push({
      title: "Across the resonances",
      figure: figures.acrossResonance,
      testId: "across-resonance-chart",
      label:
        "Per-revolution means of the full equations beside the averaged law (2.8) through the resonances, and their relative deviation",
    });
  return charts;
}

function SimulationSummary({ result }: { readonly result: Simulation }) {
  const fluid = result.damper_type === "fluid";
  const across = result.across_resonance;
  const first = result.omega1_deg_s[0];
  const last = result.omega1_deg_s.at(-1);
  return (
    <dl class="stats">
      <Stat
        label="τ fitted to ω₁ (4.2)"
        value={formatFixed(result.fitted_tau_days, 2)}
        unit="days"
        testId="orientation-fitted-tau"
      />
      <Stat
        label="τ fitted to the averaged law"
        value={formatFixed(result.fitted_tau_averaged_days, 2)}
        unit="days"
      />
      {fluid ? (
        <Stat
          label="τ = 1/(εα + k/A) of (3.1)"
          value={formatFixed(result.tau_exponential_days, 2)}
          unit="days"
        />
      ) : (
        <Stat
          label="τ = b²/(εa), κ₂ = 0 limit"
          value={formatFixed(result.tau_exponential_days, 2)}
          unit="days"
        />
      )}
      <Stat
        label="ω₁ start → end"
        value={`${formatFixed(first, 4)} → ${formatFixed(last, 4)}`}
        unit="deg/s"
      />
      <Stat
        label="max |trend − averaged| / averaged"
        value={formatSignificant(result.max_relative_deviation, 2)}
        testId="orientation-deviation"
      />
      {fluid ? (
        <Stat label="drift of h + E_d − W" value={formatSignificant(result.invariant_drift, 2)} />
      ) : (
        <Stat label="drift of h + E_d" value={formatSignificant(result.invariant_drift, 2)} />
      )}
      {across && (
        <Stat
          label="deviation from (2.8) before → after a resonance"
          value={`${formatSignificant(across.max_deviation_before, 2)} → ${formatSignificant(
            across.max_deviation_after,
            2,
          )}`}
          testId="orientation-crossing-deviation"
        />
      )}
      <Stat label="β₀ at Ω(0)" value={formatFixed(result.beta0_initial_deg, 3)} unit="deg" />
      <Stat
        label="synchronous limit"
        value={formatFixed(result.synchronous_limit_days, 2)}
        unit="days"
      />
    </dl>
  );
}

function DecayLawSummary({ result }: { readonly result: DecayLaw }) {
  const tau = result.tau_days_local;
  return (
    <dl class="stats">
      <Stat
        label="local τ start → end"
        value={`${formatFixed(tau[0], 2)} → ${formatFixed(tau.at(-1), 2)}`}
        unit="days"
        testId="orientation-local-tau"
      />
      <Stat
        label="τ = 1/(εα) of (3.1)"
        value={formatFixed(result.fluid?.tau_days ?? result.flywheel?.tau_exponential_days, 2)}
        unit="days"
      />
      <Stat
        label="Ω start → end"
        value={`${formatFixed(result.omega_deg_s[0], 4)} → ${formatFixed(result.omega_deg_s.at(-1), 4)}`}
        unit="deg/s"
      />
      <Stat
        label="synchronous limit"
        value={formatFixed(result.synchronous_limit_days, 2)}
        unit="days"
      />
      {result.evolution && (
        <Stat
          label="resonances passed (2.7)"
          value={
            result.evolution.passages.length === 0
              ? "none"
              : `${result.evolution.passages.length}, the first at ${formatFixed(
                  result.evolution.passages[0]?.t_days,
                  2,
                )} d`
          }
          testId="orientation-resonances-passed"
        />
      )}
    </dl>
  );
}

interface ResultsProps {
  readonly state: OrientationState;
  readonly shown: Shown;
}

/** The shown result: its figures, its key numbers, and what can be done with it. */
export function OrientationResults({ state, shown }: ResultsProps) {
  const revision = JSON.stringify(shown.request);
  const linked: PlotEvents = { onXRangeChange: state.setXRange };
  const warnings = shown.result.warnings;
  return (
    <div class="results" data-testid="orientation-results" data-kind={shown.kind}>
      <div class="results-header">
        <div>
          <h1 class="results-title">
            {shown.kind === "simulation" ? "Full equations (1.1)–(1.2)" : "Averaged decay law"}
          </h1>
          <p class="muted small">
            λ = {shown.request.lambda}, ω₀ = {shown.request.omega0_deg_s} deg/s, Ω(0) ={" "}
            {shown.request.omega_initial_deg_s} deg/s, {shown.request.duration_days} days,{" "}
            {shown.request.damper.type} damper
          </p>
        </div>
        <div class="results-actions">
          {shown.analysisId !== null && (
            <CopyLink hash={orientationHash({ view: "analysis", analysis: shown.analysisId })} />
          )}
          {shown.kind === "simulation" && (
            <button
              type="button"
              class="button secondary"
              disabled={state.busy !== null}
              data-testid="send-to-spin-decay"
              title="Store the simulated ω₁ as a dataset and fit it in the Spin decay workspace"
              onClick={state.sendToSpinDecay}
            >
              {state.busy === "send" ? "Sending…" : "Send ω₁ to Spin decay"}
            </button>
          )}
          <ReportButton
            busy={state.busy === "report"}
            disabled={state.busy !== null}
            testId="download-report"
            onClick={state.downloadReport}
          />
          <button
            type="button"
            class="button secondary"
            data-testid="export-csv"
            onClick={state.exportCsv}
          >
            Export CSV
          </button>
        </div>
      </div>

      {state.actionError && (
        <ProblemMessage
          error={state.actionError}
          testId="orientation-action-error"
          onDismiss={state.dismissActionError}
        />
      )}

      <section class="card summary-card" aria-label="Summary" data-testid="orientation-summary">
        <h2>Summary</h2>
        {shown.kind === "simulation" ? (
          <SimulationSummary result={shown.result} />
        ) : (
          <DecayLawSummary result={shown.result} />
        )}
        {shown.kind === "decay-law" && (
          <p class="muted small">
            The averaged law alone: the full equations of the fluid damper need its whole tensor R
            (Model: full equations).
          </p>
        )}
        {warnings.length > 0 && (
          <ul class="warning-list" data-testid="orientation-warnings">
            {warnings.map((warning) => (
              <li key={warning}>{warning}</li>
            ))}
          </ul>
        )}
      </section>

      <div class="chart-grid orientation-charts">
        {shown.kind === "simulation" ? (
          simulationCharts(shown.figures).map((chart) => (
            <ChartCard
              key={chart.testId}
              {...chart}
              revision={revision}
              xRange={state.xRange}
              events={linked}
            />
          ))
        ) : (
          <ChartCard
            title="Averaged spin decay"
            figure={shown.figures.decay}
            testId="decay-law-chart"
            label="Ω(t) of the averaged law and its local decay time"
            revision={revision}
            xRange={null}
          />
        )}
      </div>
    </div>
  );
}
