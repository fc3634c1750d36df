// Damper identification: the one damper parameter that reproduces a fitted τ through the
// averaged law, with its interval from τ's; "Simulate with this damper" puts it into the
// simulation form. Opened from a stored fit by `#/orientation/identify?dataset=…&fit=…`.

import { useState } from "preact/hooks";

import type { ApiError } from "../../api/client";
import { type IdentifyFrom, orientationHash, replaceHash } from "../../app/routing";
import { NumberField } from "../../components/NumberField";
import { ProblemMessage } from "../../components/ProblemMessage";
import { formatSignificant } from "../../format/numbers";
import {
  DEFAULT_IDENTIFY,
  FREE_LABELS,
  FREE_PARAMETERS,
  type FreeParameter,
  type IdentifyDraft,
  type IdentifyErrors,
  type IdentifyField,
  identifiedDamper,
  identifyRequest,
} from "./identify-form";
import { type Damper, type Identification, orientationApi } from "./orientation-api";
import type { Law, ParamsDraft } from "./orientation-params";

import { SubmitButton, SubmitForm } from "../../components/SubmitForm";
import { SelectField } from "../../components/SelectField";
import { asApiError } from "../../app/api-error";

/** [lo, hi] to `digits` significant digits (κ₂ is of order 1e-5), "open" for a missing end. */
function range(bounds: readonly (number | null)[], digits = 4): string {
  const end = (value: number | null | undefined) =>
    value === null || value === undefined ? "open" : formatSignificant(value, digits);
  return `${end(bounds[0])} – ${end(bounds[1])}`;
}

export interface Satellite {
  readonly lambda: number;
  readonly omega0_deg_s: number;
  readonly omega_initial_deg_s: number;
  readonly duration_days: number;
}

interface IdentifyPanelProps {
  readonly params: ParamsDraft;
  /** The stored fit the address names, if any. */
  readonly from: IdentifyFrom | null;
  /** Shown open (the address asks for the identification). */
  readonly open: boolean;
  readonly onSimulate: (damper: Damper, satellite: Satellite) => void;
}

export function IdentifyPanel({ params, from, open, onSimulate }: IdentifyPanelProps) {
  const [draft, setDraft] = useState<IdentifyDraft>(() => ({
    ...DEFAULT_IDENTIFY,
    source: from === null ? "given" : "fit",
  }));
  const [errors, setErrors] = useState<IdentifyErrors>({});
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<ApiError | null>(null);
  const [answer, setAnswer] = useState<Identification | null>(null);
  const model = params.damperType;
  const frees = FREE_PARAMETERS[model];
  const free = frees.includes(draft.free) ? draft.free : frees[0];
  const update = (patch: Partial<IdentifyDraft>) => setDraft((d) => ({ ...d, ...patch }));
  const fieldOf = (field: IdentifyField) => ({
    id: `identify-${field}`,
    testId: `identify-${field}`,
    value: draft[field],
    error: errors[field],
    onInput: (value: string) => update({ [field]: value }),
  });

  const identify = async () => {
    const parsed = identifyRequest({ ...draft, free }, params, from);
    if (!parsed.ok) {
      setErrors(parsed.errors);
      return;
    }
    setErrors({});
    setError(null);
    setBusy(true);
    try {
      setAnswer(await orientationApi.identify(parsed.request));
    } catch (raw) {
      setAnswer(null);
      setError(asApiError(raw));
    } finally {
      setBusy(false);
    }
  };

  return (
    <details
      class="card identify-panel"
      open={open}
      data-testid="identify-panel"
      onToggle={(event) => {
        // An open panel is part of what the address says is on screen.
        if (event.currentTarget.open) replaceHash(orientationHash({ view: "identify", from }));
      }}
    >
      <summary>
        <h2>Identify the damper</h2>
      </summary>
      <p class="muted small">
        The {model} damper parameter that gives a fitted τ through the averaged law, with λ, ω₀ and
        the other damper constants of the form above.
      </p>
      <SubmitForm testId="identify-form" onSubmit={() => void identify()}>
        <SelectField<IdentifyDraft["source"]>
          id="identify-source"
          label="τ from"
          value={draft.source}
          testId="identify-source"
          options={[
            {
              value: "fit",
              label:
                from === null
                  ? "a stored fit (open one from Spin decay)"
                  : `fit ${from.fit.slice(0, 8)}`,
              disabled: from === null,
            },
            { value: "given", label: "the values below" },
          ]}
          onChange={(source) => update({ source })}
        />
        {draft.source === "given" && (
          <>
            <NumberField {...fieldOf("tau")} label="Fitted τ" unit="days" />
            <div class="field-pair">
              <NumberField {...fieldOf("tauLo")} label="τ 95% low" unit="days" />
              <NumberField {...fieldOf("tauHi")} label="τ 95% high" unit="days" />
            </div>
            <div class="field-pair">
              <NumberField {...fieldOf("rateLo")} label="Lowest rate" unit="deg/s" />
              <NumberField {...fieldOf("rateHi")} label="Highest rate" unit="deg/s" />
            </div>
          </>
        )}
        <SelectField<FreeParameter>
          id="identify-free"
          label="Free parameter"
          value={free}
          testId="identify-free"
          options={frees.map((name) => ({ value: name, label: FREE_LABELS[name] }))}
          onChange={(free) => update({ free })}
        />
        <SelectField<Law>
          id="identify-law"
          label="Averaged law"
          value={draft.law}
          options={[
            { value: "exact-average", label: "Exact average (2.8)" },
            { value: "closed-form", label: "Exponential (3.1)/(3.3)" },
          ]}
          onChange={(law) => update({ law })}
        />
        {errors.form && <p class="field-error">{errors.form}</p>}
        <SubmitButton label="Identify" busy={busy} busyLabel="Identifying…" testId="identify-run" />
      </SubmitForm>
      {error && (
        <ProblemMessage
          error={error}
          context="damper identification"
          testId="identify-problem"
          onDismiss={() => setError(null)}
        />
      )}
      {answer && <IdentifyAnswer answer={answer} onSimulate={onSimulate} />}
    </details>
  );
}

function IdentifyAnswer({
  answer,
  onSimulate,
}: {
  readonly answer: Identification;
  readonly onSimulate: (damper: Damper, satellite: Satellite) => void;
}) {
  // The answer names its parameter as a plain string: one this form does not know shows as is.
  const labels: Readonly<Partial<Record<string, string>>> = FREE_LABELS;
  const label = labels[answer.free_parameter] ?? answer.free_parameter;
  const satellite: Satellite = {
    lambda: answer.lambda,
    omega0_deg_s: answer.omega0_deg_s,
    omega_initial_deg_s: Number(Math.max(...answer.omega_range_deg_s).toPrecision(4)),
    // One τ from the highest measured rate: the run stays where the fit was made (a longer
    // one can pass below the resonances, where the averaged law no longer holds).
    duration_days: Number(answer.tau_days.toPrecision(3)),
  };
  return (
    <div class="identify-answer" data-testid="identify-answer">
      <p class="small">
        τ {formatSignificant(answer.tau_days, 4)} days, 95% {range(answer.tau_ci95_days)} days,
        between {range(answer.omega_range_deg_s, 3)} deg/s; λ {answer.lambda}, ω₀{" "}
        {answer.omega0_deg_s} deg/s{answer.refined ? "; refined against fits of (4.2)" : ""}.
      </p>
      <p class="muted small" data-testid="identify-message">
        {answer.message}
      </p>
      {answer.solutions.length === 0 ? (
        <p class="warning-list" data-testid="identify-none">
          No value of {label} gives it: the reachable τ is {range(answer.tau_reachable_days)} days.
        </p>
      ) : (
        <ul class="identify-solutions">
          {answer.solutions.map((solution, index) => {
            const damper = identifiedDamper(solution.damper);
            return (
              <li key={index} data-testid="identify-solution">
                <strong data-testid="identify-value">
                  {label} = {formatSignificant(solution.value, 4)}
                </strong>{" "}
                <span class="muted small">
                  95% {range(solution.interval)} ({solution.branch})
                </span>
                {damper && (
                  <button
                    type="button"
                    class="button secondary"
                    data-testid="simulate-with-damper"
                    title="Put this damper, λ and ω₀ into the simulation form"
                    onClick={() => onSimulate(damper, satellite)}
                  >
                    Simulate with this damper
                  </button>
                )}
              </li>
            );
          })}
        </ul>
      )}
    </div>
  );
}
