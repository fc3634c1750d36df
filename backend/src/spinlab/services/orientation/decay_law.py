"""Orientation-regime use cases: conical precession, resonances, applicability domain, averaged
decay laws and the full equations of motion, as stateless computations.

The inputs and their units live in :mod:`spinlab.services.orientation.inputs`, the full
equations in :mod:`spinlab.services.orientation.simulation`; this module is what the routes,
the reports and the jobs call.
"""

from __future__ import annotations

import logging
import math
from typing import Any, cast

import numpy as np

from spinlab import units
from spinlab.errors import ComputationFailed, ParameterError
from spinlab.figures import orientation as orientation_figures
from spinlab.json_numbers import series_json
from spinlab.limits import require_at_most, time_budget_remaining
from spinlab.physics.averaged_decay import decay_law, fluid_alpha_per_s, flywheel_coefficients
from spinlab.physics.conical_precession import (
    beta0_rad,
    existence_limit_rad_s,
    p0_rad_s,
    precession_exists,
)
from spinlab.physics.dampers import FluidDamper, FlywheelDamper, flywheel_damper
from spinlab.physics.external_moments import fluid_with_moment_closed_form
from spinlab.physics.resonances import MAX_HARMONIC, resonances
from spinlab.physics.satellite_motion import simulate
from spinlab.schemas.orientation import (
    ApplicabilityOut,
    ApplicabilityRequest,
    DecayLawOut,
    DecayLawRequest,
    PrecessionOut,
    PrecessionRequest,
    ResonancesOut,
    ResonancesRequest,
)
from spinlab.services.orientation.evolution import (
    evolution_series,
    evolution_warnings,
    moment_from,
    needs_evolution,
    tau_local,
)
from spinlab.services.orientation.inputs import (
    api_fields,
    applicability_json,
    check_satellite,
    checked_inputs,
    damper_from,
    days,
    deg,
    domain_of,
    domain_warnings,
    finite_series_json,
    guarded,
    resonance_json,
    synchronous_limit_days,
)
from spinlab.services.orientation.preset import (
    PRESET_AXIS,
    PRESET_FLYWHEEL,
    PRESET_LAMBDA,
    PRESET_OMEGA0_DEG_S,
    PRESET_OMEGA_INITIAL_DEG_S,
    preset,
)
from spinlab.services.orientation.simulation import (
    MIN_RUN_SAMPLES,
    SIMULATION_JOB,
    compute_simulation,
    run_simulation,
    simulation_figures,
    simulation_json,
    simulation_result,
)
from spinlab.settings import Settings

__all__ = [
    "MIN_RUN_SAMPLES",
    "SIMULATION_JOB",
    "api_fields",
    "applicability",
    "compute_decay_law",
    "compute_simulation",
    "decay_law_figures",
    "decay_law_result",
    "find_resonances",
    "precession",
    "preset",
    "run_simulation",
    "simulation_figures",
    "simulation_json",
    "simulation_result",
    "warm_up",
]

_log = logging.getLogger("spinlab.orientation")

#: Seconds per harmonic pair (l, m) of the conditions (2.6), priced against the time budget:
#: three times the 0.34 ms one quartic with its root polishing takes on a 2-core machine.
SECONDS_PER_HARMONIC_PAIR = 1e-3


@guarded
def precession(request: PrecessionRequest) -> PrecessionOut:
    """The conical precession (2.3) at the requested Ω, or ``exists: false`` beyond it."""
    check_satellite(request)
    omega0 = units.deg_s_to_rad_s(request.omega0_deg_s)
    omega = units.deg_s_to_rad_s(request.omega_deg_s)
    with api_fields():
        exists = precession_exists(request.lam, omega0, omega)
        limit = existence_limit_rad_s(request.lam, omega0)
        p0 = p0_rad_s(request.lam, omega)
        beta0 = beta0_rad(request.lam, omega0, omega) if exists else None
    domain = domain_of(request.lam, omega0)
    return PrecessionOut(
        exists=exists,
        omega_deg_s=request.omega_deg_s,
        omega_over_omega0=omega / omega0,
        beta0_deg=None if beta0 is None else deg(beta0),
        cos2_beta0=None if beta0 is None else math.cos(beta0) ** 2,
        p0_deg_s=deg(p0),
        transverse_rate_deg_s=None if beta0 is None else deg(omega0 * math.cos(beta0)),
        existence_limit_deg_s=deg(limit),
        in_applicability_domain=exists and domain.contains(omega),
    )


@guarded
def find_resonances(request: ResonancesRequest) -> ResonancesOut:
    """Resonant Ω of (2.7), or of (2.6) when ``m_max`` is given, with β₀(Ω) kept exactly."""
    check_satellite(request)
    omega0 = units.deg_s_to_rad_s(request.omega0_deg_s)
    orders = (request.l_max, request.m_max if request.m_max is not None else -1)
    if all(0 <= order <= MAX_HARMONIC for order in orders):
        # (2.6) solves one quartic per pair (l, m): price the table against the time budget.
        pairs = (2 * orders[0] + 1) * (orders[1] + 1)
        require_at_most(
            "sync_time_budget_s",
            pairs * SECONDS_PER_HARMONIC_PAIR,
            max(time_budget_remaining(), 0.0),
            what="The estimated time for the (l, m) harmonics",
            field="m_max",
            unit="s",
        )
    with api_fields():
        found = resonances(request.lam, omega0, l_max=request.l_max, m_max=request.m_max)
    return ResonancesOut.model_validate(
        {
            "condition": "(2.7)" if request.m_max is None else "(2.6)",
            "resonances": [resonance_json(r) for r in found],
        }
    )


@guarded
def applicability(request: ApplicabilityRequest, *, figures: bool = False) -> ApplicabilityOut:
    """The domain of the exponential law (4.1), with β₀(Ω) and the resonances on request."""
    check_satellite(request)
    omega0 = units.deg_s_to_rad_s(request.omega0_deg_s)
    domain = domain_of(request.lam, omega0, cos2_min=request.cos2_min, l_max=request.l_max)
    result = applicability_json(domain, omega0)
    if figures:
        result["figures"] = {
            "beta0": orientation_figures.beta0_figure(
                request.lam, request.omega0_deg_s, result, omega_mark_deg_s=None
            )
        }
    return ApplicabilityOut.model_validate(result)


@guarded
def compute_decay_law(request: DecayLawRequest, settings: Settings) -> dict[str, Any]:
    """Ω(t) under the requested averaged law; the result as JSON types in API units."""
    require_at_most(
        "max_sync_samples",
        request.n_points,
        settings.max_sync_samples,
        what="The number of output points",
        field="n_points",
    )
    damper = damper_from(request.damper)
    # The exact average (2.8) is integrated between and through the resonances; the closed
    # forms (3.1)/(3.4) know nothing of them and keep the synchronous limit.
    through = request.law == "exact-average"
    moment = moment_from(request.external_moment)
    if not moment.is_zero and not through and isinstance(damper, FlywheelDamper):
        raise ParameterError(
            "external_moment: the flywheel's closed form (3.4) has no term for an external "
            'moment; use law "exact-average", which integrates (2.9) with it',
            field="external_moment",
        )
    lam, omega0, omega_initial, duration = checked_inputs(
        request, damper, through_resonances=through or not moment.is_zero
    )
    t = np.linspace(0.0, duration, request.n_points)
    domain = domain_of(lam, omega0)
    applicability = applicability_json(domain, omega0)
    evolution: dict[str, Any] | None = None
    moment_notes: list[str] = []
    if not moment.is_zero and not through:
        # The fluid damper's closed form (3.1) with the moment: Ω_∞ + (Ω₀ − Ω_∞)e^(−(εα+K)t).
        fluid_damper = cast(FluidDamper, damper)
        with api_fields():
            omega_rad_s = fluid_with_moment_closed_form(
                lam, omega0, fluid_damper, moment, omega_initial, t
            )
        series: dict[str, Any] = {
            "t_days": finite_series_json(t, units.DAY),
            "omega_deg_s": finite_series_json(omega_rad_s, units.DEG),
            "tau_days_local": tau_local(lam, omega0, damper, omega_rad_s, moment, False),
        }
        message = "closed form (3.1) with the external moment"
        omega_series = omega_rad_s
        largest = max((r.omega_rad_s for r in domain.resonances), default=0.0)
        if np.any(np.abs(omega_rad_s) <= largest):
            moment_notes.append(
                "|Ω| falls below the largest resonance of (2.7), which the closed form does not "
                'know: the exact average (law "exact-average") integrates across them.'
            )
    elif through and (
        not moment.is_zero or needs_evolution(lam, omega0, damper, omega_initial, duration)
    ):
        evo, series = evolution_series(lam, omega0, damper, omega_initial, t, moment)
        if not evo.success:
            raise ComputationFailed(
                f"The integration of the averaged law did not succeed: {evo.message}",
                field="law",
            )
        evolution = series.pop("evolution")
        message = evo.message
        omega_series = np.asarray(series["omega_deg_s"]) * units.DEG
    else:
        with api_fields():
            law = decay_law(lam, omega0, damper, omega_initial, t, law=request.law)
        if not law.success:
            raise ComputationFailed(
                f"The integration of the averaged law did not succeed: {law.message}",
                field="law",
            )
        series = {
            "t_days": finite_series_json(t, units.DAY),
            "omega_deg_s": finite_series_json(law.omega_rad_s, units.DEG),
            "tau_days_local": series_json(law.tau_local_s, units.DAY),
        }
        message = law.message
        omega_series = law.omega_rad_s
    flywheel: dict[str, Any] | None = None
    fluid: dict[str, Any] | None = None
    if isinstance(damper, FlywheelDamper):
        coef = flywheel_coefficients(lam, omega0, damper)
        exponential = (
            coef.b**2 / (coef.eps * coef.a)
            if damper.kappa2_per_s2 == 0.0 and coef.eps * coef.a > 0.0
            else None
        )
        flywheel = {
            "a_per_s3": coef.a,
            "b_per_s": coef.b,
            "c_per_s": coef.c,
            "j_over_a": coef.eps,
            "tau_exponential_days": days(exponential),
        }
    else:
        eps_alpha = fluid_alpha_per_s(lam, omega0, damper)
        fluid = {
            "eps_alpha_per_s": eps_alpha,
            "tau_days": days(1.0 / eps_alpha) if eps_alpha > 0.0 else None,
        }
    return {
        "law": request.law,
        "damper_type": request.damper.type,
        **series,
        "synchronous_limit_days": synchronous_limit_days(lam, omega0, damper, omega_initial),
        "flywheel": flywheel,
        "fluid": fluid,
        "applicability": applicability,
        "success": True,
        "message": message,
        "evolution": evolution,
        "warnings": domain_warnings(domain, omega_series)
        + ([] if evolution is None else evolution_warnings(evolution))
        + moment_notes,
    }


def decay_law_figures(request: DecayLawRequest, result: dict[str, Any]) -> dict[str, Any]:
    return {
        "decay": orientation_figures.decay_law_figure(result),
        "beta0": orientation_figures.beta0_figure(
            request.lam,
            request.omega0_deg_s,
            result["applicability"],
            omega_mark_deg_s=request.omega_initial_deg_s,
        ),
    }


def decay_law_result(
    request: DecayLawRequest, settings: Settings, *, figures: bool = False
) -> DecayLawOut:
    result = compute_decay_law(request, settings)
    if figures:
        result["figures"] = decay_law_figures(request, result)
    return DecayLawOut.model_validate(result)


# --- start-up -----------------------------------------------------------------------------


def warm_up() -> None:
    """Compile (or load from numba's cache) the satellite integrator; run by each worker."""
    try:
        damper = flywheel_damper(axis=PRESET_AXIS, **PRESET_FLYWHEEL)
        simulate(
            PRESET_LAMBDA,
            units.deg_s_to_rad_s(PRESET_OMEGA0_DEG_S),
            damper,
            600.0,
            omega_initial_rad_s=units.deg_s_to_rad_s(PRESET_OMEGA_INITIAL_DEG_S),
            n_samples=3,
        )
        _log.info("orientation integrator compiled")
    except Exception:  # a failed warm-up only means the first request compiles instead
        _log.exception("warm-up of the orientation integrator failed")
