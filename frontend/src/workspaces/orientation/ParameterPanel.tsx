import type { Busy } from "./useOrientation";
import {
  simulates,
  TENSOR_FIELDS,
  type DamperType,
  type FluidModel,
  type Law,
  type ParamErrors,
  type ParamField,
  type ParamsDraft,
  type TensorField,
} from "./orientation-params";
import { NumberField } from "../../components/NumberField";
import { SubmitButton, SubmitForm } from "../../components/SubmitForm";
import { SelectField } from "../../components/SelectField";

/** The input's id and test ids of a parameter field. */
function paramOf(field: ParamField) {
  return {
    id: `orientation-${field}`,
    name: field,
    testId: `orientation-param-${field}`,
    errorTestId: `orientation-error-${field}`,
  };
}

type AxisField = "axis1" | "axis2" | "axis3";

/** The labels of the six tensor entries, in the order of TENSOR_FIELDS. */
const TENSOR_LABELS: Readonly<Record<TensorField, string>> = {
  r11: "R₁₁",
  r22: "R₂₂",
  r33: "R₃₃",
  r12: "R₁₂",
  r13: "R₁₃",
  r23: "R₂₃",
};

function tensorPatch(field: TensorField, value: string): Partial<ParamsDraft> {
  const patch: Partial<Record<TensorField, string>> = {};
  patch[field] = value;
  return patch;
}

interface TensorFieldsProps {
  readonly draft: ParamsDraft;
  readonly error: string | undefined;
  readonly onChange: (patch: Partial<ParamsDraft>) => void;
}

/** The six entries of the symmetric cavity tensor R/A: the diagonal, then the off-diagonal. */
function TensorFields({ draft, error, onChange }: TensorFieldsProps) {
  return (
    <fieldset class="axis-fields tensor-fields" aria-invalid={error !== undefined}>
      <legend>
        Cavity tensor R/A <span class="unit">s, body frame</span>
      </legend>
      <div class="tensor-grid">
        {TENSOR_FIELDS.map((field) => (
          <label key={field} class="tensor-entry">
            <span>{TENSOR_LABELS[field]}</span>
            <input
              class="control"
              type="text"
              inputMode="decimal"
              autoComplete="off"
              aria-label={`${TENSOR_LABELS[field]}/A`}
              value={draft[field]}
              aria-invalid={error !== undefined}
              data-testid={`orientation-param-${field}`}
              onInput={(event) => onChange(tensorPatch(field, event.currentTarget.value))}
            />
          </label>
        ))}
      </div>
      {error ? (
        <p class="field-error" data-testid="orientation-error-tensor">
          {error}
        </p>
      ) : (
        <p class="hint">
          Chernousko's R in kg·m²·s divided by A in kg·m²: symmetric, positive semi-definite; the
          averaged law (3.1) sees only R₂₂ + R₃₃
        </p>
      )}
    </fieldset>
  );
}

function axisPatch(field: AxisField, value: string): Partial<ParamsDraft> {
  if (field === "axis1") return { axis1: value };
  return field === "axis2" ? { axis2: value } : { axis3: value };
}

interface ParameterPanelProps {
  readonly draft: ParamsDraft;
  readonly errors: ParamErrors;
  readonly busy: Busy;
  readonly presetNotes: string | null;
  readonly onChange: (patch: Partial<ParamsDraft>) => void;
  readonly onRun: () => void;
  readonly onPreset: () => void;
}

/** λ, ω₀, the damper and the run: the inputs of the orientation routes, with the paper's preset. */
export function ParameterPanel(props: ParameterPanelProps) {
  const { draft, errors, busy, presetNotes, onChange, onRun, onPreset } = props;
  const flywheel = draft.damperType === "flywheel";
  const full = simulates(draft);
  const axisError = errors.axis ?? errors.axis1 ?? errors.axis2 ?? errors.axis3;
  const tensorError =
    errors.tensor ?? TENSOR_FIELDS.map((field) => errors[field]).find((e) => e !== undefined);
  return (
    <section class="card" aria-labelledby="orientation-params-heading">
      <h2 id="orientation-params-heading">Satellite and damper</h2>
      <SubmitForm testId="orientation-form" onSubmit={onRun}>
        <NumberField
          {...paramOf("lambda")}
          label="λ = A/C"
          unit=""
          value={draft.lambda}
          error={errors.lambda}
          hint="Axial over equatorial moment of inertia, 0 < λ < 1"
          onInput={(lambda) => onChange({ lambda })}
        />
        <NumberField
          {...paramOf("omega0")}
          label="Orbital rate ω₀"
          unit="deg/s"
          value={draft.omega0}
          error={errors.omega0}
          onInput={(omega0) => onChange({ omega0 })}
        />
        <SelectField<DamperType>
          id="orientation-damper-type"
          label="Damper"
          value={draft.damperType}
          testId="orientation-param-damperType"
          options={[
            { value: "flywheel", label: "Flywheel" },
            { value: "fluid", label: "Viscous fluid in a cavity" },
          ]}
          error={errors.damperType}
          errorTestId="orientation-error-damperType"
          onChange={(damperType) => onChange({ damperType })}
        />
        {flywheel ? (
          <>
            <NumberField
              {...paramOf("jOverA")}
              label="ε = J/A"
              unit=""
              value={draft.jOverA}
              error={errors.jOverA}
              hint="Flywheel over carrier axial moment"
              onInput={(jOverA) => onChange({ jOverA })}
            />
            <NumberField
              {...paramOf("kappa1")}
              label="Friction κ₁ = g₁/J"
              unit="1/s"
              value={draft.kappa1}
              error={errors.kappa1}
              onInput={(kappa1) => onChange({ kappa1 })}
            />
            <NumberField
              {...paramOf("kappa2")}
              label="Spring κ₂ = g₂/J"
              unit="1/s²"
              value={draft.kappa2}
              error={errors.kappa2}
              onInput={(kappa2) => onChange({ kappa2 })}
            />
            <fieldset class="axis-fields" aria-invalid={axisError !== undefined}>
              <legend>
                Axis n <span class="unit">unit vector, body frame</span>
              </legend>
              <div class="axis-row">
                {(["axis1", "axis2", "axis3"] as const).map((field, index) => (
                  <input
                    key={field}
                    class="control"
                    type="text"
                    inputMode="decimal"
                    autoComplete="off"
                    aria-label={`n${index + 1}`}
                    value={draft[field]}
                    aria-invalid={axisError !== undefined}
                    data-testid={`orientation-param-${field}`}
                    onInput={(event) => onChange(axisPatch(field, event.currentTarget.value))}
                  />
                ))}
              </div>
              {axisError && (
                <p class="field-error" data-testid="orientation-error-axis">
                  {axisError}
                </p>
              )}
            </fieldset>
          </>
        ) : (
          <>
            <SelectField<FluidModel>
              id="orientation-fluid-model"
              label="Model"
              value={draft.fluidModel}
              testId="orientation-param-fluidModel"
              options={[
                { value: "full", label: "Full equations, tensor R" },
                { value: "averaged", label: "Averaged law, R₂₂ + R₃₃" },
              ]}
              onChange={(fluidModel) => onChange({ fluidModel })}
            />
            {draft.fluidModel === "full" ? (
              <TensorFields draft={draft} error={tensorError} onChange={onChange} />
            ) : (
              <>
                <NumberField
                  {...paramOf("r22r33")}
                  label="(R₂₂ + R₃₃)/A"
                  unit="s"
                  value={draft.r22r33}
                  error={errors.r22r33}
                  hint="Chernousko's damping matrix over A"
                  onInput={(r22r33) => onChange({ r22r33 })}
                />
                <SelectField<Law>
                  id="orientation-law"
                  label="Averaged law"
                  value={draft.law}
                  testId="orientation-param-law"
                  options={[
                    { value: "exact-average", label: "Exact average (2.8), cos²β₀ kept" },
                    { value: "closed-form", label: "Exponential (3.1), cos²β₀ ≈ 1" },
                  ]}
                  onChange={(law) => onChange({ law })}
                />
              </>
            )}
          </>
        )}
        <details class="advanced" open={draft.momentConstant !== "0" || draft.momentLinear !== "0"}>
          <summary>External moment about Ox₁</summary>
          <NumberField
            {...paramOf("momentConstant")}
            label="Constant moment M_c/A"
            unit="deg/s per day"
            value={draft.momentConstant}
            error={errors.momentConstant ?? errors.moment}
            hint="The change of Ω it alone makes; 0 for none"
            onInput={(momentConstant) => onChange({ momentConstant })}
          />
          <NumberField
            {...paramOf("momentLinear")}
            label="Dissipative moment −kω₁, k/A"
            unit="1/day"
            value={draft.momentLinear}
            error={errors.momentLinear}
            hint="Alone it gives τ = 1/(k/A); 0 for none"
            onInput={(momentLinear) => onChange({ momentLinear })}
          />
        </details>
        <NumberField
          {...paramOf("omegaInitial")}
          label="Initial spin rate Ω(0)"
          unit="deg/s"
          value={draft.omegaInitial}
          error={errors.omegaInitial}
          onInput={(omegaInitial) => onChange({ omegaInitial })}
        />
        <NumberField
          {...paramOf("duration")}
          label="Duration"
          unit="days"
          value={draft.duration}
          error={errors.duration}
          onInput={(duration) => onChange({ duration })}
        />
        <details class="advanced">
          <summary>Integration</summary>
          {full && (
            <NumberField
              {...paramOf("rtol")}
              label="Relative tolerance"
              unit=""
              value={draft.rtol}
              error={errors.rtol}
              onInput={(rtol) => onChange({ rtol })}
            />
          )}
          <NumberField
            {...paramOf("nPoints")}
            label="Points per series"
            unit=""
            value={draft.nPoints}
            error={errors.nPoints}
            onInput={(nPoints) => onChange({ nPoints })}
          />
        </details>
        <div class="form-actions">
          <SubmitButton
            label={full ? "Simulate" : "Compute law"}
            busy={busy === "run"}
            busyLabel="Running…"
            disabled={busy === "preset"}
            testId="orientation-run"
          />
          <button
            type="button"
            class="button secondary"
            data-testid="orientation-preset"
            title={presetNotes ?? undefined}
            onClick={onPreset}
          >
            Paper preset
          </button>
        </div>
        {presetNotes && (
          <details class="advanced preset-notes">
            <summary>Where the preset comes from</summary>
            <p class="hint" data-testid="orientation-preset-notes">
              {presetNotes}
            </p>
          </details>
        )}
      </SubmitForm>
    </section>
  );
}
