import { quantityHelp } from "../../components/help-texts";

/** One quantity of a `<dl class="stats">`: its label (with the glossary's help), value, unit. */
export function Stat({
  label,
  value,
  unit,
  testId,
}: {
  readonly label: string;
  readonly value: string;
  readonly unit?: string;
  readonly testId?: string;
}) {
  return (
    <div class="stat">
      <dt title={quantityHelp(label)} class="has-help">
        {label}
      </dt>
      <dd data-testid={testId}>
        {value} {unit && value !== "—" && <span class="unit">{unit}</span>}
      </dd>
    </div>
  );
}
