import type { ApplicabilityDomain } from "./spin-decay-api";
import { formatFixed } from "../../format/numbers";
import type { FieldErrors, FitOptionsDraft } from "./fit-options";
import { FitOptionFields } from "./FitOptionFields";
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
        <FitOptionFields
          draft={draft}
          errors={errors}
          idPrefix="fit"
          testIdPrefix="fit-option"
          hints={{
            sigma: draft.weighted
              ? "Per point; gives χ² and its test"
              : "Unweighted, as in the paper",
            threshold: domain
              ? `Domain: ${formatFixed(domain.omega_min_deg_s, 3)} ≤ |Ω| ≤ ${formatFixed(domain.omega_max_deg_s, 3)} deg/s`
              : "Empty: the domain's lower bound",
          }}
          onChange={onChange}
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
