"""Coaxial-bodies use cases: one simulation, the Fig. 3 design map, the Fig. 4 curves, the preset.

Requests and results are in SI units already (kg·m², rad/s, rad, s), the units of
``spinlab.physics``; what is converted here is the shape: validated parameters in, JSON-ready
bodies out (NaN, from a cell whose integration failed, becomes null). Every rejection of the
numerics (:class:`~spinlab.parameter_checks.ParameterValueError`) becomes a 422 naming
the field of the request body.

Synchronous requests are bounded before any work starts, by the number of cells of a map
(:data:`MAX_SYNC_CELLS`, 64 × 64; larger maps are a ``design-map`` job), by the samples of the
answer (``Settings.max_sync_samples``) and by the work of the integration, measured in
nutation periods (:data:`MAX_SYNC_PERIODS`, :data:`MAX_SYNC_CELL_PERIODS`), since the cost of
one simulation grows with |ω|·T.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from spinlab.errors import ParameterError
from spinlab.figures import coaxial as coaxial_figures
from spinlab.jobs.validation import physics_fields
from spinlab.json_numbers import finite_or_none, json_floats, series_json
from spinlab.limits import require_at_most
from spinlab.physics import coaxial_ensemble
from spinlab.physics.coaxial_analytic import design_criterion, point_region
from spinlab.physics.coaxial_comparison import compare_with_approximations
from spinlab.physics.coaxial_design_map import (
    Candidate,
    CandidateCurve,
    candidate_curves,
    compute_design_map,
)
from spinlab.physics.coaxial_params import CentreOfMassShift, CoaxialParameters
from spinlab.schemas.coaxial import (
    METRIC_UNITS,
    CandidateIn,
    CurvesOut,
    CurvesRequest,
    DesignMapOut,
    DesignMapRequest,
    SimulateRequest,
    SimulationOut,
)
from spinlab.services.coaxial.design_map_job import KERNEL_LOCK, centre_of_mass, parameters
from spinlab.settings import Settings

#: Cells of one synchronous map (a 64 × 64 map answers in about a second).
MAX_SYNC_CELLS = 64 * 64
#: Nutation periods |ω|T/2π of one synchronous simulation (SciPy's DOP853, ~2 ms a period).
MAX_SYNC_PERIODS = 2_000.0
#: Cells × nutation periods of one synchronous map or set of curves (compiled ensemble,
#: ~16 µs a cell-period on two cores): about 40 times the paper's 64 × 64 map.
MAX_SYNC_CELL_PERIODS = 2_500_000.0
JOB_KIND = "design-map"
REFERENCE_LABEL = "constant inertia"


def nutation_periods(params: CoaxialParameters) -> float:
    """|rate|·T/2π for the fastest rate of the motion: the work of one integration.

    An internal torque M_δ spins body 1 up (or down) during the burn; its rate can then grow
    to |σ₀| + |M_δ|·T/C₁(T), and ω with it, so the bound counts that rate too (a torque of
    1e15 N·m otherwise passed the check and tied a worker up for minutes).
    """
    c1_final = max(params.c1 - params.delta_c, 1e-300)
    sigma_bound = abs(params.sigma0_rad_s) + abs(params.m_delta_n_m) * params.burn_time_s / c1_final
    omega_bound = abs(params.omega) * sigma_bound / max(abs(params.sigma0_rad_s), 1e-300)
    rate = max(
        abs(params.omega),
        abs(params.r0_rad_s),
        params.transverse_rate_rad_s,
        sigma_bound,
        omega_bound if params.sigma0_rad_s != 0.0 else 0.0,
    )
    # A large amplitude G takes γ near the singularity of (2.14) once a period, and the steps
    # shrink there: measured, the work grows as G² beyond |G| ≈ 1 (G = 10: ~100× the steps).
    return rate * params.burn_time_s / (2.0 * math.pi) * max(1.0, params.g0**2)


def _check_samples(settings: Settings, total: int, *, what: str, field: str) -> None:
    require_at_most("max_sync_samples", total, settings.max_sync_samples, what=what, field=field)


def _check_work(cell_periods: float, *, field: str) -> None:
    require_at_most(
        "max_sync_cell_periods",
        cell_periods,
        MAX_SYNC_CELL_PERIODS,
        what="The work of the integration (cells × nutation periods |ω|T/2π)",
        job_kind=JOB_KIND,
        field=field,
    )


def _check_candidates(
    base: CoaxialParameters, candidates: list[CandidateIn] | list[Any], prefix: str
) -> list[Candidate]:
    """Unique labels and positive final inertias (4.2), naming the offending entry."""
    seen: set[str] = set()
    points = []
    for i, c in enumerate(candidates):
        where = f"{prefix}[{i}]"
        if c.label in seen:
            raise ParameterError(
                f"{where}.label: the label {c.label!r} is used twice", field=f"{where}.label"
            )
        seen.add(c.label)
        for name, value, initial, symbol, initial_symbol in (
            ("delta_a", c.delta_a, base.a1, "Δ_A", "A₁"),
            ("delta_c", c.delta_c, base.c1, "Δ_C", "C₁"),
        ):
            if not initial - value > 0.0:
                raise ParameterError(
                    f"{where}.{name}: {initial_symbol} − {symbol} = {initial - value:g} kg·m² "
                    "must stay positive (condition (4.2))",
                    field=f"{where}.{name}",
                )
            if not -initial < value:
                raise ParameterError(
                    f"{where}.{name}: {symbol} = {value:g} kg·m² is below −{initial_symbol} = "
                    f"{-initial:g} kg·m²: a burn may at most double the inertia of body 1",
                    field=f"{where}.{name}",
                )
        points.append(Candidate(c.label, float(c.delta_a), float(c.delta_c)))
    return points


def _warnings(
    params: CoaxialParameters, tau_bar: float, g: float, com: CentreOfMassShift | None = None
) -> list[str]:
    notes = []
    if com is not None and com.rho_c_final_m != 0.0:
        notes.append(
            "The full equations integrate (2.12) with the centre-of-mass term m(t)ρ_C²(t); the "
            "closed forms (3.10), (4.4) and (4.5) are those of (2.15), without it."
        )
    if params.r0_rad_s != 0.0:
        notes.append(
            "r0 ≠ 0: the Fresnel (3.10) and averaged (4.4)–(4.5) solutions assume r₀ = 0; "
            "compare them with the full equations with care."
        )
    if params.m_delta_n_m != 0.0:
        notes.append("M_δ ≠ 0: the closed forms assume no internal torque.")
    if abs(g) > 0.5:
        notes.append(f"ε = |G| = {abs(g):.3g} is not small: assumption (3.7) does not hold.")
    mu = params.delta_a / params.a_total
    dc = params.delta_c / params.c1
    if max(abs(mu), abs(dc)) > 0.5:
        notes.append(
            f"Δ_A/A = {mu:.3g}, Δ_C/C₁ = {dc:.3g}: the changes of inertia are not small (4.2)."
        )
    if abs(tau_bar) > 0.25:
        notes.append(f"|τ̄| = {abs(tau_bar):.3g} is not small: the averaging of §4 is rough.")
    return notes


def compute_simulation(request: SimulateRequest, settings: Settings) -> dict[str, Any]:
    """The full equations and every approximation for one design point, in API shape."""
    params = parameters(request)
    com = centre_of_mass(request, params)
    _check_samples(settings, request.n_samples, what="The number of samples", field="n_samples")
    require_at_most(
        "max_sync_periods",
        nutation_periods(params),
        MAX_SYNC_PERIODS,
        what="The number of nutation periods |ω|T/2π of the simulation",
        field="burn_time_s",
    )
    with physics_fields(""):
        cmp = compare_with_approximations(params, n_samples=request.n_samples, centre_of_mass=com)
    sim = cmp.simulation
    return {
        "inputs": request.model_dump(),
        "t_s": cmp.t_s.tolist(),
        "theta_rad": series_json(sim.theta),
        "theta_small_angle_rad": series_json(sim.theta_small_angle),
        "theta_approx_rad": series_json(cmp.theta_fresnel),
        "theta_averaged_rad": series_json(cmp.theta_averaged),
        "gamma_rad": series_json(sim.gamma),
        "psi_rad": series_json(sim.psi),
        "phi_rad": series_json(sim.phi),
        "delta_rad": series_json(sim.delta),
        "p2_rad_s": series_json(sim.p2),
        "q2_rad_s": series_json(sim.q2),
        "r2_rad_s": series_json(sim.r2),
        "sigma_rad_s": series_json(sim.sigma),
        "gamma_approx_rad": series_json(cmp.gamma_fresnel),
        "psi_approx_rad": series_json(cmp.psi_fresnel),
        "gamma_averaged_rad": series_json(cmp.gamma_averaged),
        "psi_averaged_rad": series_json(cmp.psi_averaged),
        "g": cmp.g,
        "transverse_rate_rad_s": cmp.transverse_rate_rad_s,
        "omega_rad_s": cmp.omega_rad_s,
        "kappa_rad_s2": cmp.kappa_rad_s2,
        "tau_bar": cmp.tau_bar,
        "mu": cmp.mu,
        "fresnel_case": cmp.fresnel_case,
        "criterion": cmp.criterion,
        "region": cmp.region,
        "k": cmp.k,
        "mean_theta2": finite_or_none(cmp.mean_theta2_full),
        "mean_theta2_small_angle": finite_or_none(sim.mean_theta2_small_angle),
        "mean_theta2_averaged": cmp.mean_theta2_averaged,
        "final_theta_rad": finite_or_none(cmp.final_theta_full),
        "final_theta_averaged_rad": cmp.final_theta_averaged,
        "max_theta_rad": finite_or_none(cmp.max_theta_full),
        "max_theta_averaged_rad": cmp.max_theta_averaged,
        "t_max_theta_s": finite_or_none(sim.t_max_theta),
        "errors": {k: finite_or_none(v) for k, v in vars(cmp.errors).items()},
        "warnings": _warnings(params, cmp.tau_bar, cmp.g, com)
        + ([] if cmp.success else [f"The full integration stopped early: {cmp.message}"]),
        "success": cmp.success,
        "message": cmp.message,
    }


def simulate(
    request: SimulateRequest, settings: Settings, *, figures: bool = False
) -> SimulationOut:
    """:func:`compute_simulation`, with the figures on request."""
    result = compute_simulation(request, settings)
    if figures:
        result["figures"] = coaxial_figures.simulation_figures(result)
    return SimulationOut.model_validate(result)


def _curve_json(
    curve: CandidateCurve,
    base: CoaxialParameters,
    *,
    rank: int | None = None,
    reference: bool = False,
) -> dict[str, Any]:
    crit = float(design_criterion(curve.delta_a, curve.delta_c, base.a_total, base.c1))
    return {
        "label": curve.label,
        "rank": rank,
        "reference": reference,
        "delta_a": curve.delta_a,
        "delta_c": curve.delta_c,
        "criterion": crit,
        "region": point_region(curve.delta_a, curve.delta_c, base.a_total, base.c1),
        "t_s": curve.t_s.tolist(),
        "theta_rad": series_json(curve.theta_full),
        "theta_small_angle_rad": series_json(curve.theta_small_angle),
        "theta_approx_rad": series_json(curve.theta_fresnel),
        "theta_averaged_rad": series_json(curve.theta_averaged),
        "success": curve.success,
    }


def _integrate_curves(
    base: CoaxialParameters,
    points: list[Candidate],
    n_samples: int,
    prefix: str,
    com: CentreOfMassShift | None = None,
) -> list[CandidateCurve]:
    with physics_fields(prefix), KERNEL_LOCK:
        return candidate_curves(base, points, n_samples, centre_of_mass=com)


def compute_design_map_json(request: DesignMapRequest, settings: Settings) -> dict[str, Any]:
    """The Fig. 3 map, ranked candidates and the requested curves, in API shape."""
    base = parameters(request.base, "base")
    cells = request.n_a * request.n_c
    require_at_most(
        "max_sync_cells",
        cells,
        MAX_SYNC_CELLS,
        what="The number of cells of the map (along Δ_A × along Δ_C)",
        job_kind=JOB_KIND,
        # The larger dimension is the one to reduce.
        field="n_a" if request.n_a >= request.n_c else "n_c",
    )
    points = _check_candidates(base, request.candidates, "candidates")
    by_label = {p.label: p for p in points}
    wanted = []
    for i, label in enumerate(request.curve_labels):
        if label not in by_label:
            raise ParameterError(
                f"curve_labels[{i}]: no candidate is labelled {label!r}",
                field=f"curve_labels[{i}]",
            )
        wanted.append(by_label[label])
    _check_samples(
        settings,
        len(wanted) * request.curve_samples,
        what="The samples of the curves, len(curve_labels)·curve_samples",
        field="curve_samples",
    )
    _check_work((cells + len(points) + len(wanted) + 1) * nutation_periods(base), field="n_a")
    com = centre_of_mass(
        request.base,
        base,
        "base",
        delta_a_max=max([request.delta_a_range[1], *(p.delta_a for p in points)]),
    )
    with physics_fields(""), KERNEL_LOCK:
        dm = compute_design_map(
            base,
            request.delta_a_range,
            request.delta_c_range,
            request.n_a,
            request.n_c,
            request.metric,
            points,
            centre_of_mass=com,
        )
    ranks = {c.label: c.rank for c in dm.candidates}
    curves = None
    if wanted:
        computed = _integrate_curves(base, wanted, request.curve_samples, "curve_labels", com)
        curves = [_curve_json(c, base, rank=ranks[c.label]) for c in computed]
    n_failed = int(np.count_nonzero(~np.isfinite(dm.metric_full)))
    return {
        "inputs": request.model_dump(),
        "k": dm.k,
        "line": {"delta_c": list(dm.line_delta_c), "delta_a": list(dm.line_delta_a)},
        "metric": dm.metric,
        "metric_unit": METRIC_UNITS[dm.metric],
        "grid": {
            "delta_a": dm.delta_a.tolist(),
            "delta_c": dm.delta_c.tolist(),
            "metric_full": json_floats(dm.metric_full),
            "metric_averaged": json_floats(dm.metric_averaged),
            "criterion": json_floats(dm.criterion),
            "region": dm.region.tolist(),
        },
        "candidates": [
            {
                "label": c.label,
                "rank": c.rank,
                "delta_a": c.delta_a,
                "delta_c": c.delta_c,
                "criterion": c.criterion,
                "signed_distance": c.signed_distance,
                "region": c.region,
                "metric_full": finite_or_none(c.metric_full),
                "metric_averaged": finite_or_none(c.metric_averaged),
            }
            for c in dm.candidates
        ],
        "constant_inertia": {
            "metric_full": finite_or_none(dm.constant_inertia_full),
            "metric_averaged": dm.constant_inertia_averaged,
        },
        "curves": curves,
        "n_failed_cells": n_failed,
        "success": dm.success,
        "message": dm.message,
    }


def design_map(
    request: DesignMapRequest, settings: Settings, *, figures: bool = False
) -> DesignMapOut:
    """:func:`compute_design_map_json`, with the figures on request."""
    result = compute_design_map_json(request, settings)
    if figures:
        result["figures"] = coaxial_figures.design_map_figures(result)
    return DesignMapOut.model_validate(result)


def compute_curves_json(request: CurvesRequest, settings: Settings) -> dict[str, Any]:
    """θ(t) of the requested points (and the constant-inertia reference), in API shape."""
    base = parameters(request.base, "base")
    points = _check_candidates(base, request.candidates, "candidates")
    if request.include_reference and REFERENCE_LABEL in {p.label for p in points}:
        raise ParameterError(
            f"candidates: the label {REFERENCE_LABEL!r} is reserved for the reference curve",
            field="candidates",
        )
    n_curves = len(points) + int(request.include_reference)
    _check_samples(
        settings,
        n_curves * request.n_samples,
        what="The samples of the curves, curves·n_samples",
        field="n_samples",
    )
    _check_work(n_curves * nutation_periods(base), field="candidates")
    everything = points + (
        [Candidate(REFERENCE_LABEL, 0.0, 0.0)] if request.include_reference else []
    )
    com = centre_of_mass(request.base, base, "base", delta_a_max=max(p.delta_a for p in everything))
    computed = _integrate_curves(base, everything, request.n_samples, "candidates", com)
    ranks = [c.rank for c in request.candidates] + [None]
    curves = [
        _curve_json(c, base, rank=ranks[i], reference=i >= len(points))
        for i, c in enumerate(computed)
    ]
    return {"inputs": request.model_dump(), "curves": curves}


def curves(request: CurvesRequest, settings: Settings, *, figures: bool = False) -> CurvesOut:
    """:func:`compute_curves_json`, with the θ(t) figure on request."""
    result = compute_curves_json(request, settings)
    if figures:
        result["figures"] = coaxial_figures.curves_figures(result)
    return CurvesOut.model_validate(result)


def warm_up() -> None:
    """Compile (or load from numba's cache) the ensemble kernels; run by each worker at start."""
    with KERNEL_LOCK:
        coaxial_ensemble.warm_up()
