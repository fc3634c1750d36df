import { parseFigure, type Figure } from "../../charts/figure";
import { PlotlyChart } from "../../charts/PlotlyChart";
import { ProblemMessage } from "../../components/ProblemMessage";
import { hashFor } from "../../app/routing";
import { formatDate, formatFixed, formatSignificant, formatWithError } from "../../format/numbers";
import { bandText, dueText, STATUS_TITLES, type WatchSummary } from "./watch-api";
import { useWatchList, type StreamState } from "./useWatchList";
import "./watch.css";

const NO_HIDDEN_GROUPS: ReadonlySet<string> = new Set();

const STREAM_TEXT: Readonly<Record<StreamState, string>> = {
  connecting: "Connecting to the event stream…",
  live: "Live: updated as measurements arrive",
  reconnecting: "Event stream interrupted, reconnecting…",
  closed: "Event stream closed: reload the page to follow the updates",
};

function trendFigure(item: WatchSummary): Figure | null {
  if (item.tau_trend_figure === null || item.tau_trend_figure === undefined) return null;
  try {
    return parseFigure(item.tau_trend_figure, "tau_trend_figure");
  } catch {
    return null;
  }
}

function WatchCard({ item }: { readonly item: WatchSummary }) {
  const latest = item.latest;
  const fitLink = hashFor({ id: "spin-decay" }, { dataset: item.dataset_id });
  const figure = trendFigure(item);
  const band = bandText(item.respin_interval_in_days);
  const [tauLow, tauHigh] = latest?.tau_ci95_days ?? [null, null];
  const tauError =
    latest?.tau_days != null && tauLow != null && tauHigh != null ? (tauHigh - tauLow) / 2 : null;
  return (
    <li
      class={`card watch-card status-${item.status}`}
      data-testid="watch-card"
      data-dataset-id={item.dataset_id}
      data-status={item.status}
    >
      <div class="watch-card-head">
        <span class="watch-status-dot" aria-hidden="true" />
        <a class="watch-name" href={fitLink} title="Open the dataset's fit in Spin decay">
          {item.name}
        </a>
        <span class="watch-status" data-testid="watch-status">
          {STATUS_TITLES[item.status]}
        </span>
      </div>
      <dl class="stats watch-stats">
        <div class="stat">
          <dt>Next spin-up</dt>
          <dd data-testid="watch-due">{dueText(item.respin_due_in_days)}</dd>
          {band !== null && <dd class="muted">crossing {band}</dd>}
          {latest?.respin_due_at && (
            <dd class="muted">due {formatDate(latest.respin_due_at)} UTC</dd>
          )}
        </div>
        <div class="stat">
          <dt>Latest rate ω₁ (fitted)</dt>
          <dd data-testid="watch-rate">
            {latest ? `${formatSignificant(latest.omega1_deg_s, 3)} deg/s` : "—"}
          </dd>
          {latest && (
            <dd class="muted">
              measured {formatSignificant(latest.omega1_measured_deg_s, 3)} deg/s on{" "}
              {formatDate(latest.last_measurement_at)}
            </dd>
          )}
        </div>
        <div class="stat">
          <dt>τ of the current interval</dt>
          <dd data-testid="watch-tau">
            {latest ? `${formatWithError(latest.tau_days, tauError, 2)} days` : "—"}
          </dd>
          {latest && (
            <dd class="muted" data-testid="watch-revision">
              interval {latest.interval_label}, {latest.n_points} points, revision {latest.revision}
            </dd>
          )}
        </div>
      </dl>
      <div class="watch-trend">
        <p class="watch-trend-title">
          τ of successive intervals (95 % intervals), threshold{" "}
          {latest ? `${formatFixed(latest.threshold_deg_s, 4)} deg/s` : "—"}
        </p>
        {figure !== null && item.tau_trend.length > 0 ? (
          <PlotlyChart
            figure={figure}
            testId="watch-trend"
            label={`τ trend of ${item.name}`}
            view={{
              revision: `${item.dataset_id}-${item.n_refits}`,
              hiddenGroups: NO_HIDDEN_GROUPS,
              xRange: null,
              imageName: `tau-trend-${item.dataset_id}`,
            }}
          />
        ) : (
          <p class="muted">No refit yet.</p>
        )}
      </div>
      <a class="button secondary watch-open" href={fitLink} data-testid="watch-open-fit">
        Open the fit in Spin decay
      </a>
    </li>
  );
}

/** The Watch workspace: every watched dataset, its next spin-up and τ trend, kept live. */
export default function WatchWorkspace() {
  const state = useWatchList();
  const items = state.list?.items ?? [];
  return (
    <div class="workspace watch" data-testid="watch-workspace">
      <div class="workspace-main" aria-live="polite">
        <div class="watch-header">
          <h2>Watched datasets</h2>
          <span class="watch-stream" data-testid="watch-stream" data-state={state.stream}>
            {STREAM_TEXT[state.stream]}
          </span>
        </div>
        {state.error !== null && <ProblemMessage error={state.error} testId="watch-problem" />}
        {state.list !== null && items.length === 0 && (
          <div class="card empty-state" data-testid="watch-empty">
            <h2>No dataset is watched</h2>
            <p>
              A watched dataset is refitted after every append and its next spin-up forecast: watch
              one with <code>PUT /api/v1/datasets/&#123;id&#125;/watch</code> (see the API docs),
              and it appears here.
            </p>
          </div>
        )}
        {items.length > 0 && (
          <ul class="watch-grid" data-testid="watch-list">
            {items.map((item) => (
              <WatchCard key={item.dataset_id} item={item} />
            ))}
          </ul>
        )}
      </div>
    </div>
  );
}
