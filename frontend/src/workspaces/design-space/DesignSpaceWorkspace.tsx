import "./design-space.css";

import { ProblemMessage } from "../../components/ProblemMessage";
import { ApproximationErrors } from "./ApproximationErrors";
import { CandidateTable } from "./CandidateTable";
import { MapJob } from "./MapJob";
import { MapResults } from "./MapResults";
import { MapForm, SystemForm } from "./SystemForm";
import { useDesignSpace } from "./useDesignSpace";
import { useWriteAccess } from "../../app/identity";

function EmptyState() {
  return (
    <section class="card empty-state" data-testid="design-empty-state">
      <h2>Design space</h2>
      <p>
        Two coaxial bodies: a spinning solid-rocket motor whose inertia falls as it burns, and a
        body that does not spin. The charge layout fixes the changes Δ_A, Δ_C of the motor's
        inertias; the map shows how the nutation over the burn depends on them (Fig. 3 of the
        paper), and the curves show θ(t) for chosen points (Fig. 4).
      </p>
      <p class="muted">
        The forms hold the paper's §4 example. Compute the map, then click a candidate or a cell.
      </p>
    </section>
  );
}

/** The Design space workspace: the Fig. 3 map of the coaxial bodies and the Fig. 4 curves. */
export default function DesignSpaceWorkspace() {
  const write = useWriteAccess();
  const state = useDesignSpace(write.allowed);
  const { system, mapDraft, map, mapStatus, preset } = state;
  const computing = mapStatus.state === "loading";

  return (
    <div class="workspace design-space" data-testid="design-space-workspace">
      <aside class="sidebar">
        {preset.state === "failed" && (
          <ProblemMessage error={preset.error} context="paper example" testId="preset-error" />
        )}
        {preset.state === "loading" && <p class="workspace-status">Loading the paper example…</p>}
        {mapDraft && (
          <MapForm
            draft={mapDraft}
            errors={state.errors}
            computing={computing}
            disabled={system === null}
            onChange={state.updateMapDraft}
            onSubmit={() => void state.computeMap()}
          />
        )}
        {system && (
          <SystemForm
            draft={system}
            errors={state.errors}
            onChange={state.updateSystem}
            onReset={state.resetToPreset}
          />
        )}
        {system && (
          <CandidateTable
            rows={state.rows}
            errors={state.errors}
            importErrors={state.importErrors}
            onChange={state.updateRow}
            onAdd={state.addRow}
            onRemove={state.removeRow}
            onImport={(file, mode) => void state.importCandidates(file, mode)}
            onDismissImportErrors={state.dismissImportErrors}
          />
        )}
      </aside>
      <div class="workspace-main" aria-live="polite" aria-busy={computing}>
        {mapStatus.state === "failed" && (
          <ProblemMessage error={mapStatus.error} context="design map" testId="map-error" />
        )}
        {mapStatus.state === "refused" && (
          <section class="card ds-refused" role="alert" data-testid="map-refused">
            <p>
              <strong>{mapStatus.error.title}.</strong> {mapStatus.error.detail}
            </p>
            <p class="muted small">
              A map of {mapStatus.request.n_a} × {mapStatus.request.n_c} cells runs as a job on the
              server: its progress shows here, and it keeps running when this page is closed.
            </p>
            <button
              type="button"
              class="button"
              data-testid="run-map-as-job"
              disabled={mapStatus.submitting || !write.allowed}
              title={write.title}
              onClick={() => void state.runAsJob()}
            >
              {mapStatus.submitting ? "Submitting…" : "Run as job"}
            </button>
          </section>
        )}
        {state.mapJobId !== null && (
          <MapJob
            key={state.mapJobId}
            jobId={state.mapJobId}
            onMap={state.showJobMap}
            onDismiss={state.dismissMapJob}
          />
        )}
        {computing && !map && (
          <p class="workspace-status" data-testid="map-loading">
            Integrating every cell of the map…
          </p>
        )}
        {map ? (
          <MapResults state={state} shown={map} />
        ) : (
          !computing && mapStatus.state !== "refused" && state.mapJobId === null && <EmptyState />
        )}
        {preset.state === "ready" && <ApproximationErrors example={preset.value.inputs} />}
      </div>
    </div>
  );
}
