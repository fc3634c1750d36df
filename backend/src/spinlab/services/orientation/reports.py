"""Reports and replay of orientation-regime results: a full simulation and an averaged law.

Both results are stateless: a report is built from the same body as its compute route and
embeds that body as its replay input, so ``POST /api/v1/replay`` recomputes the answer of the
route (the integrations are deterministic: the replay equals the original to round-off).
"""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel

from spinlab.errors import fields_under
from spinlab.figures.orientation import closed_form_name
from spinlab.reports.html_report import Report, Table
from spinlab.reports.number_text import significant
from spinlab.schemas.orientation import (
    DecayLawRequest,
    FluidDamperIn,
    FlywheelDamperIn,
    RequiredMomentsRequest,
    SimulationRequest,
)
from spinlab.services.orientation.decay_law import compute_decay_law, decay_law_figures
from spinlab.services.orientation.evolution import moment_from
from spinlab.services.orientation.required_moments import required_moments
from spinlab.services.orientation.simulation import compute_simulation, simulation_figures
from spinlab.settings import Settings, get_settings

SIMULATION_KIND = "orientation-simulation"
DECAY_LAW_KIND = "orientation-decay-law"
REQUIRED_MOMENTS_KIND = "orientation-required-moments"


def _replay(kind: str, request: BaseModel) -> dict[str, Any]:
    return {"kind": kind, "inputs": request.model_dump(mode="json", by_alias=True)}


def replay_simulation(payload: dict[str, Any]) -> dict[str, Any]:
    """Recompute a simulation from the replay JSON of its report."""
    request = SimulationRequest.model_validate(payload["inputs"])
    with fields_under("inputs."):
        return compute_simulation(request, get_settings())


def replay_decay_law(payload: dict[str, Any]) -> dict[str, Any]:
    """Recompute an averaged decay law from the replay JSON of its report."""
    request = DecayLawRequest.model_validate(payload["inputs"])
    with fields_under("inputs."):
        return compute_decay_law(request, get_settings())


def replay_required_moments(payload: dict[str, Any]) -> dict[str, Any]:
    """Recompute the required external moments from the replay JSON of their report."""
    request = RequiredMomentsRequest.model_validate(payload["inputs"])
    with fields_under("inputs."):
        return required_moments(request).model_dump(mode="json", exclude={"figures"})


def _damper_rows(damper: FlywheelDamperIn | FluidDamperIn) -> list[tuple[str, str]]:
    if isinstance(damper, FluidDamperIn):
        rows = [("damper", "viscous fluid in a cavity (example 1, §3)")]
        if damper.r22_plus_r33_over_a is not None:
            rows.append(("(R₂₂ + R₃₃)/A (s)", f"{damper.r22_plus_r33_over_a:g}"))
        if damper.r_over_a_s is not None:
            r = ", ".join(f"{c:g}" for c in damper.r_over_a_s)
            rows.append(("[R₁₁, R₂₂, R₃₃, R₁₂, R₁₃, R₂₃]/A (s)", f"[{r}]"))
        return rows
    n = ", ".join(f"{c:g}" for c in damper.axis)
    return [
        ("damper", "elastic flywheel (example 2, §3)"),
        ("ε = J/A", f"{damper.j_over_a:g}"),
        ("κ₁ = g₁/J (1/s)", f"{damper.kappa1_per_s:g}"),
        ("κ₂ = g₂/J (1/s²)", f"{damper.kappa2_per_s2:g}"),
        ("axis n (body frame)", f"[{n}]"),
    ]


def damper_name(request: DecayLawRequest | SimulationRequest) -> str:
    """How the subtitles name the damper (and the external moment, if any)."""
    name = "a viscous-fluid damper" if request.damper.type == "fluid" else "a flywheel damper"
    if request.external_moment is not None:
        name += " and an external moment about Ox₁"
    return name


def _moment_rows(request: DecayLawRequest | SimulationRequest) -> list[tuple[str, str]]:
    moment = request.external_moment
    if moment is None:
        return []
    return [
        ("M_c/A of a constant moment (deg/s per day)", f"{moment.constant_deg_s_per_day:g}"),
        ("k/A of −kω₁ (1/day)", f"{moment.linear_per_day:g}"),
    ]


def common_inputs(request: DecayLawRequest | SimulationRequest) -> list[tuple[str, str]]:
    return [
        ("λ = A/C", f"{request.lam:g}"),
        ("ω₀, orbital rate (deg/s)", f"{request.omega0_deg_s:g}"),
        *_damper_rows(request.damper),
        *_moment_rows(request),
        ("Ω(0) (deg/s)", f"{request.omega_initial_deg_s:g}"),
        ("duration (days)", f"{request.duration_days:g}"),
    ]


def domain_table(applicability: dict[str, Any]) -> Table:
    return Table(
        "Applicability domain of the exponential law (4.1)",
        ["bound", "Ω (deg/s)", "Ω/ω₀", "set by"],
        [
            [
                "lower",
                significant(applicability["omega_min_deg_s"], 4),
                significant(applicability["omega_min_over_omega0"], 4),
                applicability["limited_by"]["min"],
            ],
            [
                "upper",
                significant(applicability["omega_max_deg_s"], 4),
                significant(applicability["omega_max_over_omega0"], 4),
                applicability["limited_by"]["max"],
            ],
        ],
    )


def crossing_table(across: dict[str, Any]) -> Table:
    """The deviation of the full equations from (2.8) on each stretch between passages."""
    rows = []
    for seg in across["segments"]:
        r = seg["resonance_at_start"]
        passed = (
            "—"
            if r is None
            else f"l = {r['l']} of {r['condition']}, Ω = {significant(r['omega_deg_s'], 4)}"
        )
        rows.append(
            [
                f"{significant(seg['t_start_days'], 4)} → {significant(seg['t_end_days'], 4)}",
                passed,
                str(seg["n_revolutions"]),
                significant(seg["max_abs_deviation"], 3),
                significant(seg["mean_deviation"], 3),
            ]
        )
    return Table(
        "Full equations beside the averaged law (2.8) across the resonances, per revolution",
        ["stretch (days)", "resonance passed at its start (deg/s)", "revolutions",
         "max |full / (2.8) − 1|", "mean of full / (2.8) − 1"],
        rows,
    )  # fmt: skip


def first_last(values: list[float | None]) -> str:
    present = [v for v in values if v is not None]
    if not present:
        return "—"
    return f"{significant(present[0], 4)} → {significant(present[-1], 4)}"


def simulation_report(request: SimulationRequest, settings: Settings) -> Report:
    """The report of one run of the full equations beside the averaged theory."""
    result = compute_simulation(request, settings)
    decay = Table(
        "Decay time τ",
        ["quantity", "value (days)"],
        [
            ["τ of the fit (4.2) to the simulated ω₁", significant(result["fitted_tau_days"], 4)],
            [
                "τ of the same fit to the averaged law (2.8)",
                significant(result["fitted_tau_averaged_days"], 4),
            ],
            ["local τ = −Ω/Ω̇ of (3.3), start → end", first_last(result["tau_local_days"])],
            [
                "τ = b²/(εa), κ₂ = 0 exponential limit",
                significant(result["tau_exponential_days"], 4),
            ],
            [
                "synchronous limit (Ω reaches the largest resonance)",
                significant(result["synchronous_limit_days"], 4),
            ],
        ],
    )
    omega = result["omega1_deg_s"]
    closed = closed_form_name(result, not moment_from(request.external_moment).is_zero)
    agreement = Table(
        "Full equations (1.1)–(1.2) against the averaged theory",
        ["quantity", "value"],
        [
            [
                "ω₁ at start → end (deg/s)",
                f"{significant(omega[0], 5)} → {significant(omega[-1], 5)}",
            ],
            ["averaged law at the end (deg/s)", significant(result["averaged_deg_s"][-1], 5)],
            [
                f"closed form {closed} at the end (deg/s)",
                significant(result["closed_form_deg_s"][-1], 5),
            ],
            [
                "max |trend − averaged| / |averaged|",
                significant(result["max_relative_deviation"], 3),
            ],
            ["drift of h + E_d − W (relative)", significant(result["invariant_drift"], 3)],
            ["β₀ at Ω(0) (deg)", significant(result["beta0_initial_deg"], 4)],
            ["P₀ at Ω(0) (deg/s)", significant(result["p0_initial_deg_s"], 4)],
            [
                "orientation error, start → end (deg)",
                f"{significant(result['orientation_error_deg'][0], 4)} → "
                f"{significant(result['orientation_error_deg'][-1], 4)}",
            ],
            ["DOP853 steps / evaluations", f"{result['nsteps']} / {result['nfev']}"],
        ],
    )
    tables = [decay, agreement]
    if result["across_resonance"] is not None:
        tables.append(crossing_table(result["across_resonance"]))
    inputs = [
        *common_inputs(request),
        ("γ₀ (deg)", f"{request.gamma0_deg:g}"),
        ("εB/C, asymmetry", f"{request.epsilon_b_over_c:g}"),
        ("rtol of DOP853", f"{request.rtol:g}"),
        ("samples (of the run)", f"{request.n_points} ({result['n_samples_run']})"),
    ]
    return Report(
        title="Orientation regime: full equations against the averaged decay law",
        subtitle=f"Satellite in gravity-gradient orientation with {damper_name(request)} on a "
        "circular orbit: equations (1.1)–(1.2) from the conical precession (2.3), beside the "
        f"averaged law (2.8) and the closed form {closed}",
        inputs=inputs,
        tables=[*tables, domain_table(result["applicability"])],
        figures=simulation_figures(request, result),
        replay=_replay(SIMULATION_KIND, request),
        warnings=list(result["warnings"]),
    )


def decay_law_report(request: DecayLawRequest, settings: Settings) -> Report:
    """The report of one averaged decay law Ω(t)."""
    result = compute_decay_law(request, settings)
    omega = result["omega_deg_s"]
    rows = [
        ["Ω at start → end (deg/s)", f"{significant(omega[0], 5)} → {significant(omega[-1], 5)}"],
        ["local τ = −Ω/Ω̇, start → end (days)", first_last(result["tau_days_local"])],
        ["synchronous limit (days)", significant(result["synchronous_limit_days"], 4)],
    ]
    if result["flywheel"] is not None:
        fly = result["flywheel"]
        rows += [
            ["a of (3.3) (1/s³)", significant(fly["a_per_s3"], 4)],
            ["b of (3.3) (1/s)", significant(fly["b_per_s"], 4)],
            ["c of (3.3) (1/s)", significant(fly["c_per_s"], 4)],
            ["τ = b²/(εa), κ₂ = 0 limit (days)", significant(fly["tau_exponential_days"], 4)],
        ]
    if result["fluid"] is not None:
        rows += [
            ["εα of (3.1) (1/s)", significant(result["fluid"]["eps_alpha_per_s"], 4)],
            ["τ = 1/(εα) (days)", significant(result["fluid"]["tau_days"], 4)],
        ]
    law = (
        "exact average (2.8), cos²β₀ kept"
        if request.law == "exact-average"
        else "closed form (3.1)/(3.4), cos²β₀ ≈ 1"
    )
    return Report(
        title=f"Averaged spin decay of the {request.damper.type} damper",
        subtitle=f"Ω̇ = εQ₁(Ω) of (2.8)/(2.9): {law}",
        inputs=[*common_inputs(request), ("law", law), ("samples", str(request.n_points))],
        tables=[
            Table("Decay", ["quantity", "value"], rows),
            domain_table(result["applicability"]),
        ],
        figures=decay_law_figures(request, result),
        replay=_replay(DECAY_LAW_KIND, request),
        warnings=list(result["warnings"]),
    )


def required_moments_report(request: RequiredMomentsRequest) -> Report:
    """The report of §4's check: the external moment that alone would give the observed τ."""
    out = required_moments(request, figures=True)
    with_a = out.linear_n_m_s is not None and out.constant_n_m is not None
    columns = ["moment about Ox₁", "per unit A", "for the given A"]

    def in_si(value: float | None, unit: str) -> str:
        return "—" if value is None else f"{significant(value, 4)} {unit}"

    moments = Table(
        "External moments that would each, alone, give the observed τ",
        columns,
        [
            [
                "linear, −kω₁ (the form of the eddy-current moment): k/A = 1/τ",
                f"{significant(out.linear_per_day, 4)} 1/day",
                in_si(out.linear_n_m_s, "N·m·s"),
            ],
            [
                "constant, M_c: takes Ω₀ to Ω₀e^(−T/τ) over the interval",
                f"{significant(out.constant_deg_s_per_day, 4)} deg/s per day",
                in_si(out.constant_n_m, "N·m"),
            ],
        ],
    )
    gap = Table(
        "How far the constant moment's straight line strays from the exponential (4.2)",
        ["quantity", "value"],
        [
            ["largest |gap| (deg/s)", significant(out.constant_largest_gap_deg_s, 4)],
            [
                "largest |gap| / |Ω₀|",
                significant(out.constant_largest_gap_deg_s / abs(out.omega_initial_deg_s), 3),
            ],
            ["at t − t₀ (days)", significant(out.constant_largest_gap_at_days, 4)],
        ],
    )
    inputs = [
        ("observed τ (days)", f"{request.tau_days:g}"),
        ("Ω₀ at the start of the interval (deg/s)", f"{request.omega_initial_deg_s:g}"),
        ("interval T (days)", f"{request.interval_days:g}"),
        ("A (kg·m²)", "—" if request.a_kg_m2 is None else f"{request.a_kg_m2:g}"),
    ]
    warnings = (
        [] if with_a else ["Without A the moments are given per unit axial moment of inertia only."]
    )
    figures = out.figures or {}
    return Report(
        title="External moments that would explain the observed spin decay",
        subtitle="§4's check of the ⟨m₁⟩ term of (2.9): how large a moment about the "
        "longitudinal axis, with no damper, would have to be to give the decay time τ of (4.1)",
        inputs=inputs,
        tables=[moments, gap],
        figures=figures,
        replay=_replay(REQUIRED_MOMENTS_KIND, request),
        warnings=warnings,
    )
