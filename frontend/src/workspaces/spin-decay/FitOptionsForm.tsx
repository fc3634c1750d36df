import type { ApplicabilityDomain } from "./spin-decay-api";
import { formatFixed } from "../../format/numbers";
import type { FieldErrors, FitOptionsDraft } from "./fit-options";
import { NumberField } from "../../components/NumberField";
import { SubmitButton, SubmitForm } from "../../components/SubmitForm";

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

/** Options of the fit (4.2): weighting, and the parameters of the applicability domain. */
export function FitOptionsForm(props: FitOptionsFormProps) {
  const { draft, errors, domain, disabled, fitting, onChange, onSubmit, onReset } = props;
  return (
    <section class="card" aria-labelledby="fit-options-heading">
      <h2 id="fit-options-heading">Fit options</h2>
      <SubmitForm testId="fit-options-form" onSubmit={onSubmit}>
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
          id="fit-sigma"
          name="sigma"
          testId="fit-option-sigma"
          label="Measurement σ"
          unit="deg/s"
          value={draft.sigma}
          disabled={!draft.weighted}
          hint={draft.weighted ? "Per point; gives χ² and its test" : "Unweighted, as in the paper"}
          error={errors.sigma}
          onInput={(sigma) => onChange({ sigma })}
        />
        <NumberField
          id="fit-lambda"
          name="lambda"
          testId="fit-option-lambda"
          label="λ = A/C"
          unit=""
          value={draft.lambda}
          error={errors.lambda}
          onInput={(lambda) => onChange({ lambda })}
        />
        <NumberField
          id="fit-omega0"
          name="omega0"
          testId="fit-option-omega0"
          label="Orbital rate ω₀"
          unit="deg/s"
          value={draft.omega0}
          error={errors.omega0}
          onInput={(omega0) => onChange({ omega0 })}
        />
        <NumberField
          id="fit-threshold"
          name="threshold"
          testId="fit-option-threshold"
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
          <SubmitButton
            label="Fit"
            busy={fitting}
            busyLabel="Fitting…"
            disabled={disabled}
            testId="fit-submit"
          />
          <button type="button" class="button secondary" onClick={onReset}>
            Defaults
          </button>
        </div>
      </SubmitForm>
    </section>
  );
}
