import type { Metric } from "./coaxial-api";
import {
  CENTRE_OF_MASS_FIELDS,
  type FieldErrors,
  type MapDraft,
  METRICS,
  SYSTEM_FIELDS,
  type SystemDraft,
  type TransverseSign,
} from "./design-form";
import { NumberField } from "../../components/NumberField";
import { SubmitButton, SubmitForm } from "../../components/SubmitForm";

/** The input's id and test ids from the request field path the value fills. */
function fieldOf(name: string) {
  return {
    id: `ds-${name.replace(/[^\w-]+/g, "-")}`,
    name,
    testId: `field-${name}`,
    errorTestId: "field-error",
  };
}

interface SystemFormProps {
  readonly draft: SystemDraft;
  readonly errors: FieldErrors;
  readonly onChange: (patch: Partial<SystemDraft>) => void;
  readonly onReset: () => void;
}

/** Inertias, burn and initial state of the two coaxial bodies (the paper's §4 by default). */
export function SystemForm({ draft, errors, onChange, onReset }: SystemFormProps) {
  const transverseKey = `base.${draft.transverseMode}`;
  return (
    <section class="card" aria-labelledby="ds-system-heading" data-testid="system-form">
      <h2 id="ds-system-heading">Coaxial system</h2>
      <p class="hint">
        Body 1 (the spinning motor) loses inertia linearly over the burn, A₁(t) = A₁ − Δ_A·t/T,
        C₁(t) = C₁ − Δ_C·t/T (3.1); body 2 does not spin.
      </p>
      <div class="ds-field-grid">
        {SYSTEM_FIELDS.map(({ key, label, unit }) => (
          <NumberField
            key={key}
            {...fieldOf(`base.${key}`)}
            label={label}
            unit={unit}
            value={draft.values[key]}
            error={errors[`base.${key}`]}
            onInput={(value) => onChange({ values: { ...draft.values, [key]: value } })}
          />
        ))}
      </div>
      <fieldset class="ds-transverse">
        <legend>Initial transverse motion</legend>
        {(
          [
            ["transverse_rate_rad_s", "rate √(p₂² + q₂²), rad/s"],
            ["g0", "amplitude G(0) = L₀"],
          ] as const
        ).map(([mode, text]) => (
          <label class="checkbox" key={mode}>
            <input
              type="radio"
              name="transverse-mode"
              value={mode}
              checked={draft.transverseMode === mode}
              data-testid={`transverse-mode-${mode}`}
              onChange={() => onChange({ transverseMode: mode })}
            />
            {text}
          </label>
        ))}
        <NumberField
          {...fieldOf(transverseKey)}
          label={draft.transverseMode === "g0" ? "G(0)" : "Transverse rate"}
          unit={draft.transverseMode === "g0" ? "" : "rad/s"}
          value={draft.transverse}
          error={errors[transverseKey]}
          hint={
            draft.transverseMode === "g0"
              ? "G(0) carries its own sign: p₂(0) = ωG(0) sin s₀, q₂(0) = ωG(0) cos s₀."
              : undefined
          }
          onInput={(transverse) => onChange({ transverse })}
        />
        {draft.transverseMode === "transverse_rate_rad_s" && (
          <label class="field" for="ds-transverse-sign">
            <span>Direction of the rate</span>
            <select
              id="ds-transverse-sign"
              value={String(draft.transverseSign)}
              data-testid="field-transverse-sign"
              onChange={(event) =>
                onChange({ transverseSign: Number(event.currentTarget.value) as TransverseSign })
              }
            >
              <option value="1">+ (the preset)</option>
              <option value="-1">−</option>
            </select>
            {errors["base.transverse_rate_sign"] !== undefined && (
              <p class="field-error" data-testid="field-error">
                {errors["base.transverse_rate_sign"]}
              </p>
            )}
          </label>
        )}
        <p class="hint" data-testid="transverse-sign-note">
          ± gives (p₂, q₂)(0) = ±rate·(sin s₀, cos s₀). The paper’s “L₀ = 1.1 rad/s” is read as the
          rate ωL₀ of (3.6), which for s₀ = 0 is q₂(0): the preset takes it with its printed sign,
          q₂(0) = +1.1 rad/s, so G(0) = 1.1/ω ≈ −0.306 (ω = −3.6 rad/s). The text does not fix the
          sign; the other one gives ⟨θ²⟩ 0.253 instead of 0.136 rad² on the line.
        </p>
      </fieldset>
      <fieldset class="ds-transverse" data-testid="centre-of-mass">
        <legend>Centre of mass (2.12)</legend>
        <label class="checkbox">
          <input
            type="checkbox"
            checked={draft.centreOfMass.enabled}
            data-testid="centre-of-mass-enabled"
            onChange={(event) =>
              onChange({
                centreOfMass: { ...draft.centreOfMass, enabled: event.currentTarget.checked },
              })
            }
          />
          the centre of mass moves along the axis during the burn
        </label>
        {draft.centreOfMass.enabled && (
          <div class="ds-field-grid">
            {CENTRE_OF_MASS_FIELDS.map(({ key, draft: part, label, unit }) => (
              <NumberField
                key={key}
                {...fieldOf(`base.centre_of_mass.${key}`)}
                label={label}
                unit={unit}
                value={draft.centreOfMass[part]}
                error={errors[`base.centre_of_mass.${key}`]}
                onInput={(value) =>
                  onChange({ centreOfMass: { ...draft.centreOfMass, [part]: value } })
                }
              />
            ))}
          </div>
        )}
        <p class="hint">
          m(t) and ρ_C(t) change linearly, ρ_C(0) = 0: the full equations then use the reduced
          inertia A₃(t) − m(t)ρ_C²(t) of (2.12); the approximations (3.10), (4.4), (4.5) are those
          of (2.15), without the term. ρ_C(T) = 0 is (2.15) exactly.
        </p>
      </fieldset>
      <div class="form-actions">
        <button type="button" class="button secondary" data-testid="reset-preset" onClick={onReset}>
          Paper example
        </button>
      </div>
    </section>
  );
}

interface MapFormProps {
  readonly draft: MapDraft;
  readonly errors: FieldErrors;
  readonly computing: boolean;
  readonly disabled: boolean;
  readonly onChange: (patch: Partial<MapDraft>) => void;
  readonly onSubmit: () => void;
}

/** Ranges and grid of the map over {Δ_A, Δ_C}, the metric, and the button that computes it. */
export function MapForm({ draft, errors, computing, disabled, onChange, onSubmit }: MapFormProps) {
  return (
    <section class="card" aria-labelledby="ds-map-heading">
      <h2 id="ds-map-heading">Design map</h2>
      <SubmitForm testId="map-form" onSubmit={onSubmit}>
        <div class="ds-field-grid">
          <NumberField
            {...fieldOf("delta_a_range.lo")}
            label="Δ_A from"
            unit="kg·m²"
            value={draft.deltaALo}
            error={undefined}
            onInput={(deltaALo) => onChange({ deltaALo })}
          />
          <NumberField
            {...fieldOf("delta_a_range.hi")}
            label="Δ_A to"
            unit="kg·m²"
            value={draft.deltaAHi}
            error={errors["delta_a_range"]}
            onInput={(deltaAHi) => onChange({ deltaAHi })}
          />
          <NumberField
            {...fieldOf("delta_c_range.lo")}
            label="Δ_C from"
            unit="kg·m²"
            value={draft.deltaCLo}
            error={undefined}
            onInput={(deltaCLo) => onChange({ deltaCLo })}
          />
          <NumberField
            {...fieldOf("delta_c_range.hi")}
            label="Δ_C to"
            unit="kg·m²"
            value={draft.deltaCHi}
            error={errors["delta_c_range"]}
            onInput={(deltaCHi) => onChange({ deltaCHi })}
          />
          <NumberField
            {...fieldOf("n_a")}
            label="Cells along Δ_A"
            unit=""
            value={draft.nA}
            error={errors["n_a"]}
            onInput={(nA) => onChange({ nA })}
          />
          <NumberField
            {...fieldOf("n_c")}
            label="Cells along Δ_C"
            unit=""
            value={draft.nC}
            error={errors["n_c"]}
            onInput={(nC) => onChange({ nC })}
          />
        </div>
        <label class="field" for="ds-metric">
          <span>Metric</span>
          <select
            id="ds-metric"
            value={draft.metric}
            data-testid="field-metric"
            onChange={(event) => onChange({ metric: event.currentTarget.value as Metric })}
          >
            {METRICS.map((m) => (
              <option key={m.value} value={m.value}>
                {m.label}
              </option>
            ))}
          </select>
        </label>
        <p class="hint">
          Up to 64 × 64 cells answer at once, larger maps run as a job; every cell is a full
          simulation of (2.14)–(2.15).
        </p>
        <div class="form-actions">
          <SubmitButton
            label="Compute map"
            busy={computing}
            busyLabel="Computing…"
            disabled={disabled}
            testId="compute-map"
          />
        </div>
      </SubmitForm>
    </section>
  );
}
