import { useEffect, useState } from "preact/hooks";

import type { ApiError } from "../../api/client";
import { type DatasetSummary, datasetsApi } from "../../api/datasets-api";
import { formatCount, formatDate } from "../../format/numbers";
import { asApiError } from "../../app/api-error";
import type { FitOptionsDraft } from "../spin-decay/fit-options";
import { FitOptionFields } from "../spin-decay/FitOptionFields";
import { DEFAULT_REFIT_DRAFT, parseRefit, type RefitDraft } from "./job-forms";
import { type SubmitHandler, SubmitRefusal, useJobSubmission } from "./job-submission";
import { SubmitButton, SubmitForm } from "../../components/SubmitForm";

type Datasets =
  | { readonly state: "loading" }
  | { readonly state: "ready"; readonly items: readonly DatasetSummary[] }
  | { readonly state: "failed"; readonly error: ApiError };

function useDatasets(): Datasets {
  const [datasets, setDatasets] = useState<Datasets>({ state: "loading" });
  useEffect(() => {
    const controller = new AbortController();
    datasetsApi.listDatasets(controller.signal).then(
      (list) => setDatasets({ state: "ready", items: list.items }),
      (cause: unknown) => {
        if (!controller.signal.aborted) {
          setDatasets({ state: "failed", error: asApiError(cause, "Datasets could not be read") });
        }
      },
    );
    return () => controller.abort();
  }, []);
  return datasets;
}

interface RefitFormProps {
  readonly onSubmit: SubmitHandler;
}

/** Stored datasets refitted with one set of options (those of the synchronous fit). */
export function RefitForm({ onSubmit }: RefitFormProps) {
  const datasets = useDatasets();
  const [draft, setDraft] = useState<RefitDraft>(DEFAULT_REFIT_DRAFT);
  const { errors, busy, failure, submit, clear } = useJobSubmission(onSubmit);
  const chosen = new Set(draft.datasetIds);

  const toggle = (id: string, on: boolean) =>
    setDraft((d) => ({
      ...d,
      datasetIds: on ? [...d.datasetIds, id] : d.datasetIds.filter((x) => x !== id),
    }));
  const updateOptions = (patch: Partial<FitOptionsDraft>) =>
    setDraft((d) => ({ ...d, options: { ...d.options, ...patch } }));

  const label = () => {
    const n = draft.datasetIds.length;
    return `${n} ${n === 1 ? "dataset" : "datasets"}`;
  };
  return (
    <SubmitForm testId="refit-form" onSubmit={() => void submit(parseRefit(draft), label)}>
      <div class="field">
        <span class="field-label">Datasets</span>
        {datasets.state === "loading" && <p class="hint">Reading the datasets…</p>}
        {datasets.state === "failed" && (
          <p class="field-error">
            {datasets.error.title}: {datasets.error.detail}
          </p>
        )}
        {datasets.state === "ready" && datasets.items.length === 0 && (
          <p class="hint">No stored datasets: upload logs in the Spin decay workspace first.</p>
        )}
        {datasets.state === "ready" && datasets.items.length > 0 && (
          <>
            <div class="dataset-choices" data-testid="refit-datasets">
              {datasets.items.map((dataset) => (
                <label class="checkbox" key={dataset.id}>
                  <input
                    type="checkbox"
                    checked={chosen.has(dataset.id)}
                    onChange={(event) => toggle(dataset.id, event.currentTarget.checked)}
                  />
                  <span class="dataset-choice">
                    {dataset.name}
                    <span class="muted small">
                      {" "}
                      · {formatCount(dataset.intervals.length, "interval")} ·{" "}
                      {formatDate(dataset.created_at)}
                    </span>
                  </span>
                </label>
              ))}
            </div>
            <button
              type="button"
              class="button secondary small-button"
              onClick={() =>
                setDraft((d) => ({
                  ...d,
                  datasetIds:
                    d.datasetIds.length === datasets.items.length
                      ? []
                      : datasets.items.map((x) => x.id),
                }))
              }
            >
              {draft.datasetIds.length === datasets.items.length ? "Choose none" : "Choose all"}
            </button>
          </>
        )}
        {errors["datasets"] && <p class="field-error">{errors["datasets"]}</p>}
      </div>
      <FitOptionFields
        draft={draft.options}
        errors={{
          sigma: errors["options.sigma"],
          lambda: errors["options.lambda"],
          omega0: errors["options.omega0"],
          threshold: errors["options.threshold"],
        }}
        idPrefix="refit"
        testIdPrefix="refit"
        onChange={updateOptions}
      />
      <SubmitRefusal failure={failure} />
      <div class="form-actions">
        <SubmitButton label="Refit" busy={busy} busyLabel="Submitting…" testId="refit-submit" />
        <button
          type="button"
          class="button secondary"
          onClick={() => {
            setDraft((d) => ({ ...DEFAULT_REFIT_DRAFT, datasetIds: d.datasetIds }));
            clear();
          }}
        >
          Defaults
        </button>
      </div>
    </SubmitForm>
  );
}
