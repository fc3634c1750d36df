export interface SelectOption<T extends string> {
  readonly value: T;
  readonly label: string;
  /** Shown but not choosable (what it needs is missing). */
  readonly disabled?: boolean;
}

interface SelectFieldProps<T extends string> {
  readonly id: string;
  readonly label: string;
  readonly value: T;
  readonly options: readonly SelectOption<T>[];
  readonly testId?: string;
  /** The message of the choice's error, below the select; the select is then marked invalid. */
  readonly error?: string | undefined;
  readonly errorTestId?: string;
  readonly onChange: (value: T) => void;
}

/** A labelled select of a few named values. */
export function SelectField<T extends string>(props: SelectFieldProps<T>) {
  const { id, label, value, options, testId, error, errorTestId, onChange } = props;
  return (
    <div class="field">
      <label for={id}>{label}</label>
      <select
        id={id}
        value={value}
        data-testid={testId}
        aria-invalid={"error" in props ? error !== undefined : undefined}
        onChange={(event) => {
          const chosen = options.find((o) => o.value === event.currentTarget.value);
          if (chosen) onChange(chosen.value);
        }}
      >
        {options.map((o) => (
          <option key={o.value} value={o.value} disabled={o.disabled}>
            {o.label}
          </option>
        ))}
      </select>
      {error && (
        <p class="field-error" data-testid={errorTestId}>
          {error}
        </p>
      )}
    </div>
  );
}
