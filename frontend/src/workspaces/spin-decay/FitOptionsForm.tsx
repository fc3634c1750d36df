import type { ApplicabilityDomain } from "../../api/types";
import { formatFixed } from "../../format/numbers";
import type { DraftField, FieldErrors, FitOptionsDraft } from "./fit-options";
import { useWriteAccess } from "../../app/identity";

interface FitOptionsFormProps {
  readonly draft: FitOptionsDraft;
  readonly errors: FieldErrors;
  readonly domain: ApplicabilityDomain | null;
  readonly disabled: boolean;
  readonly fitting: boolean;
  readonly onChange: (patch: Partial<FitOptionsDraft>) => void;
  readonly onSubmit: () => void;
  readonly onReset: () => void;
}

interface NumberFieldProps {
  readonly field: DraftField;
  readonly label: string;
  readonly unit: string;
  readonly value: string;
  readonly placeholder?: string;
  readonly hint?: string;
  readonly error: string | undefined;
  readonly disabled?: boolean;
  readonly onInput: (value: string) => void;
}

function NumberField(props: NumberFieldProps) {
  const { field, label, unit, value, placeholder, hint, error, disabled, onInput } = props;
  const id = `fit-${field}`;
  return (
    <div class="field">
      <label for={id}>
        {label} <span class="unit">{unit}</span>
      </label>
      <input
        id={id}
        name={field}
        type="text"
        inputMode="decimal"
        autoComplete="off"
        value={value}
        placeholder={placeholder}
        disabled={disabled}
        aria-invalid={error !== undefined}
        aria-describedby={error ? `${id}-error` : undefined}
        data-testid={`fit-option-${field}`}
        onInput={(event) => onInput(event.currentTarget.value)}
      />
      {error ? (
        <p class="field-error" id={`${id}-error`}>
          {error}
        </p>
      ) : (
        hint && <p class="hint">{hint}</p>
      )}
    </div>
  );
}

/** Options of the fit (4.2): weighting, and the parameters of the applicability domain. */
export function FitOptionsForm(props: FitOptionsFormProps) {
  const { draft, errors, domain, disabled, fitting, onChange, onSubmit, onReset } = props;
  const write = useWriteAccess();
  return (
    <section class="card" aria-labelledby="fit-options-heading">
      <h2 id="fit-options-heading">Fit options</h2>
      <form
        data-testid="fit-options-form"
        noValidate
        onSubmit={(event) => {
          event.preventDefault();
          onSubmit();
        }}
      >
        <label class="checkbox">
          <input
            type="checkbox"
            checked={draft.weighted}
            data-testid="fit-option-weighted"
            onChange={(event) => onChange({ weighted: event.currentTarget.checked })}
          />
          Weighted fit with measurement σ
        </label>
        <NumberField
          field="sigma"
          label="Measurement σ"
          unit="deg/s"
          value={draft.sigma}
          disabled={!draft.weighted}
          hint={draft.weighted ? "Per point; gives χ² and its test" : "Unweighted, as in the paper"}
          error={errors.sigma}
          onInput={(sigma) => onChange({ sigma })}
        />
        <NumberField
          field="lambda"
          label="λ = A/C"
          unit=""
          value={draft.lambda}
          error={errors.lambda}
          onInput={(lambda) => onChange({ lambda })}
        />
        <NumberField
          field="omega0"
          label="Orbital rate ω₀"
          unit="deg/s"
          value={draft.omega0}
          error={errors.omega0}
          onInput={(omega0) => onChange({ omega0 })}
        />
        <NumberField
          field="threshold"
          label="Re-spin threshold"
          unit="deg/s"
          value={draft.threshold}
          placeholder="domain lower bound"
          hint={
            domain
              ? `Domain: ${formatFixed(domain.omega_min_deg_s, 3)} ≤ |Ω| ≤ ${formatFixed(domain.omega_max_deg_s, 3)} deg/s`
              : "Empty: the domain's lower bound"
          }
          error={errors.threshold}
          onInput={(threshold) => onChange({ threshold })}
        />
        <div class="form-actions">
          <button
            type="submit"
            class="button primary"
            disabled={disabled || !write.allowed}
            title={write.title}
            data-testid="fit-submit"
          >
            {fitting ? "Fitting…" : "Fit"}
          </button>
          <button type="button" class="button secondary" onClick={onReset}>
            Defaults
          </button>
        </div>
      </form>
    </section>
  );
}
