import { useEffect, useState } from "preact/hooks";

import type { ApiError } from "../../api/client";
import type { DatasetSummary } from "../../api/datasets-api";
import { ProblemMessage } from "../../components/ProblemMessage";
import { formatDate } from "../../format/numbers";

interface DatasetListProps {
  readonly datasets: readonly DatasetSummary[];
  readonly state: "loading" | "ready" | "failed";
  readonly error: ApiError | null;
  readonly selectedId: string | null;
  readonly deleting: boolean;
  readonly onSelect: (id: string) => void;
  readonly onDelete: (id: string) => void;
}

function plural(count: number, one: string, many: string): string {
  return `${count} ${count === 1 ? one : many}`;
}

/** The stored datasets; deleting takes a second click on the same button to confirm. */
export function DatasetList(props: DatasetListProps) {
  const { datasets, state, error, selectedId, deleting, onSelect, onDelete } = props;
  const [confirming, setConfirming] = useState<string | null>(null);

  useEffect(() => {
    if (confirming === null) return undefined;
    const timer = setTimeout(() => setConfirming(null), 4000);
    return () => clearTimeout(timer);
  }, [confirming]);

  return (
    <section class="card" aria-labelledby="datasets-heading">
      <h2 id="datasets-heading">
        Datasets {state === "ready" && <span class="count">{datasets.length}</span>}
      </h2>
      {error && <ProblemMessage error={error} testId="datasets-error" />}
      {state === "loading" && <p class="muted">Loading…</p>}
      {state === "ready" && datasets.length === 0 && (
        <p class="muted" data-testid="datasets-empty">
          No datasets stored yet.
        </p>
      )}
      <ul class="dataset-list" data-testid="dataset-list" data-state={state}>
        {datasets.map((dataset) => {
          const selected = dataset.id === selectedId;
          return (
            <li
              key={dataset.id}
              class={selected ? "dataset-item selected" : "dataset-item"}
              data-testid="dataset-item"
              data-dataset-id={dataset.id}
            >
              <button
                type="button"
                class="dataset-select"
                aria-pressed={selected}
                onClick={() => onSelect(dataset.id)}
              >
                <span class="dataset-name">{dataset.name}</span>
                <span class="dataset-meta">
                  {plural(dataset.intervals.length, "interval", "intervals")} ·{" "}
                  {plural(dataset.n_points, "point", "points")} · {dataset.format.toUpperCase()} ·{" "}
                  <span class="nowrap">{formatDate(dataset.created_at)}</span>
                </span>
              </button>
              <button
                type="button"
                class={confirming === dataset.id ? "icon-button danger confirming" : "icon-button"}
                disabled={deleting}
                aria-label={`Delete ${dataset.name}`}
                title={confirming === dataset.id ? "Click again to delete" : "Delete"}
                data-testid="dataset-delete"
                onClick={() => {
                  if (confirming === dataset.id) {
                    setConfirming(null);
                    onDelete(dataset.id);
                  } else {
                    setConfirming(dataset.id);
                  }
                }}
              >
                {confirming === dataset.id ? "Delete?" : "✕"}
              </button>
            </li>
          );
        })}
      </ul>
    </section>
  );
}
