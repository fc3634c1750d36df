export interface NumberFieldProps {
  /** The input's id; its error message is `${id}-error`, which the input points to. */
  readonly id: string;
  /** The request field the value fills, for forms that name their inputs. */
  readonly name?: string;
  readonly label: string;
  /**
   * Shown after the label in a muted span. Empty for a dimensionless value; left out where the
   * label already carries its unit, as in "Horizon (days)".
   */
  readonly unit?: string;
  readonly value: string;
  /** The message of the value's error; an empty message still marks the input invalid. */
  readonly error: string | undefined;
  /** Shown below the input while there is no error. */
  readonly hint?: string | undefined;
  readonly placeholder?: string | undefined;
  readonly disabled?: boolean | undefined;
  readonly testId?: string;
  readonly errorTestId?: string;
  readonly onInput: (value: string) => void;
}

/**
 * A labelled text input for a decimal number, with its error (or its hint) below.
 *
 * A text input rather than `type="number"`, so that what was typed is kept as typed (an
 * exponent, a trailing dot) and the form's own parser says what is wrong with it.
 */
export function NumberField(props: NumberFieldProps) {
  const { id, name, label, unit, value, error, hint, placeholder, disabled, onInput } = props;
  const errorId = `${id}-error`;
  return (
    <div class="field">
      <label for={id}>
        {unit === undefined ? (
          label
        ) : (
          <>
            {label} {unit && <span class="unit">{unit}</span>}
          </>
        )}
      </label>
      <input
        id={id}
        name={name}
        type="text"
        inputMode="decimal"
        autoComplete="off"
        value={value}
        placeholder={placeholder}
        disabled={disabled}
        aria-invalid={error !== undefined}
        aria-describedby={error ? errorId : undefined}
        data-testid={props.testId}
        onInput={(event) => onInput(event.currentTarget.value)}
      />
      {error ? (
        <p class="field-error" id={errorId} data-testid={props.errorTestId}>
          {error}
        </p>
      ) : (
        hint && <p class="hint">{hint}</p>
      )}
    </div>
  );
}
