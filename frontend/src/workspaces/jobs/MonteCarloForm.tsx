import { useEffect, useState } from "preact/hooks";

import type { ApiError } from "../../api/client";
import { asApiError } from "../../app/api-error";
import { orientationApi } from "../orientation/orientation-api";
import { NumberField } from "../../components/NumberField";
import { SelectField } from "../../components/SelectField";
import {
  type CoaxialMetric,
  type DispersionDraft,
  type Distribution,
  defaultMonteCarloDraft,
  type FormErrors,
  MAX_DISPERSIONS,
  type Model,
  type MonteCarloDraft,
  parametersOf,
  parseMonteCarlo,
  type SatelliteBase,
  satelliteBaseFromPreset,
  type TauMethod,
} from "./job-forms";
import { type SubmitHandler, SubmitRefusal, useJobSubmission } from "./job-submission";
import { SubmitButton, SubmitForm } from "../../components/SubmitForm";

const METRICS: readonly { value: CoaxialMetric; label: string }[] = [
  { value: "max_theta", label: "Largest θ over the burn (rad)" },
  { value: "final_theta", label: "θ(T) at burn-out (rad)" },
  { value: "mean_theta2", label: "Mean of θ² over the burn (rad²)" },
];

const TAU_METHODS: readonly { value: TauMethod; label: string }[] = [
  { value: "averaged", label: "Averaged law (2.8): fast" },
  { value: "full", label: "Full equations (1.1)–(1.2): slow" },
];

const DISTRIBUTIONS: readonly { value: Distribution; label: string }[] = [
  { value: "normal", label: "Normal" },
  { value: "uniform", label: "Uniform" },
];

type Base =
  | { readonly state: "idle" | "loading" }
  | { readonly state: "ready"; readonly base: SatelliteBase }
  | { readonly state: "failed"; readonly error: ApiError };

/** The paper's satellite, read from the orientation preset when the satellite model is chosen. */
function useSatelliteBase(wanted: boolean): Base {
  const [base, setBase] = useState<Base>({ state: "idle" });
  useEffect(() => {
    if (!wanted || base.state === "ready" || base.state === "loading") return;
    setBase({ state: "loading" });
    orientationApi.preset().then(
      (preset) => setBase({ state: "ready", base: satelliteBaseFromPreset(preset) }),
      (cause: unknown) =>
        setBase({ state: "failed", error: asApiError(cause, "The preset could not be read") }),
    );
  }, [wanted, base.state]);
  return base;
}

interface DispersionRowProps {
  readonly index: number;
  readonly model: Model;
  readonly dispersion: DispersionDraft;
  readonly errors: FormErrors;
  readonly onChange: (patch: Partial<DispersionDraft>) => void;
  readonly onRemove: () => void;
}

function DispersionRow({
  index,
  model,
  dispersion,
  errors,
  onChange,
  onRemove,
}: DispersionRowProps) {
  const parameters = parametersOf(model);
  const unit = parameters.find((p) => p.name === dispersion.parameter)?.unit ?? "";
  const key = `dispersions[${index}]`;
  return (
    <fieldset class="dispersion" data-testid="mc-dispersion">
      <legend class="visually-hidden">Dispersed parameter {index + 1}</legend>
      <div class="dispersion-head">
        <select
          aria-label={`Parameter ${index + 1}`}
          value={dispersion.parameter}
          data-testid="mc-dispersion-parameter"
          onChange={(event) => onChange({ parameter: event.currentTarget.value })}
        >
          {parameters.map((p) => (
            <option key={p.name} value={p.name}>
              {p.label}
            </option>
          ))}
        </select>
        <button
          type="button"
          class="icon-button"
          aria-label={`Remove parameter ${index + 1}`}
          onClick={onRemove}
        >
          ×
        </button>
      </div>
      {errors[`${key}.parameter`] && <p class="field-error">{errors[`${key}.parameter`]}</p>}
      <div class="dispersion-body">
        <select
          aria-label={`Distribution of parameter ${index + 1}`}
          value={dispersion.distribution}
          onChange={(event) =>
            onChange({
              distribution: event.currentTarget.value === "uniform" ? "uniform" : "normal",
            })
          }
        >
          {DISTRIBUTIONS.map((d) => (
            <option key={d.value} value={d.value}>
              {d.label}
            </option>
          ))}
        </select>
        <input
          type="text"
          inputMode="decimal"
          aria-label={`Scale of parameter ${index + 1}`}
          value={dispersion.scale}
          aria-invalid={errors[`${key}.scale`] !== undefined}
          data-testid="mc-dispersion-scale"
          onInput={(event) => onChange({ scale: event.currentTarget.value })}
        />
        <select
          aria-label={`Unit of the scale of parameter ${index + 1}`}
          value={dispersion.relative ? "relative" : "absolute"}
          onChange={(event) => onChange({ relative: event.currentTarget.value === "relative" })}
        >
          <option value="relative">%</option>
          <option value="absolute">{unit || "absolute"}</option>
        </select>
      </div>
      {errors[`${key}.scale`] && <p class="field-error">{errors[`${key}.scale`]}</p>}
    </fieldset>
  );
}

interface MonteCarloFormProps {
  readonly onSubmit: SubmitHandler;
}

/** A dispersion study of either model: parameters, distributions, samples, the quantity. */
export function MonteCarloForm({ onSubmit }: MonteCarloFormProps) {
  const [draft, setDraft] = useState<MonteCarloDraft>(() => defaultMonteCarloDraft());
  const { errors, busy, failure, submit, clear } = useJobSubmission(onSubmit);
  const base = useSatelliteBase(draft.model === "satellite");

  const update = (patch: Partial<MonteCarloDraft>) => setDraft((d) => ({ ...d, ...patch }));
  const updateDispersion = (index: number, patch: Partial<DispersionDraft>) =>
    setDraft((d) => ({
      ...d,
      dispersions: d.dispersions.map((x, i) => (i === index ? { ...x, ...patch } : x)),
    }));
  const addDispersion = () =>
    setDraft((d) => {
      const used = new Set(d.dispersions.map((x) => x.parameter));
      const next = parametersOf(d.model).find((p) => !used.has(p.name));
      if (next === undefined) return d;
      const added: DispersionDraft = {
        parameter: next.name,
        distribution: "normal",
        scale: "5",
        relative: true,
      };
      return { ...d, dispersions: [...d.dispersions, added] };
    });

  const label = () => {
    const samples = Number(draft.nSamples.trim());
    return `${draft.model === "coaxial" ? "coaxial" : "satellite"}, ${samples.toLocaleString("en-US")} samples`;
  };
  return (
    <SubmitForm
      testId="monte-carlo-form"
      onSubmit={() =>
        void submit(parseMonteCarlo(draft, base.state === "ready" ? base.base : null), label)
      }
    >
      <SelectField<Model>
        id="mc-model"
        label="Model"
        value={draft.model}
        testId="mc-model"
        options={[
          { value: "coaxial", label: "Coaxial bodies (nutation angle over the burn)" },
          { value: "satellite", label: "Satellite with flywheel damper (decay time τ)" },
        ]}
        onChange={(model) => {
          setDraft(defaultMonteCarloDraft(model));
          clear();
        }}
      />
      <p class="hint">
        {draft.model === "coaxial"
          ? "Nominal values: the §4 example of the coaxial paper."
          : base.state === "ready"
            ? "Nominal values: the paper's λ, ω₀ and a flywheel damper of τ ≈ 8.5 days."
            : base.state === "failed"
              ? `The nominal satellite could not be read: ${base.error.detail}`
              : "Reading the paper's satellite parameters…"}
      </p>
      {errors["base"] && <p class="field-error">{errors["base"]}</p>}
      {draft.model === "coaxial" ? (
        <SelectField<CoaxialMetric>
          id="mc-metric"
          label="Quantity"
          value={draft.metric}
          options={METRICS}
          testId="mc-metric"
          onChange={(metric) => update({ metric })}
        />
      ) : (
        <SelectField<TauMethod>
          id="mc-tau-method"
          label="τ from"
          value={draft.tauMethod}
          options={TAU_METHODS}
          testId="mc-tau-method"
          onChange={(tauMethod) => update({ tauMethod })}
        />
      )}
      <div class="field">
        <span class="field-label">Dispersed parameters</span>
        <p class="hint">
          Scale: σ (normal) or half-width (uniform), in % of the nominal value or in the
          parameter&apos;s unit.
        </p>
        {draft.dispersions.map((dispersion, index) => (
          <DispersionRow
            key={index}
            index={index}
            model={draft.model}
            dispersion={dispersion}
            errors={errors}
            onChange={(patch) => updateDispersion(index, patch)}
            onRemove={() =>
              setDraft((d) => ({ ...d, dispersions: d.dispersions.filter((_, i) => i !== index) }))
            }
          />
        ))}
        {errors["dispersions"] && <p class="field-error">{errors["dispersions"]}</p>}
        {draft.dispersions.length < Math.min(MAX_DISPERSIONS, parametersOf(draft.model).length) && (
          <button type="button" class="button secondary small-button" onClick={addDispersion}>
            Add a parameter
          </button>
        )}
      </div>
      <NumberField
        id="mc-samples"
        label="Samples"
        value={draft.nSamples}
        error={errors["nSamples"]}
        hint="2 to 20,000"
        testId="mc-samples"
        onInput={(nSamples) => update({ nSamples })}
      />
      <NumberField
        id="mc-seed"
        label="Random seed"
        value={draft.seed}
        error={errors["seed"]}
        placeholder="drawn by the server"
        hint="Stored with the job, so the study can be repeated"
        testId="mc-seed"
        onInput={(seed) => update({ seed })}
      />
      <SubmitRefusal failure={failure} />
      <div class="form-actions">
        <SubmitButton
          label="Run Monte Carlo"
          busy={busy}
          busyLabel="Submitting…"
          disabled={draft.model === "satellite" && base.state !== "ready"}
          testId="mc-submit"
        />
        <button
          type="button"
          class="button secondary"
          onClick={() => {
            setDraft(defaultMonteCarloDraft(draft.model));
            clear();
          }}
        >
          Defaults
        </button>
      </div>
    </SubmitForm>
  );
}
