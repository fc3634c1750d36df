import { useState } from "preact/hooks";

import { ApiError } from "../../api/client";
import { downloadText } from "../../browser/download";
import { type Figure, parseFigure } from "../../charts/figure";
import { PlotlyChart } from "../../charts/PlotlyChart";
import { NumberField } from "../../components/NumberField";
import { ProblemMessage } from "../../components/ProblemMessage";
import { formatDate, formatFixed, formatPValue } from "../../format/numbers";
import {
  DEFAULT_PLANNER,
  type PlannerDraft,
  type PlannerField,
  type RespinPlan,
  parsePlanner,
  plannerFieldOf,
  reportQuery,
  respinRequest,
} from "./respin-plan";
import { type Fit, spinDecayApi } from "./spin-decay-api";
import { ReportButton } from "../../components/ReportButton";
import { SubmitForm } from "../../components/SubmitForm";
import { asApiError } from "../../app/api-error";

/** The forecast has no legend groups to hide; one set, so that a render does not redraw it. */
const NO_HIDDEN: ReadonlySet<string> = new Set();

type PlanState =
  | { readonly state: "idle" | "loading" }
  | { readonly state: "ready"; readonly plan: RespinPlan; readonly figure: Figure }
  | { readonly state: "failed"; readonly error: ApiError };

function Schedule({ plan }: { readonly plan: RespinPlan }) {
  if (plan.schedule.length === 0) {
    return <p class="muted">No spin-up is due within the horizon.</p>;
  }
  return (
    <div class="table-scroll">
      <table class="interval-table" data-testid="respin-schedule">
        <thead>
          <tr>
            <th scope="col">Spin-up</th>
            <th scope="col" class="num">
              Day
            </th>
            <th scope="col" class="num" title="Median |Ω| just before the spin-up">
              Rate before <span class="unit">deg/s</span>
            </th>
            <th scope="col" class="num">
              Rate after <span class="unit">deg/s</span>
            </th>
            <th scope="col" class="num">
              Δω <span class="unit">deg/s</span>
            </th>
            <th
              scope="col"
              class="num"
              title="Probability that |Ω| left the domain in the free interval that ends here"
            >
              P(left domain before)
            </th>
          </tr>
        </thead>
        <tbody>
          {plan.schedule.map((event, index) => (
            <tr key={event.date} data-testid="respin-event">
              <th scope="row">
                #{index + 1} · {formatDate(event.date)}
              </th>
              <td class="num">{formatFixed(event.after_days, 2)}</td>
              <td class="num">{formatFixed(event.rate_before_deg_s, 4)}</td>
              <td class="num">{formatFixed(event.rate_after_deg_s, 4)}</td>
              <td class="num">{formatFixed(event.delta_omega_mean_deg_s, 4)}</td>
              <td class="num">{formatPValue(event.p_exit_before)}</td>
            </tr>
          ))}
        </tbody>
      </table>
    </div>
  );
}

interface RespinPlannerProps {
  readonly fit: Fit;
  readonly baseName: string;
}

/**
 * The re-spin planner on the shown fit: τ from the spread of the intervals' τ, the current
 * rate and date from the last interval's fitted curve, the forecast of |Ω| with its band and
 * the spin-up schedule from `POST /planning/respin` (the server draws the figure).
 */
export function RespinPlanner({ fit, baseName }: RespinPlannerProps) {
  const [draft, setDraft] = useState<PlannerDraft>(DEFAULT_PLANNER);
  const [errors, setErrors] = useState<Partial<Record<PlannerField, string>>>({});
  const [plan, setPlan] = useState<PlanState>({ state: "idle" });
  const [report, setReport] = useState<"idle" | "loading">("idle");
  const update = (patch: Partial<PlannerDraft>) => setDraft((d) => ({ ...d, ...patch }));

  const run = async () => {
    const parsed = parsePlanner(draft);
    if (!parsed.ok) {
      setErrors(parsed.errors);
      return;
    }
    setErrors({});
    setPlan({ state: "loading" });
    try {
      const answer = await spinDecayApi.planRespin(respinRequest(fit, parsed));
      const figure = parseFigure(answer.figures?.["forecast"], "figures.forecast");
      setPlan({ state: "ready", plan: answer, figure });
    } catch (error) {
      const apiError = asApiError(error, "Re-spin plan failed");
      const field = plannerFieldOf(apiError.field);
      if (field !== null) setErrors({ [field]: apiError.detail || apiError.title });
      setPlan({ state: "failed", error: apiError });
    }
  };

  const downloadReport = async () => {
    const parsed = parsePlanner(draft);
    if (!parsed.ok) return;
    setReport("loading");
    try {
      const html = await spinDecayApi.getFitReport(fit.dataset_id, fit.id, reportQuery(parsed));
      downloadText(`${baseName}-respin-report.html`, "text/html", html);
    } catch (error) {
      setPlan({ state: "failed", error: asApiError(error, "Re-spin plan failed") });
    } finally {
      setReport("idle");
    }
  };

  const shown = plan.state === "ready" ? plan.plan : null;
  return (
    <section class="card" aria-labelledby="respin-heading" data-testid="respin-planner">
      <h2 id="respin-heading">Re-spin planner</h2>
      <p class="hint">
        Spin-up dates that keep |Ω| inside the applicability domain with the chosen confidence per
        free interval, by Monte Carlo over τ (the mean and spread of this fit's intervals), from the
        last interval's fitted rate.
      </p>
      <SubmitForm class="planner-form" onSubmit={() => void run()}>
        <NumberField
          id="respin-horizon"
          testId="respin-horizon"
          label="Horizon (days)"
          value={draft.horizon}
          error={errors.horizon}
          onInput={(horizon) => update({ horizon })}
        />
        <NumberField
          id="respin-confidence"
          testId="respin-confidence"
          label="Confidence (%)"
          value={draft.confidence}
          error={errors.confidence}
          onInput={(confidence) => update({ confidence })}
        />
        <NumberField
          id="respin-restored"
          testId="respin-restored"
          label="Restored rate (deg/s)"
          value={draft.restored}
          placeholder={`Ω_max, ${formatFixed(fit.domain.omega_max_deg_s, 4)}`}
          error={errors.restored}
          onInput={(restored) => update({ restored })}
        />
        <button
          type="submit"
          class="button primary"
          disabled={plan.state === "loading"}
          data-testid="plan-respin"
        >
          {plan.state === "loading" ? "Planning…" : "Plan re-spins"}
        </button>
        {shown && (
          <ReportButton
            busy={report === "loading"}
            testId="respin-report"
            label="Report with this plan"
            onClick={() => void downloadReport()}
          />
        )}
      </SubmitForm>
      {plan.state === "failed" && (
        <ProblemMessage
          error={plan.error}
          context="re-spin plan"
          testId="respin-error"
          onDismiss={() => setPlan({ state: "idle" })}
        />
      )}
      {plan.state === "ready" && (
        <div data-testid="respin-result">
          <div class="planner-facts">
            <span>
              Spin-ups in {formatFixed(plan.plan.horizon_days, 0)} days:{" "}
              <strong data-testid="respin-count">{plan.plan.n_spinups}</strong>
            </span>
            <span>
              First after <strong>{formatFixed(plan.plan.first_spinup_days, 2)} d</strong>, then
              every{" "}
              <strong data-testid="respin-cadence">
                {formatFixed(plan.plan.cadence_days, 2)} d
              </strong>
            </span>
            <span>
              Total Δω <strong>{formatFixed(plan.plan.total_delta_omega_deg_s, 3)} deg/s</strong>
            </span>
            <span title="Per free interval, the largest probability that |Ω| leaves the domain before the next spin-up">
              P(leave domain between spin-ups) ≤{" "}
              <strong>{formatPValue(plan.plan.p_exit_max)}</strong>
            </span>
            <span>
              τ = {formatFixed(plan.plan.tau_mean_days, 2)} ±{" "}
              {formatFixed(plan.plan.tau_std_days, 2)} d ({plan.plan.tau_distribution})
            </span>
          </div>
          {plan.plan.warnings.map((warning) => (
            <p key={warning} class="warning">
              {warning}
            </p>
          ))}
          <PlotlyChart
            figure={plan.figure}
            testId="respin-chart"
            label="Forecast of |Ω| with its prediction band and the planned spin-ups"
            view={{
              revision: `${fit.id}-${plan.plan.horizon_days}-${plan.plan.confidence}-${plan.plan.omega_restored_deg_s}`,
              hiddenGroups: NO_HIDDEN,
              xRange: null,
              imageName: `${baseName}-respin`,
            }}
          />
          <Schedule plan={plan.plan} />
        </div>
      )}
    </section>
  );
}
