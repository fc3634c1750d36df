"""Where the coaxial paper's closed forms can be trusted: the error scan, its figure and report.

A scan runs one full integration of (2.14)–(2.15) per value of the family's parameter
(:func:`spinlab.physics.coaxial_error_scaling.approximation_error_scan`). It is bounded before
any work starts by the number of values (the request model) and by the summed work of the
integrations in nutation periods (:data:`MAX_SYNC_SCAN_PERIODS`), as one simulation is.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from spinlab.errors import ParameterError
from spinlab.figures import coaxial_errors as figures
from spinlab.jobs.validation import physics_fields
from spinlab.json_numbers import series_json
from spinlab.limits import require_at_most
from spinlab.physics.coaxial_error_scaling import (
    CLOSED_FORMS,
    ScalingLaw,
    approximation_error_scan,
    scan_member,
)
from spinlab.physics.coaxial_params import ParameterValueError
from spinlab.reports.html_report import Report, Table
from spinlab.reports.number_text import significant
from spinlab.schemas.coaxial_errors import (
    DEFAULT_VALUES,
    ApproximationErrorScanOut,
    ApproximationErrorsRequest,
)
from spinlab.services.coaxial.design_map_job import parameters
from spinlab.services.coaxial.reports import under_inputs
from spinlab.services.coaxial.simulation import MAX_SYNC_PERIODS, nutation_periods
from spinlab.settings import Settings, get_settings

KIND = "coaxial-approximation-errors"
#: Summed nutation periods of the integrations of one scan: four times one simulation's bound
#: (SciPy's DOP853, ~2 ms a period: about 16 s). The paper's example is 80 periods a member.
MAX_SYNC_SCAN_PERIODS = 4 * MAX_SYNC_PERIODS

#: Below this relative error a closed form is exact along the family, up to the integrator.
SOLVER_ACCURACY = 1e-7

PARAMETER_LABELS = {"g": "|G|, amplitude of (3.2)", "mu": "μ = Δ_A/A of (4.2)"}

#: What each closed form is, and what its error is measured against.
CLOSED_FORM_LABELS: dict[str, tuple[str, str]] = {
    "exact_phase_3_4": (
        "transverse rates with the exact phase (3.4)",
        "largest |Δ(p₂, q₂)| over [0, T], relative to |ωG|",
    ),
    "truncated_rates_3_6": (
        "transverse rates with the truncated phase (3.6)",
        "largest |Δ(p₂, q₂)| over [0, T], relative to |ωG|",
    ),
    "small_angle_3_8": (
        "small-angle angle √(γ² + ψ²) (3.8)",
        "largest |Δθ| over [0, T], relative to max θ",
    ),
    "fresnel_angles_3_10": (
        "Fresnel-integral angles (3.10)",
        "largest |Δθ| over [0, T], relative to max θ",
    ),
    "averaged_angles_4_4": (
        "averaged angles (4.4)",
        "largest |Δθ| over [0, T], relative to max θ",
    ),
    "final_theta_4_4": ("θ(T) of (4.4)", "|Δθ(T)|, relative to max θ"),
    "max_theta_4_4": ("max θ of (4.4)", "|Δ max θ|, relative to max θ"),
    "mean_theta2_4_5": ("⟨θ²⟩ of (4.5)", "|Δ⟨θ²⟩|, relative to ⟨θ²⟩ of the full equations"),
}


def _law(law: ScalingLaw | None) -> dict[str, float] | None:
    if law is None:
        return None
    return {
        "exponent": law.exponent,
        "prefactor": law.prefactor,
        "floor": law.floor,
        "rms_log_residual": law.rms_log_residual,
        "x_min": law.x_min,
        "x_max": law.x_max,
    }


def compute_errors(request: ApproximationErrorsRequest, settings: Settings) -> dict[str, Any]:
    """The scan in API shape; bounded by :data:`MAX_SYNC_SCAN_PERIODS` before it starts."""
    base = parameters(request.base, "base")
    if request.base.centre_of_mass is not None:
        raise ParameterError(
            "base.centre_of_mass: the closed forms are those of (2.15), without the "
            "centre-of-mass term; scan their errors without it",
            field="base.centre_of_mass",
        )
    values = request.values if request.values is not None else DEFAULT_VALUES[request.parameter]
    if request.parameter == "g" and base.g0 == 0.0:
        raise ParameterError(
            "base: the base case has G = 0 (no transverse rate): there is no amplitude to scale",
            field="base.transverse_rate_rad_s" if request.base.g0 is None else "base.g0",
        )
    if request.parameter == "mu" and base.delta_a <= 0.0:
        raise ParameterError(
            "base.delta_a: the base case has no burn (Δ_A = 0): there is no μ to scale",
            field="base.delta_a",
        )
    members = []
    for i, value in enumerate(values):
        # A member the numerics refuse (Δ_A = μ·A past A₁, say) is the value's fault.
        try:
            members.append(scan_member(base, request.parameter, value))
        except ParameterValueError as exc:
            where = f"values[{i}]"
            raise ParameterError(
                f"{where}: the member at {value:g} is refused: {exc}", field=where
            ) from exc
    require_at_most(
        "max_sync_scan_periods",
        sum(nutation_periods(m) for m in members),
        MAX_SYNC_SCAN_PERIODS,
        what="The summed nutation periods |ω|T/2π of the scan's integrations",
        field="values",
    )
    with physics_fields(""):
        scan = approximation_error_scan(
            base, request.parameter, values, n_samples=request.n_samples
        )
    closed_forms = []
    for name in CLOSED_FORMS:
        label, error_of = CLOSED_FORM_LABELS[name]
        theory = scan.theory.get(name)
        power, floored = scan.power_laws.get(name), scan.floored_laws.get(name)
        errors = scan.relative_errors[name]
        exact = bool(np.all(np.nan_to_num(errors, nan=np.inf) < SOLVER_ACCURACY))
        fitted: str | None = None
        if exact:
            fitted = None
        elif theory is not None and theory.with_floor and floored is not None:
            fitted = "floored"
        elif power is not None:
            fitted = "power"
        closed_forms.append(
            {
                "name": name,
                "label": label,
                "error_of": error_of,
                "relative_errors": series_json(errors),
                "at_solver_accuracy": exact,
                "power_law": _law(power),
                "floored_law": _law(floored),
                "theory_exponent": theory.exponent if theory else None,
                "theory_with_floor": bool(theory and theory.with_floor),
                "theory_reason": theory.reason if theory else None,
                "fitted_law": fitted,
            }
        )
    warnings = [] if scan.success else [f"Some full integrations failed: {scan.message}"]
    return {
        "inputs": {**request.model_dump(), "values": [float(v) for v in scan.values]},
        "parameter": request.parameter,
        "parameter_label": PARAMETER_LABELS[request.parameter],
        "values": [float(v) for v in scan.values],
        "closed_forms": closed_forms,
        "mean_theta2_bound": series_json(scan.mean_theta2_bound),
        "success": scan.success,
        "message": scan.message,
        "warnings": warnings,
    }


def approximation_errors(
    request: ApproximationErrorsRequest, settings: Settings, *, figures_wanted: bool = False
) -> ApproximationErrorScanOut:
    """:func:`compute_errors`, with the figure on request."""
    result = compute_errors(request, settings)
    if figures_wanted:
        result["figures"] = figures.approximation_error_figures(result)
    return ApproximationErrorScanOut.model_validate(result)


def scaling_law_text(closed_form: dict[str, Any], symbol: str) -> str:
    """The fitted law as printed beside the figure: ``1.2e-3 + 4.1·|G|^1.99``."""
    if closed_form["at_solver_accuracy"]:
        return f"exact: at the solver's accuracy (< {SOLVER_ACCURACY:g})"
    kind = closed_form["fitted_law"]
    law = closed_form["floored_law"] if kind == "floored" else closed_form["power_law"]
    if law is None:
        return "—"
    text = f"{significant(law['prefactor'], 3)}·{symbol}^{law['exponent']:.2f}"
    if law["floor"] > 0.0:
        text = f"{significant(law['floor'], 3)} + {text}"
    return text


def report(request: ApproximationErrorsRequest, settings: Settings) -> Report:
    """The scan's report: the inputs, the scaling laws beside the theory's, errors, figure."""
    result = compute_errors(request, settings)
    symbol = "|G|" if result["parameter"] == "g" else "μ"
    laws = Table(
        "Scaling of each closed form's error along the family",
        ["closed form", "error of", "fitted law", "theory exponent", "fit RMS (log)", "why"],
        [
            [
                cf["label"],
                cf["error_of"],
                scaling_law_text(cf, symbol),
                "—"
                if cf["theory_exponent"] is None
                else f"{cf['theory_exponent']:g}"
                + (" above a floor" if cf["theory_with_floor"] else ""),
                significant(
                    (cf["floored_law"] if cf["fitted_law"] == "floored" else cf["power_law"])[
                        "rms_log_residual"
                    ]
                    if cf["fitted_law"]
                    else None,
                    2,
                ),
                cf["theory_reason"] or "—",
            ]
            for cf in result["closed_forms"]
        ],
    )
    errors = Table(
        f"Relative errors at each value of {symbol}",
        [symbol, *[cf["label"] for cf in result["closed_forms"]]],
        [
            [
                significant(x, 4),
                *[significant(cf["relative_errors"][i], 3) for cf in result["closed_forms"]],
            ]
            for i, x in enumerate(result["values"])
        ],
    )
    inputs = result["inputs"]
    base = inputs["base"]
    return Report(
        title="Coaxial bodies: where the paper's approximations hold",
        subtitle="Errors of the closed forms (3.6), (3.8), (3.10), (4.4), (4.5) against the full "
        f"equations (2.14)–(2.15), along {PARAMETER_LABELS[result['parameter']]}",
        inputs=[
            ("family parameter", PARAMETER_LABELS[result["parameter"]]),
            ("values", ", ".join(significant(v, 4) for v in result["values"])),
            ("samples per run", str(inputs["n_samples"])),
            *[
                (key, significant(value, 6))
                for key, value in base.items()
                if isinstance(value, float)
            ],
        ],
        tables=[laws, errors],
        figures=figures.approximation_error_figures(result),
        replay={"kind": KIND, "inputs": request.model_dump(mode="json")},
        warnings=list(result["warnings"]),
    )


def replay(payload: dict[str, Any]) -> dict[str, Any]:
    """Recompute a scan from the replay JSON of its report."""
    request = ApproximationErrorsRequest.model_validate(payload["inputs"])
    with under_inputs():
        return compute_errors(request, get_settings())
