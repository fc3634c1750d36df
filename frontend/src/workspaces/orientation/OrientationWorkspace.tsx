import { PlotlyChart } from "../../charts/PlotlyChart";
import { ProblemMessage } from "../../components/ProblemMessage";
import { useMemo } from "preact/hooks";

import { useWriteAccess } from "../../app/identity";
import { orientationRoute } from "../../app/routing";
import { IdentifyPanel } from "./IdentifyPanel";
import { OrientationResults } from "./OrientationResults";
import { ParameterPanel } from "./ParameterPanel";
import { RequiredMomentsCard } from "./RequiredMomentsCard";
import { useOrientation } from "./useOrientation";
import "./orientation.css";

const NO_GROUPS: ReadonlySet<string> = new Set();

function Introduction() {
  return (
    <section class="card empty-state" data-testid="orientation-empty">
      <h2>Orientation regime</h2>
      <p>
        A spin-stabilised satellite in gravity-gradient orientation: its symmetry axis precesses on
        a cone of half-angle β₀(Ω) about the local vertical (2.3), and a damper brakes the spin.
        Simulate the full equations with the flywheel or the viscous-fluid damper (and an external
        moment about the symmetry axis) to see how closely the averaged decay law follows them, also
        across the resonances, or compute the averaged laws alone.
      </p>
      <p class="muted">
        The band in the chart below is where the exponential law (4.1) applies: above the largest
        resonance of (2.7), and where cos²β₀ ≥ 0.99.
      </p>
    </section>
  );
}

/** The Orientation regime workspace: precession, resonances, damping and the full dynamics. */
export default function OrientationWorkspace() {
  const write = useWriteAccess();
  const state = useOrientation(write.allowed);
  // A link from a fit (`#/orientation/identify?dataset=…&fit=…`) opens the identification.
  const route = useMemo(() => orientationRoute(window.location.hash), []);
  const from = route.view === "identify" ? route.from : null;
  const { shown, beta0, domainWarnings } = state;
  return (
    <div class="workspace orientation" data-testid="orientation-workspace">
      <aside class="sidebar">
        <ParameterPanel
          draft={state.draft}
          errors={state.fieldErrors}
          busy={state.busy}
          presetNotes={state.presetNotes}
          onChange={state.updateDraft}
          onRun={state.run}
          onPreset={state.resetToPreset}
        />
        <IdentifyPanel
          params={state.draft}
          from={from}
          open={route.view === "identify"}
          onSimulate={(damper, satellite) => {
            state.fillDamper(damper, satellite);
            document
              .querySelector<HTMLElement>("[data-testid=orientation-form]")
              ?.scrollIntoView({ block: "start", behavior: "smooth" });
          }}
        />
      </aside>
      <div class="workspace-main" aria-live="polite" aria-busy={state.busy === "run"}>
        {state.error && (
          <ProblemMessage
            error={state.error}
            testId="orientation-problem"
            onDismiss={state.dismissError}
          />
        )}
        {shown ? <OrientationResults state={state} shown={shown} /> : <Introduction />}
        <section class="card chart-card" aria-label="Conical precession">
          <h2>Conical precession and resonances</h2>
          {!shown && domainWarnings.length > 0 && (
            <ul class="warning-list" data-testid="domain-warnings">
              {domainWarnings.map((warning) => (
                <li key={warning}>{warning}</li>
              ))}
            </ul>
          )}
          {beta0 ? (
            <PlotlyChart
              figure={beta0}
              testId="beta0-chart"
              label="Tilt β₀ of the precession axis against the spin rate, with the resonances"
              view={{
                revision: shown ? JSON.stringify(shown.request) : "domain",
                hiddenGroups: NO_GROUPS,
                xRange: null,
                imageName: "beta0",
              }}
            />
          ) : (
            <p class="chart-placeholder muted">Loading chart…</p>
          )}
        </section>
        <RequiredMomentsCard />
      </div>
    </div>
  );
}
