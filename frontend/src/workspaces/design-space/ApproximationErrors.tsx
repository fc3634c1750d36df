import { useRef, useState } from "preact/hooks";

import type { ApiError } from "../../api/client";
import { downloadText } from "../../browser/download";
import { PlotlyChart } from "../../charts/PlotlyChart";
import { parseFigure } from "../../charts/figure";
import { ProblemMessage } from "../../components/ProblemMessage";
import { ReportButton } from "../../components/ReportButton";
import { formatFixed, formatSignificant } from "../../format/numbers";
import {
  type ApproximationErrorsRequest,
  type ApproximationErrorsResult,
  type ClosedFormErrors,
  type CoaxialInputs,
  coaxialApi,
} from "./coaxial-api";

import { SubmitForm } from "../../components/SubmitForm";
import { asApiError } from "../../app/api-error";

type Family = "g" | "mu";

/** The two families that isolate one small parameter each (as the theory separates them). */
const FAMILIES: Readonly<
  Record<
    Family,
    {
      readonly label: string;
      readonly symbol: string;
      readonly note: string;
      /** The family's base: the paper's example (the preset's inputs) with changes. */
      readonly base: (example: CoaxialInputs) => CoaxialInputs;
      readonly values: string;
    }
  >
> = {
  g: {
    label: "amplitude |G| of (3.2)",
    symbol: "|G|",
    note: "The paper's example without the burn (Δ_A = Δ_C = 0, so τ̄ = 0): only the errors in G are left. The initial angles scale with G.",
    base: (example) => ({ ...example, delta_a: 0, delta_c: 0 }),
    values: "0.01, 0.02, 0.04, 0.08, 0.16, 0.32",
  },
  mu: {
    label: "μ = Δ_A/A of (4.2)",
    symbol: "μ",
    note: "The paper's burn direction (Δ_C/Δ_A = 0.1) at G = −0.005, so that only the errors in μ are left. Δ_C scales with Δ_A.",
    base: (example) => {
      // The example's G(0) = rate/ω with ω = −C₁σ₀/A; its angles scaled to G = −0.005.
      const g = -0.005;
      const gExample = Math.abs(
        (example.transverse_rate_rad_s ?? 0) /
          ((example.c1 * example.sigma0_rad_s) / (example.a1 + example.a2)),
      );
      const scale = gExample > 0 ? Math.abs(g) / gExample : 1;
      return {
        ...example,
        delta_a: 0.5,
        delta_c: 0.05,
        transverse_rate_rad_s: null,
        g0: g,
        gamma0_rad: example.gamma0_rad * scale,
        psi0_rad: example.psi0_rad * scale,
      };
    },
    values: "0.025, 0.05, 0.1, 0.2",
  },
};

type Status =
  | { readonly state: "idle" }
  | { readonly state: "loading" }
  | { readonly state: "failed"; readonly error: ApiError }
  | { readonly state: "done"; readonly result: ApproximationErrorsResult; readonly id: number };

function parseValues(text: string): number[] | null {
  const parts = text
    .split(/[,;\s]+/)
    .map((p) => p.trim())
    .filter((p) => p !== "");
  const values = parts.map(Number);
  return values.length >= 2 && values.every((v) => Number.isFinite(v) && v > 0 && v < 1)
    ? values
    : null;
}

function fittedLaw(cf: ClosedFormErrors, symbol: string): string {
  if (cf.at_solver_accuracy) return "exact: at the solver's accuracy (< 1e-7)";
  const law = cf.fitted_law === "floored" ? cf.floored_law : cf.power_law;
  if (law === null) return "—";
  const power = `${formatSignificant(law.prefactor, 3)}·${symbol}^${formatFixed(law.exponent, 2)}`;
  return law.floor > 0 ? `${formatSignificant(law.floor, 2)} + ${power}` : power;
}

function theory(cf: ClosedFormErrors): string {
  if (cf.theory_exponent === null) return "—";
  return `${cf.theory_exponent}${cf.theory_with_floor ? " above a floor" : ""}`;
}

/** Where the paper's closed forms can be trusted: their errors against the full equations. */
export function ApproximationErrors({ example }: { readonly example: CoaxialInputs }) {
  const [family, setFamily] = useState<Family>("g");
  const [valuesText, setValuesText] = useState<string>(FAMILIES.g.values);
  const [status, setStatus] = useState<Status>({ state: "idle" });
  const [reportError, setReportError] = useState<ApiError | null>(null);
  const runs = useRef(0);
  const values = parseValues(valuesText);
  const spec = FAMILIES[family];

  const request = (): ApproximationErrorsRequest | null =>
    values === null
      ? null
      : { base: spec.base(example), parameter: family, values, n_samples: 1001 };

  const run = async () => {
    const body = request();
    if (body === null) return;
    setStatus({ state: "loading" });
    try {
      const result = await coaxialApi.computeApproximationErrors(body);
      runs.current += 1;
      setStatus({ state: "done", result, id: runs.current });
    } catch (error) {
      setStatus({ state: "failed", error: asApiError(error) });
    }
  };

  const report = async () => {
    const body = request();
    if (body === null) return;
    setReportError(null);
    try {
      const html = await coaxialApi.getApproximationErrorsReport(body);
      downloadText(`spinlab-approximation-errors-${family}-report.html`, "text/html", html);
    } catch (error) {
      setReportError(asApiError(error));
    }
  };

  const figure =
    status.state === "done" && status.result.figures?.["errors"]
      ? parseFigure(status.result.figures["errors"], "errors")
      : null;

  return (
    <section class="card ds-approximations" data-testid="approximation-errors">
      <h2>Where the approximations hold</h2>
      <p class="hint">
        Each closed form of the paper — the rates (3.4) and (3.6), the small-angle θ (3.8), the
        Fresnel angles (3.10), the averaged solution (4.4) and ⟨θ²⟩ (4.5) — against the full
        equations (2.14)–(2.15), along one small parameter. One full integration per value; the
        fitted law error ≈ C·x^p is printed beside the exponent the theory predicts.
      </p>
      <SubmitForm class="ds-approximations-form" onSubmit={() => void run()}>
        <label class="field">
          <span>Family</span>
          <select
            data-testid="approximations-family"
            value={family}
            onChange={(event) => {
              const next = event.currentTarget.value as Family;
              setFamily(next);
              setValuesText(FAMILIES[next].values);
            }}
          >
            <option value="g">{FAMILIES.g.label}</option>
            <option value="mu">{FAMILIES.mu.label}</option>
          </select>
        </label>
        <label class="field">
          <span>Values of {spec.symbol} (2 to 64, between 0 and 1)</span>
          <input
            type="text"
            inputMode="decimal"
            data-testid="approximations-values"
            value={valuesText}
            aria-invalid={values === null}
            onInput={(event) => setValuesText(event.currentTarget.value)}
          />
          {values === null && (
            <p class="field-error" role="alert">
              Give at least two positive numbers, separated by commas.
            </p>
          )}
        </label>
        <p class="hint">{spec.note}</p>
        <div class="form-actions">
          <button
            type="submit"
            class="button"
            data-testid="approximations-run"
            disabled={values === null || status.state === "loading"}
          >
            {status.state === "loading" ? "Integrating…" : "Compute the errors"}
          </button>
          <ReportButton
            busy={false}
            disabled={values === null}
            testId="approximations-report"
            label="Report (HTML)"
            onClick={() => void report()}
          />
        </div>
      </SubmitForm>
      {status.state === "failed" && (
        <ProblemMessage
          error={status.error}
          context="approximation errors"
          testId="approximations-error"
        />
      )}
      {reportError && (
        <ProblemMessage error={reportError} context="report" testId="approximations-report-error" />
      )}
      {status.state === "done" && figure && (
        <div data-testid="approximations-result">
          <PlotlyChart
            figure={figure}
            testId="approximations-chart"
            label="Relative error of each closed form against the full equations, log-log"
            view={{
              revision: `approximations-${status.id}`,
              hiddenGroups: new Set<string>(),
              xRange: null,
              imageName: `spinlab-approximation-errors-${status.result.parameter}`,
            }}
          />
          <div class="table-scroll">
            <table class="ds-laws" data-testid="approximations-laws">
              <caption>Scaling of each error along {status.result.parameter_label}</caption>
              <thead>
                <tr>
                  <th scope="col">closed form</th>
                  <th scope="col">error of</th>
                  <th scope="col">fitted law</th>
                  <th scope="col">theory exponent</th>
                </tr>
              </thead>
              <tbody>
                {status.result.closed_forms.map((cf) => (
                  <tr key={cf.name} data-closed-form={cf.name} title={cf.theory_reason ?? ""}>
                    <td>{cf.label}</td>
                    <td class="ds-laws-of">{cf.error_of}</td>
                    <td data-testid="approximations-law">
                      {fittedLaw(cf, FAMILIES[status.result.parameter].symbol)}
                    </td>
                    <td>{theory(cf)}</td>
                  </tr>
                ))}
              </tbody>
            </table>
          </div>
        </div>
      )}
    </section>
  );
}
