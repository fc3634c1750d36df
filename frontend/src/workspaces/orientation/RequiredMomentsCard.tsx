// §4's check of the ⟨m₁⟩ term of (2.9): how large an external moment about the symmetry axis
// would have to be, alone and with no damper, to give an observed decay time τ. The paper
// rules out the eddy-current and the non-potential aerodynamic moments by order of magnitude;
// this card gives the magnitude to set beside such estimates, its figure and its report.

import { useState } from "preact/hooks";

import type { ApiError } from "../../api/client";
import { downloadText } from "../../browser/download";
import { type Figure, parseFigure } from "../../charts/figure";
import { PlotlyChart } from "../../charts/PlotlyChart";
import { NumberField } from "../../components/NumberField";
import { ProblemMessage } from "../../components/ProblemMessage";
import { formatSignificant } from "../../format/numbers";
import {
  type RequiredMoments,
  type RequiredMomentsRequest,
  orientationApi,
} from "./orientation-api";
import {
  DEFAULT_REQUIRED_MOMENTS,
  type RequiredMomentsDraft,
  type RequiredMomentsErrors,
  type RequiredMomentsField,
  requiredMomentsRequest,
} from "./required-moments-form";
import { Stat } from "./Stat";

import { ReportButton } from "../../components/ReportButton";
import { SubmitButton, SubmitForm } from "../../components/SubmitForm";
import { asApiError, fieldErrorOf } from "../../app/api-error";

const NO_GROUPS: ReadonlySet<string> = new Set();

interface Answered {
  readonly request: RequiredMomentsRequest;
  readonly answer: RequiredMoments;
  readonly figure: Figure;
}

// The request's field names, as the form's: a 422 of the route marks the field it names.
const FORM_FIELDS: Readonly<Record<string, RequiredMomentsField>> = {
  tau_days: "tau",
  omega_initial_deg_s: "omegaInitial",
  interval_days: "interval",
  a_kg_m2: "a",
};

export function RequiredMomentsCard() {
  const [draft, setDraft] = useState<RequiredMomentsDraft>(DEFAULT_REQUIRED_MOMENTS);
  const [errors, setErrors] = useState<RequiredMomentsErrors>({});
  const [busy, setBusy] = useState<"compute" | "report" | null>(null);
  const [error, setError] = useState<ApiError | null>(null);
  const [shown, setShown] = useState<Answered | null>(null);
  const fieldOf = (field: RequiredMomentsField) => ({
    id: `moments-${field}`,
    testId: `moments-${field}`,
    value: draft[field],
    error: errors[field],
    onInput: (value: string) => setDraft((d) => ({ ...d, [field]: value })),
  });

  const compute = async () => {
    const parsed = requiredMomentsRequest(draft);
    if (!parsed.ok) {
      setErrors(parsed.errors);
      return;
    }
    setErrors({});
    setError(null);
    setBusy("compute");
    try {
      const answer = await orientationApi.requiredMoments(parsed.request);
      const figure = parseFigure(answer.figures?.["omega"], "figures.omega");
      setShown({ request: parsed.request, answer, figure });
    } catch (raw) {
      setShown(null);
      const apiError = asApiError(raw);
      const named = fieldErrorOf(apiError, (field) =>
        field === null ? null : (FORM_FIELDS[field] ?? null),
      );
      if (named !== null) setErrors(named);
      setError(apiError);
    } finally {
      setBusy(null);
    }
  };

  const downloadReport = async () => {
    if (shown === null) return;
    setBusy("report");
    try {
      const html = await orientationApi.report("required-moments", shown.request);
      const { tau_days } = shown.request;
      downloadText(`spinlab-required-moments-tau-${String(tau_days)}d.html`, "text/html", html);
    } catch (raw) {
      setError(asApiError(raw));
    } finally {
      setBusy(null);
    }
  };

  return (
    <section
      class="card required-moments"
      aria-label="External moments that would explain τ"
      data-testid="required-moments"
    >
      <h2>Could an external moment explain τ?</h2>
      <p class="muted small">
        §4 rules out the eddy-current moment of the Earth’s magnetic field and the non-potential
        aerodynamic moment by order of magnitude. For an observed τ, this is how large either kind
        would have to be, alone and with no damper: a linear moment −kω₁ or a constant one about the
        symmetry axis.
      </p>
      <SubmitForm testId="moments-form" class="moments-form" onSubmit={() => void compute()}>
        <NumberField {...fieldOf("tau")} label="Observed τ" unit="days" />
        <NumberField {...fieldOf("omegaInitial")} label="Ω₀ at the start" unit="deg/s" />
        <NumberField {...fieldOf("interval")} label="Interval T" unit="days" />
        <NumberField
          {...fieldOf("a")}
          label="Axial inertia A"
          unit="kg·m²"
          hint="Optional: to answer in N·m·s and N·m"
          placeholder="optional"
        />
        <div class="moments-actions">
          <SubmitButton
            label="Compute moments"
            busy={busy === "compute"}
            busyLabel="Computing…"
            disabled={busy !== null}
            testId="moments-run"
          />
        </div>
      </SubmitForm>
      {error && (
        <ProblemMessage
          error={error}
          context="required moments"
          testId="moments-problem"
          onDismiss={() => setError(null)}
        />
      )}
      {shown && (
        <MomentsAnswer
          shown={shown}
          reportBusy={busy === "report"}
          disabled={busy !== null}
          onReport={() => void downloadReport()}
        />
      )}
    </section>
  );
}

function MomentsAnswer({
  shown,
  reportBusy,
  disabled,
  onReport,
}: {
  readonly shown: Answered;
  readonly reportBusy: boolean;
  readonly disabled: boolean;
  readonly onReport: () => void;
}) {
  const { answer, figure } = shown;
  const share = answer.constant_largest_gap_deg_s / Math.abs(answer.omega_initial_deg_s);
  return (
    <div class="moments-answer" data-testid="moments-answer">
      <dl class="stats">
        <Stat
          label="linear moment, k/A"
          value={formatSignificant(answer.linear_per_day, 4)}
          unit="1/day"
          testId="moments-linear"
        />
        {answer.linear_n_m_s !== null && (
          <Stat
            label="linear moment, k"
            value={formatSignificant(answer.linear_n_m_s, 4)}
            unit="N·m·s"
            testId="moments-linear-si"
          />
        )}
        <Stat
          label="constant moment, M_c/A"
          value={formatSignificant(answer.constant_deg_s_per_day, 4)}
          unit="deg/s per day"
          testId="moments-constant"
        />
        {answer.constant_n_m !== null && (
          <Stat
            label="constant moment, M_c"
            value={formatSignificant(answer.constant_n_m, 4)}
            unit="N·m"
            testId="moments-constant-si"
          />
        )}
        <Stat
          label="largest gap, line − (4.2)"
          value={formatSignificant(answer.constant_largest_gap_deg_s, 3)}
          unit="deg/s"
          testId="moments-gap"
        />
      </dl>
      <p class="small" data-testid="moments-reading">
        The linear moment gives the exponential (4.1) itself. A constant moment brakes along a
        straight line to the same Ω at the end of the interval:{" "}
        {formatSignificant(answer.constant_largest_gap_at_days, 3)} days in, it is{" "}
        {formatSignificant(answer.constant_largest_gap_deg_s, 3)} deg/s (
        {formatSignificant(100 * share, 2)}% of Ω₀) away from it, so rates measured more precisely
        than that tell the two apart.
      </p>
      <PlotlyChart
        figure={figure}
        testId="moments-chart"
        label="Ω over the interval under either external moment alone, beside the exponential"
        view={{
          revision: JSON.stringify(shown.request),
          hiddenGroups: NO_GROUPS,
          xRange: null,
          imageName: "required-moments",
        }}
      />
      <div class="results-actions">
        <ReportButton
          busy={reportBusy}
          disabled={disabled}
          testId="moments-report"
          onClick={onReport}
        />
      </div>
    </div>
  );
}
