"""Reports and replay of coaxial results: one simulation and the Fig. 3 design map.

Both results are stateless: the report is built from the same body as the compute route, and
embeds that body as its replay input, so ``POST /api/v1/replay`` recomputes exactly the
answer of the route (the integrations are deterministic).
"""

from __future__ import annotations

from contextlib import AbstractContextManager
from typing import Any

from spinlab.errors import ParameterError, fields_under
from spinlab.figures import coaxial as coaxial_figures
from spinlab.physics.coaxial_analytic import REGION_MEANINGS, REGIONS_EXPLAINED
from spinlab.reports.html_report import Report, Table
from spinlab.reports.number_text import significant
from spinlab.schemas.coaxial import (
    METRIC_UNITS,
    CoaxialInputs,
    CurvePointIn,
    CurvesRequest,
    DesignMapRequest,
    SimulateRequest,
)
from spinlab.services.coaxial import simulation as coaxial
from spinlab.settings import Settings, get_settings

SIMULATION_KIND = "coaxial-simulation"
DESIGN_MAP_KIND = "coaxial-design-map"

_ERROR_LABELS = {
    "exact_phase_rate_rad_s": ("(p₂, q₂), exact phase (3.4)", "rad/s"),
    "truncated_rate_rad_s": ("(p₂, q₂), truncated phase (3.6)", "rad/s"),
    "transverse_rate_drift_rad_s": ("drift of √(p₂² + q₂²), full equations", "rad/s"),
    "small_angle_theta_rad": ("θ ≈ √(γ² + ψ²) (3.8)", "rad"),
    "fresnel_gamma_rad": ("γ, Fresnel solution (3.10)", "rad"),
    "fresnel_psi_rad": ("ψ, Fresnel solution (3.10)", "rad"),
    "fresnel_theta_rad": ("θ, Fresnel solution (3.10)", "rad"),
    "averaged_gamma_rad": ("γ, averaged solution (4.4)", "rad"),
    "averaged_psi_rad": ("ψ, averaged solution (4.4)", "rad"),
    "averaged_theta_rad": ("θ, averaged solution (4.4)", "rad"),
    "mean_theta2_averaged_rel": ("⟨θ²⟩ of (4.5), relative", "—"),
    "final_theta_averaged_rad": ("θ(T) of (4.4)", "rad"),
    "max_theta_averaged_rad": ("max θ of (4.4)", "rad"),
}

_INPUT_LABELS = (
    ("a1", "A₁, body 1 at t = 0 (kg·m²)"),
    ("a2", "A₂, body 2 (kg·m²)"),
    ("c1", "C₁, body 1 at t = 0 (kg·m²)"),
    ("c2", "C₂, body 2 (kg·m²)"),
    ("delta_a", "Δ_A = A₁ − A₁(T) (kg·m²)"),
    ("delta_c", "Δ_C = C₁ − C₁(T) (kg·m²)"),
    ("burn_time_s", "burn time T (s)"),
    ("sigma0_rad_s", "σ₀, spin of body 1 relative to body 2 (rad/s)"),
    ("r0_rad_s", "r₀, axial rate of body 2 (rad/s)"),
    ("gamma0_rad", "γ₀ (rad)"),
    ("psi0_rad", "ψ₀ (rad)"),
    ("transverse_rate_rad_s", "initial transverse rate √(p₂² + q₂²) (rad/s)"),
    ("transverse_rate_sign", "its sign: (p₂, q₂)(0) = ±√(p₂² + q₂²)·(sin s₀, cos s₀)"),
    ("g0", "G(0) = L₀ of (3.2)"),
    ("s0_rad", "s₀ (rad)"),
    ("phi0_rad", "φ₀ (rad)"),
    ("delta0_rad", "δ₀ (rad)"),
    ("m_delta_n_m", "internal torque M_δ (N·m)"),
)


def input_rows(inputs: dict[str, Any], *, design_point: bool) -> list[tuple[str, str]]:
    rows = []
    for key, label in _INPUT_LABELS:
        if not design_point and key in ("delta_a", "delta_c"):
            continue
        value = inputs.get(key)
        if value is None:
            continue
        if key == "transverse_rate_sign":
            # Only a transverse rate has a separate sign; G(0) carries its own.
            if inputs.get("transverse_rate_rad_s") is None:
                continue
            rows.append((label, "+1" if value > 0 else "−1"))
            continue
        rows.append((label, f"{value:g}"))
    return rows


def _replay(kind: str, request: SimulateRequest | DesignMapRequest) -> dict[str, Any]:
    return {"kind": kind, "inputs": request.model_dump(mode="json")}


def under_inputs() -> AbstractContextManager[None]:
    """Name a rejected field as a path in the replay JSON (``inputs.base.a1``)."""
    return fields_under("inputs.", (ParameterError,))


def replay_simulation(payload: dict[str, Any]) -> dict[str, Any]:
    """Recompute a simulation from the replay JSON of its report."""
    request = SimulateRequest.model_validate(payload["inputs"])
    with under_inputs():
        return coaxial.compute_simulation(request, get_settings())


def replay_design_map(payload: dict[str, Any]) -> dict[str, Any]:
    """Recompute a design map from the replay JSON of its report."""
    request = DesignMapRequest.model_validate(payload["inputs"])
    with under_inputs():
        return coaxial.compute_design_map_json(request, get_settings())


def simulation_report(request: SimulateRequest, settings: Settings) -> Report:
    """The report of one simulation: inputs, metrics, approximation errors, θ(t) and angles."""
    result = coaxial.compute_simulation(request, settings)
    inputs = result["inputs"]
    metrics = Table(
        "Nutation over the burn: full equations and approximations",
        ["quantity", "full equations", "approximation"],
        [
            [
                "⟨θ²⟩ = (1/T)∫θ² dt (rad²)",
                significant(result["mean_theta2"], 5),
                f"{significant(result['mean_theta2_averaged'], 5)} (4.5)",
            ],
            [
                "(1/T)∫(γ² + ψ²) dt (rad²)",
                significant(result["mean_theta2_small_angle"], 5),
                "—",
            ],
            [
                "θ(T) (rad)",
                significant(result["final_theta_rad"], 5),
                f"{significant(result['final_theta_averaged_rad'], 5)} (4.4)",
            ],
            [
                "max θ (rad)",
                f"{significant(result['max_theta_rad'], 5)} at t = "
                f"{significant(result['t_max_theta_s'], 4)} s",
                f"{significant(result['max_theta_averaged_rad'], 5)} (4.4)",
            ],
        ],
    )
    theory = Table(
        "Parameters of the theory",
        ["quantity", "value"],
        [
            ["ω of (3.2) (rad/s)", significant(result["omega_rad_s"], 5)],
            ["G = L₀ of (3.2)", significant(result["g"], 5)],
            ["|ωG|, transverse rate (rad/s)", significant(result["transverse_rate_rad_s"], 5)],
            ["κ of (3.5) (rad/s²)", significant(result["kappa_rad_s2"], 5)],
            ["τ̄ of §4", significant(result["tau_bar"], 5)],
            ["μ = Δ_A/A", significant(result["mu"], 5)],
            ["case of (3.10)", str(result["fresnel_case"])],
            ["criterion Δ_A/A − Δ_C/C₁ (4.9)", significant(result["criterion"], 5)],
            ["region", REGION_MEANINGS[result["region"]]],
            ["k = A/C₁ of the line (4.10)", significant(result["k"], 5)],
        ],
    )
    errors = Table(
        "Largest error of each approximation against the full equations over [0, T]",
        ["approximation", "max error", "unit"],
        [
            [_ERROR_LABELS[key][0], significant(value, 3), _ERROR_LABELS[key][1]]
            for key, value in result["errors"].items()
        ],
    )
    warnings = list(result["warnings"])
    return Report(
        title="Coaxial bodies of variable mass: nutation under the burn",
        subtitle="Full equations (2.14)–(2.15) for the linear inertia laws (3.1), beside the "
        "Fresnel (3.10) and averaged (4.4)–(4.5) solutions",
        inputs=[*input_rows(inputs, design_point=True), ("samples", str(inputs["n_samples"]))],
        tables=[metrics, theory, errors],
        figures=coaxial_figures.simulation_figures(result),
        replay=_replay(SIMULATION_KIND, request),
        warnings=warnings,
    )


def _report_curves(
    request: DesignMapRequest, result: dict[str, Any], settings: Settings
) -> list[dict[str, Any]]:
    ranked = result["candidates"]
    named = set(request.curve_labels)
    # Without a choice, the extremes of the ranking, as Fig. 4 compares them.
    chosen = [c for c in ranked if c["label"] in named] if named else ranked[:1] + ranked[1:][-1:]
    if not chosen:
        return []
    curves = coaxial.compute_curves_json(
        CurvesRequest(
            base=CoaxialInputs.model_validate(request.base.model_dump()),
            candidates=[
                CurvePointIn(
                    label=c["label"], delta_a=c["delta_a"], delta_c=c["delta_c"], rank=c["rank"]
                )
                for c in chosen
            ],
            n_samples=request.curve_samples,
        ),
        settings,
    )
    out: list[dict[str, Any]] = curves["curves"]
    return out


def design_map_report(request: DesignMapRequest, settings: Settings) -> Report:
    """The report of a design map: the map, ranked candidates and their θ(t) curves."""
    result = coaxial.compute_design_map_json(request, settings)
    inputs = result["inputs"]
    unit = METRIC_UNITS[result["metric"]]
    ref = result["constant_inertia"]["metric_full"]
    rows = []
    for c in result["candidates"]:
        ratio = (
            significant(c["metric_full"] / ref, 4)
            if c["metric_full"] is not None and ref not in (None, 0.0)
            else "—"
        )
        rows.append(
            [
                str(c["rank"]),
                c["label"],
                significant(c["delta_a"], 5),
                significant(c["delta_c"], 5),
                significant(c["criterion"], 4),
                c["region"],
                significant(c["metric_full"], 5),
                significant(c["metric_averaged"], 5),
                ratio,
            ]
        )
    candidates = Table(
        f"Candidates ranked by the criterion (4.9), metric {result['metric']} ({unit})",
        [
            "rank",
            "label",
            "Δ_A (kg·m²)",
            "Δ_C (kg·m²)",
            "Δ_A/A − Δ_C/C₁",
            "region",
            f"full equations ({unit})",
            f"averaged ({unit})",
            "full / constant inertia",
        ],
        rows,
    )
    summary = Table(
        "Line, reference and grid",
        ["quantity", "value"],
        [
            ["k = A/C₁ of the line Δ_A = k·Δ_C (4.10)", significant(result["k"], 5)],
            ["regions", REGIONS_EXPLAINED],
            [
                f"constant inertia (Δ_A = Δ_C = 0), full equations ({unit})",
                significant(result["constant_inertia"]["metric_full"], 5),
            ],
            [
                f"constant inertia, averaged ({unit})",
                significant(result["constant_inertia"]["metric_averaged"], 5),
            ],
            ["cells", f"{inputs['n_a']} × {inputs['n_c']}"],
            ["cells whose integration failed", str(result["n_failed_cells"])],
        ],
    )
    curves = _report_curves(request, result, settings)
    figures = {"map": coaxial_figures.design_map_figure(result)}
    if curves:
        figures.update(coaxial_figures.curves_figures({"curves": curves}))
    warnings = []
    if result["n_failed_cells"]:
        warnings.append(
            f"{result['n_failed_cells']} cells did not reach the end of the burn: "
            f"{result['message']}"
        )
    if inputs["base"]["r0_rad_s"] != 0.0:
        warnings.append("r₀ ≠ 0: the averaged estimate (4.5) assumes r₀ = 0.")
    return Report(
        title="Coaxial bodies of variable mass: design map of the nutation (Fig. 3)",
        subtitle="Every cell a full simulation of (2.14)–(2.15); region D, where (4.8) holds, lies "
        "above the line Δ_A = k·Δ_C (4.10), N below it, L on it",
        inputs=[
            *input_rows(inputs["base"], design_point=False),
            (
                "Δ_A range (kg·m²)",
                f"{inputs['delta_a_range'][0]:g} … {inputs['delta_a_range'][1]:g}",
            ),
            (
                "Δ_C range (kg·m²)",
                f"{inputs['delta_c_range'][0]:g} … {inputs['delta_c_range'][1]:g}",
            ),
            ("grid n_a × n_c", f"{inputs['n_a']} × {inputs['n_c']}"),
            ("metric", f"{inputs['metric']} ({unit})"),
        ],
        tables=[summary, candidates],
        figures=figures,
        replay=_replay(DESIGN_MAP_KIND, request),
        warnings=warnings,
    )
