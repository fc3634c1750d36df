import { NumberField } from "../../components/NumberField";
import type { DraftField, FieldErrors, FitOptionsDraft } from "./fit-options";

const NUMBER_FIELDS: readonly {
  readonly field: DraftField;
  readonly label: string;
  readonly unit: string;
  readonly placeholder?: string;
}[] = [
  { field: "sigma", label: "Measurement σ", unit: "deg/s" },
  { field: "lambda", label: "λ = A/C", unit: "" },
  { field: "omega0", label: "Orbital rate ω₀", unit: "deg/s" },
  {
    field: "threshold",
    label: "Re-spin threshold",
    unit: "deg/s",
    placeholder: "domain lower bound",
  },
];

interface FitOptionFieldsProps {
  readonly draft: FitOptionsDraft;
  readonly errors: FieldErrors;
  /** The inputs are `${idPrefix}-sigma`, …, with the test ids `${testIdPrefix}-sigma`, …. */
  readonly idPrefix: string;
  readonly testIdPrefix: string;
  /** Shown below a field while it has no error. */
  readonly hints?: FieldErrors;
  readonly onChange: (patch: Partial<FitOptionsDraft>) => void;
}

/**
 * The inputs of the fit (4.2), in the Spin decay workspace and in a refit job: the weighting
 * (σ is only asked for a weighted fit), λ, ω₀ and the re-spin threshold.
 */
export function FitOptionFields(props: FitOptionFieldsProps) {
  const { draft, errors, idPrefix, testIdPrefix, hints = {}, onChange } = props;
  return (
    <>
      <label class="checkbox">
        <input
          type="checkbox"
          checked={draft.weighted}
          data-testid={`${testIdPrefix}-weighted`}
          onChange={(event) => onChange({ weighted: event.currentTarget.checked })}
        />
        Weighted fit with measurement σ
      </label>
      {NUMBER_FIELDS.map(({ field, label, unit, placeholder }) => (
        <NumberField
          key={field}
          id={`${idPrefix}-${field}`}
          name={field}
          testId={`${testIdPrefix}-${field}`}
          label={label}
          unit={unit}
          value={draft[field]}
          placeholder={placeholder}
          disabled={field === "sigma" && !draft.weighted}
          hint={hints[field]}
          error={errors[field]}
          onInput={(value) => onChange({ [field]: value })}
        />
      ))}
    </>
  );
}
