interface NumberFieldProps {
  /** The request field path the value fills; also names the input and its test id. */
  readonly name: string;
  readonly label: string;
  readonly unit: string;
  readonly value: string;
  readonly error: string | undefined;
  readonly hint?: string;
  readonly disabled?: boolean;
  readonly onInput: (value: string) => void;
}

function idOf(name: string): string {
  return `ds-${name.replace(/[^\w-]+/g, "-")}`;
}

/** A labelled decimal input with its unit and the message of its error, if any. */
export function NumberField(props: NumberFieldProps) {
  const { name, label, unit, value, error, hint, disabled, onInput } = props;
  const id = idOf(name);
  return (
    <div class="field">
      <label for={id}>
        {label} {unit && <span class="unit">{unit}</span>}
      </label>
      <input
        id={id}
        name={name}
        type="text"
        inputMode="decimal"
        autoComplete="off"
        value={value}
        disabled={disabled}
        aria-invalid={error !== undefined}
        aria-describedby={error ? `${id}-error` : undefined}
        data-testid={`field-${name}`}
        onInput={(event) => onInput(event.currentTarget.value)}
      />
      {error ? (
        <p class="field-error" id={`${id}-error`} data-testid="field-error">
          {error}
        </p>
      ) : (
        hint && <p class="hint">{hint}</p>
      )}
    </div>
  );
}
