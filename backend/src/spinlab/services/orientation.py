"""Orientation-regime use cases: conical precession, resonances, applicability domain, averaged
decay laws and the full equations of motion, as stateless computations.

Units are converted here, at the boundary: requests and results speak deg, deg/s and days (damper
constants in SI), :mod:`spinlab.physics` works in rad, rad/s and seconds. The numerics reject
impossible inputs with :class:`~spinlab.physics.parameter_checks.ParameterValueError` naming
their own keyword (``lam``, ``axis``, ...); :func:`api_fields` renames it to the request field
(``lambda``, ``damper.axis``, ...) in the 422 answer.
"""

from __future__ import annotations

import logging
import math
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from functools import lru_cache, wraps
from typing import Any, ParamSpec, TypeVar

import numpy as np
from numpy.typing import ArrayLike

from spinlab import units
from spinlab.api.limits import require_at_least, require_at_most, time_budget_remaining
from spinlab.api.schemas.orientation import (
    ApplicabilityOut,
    ApplicabilityRequest,
    DecayLawOut,
    DecayLawRequest,
    DecayRequest,
    FluidDamperIn,
    FlywheelDamperIn,
    OrientationPresetOut,
    OrientationSimulationOut,
    PrecessionOut,
    PrecessionRequest,
    ResonancesOut,
    ResonancesRequest,
    SatelliteParameters,
    SimulationRequest,
)
from spinlab.errors import ComputationFailed, ParameterError
from spinlab.figures import orientation as orientation_figures
from spinlab.physics.applicability import ApplicabilityDomain, applicability_domain
from spinlab.physics.averaged_decay import (
    decay_law,
    fluid_alpha_per_s,
    flywheel_coefficients,
    synchronous_limit_s,
)
from spinlab.physics.conical_precession import (
    beta0_rad,
    existence_limit_rad_s,
    p0_rad_s,
    precession_exists,
)
from spinlab.physics.dampers import (
    Damper,
    FluidDamper,
    FlywheelDamper,
    fluid_damper,
    flywheel_damper,
)
from spinlab.physics.orientation_comparison import (
    AveragedComparison,
    compare_with_averaged,
    validate_orientation_inputs,
)
from spinlab.physics.parameter_checks import ParameterValueError
from spinlab.physics.resonances import MAX_HARMONIC, Resonance, resonances
from spinlab.physics.satellite_motion import SimulationResult, simulate
from spinlab.settings import Settings

_log = logging.getLogger("spinlab.orientation")

SIMULATION_JOB = "satellite-simulation"
"""The job kind that takes a simulation too large for one request."""

#: Request field of each keyword of the numerics.
API_FIELDS: dict[str, str] = {
    "lam": "lambda",
    "omega0_rad_s": "omega0_deg_s",
    "omega_rad_s": "omega_deg_s",
    "omega_initial_rad_s": "omega_initial_deg_s",
    "duration_s": "duration_days",
    "t_s": "duration_days",
    "j_over_a": "damper.j_over_a",
    "kappa1_per_s": "damper.kappa1_per_s",
    "kappa2_per_s2": "damper.kappa2_per_s2",
    "axis": "damper.axis",
    "r22_plus_r33_over_a_s": "damper.r22_plus_r33_over_a",
    "gamma0_rad": "gamma0_deg",
    "n_samples": "n_points",
    "state0": "omega_initial_deg_s",
}

#: Fewest samples a simulation is run with, whatever ``n_points`` asks for: the fitted τ and
#: the comparison with the averaged law are computed on the run, before decimation.
MIN_RUN_SAMPLES = 2001
#: Right-hand-side evaluations per second assumed when a run is priced against the request's
#: time budget: a fifth of what the compiled integrator does on a 2-core machine (about
#: 2 million per second, post-processing included), so a refusal is never a close call.
EVALUATIONS_PER_SECOND = 400_000.0
#: Seconds per harmonic pair (l, m) of the conditions (2.6), priced against the time budget:
#: three times the 0.34 ms one quartic with its root polishing takes on a 2-core machine.
SECONDS_PER_HARMONIC_PAIR = 1e-3
#: Orbital revolutions of the trial run that prices a simulation.
TRIAL_REVOLUTIONS = 2
#: Half the width of DOP853's stability interval on the negative real axis: the step size
#: can never exceed about this over the fastest decay rate of the damper.
STABILITY_LIMIT = 6.0
#: Right-hand-side evaluations per accepted DOP853 step (12 stages, FSAL).
EVALUATIONS_PER_STEP = 12

# The paper's Salyut-7 / Kosmos-1686 complex (§4) and a flywheel damper that gives its τ.
PRESET_LAMBDA = 0.056
PRESET_OMEGA0_DEG_S = 0.067
PRESET_OMEGA_INITIAL_DEG_S = 0.45
PRESET_DURATION_DAYS = 10.0
PRESET_FLYWHEEL = {"j_over_a": 0.043, "kappa1_per_s": 0.02, "kappa2_per_s2": 0.0}
PRESET_AXIS = (0.0, 1.0, 0.0)
PRESET_TAU_DAYS = 8.5
PRESET_NOTES = (
    "λ = 0.056 and ω₀ = 0.067 deg/s are the paper's values for the Salyut-7 / Kosmos-1686 "
    "complex (§4); Ω(0) = 0.45 deg/s is about the rate after a spin-up, just inside the domain "
    "0.13 ≤ |Ω| ≤ 0.46 deg/s of the exponential law. The flywheel has no spring (κ₂ = 0), so "
    "that (3.4) tends to the exponential law (3.1) with α = a/b² and τ = b²/(εa) = "
    "2κ₁k/(εω₀²(n₂² + n₃²)), k = (4 − 3λ)/(4(1 − λ)); κ₁ = 0.02 1/s puts b = κ₁k ≈ 2.5 times "
    "the top of the domain, so the local τ changes by only about 15 % across it; its axis is "
    "transverse (n = Ox₂). J/A = 0.043 then gives τ = 8.0 days in the exponential limit, and "
    "the fit (4.2) to a 10-day run from 0.45 deg/s about 8.5 days, the paper's mean. The "
    "fluid damper's (R₂₂ + R₃₃)/A makes 1/(εα) of (3.1) exactly 8.5 days."
)


@contextmanager
def api_fields(prefix: str = "") -> Iterator[None]:
    """Re-raise a ParameterValueError of the numerics as a ParameterError on the request field.

    Inputs that pass every physical check but lie far outside any physical range (a subnormal
    J/A, say) can still overflow or divide by zero inside the numerics; that is answered with
    422 too, never with a 500.
    """
    try:
        yield
    except ParameterValueError as exc:
        field = prefix + API_FIELDS.get(exc.field, exc.field)
        raise ParameterError(f"{field}: {exc.reason}", field=field) from exc
    except (ArithmeticError, RuntimeWarning) as exc:
        # RuntimeWarning arrives as an exception only where warnings are errors (the tests).
        raise ComputationFailed(
            f"The numerics overflowed or divided by zero for these inputs ({exc}); check that "
            "they are in physical units and ranges."
        ) from exc


P = ParamSpec("P")
R = TypeVar("R")


def _guarded(function: Callable[P, R]) -> Callable[P, R]:
    """Run a use case under :func:`api_fields`, so nothing the numerics raise becomes a 500."""

    @wraps(function)
    def guarded(*args: P.args, **kwargs: P.kwargs) -> R:
        with api_fields():
            return function(*args, **kwargs)

    return guarded


#: Smallest λ = A/C and ω₀ (deg/s) the numerics are asked to handle: below them β₀, P₀ and the
#: resonance polynomials underflow, and no spacecraft comes anywhere near.
MIN_LAMBDA = 1e-6
MIN_OMEGA0_DEG_S = 1e-6


def _check_satellite(request: SatelliteParameters) -> None:
    if request.lam < MIN_LAMBDA:
        raise ParameterError(
            f"lambda: λ = {request.lam:.3g} is below {MIN_LAMBDA:g}; the conical precession of "
            "so slender a body is not computed",
            field="lambda",
        )
    if request.omega0_deg_s < MIN_OMEGA0_DEG_S:
        raise ParameterError(
            f"omega0_deg_s: ω₀ = {request.omega0_deg_s:.3g} deg/s is below "
            f"{MIN_OMEGA0_DEG_S:g} deg/s (an orbital period of over ten years)",
            field="omega0_deg_s",
        )


def _deg(value_rad: float) -> float:
    return value_rad / units.DEG


def _finite_or_none(value: float | None) -> float | None:
    if value is None or not math.isfinite(value):
        return None
    return float(value)


def _series(values: ArrayLike, scale: float = 1.0) -> list[float | None]:
    """An array as JSON numbers in API units; non-finite entries (no value) become null."""
    array = np.asarray(values, dtype=np.float64) / scale
    return [float(v) if math.isfinite(v) else None for v in array.tolist()]


def _finite_series(values: ArrayLike, scale: float = 1.0) -> list[float]:
    array = np.asarray(values, dtype=np.float64) / scale
    if not np.all(np.isfinite(array)):
        raise ComputationFailed("The computation produced non-finite values.")
    out: list[float] = array.tolist()
    return out


def _days(value_s: float | None) -> float | None:
    v = _finite_or_none(value_s)
    return None if v is None else v / units.DAY


# --- preset, precession, resonances, applicability ----------------------------------------


def preset() -> OrientationPresetOut:
    """The paper's λ and ω₀ with a flywheel damper of the measured τ, and a fluid alternative."""
    lam, omega0 = PRESET_LAMBDA, units.deg_s_to_rad_s(PRESET_OMEGA0_DEG_S)
    # εα = 1/τ of (3.1) solved for (R₂₂ + R₃₃)/A.
    r_over_a = (4.0 - 3.0 * lam) / (
        2.0 * omega0**2 * (1.0 - lam) * units.days_to_s(PRESET_TAU_DAYS)
    )
    return OrientationPresetOut(
        lam=lam,
        omega0_deg_s=PRESET_OMEGA0_DEG_S,
        omega_initial_deg_s=PRESET_OMEGA_INITIAL_DEG_S,
        duration_days=PRESET_DURATION_DAYS,
        damper=FlywheelDamperIn(type="flywheel", axis=list(PRESET_AXIS), **PRESET_FLYWHEEL),
        fluid_damper=FluidDamperIn(type="fluid", r22_plus_r33_over_a=r_over_a),
        rtol=1e-10,
        n_points=2001,
        notes=PRESET_NOTES,
    )


def _domain(
    lam: float, omega0: float, cos2_min: float = 0.99, l_max: int = 8
) -> ApplicabilityDomain:
    with api_fields():
        return applicability_domain(lam, omega0, cos2_min=cos2_min, l_max=l_max)


@_guarded
def precession(request: PrecessionRequest) -> PrecessionOut:
    """The conical precession (2.3) at the requested Ω, or ``exists: false`` beyond it."""
    _check_satellite(request)
    omega0 = units.deg_s_to_rad_s(request.omega0_deg_s)
    omega = units.deg_s_to_rad_s(request.omega_deg_s)
    with api_fields():
        exists = precession_exists(request.lam, omega0, omega)
        limit = existence_limit_rad_s(request.lam, omega0)
        p0 = p0_rad_s(request.lam, omega)
        beta0 = beta0_rad(request.lam, omega0, omega) if exists else None
    domain = _domain(request.lam, omega0)
    return PrecessionOut(
        exists=exists,
        omega_deg_s=request.omega_deg_s,
        omega_over_omega0=omega / omega0,
        beta0_deg=None if beta0 is None else _deg(beta0),
        cos2_beta0=None if beta0 is None else math.cos(beta0) ** 2,
        p0_deg_s=_deg(p0),
        transverse_rate_deg_s=None if beta0 is None else _deg(omega0 * math.cos(beta0)),
        existence_limit_deg_s=_deg(limit),
        in_applicability_domain=exists and domain.contains(omega),
    )


def _resonance_out(r: Resonance) -> dict[str, Any]:
    return {
        "l": r.l,
        "m": r.m,
        "omega_deg_s": _deg(r.omega_rad_s),
        "omega_over_omega0": r.omega_over_omega0,
        "p0_deg_s": _deg(r.p0_rad_s),
        "beta0_deg": _deg(r.beta0_rad),
        "condition": r.condition,
        "kind": r.kind,
    }


@_guarded
def find_resonances(request: ResonancesRequest) -> ResonancesOut:
    """Resonant Ω of (2.7), or of (2.6) when ``m_max`` is given, with β₀(Ω) kept exactly."""
    _check_satellite(request)
    omega0 = units.deg_s_to_rad_s(request.omega0_deg_s)
    orders = (request.l_max, request.m_max if request.m_max is not None else -1)
    if all(0 <= order <= MAX_HARMONIC for order in orders):
        # (2.6) solves one quartic per pair (l, m): price the table against the time budget.
        pairs = (2 * orders[0] + 1) * (orders[1] + 1)
        require_at_most(
            "sync_time_budget_s",
            pairs * SECONDS_PER_HARMONIC_PAIR,
            max(time_budget_remaining(), 0.0),
            what="the estimated time for the (l, m) harmonics (s)",
            field="m_max",
        )
    with api_fields():
        found = resonances(request.lam, omega0, l_max=request.l_max, m_max=request.m_max)
    return ResonancesOut.model_validate(
        {
            "condition": "(2.7)" if request.m_max is None else "(2.6)",
            "resonances": [_resonance_out(r) for r in found],
        }
    )


def _applicability_json(domain: ApplicabilityDomain, omega0: float) -> dict[str, Any]:
    return {
        "omega_min_deg_s": _deg(domain.omega_min_rad_s),
        "omega_max_deg_s": _deg(domain.omega_max_rad_s),
        "omega_min_over_omega0": domain.omega_min_rad_s / omega0,
        "omega_max_over_omega0": domain.omega_max_rad_s / omega0,
        "limited_by": {"min": domain.limited_by_min, "max": domain.limited_by_max},
        "is_empty": domain.is_empty,
        "cos2_min": domain.cos2_min,
        "existence_limit_deg_s": _deg(domain.omega_existence_rad_s),
        "p0_at_min_deg_s": _deg(domain.p0_at_min_rad_s),
        "resonances": [_resonance_out(r) for r in domain.resonances],
        "figures": None,
    }


@_guarded
def applicability(request: ApplicabilityRequest, *, figures: bool = False) -> ApplicabilityOut:
    """The domain of the exponential law (4.1), with β₀(Ω) and the resonances on request."""
    _check_satellite(request)
    omega0 = units.deg_s_to_rad_s(request.omega0_deg_s)
    domain = _domain(request.lam, omega0, cos2_min=request.cos2_min, l_max=request.l_max)
    result = _applicability_json(domain, omega0)
    if figures:
        result["figures"] = {
            "beta0": orientation_figures.beta0_figure(
                request.lam, request.omega0_deg_s, result, omega_mark_deg_s=None
            )
        }
    return ApplicabilityOut.model_validate(result)


# --- inputs of the decay law and the simulation ------------------------------------------------


#: Largest damper constants accepted: beyond them the damper's own time scale is under a
#: millisecond, a million times faster than anything it damps, and its powers overflow.
MAX_KAPPA1_PER_S = 1e4
MAX_KAPPA2_PER_S2 = 1e8
MAX_R22_PLUS_R33_OVER_A_S = 1e9


def _check_at_most(field: str, value: float, maximum: float, unit: str, why: str) -> None:
    if value > maximum:
        raise ParameterError(
            f"{field}: {value:.6g} {unit} is above {maximum:g} {unit} ({why})", field=field
        )


def _damper(spec: FlywheelDamperIn | FluidDamperIn) -> Damper:
    if isinstance(spec, FluidDamperIn):
        _check_at_most(
            "damper.r22_plus_r33_over_a",
            spec.r22_plus_r33_over_a,
            MAX_R22_PLUS_R33_OVER_A_S,
            "s",
            "a damping time of the spin below a microsecond",
        )
    else:
        _check_at_most(
            "damper.kappa1_per_s",
            spec.kappa1_per_s,
            MAX_KAPPA1_PER_S,
            "1/s",
            "a friction time below 0.1 ms",
        )
        _check_at_most(
            "damper.kappa2_per_s2",
            spec.kappa2_per_s2,
            MAX_KAPPA2_PER_S2,
            "1/s²",
            "a spring period below a millisecond",
        )
    with api_fields():
        if isinstance(spec, FluidDamperIn):
            return fluid_damper(spec.r22_plus_r33_over_a)
        return flywheel_damper(spec.j_over_a, spec.kappa1_per_s, spec.kappa2_per_s2, spec.axis)


def _checked_inputs(request: DecayRequest, damper: Damper) -> tuple[float, float, float, float]:
    """λ, ω₀ (rad/s), Ω(0) (rad/s) and the duration (s), after every physical check."""
    _check_satellite(request)
    lam = request.lam
    omega0 = units.deg_s_to_rad_s(request.omega0_deg_s)
    omega_initial = units.deg_s_to_rad_s(request.omega_initial_deg_s)
    duration = units.days_to_s(request.duration_days)
    with api_fields():
        limit = existence_limit_rad_s(lam, omega0)
    if not abs(omega_initial) < limit:
        # Checked here as well as in the numerics, to say it in the request's units.
        raise ParameterError(
            f"omega_initial_deg_s: no conical precession at |Ω| = "
            f"{abs(request.omega_initial_deg_s):.6g} deg/s: (2.3) requires |λΩ| < ω₀|4 − 3λ|, "
            f"i.e. |Ω| < {_deg(limit):.6g} deg/s",
            field="omega_initial_deg_s",
        )
    with api_fields():
        validate_orientation_inputs(
            lam, omega0, damper=damper, omega_initial_rad_s=omega_initial, duration_s=duration
        )
    return lam, omega0, omega_initial, duration


def _synchronous_limit_days(
    lam: float, omega0: float, damper: Damper, omega_initial: float
) -> float | None:
    with api_fields():
        return _days(synchronous_limit_s(lam, omega0, damper, omega_initial))


# --- averaged decay laws ---------------------------------------------------------------------


@_guarded
def compute_decay_law(request: DecayLawRequest, settings: Settings) -> dict[str, Any]:
    """Ω(t) under the requested averaged law; the result as JSON types in API units."""
    require_at_most(
        "max_sync_samples",
        request.n_points,
        settings.max_sync_samples,
        what="n_points",
        field="n_points",
    )
    damper = _damper(request.damper)
    lam, omega0, omega_initial, duration = _checked_inputs(request, damper)
    t = np.linspace(0.0, duration, request.n_points)
    with api_fields():
        law = decay_law(lam, omega0, damper, omega_initial, t, law=request.law)
    if not law.success:
        raise ComputationFailed(
            f"The integration of the averaged law did not succeed: {law.message}", field="law"
        )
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
            "tau_exponential_days": _days(exponential),
        }
    else:
        eps_alpha = fluid_alpha_per_s(lam, omega0, damper)
        fluid = {
            "eps_alpha_per_s": eps_alpha,
            "tau_days": _days(1.0 / eps_alpha) if eps_alpha > 0.0 else None,
        }
    return {
        "law": request.law,
        "damper_type": request.damper.type,
        "t_days": _finite_series(t, units.DAY),
        "omega_deg_s": _finite_series(law.omega_rad_s, units.DEG),
        "tau_days_local": _series(law.tau_local_s, units.DAY),
        "synchronous_limit_days": _synchronous_limit_days(lam, omega0, damper, omega_initial),
        "flywheel": flywheel,
        "fluid": fluid,
        "applicability": _applicability_json(_domain(lam, omega0), omega0),
        "success": True,
        "message": law.message,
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


# --- the full equations of motion ------------------------------------------------------------


def _flywheel_only(request: SimulationRequest, damper: Damper) -> FlywheelDamper:
    if isinstance(damper, FluidDamper):
        raise ParameterError(
            "damper.type: the full equations (1.1)–(1.2) are implemented for the flywheel "
            "damper only; the viscous-fluid damper has the averaged laws "
            "(POST /api/v1/orientation/decay-law).",
            field="damper.type",
        )
    return damper


def _check_work(
    request: SimulationRequest,
    lam: float,
    omega0: float,
    damper: FlywheelDamper,
    omega_initial: float,
    duration: float,
) -> None:
    """Refuse a run that would not finish within the request's time budget.

    Two prices: a lower bound from stability alone (an explicit step cannot exceed
    STABILITY_LIMIT over the damper's fastest rate), checked before anything runs, then the
    evaluations of a trial run over the first revolutions, scaled to the whole duration (Ω only
    decays, so later revolutions take no more steps than the first).
    """
    remaining = time_budget_remaining()
    if not math.isfinite(remaining):
        return
    budget_evaluations = max(remaining, 0.0) * EVALUATIONS_PER_SECOND
    fastest = max(damper.kappa1_per_s, math.sqrt(damper.kappa2_per_s2))
    bound = duration * fastest / STABILITY_LIMIT * EVALUATIONS_PER_STEP
    _require_evaluations(bound, budget_evaluations)
    trial = min(duration, TRIAL_REVOLUTIONS * 2.0 * math.pi / omega0)
    if trial >= duration:
        return
    with api_fields():
        run = simulate(
            lam,
            omega0,
            damper,
            trial,
            omega_initial_rad_s=omega_initial,
            gamma0_rad=math.radians(request.gamma0_deg),
            epsilon_b_over_c=request.epsilon_b_over_c,
            n_samples=2,
            rtol=request.rtol,
        )
    _require_evaluations(run.nfev * duration / trial, budget_evaluations)


def _require_evaluations(evaluations: float, budget: float) -> None:
    require_at_most(
        "sync_time_budget_s",
        evaluations / EVALUATIONS_PER_SECOND,
        budget / EVALUATIONS_PER_SECOND,
        what="the estimated integration time (s)",
        job_kind=SIMULATION_JOB,
        field="duration_days",
    )


def _run_samples(n_points: int) -> tuple[int, int]:
    """Samples of the run and the decimation step, so that the requested points are a subset."""
    step = max(1, math.ceil((MIN_RUN_SAMPLES - 1) / (n_points - 1)))
    return (n_points - 1) * step + 1, step


def run_simulation(request: SimulationRequest, settings: Settings) -> SimulationResult:
    """Check the request against the physics and the synchronous bounds, then integrate."""
    require_at_most(
        "max_sync_samples",
        request.n_points,
        settings.max_sync_samples,
        what="n_points",
        job_kind=SIMULATION_JOB,
        field="n_points",
    )
    require_at_least(
        "min_sync_rtol",
        request.rtol,
        settings.min_sync_rtol,
        what="rtol",
        job_kind=SIMULATION_JOB,
        field="rtol",
    )
    damper = _flywheel_only(request, _damper(request.damper))
    lam, omega0, omega_initial, duration = _checked_inputs(request, damper)
    require_at_most(
        "max_sync_duration_s",
        duration,
        settings.max_sync_duration_s,
        what="the simulated duration (s)",
        job_kind=SIMULATION_JOB,
        field="duration_days",
    )
    _check_work(request, lam, omega0, damper, omega_initial, duration)
    n_run, _ = _run_samples(request.n_points)
    try:
        with api_fields():
            sim = simulate(
                lam,
                omega0,
                damper,
                duration,
                omega_initial_rad_s=omega_initial,
                gamma0_rad=math.radians(request.gamma0_deg),
                epsilon_b_over_c=request.epsilon_b_over_c,
                n_samples=n_run,
                rtol=request.rtol,
            )
    except ParameterError:
        raise
    except ValueError as exc:
        # The flywheel's periodic solution (3.2) does not exist (undamped spring at resonance).
        raise ParameterError(f"damper: {exc}", field="damper") from exc
    if not sim.success:
        raise ComputationFailed(
            f"The integration of the full equations stopped early: {sim.message}",
            field="duration_days",
        )
    return sim


def _warnings(sim: SimulationResult, domain: ApplicabilityDomain) -> list[str]:
    out: list[str] = []
    if sim.revolution_mid_s.size == 0:
        out.append(
            "The run is shorter than one orbital revolution: ω₁ has no per-revolution trend "
            "and the residuals are undefined."
        )
    start, end = abs(float(sim.omega1_rad_s[0])), abs(float(sim.omega1_rad_s[-1]))
    if not (domain.contains(start) and domain.contains(end)):
        out.append(
            f"Ω leaves the applicability domain {_deg(domain.omega_min_rad_s):.3f} ≤ |Ω| ≤ "
            f"{_deg(domain.omega_max_rad_s):.3f} deg/s of the exponential law (4.1) during the "
            "run."
        )
    return out


def _comparison_without_fit(sim: SimulationResult) -> AveragedComparison:
    """The comparison of :func:`compare_with_averaged` without the two fits of (4.2)."""
    start = float(sim.omega1_rad_s[0])
    with api_fields():
        exact = decay_law(sim.lam, sim.omega0_rad_s, sim.damper, start, sim.t_s)
        closed = decay_law(sim.lam, sim.omega0_rad_s, sim.damper, start, sim.t_s, "closed-form")
    return AveragedComparison(
        t_s=sim.t_s,
        trend_rad_s=sim.omega1_trend_rad_s,
        averaged_rad_s=exact.omega_rad_s,
        closed_form_rad_s=closed.omega_rad_s,
        residual_rad_s=sim.omega1_trend_rad_s - exact.omega_rad_s,
        max_relative_deviation=math.nan,
        tau_fit_s=math.nan,
        tau_fit_averaged_s=math.nan,
        tau_local_s=closed.tau_local_s,
        tau_exponential_s=None,
    )


def simulation_json(
    request: SimulationRequest, sim: SimulationResult, domain: ApplicabilityDomain
) -> dict[str, Any]:
    """The simulation against the averaged theory, decimated to ``n_points``, in API units."""
    warnings = _warnings(sim, domain)
    try:
        comparison = compare_with_averaged(sim)
    except (ValueError, RuntimeError) as exc:
        # The fit (4.2) of a ω₁ that does not decay (ε = 0) can fail; the rest still stands.
        comparison = _comparison_without_fit(sim)
        warnings.append(f"The spin-decay fit (4.2) of the simulated ω₁ failed ({exc}): no τ.")
    _, step = _run_samples(request.n_points)
    pick = slice(None, None, step)
    lam, omega0 = sim.lam, sim.omega0_rad_s
    omega_start = float(sim.omega1_rad_s[0])
    # A revolution mean exists only between the first and the last mid-revolution time; the
    # trend held constant beyond them would show the decay over half a revolution as a residual.
    mids = sim.revolution_mid_s
    interior = (
        (sim.t_s >= mids[0]) & (sim.t_s <= mids[-1]) if mids.size else np.zeros(sim.t_s.shape, bool)
    )
    trend = np.where(interior, comparison.trend_rad_s, np.nan)
    residual = np.where(interior, comparison.residual_rad_s, np.nan)
    deviation = (
        float(np.max(np.abs(residual[interior]) / np.abs(comparison.averaged_rad_s[interior])))
        if interior.any()
        else None
    )
    return {
        "t_days": _finite_series(sim.t_s[pick], units.DAY),
        "omega1_deg_s": _finite_series(sim.omega1_rad_s[pick], units.DEG),
        "omega1_trend_deg_s": _series(trend[pick], units.DEG),
        "averaged_deg_s": _finite_series(comparison.averaged_rad_s[pick], units.DEG),
        "closed_form_deg_s": _finite_series(comparison.closed_form_rad_s[pick], units.DEG),
        "residual_deg_s": _series(residual[pick], units.DEG),
        "orientation_error_deg": _finite_series(sim.orientation_error_rad[pick], units.DEG),
        "beta_deg": _finite_series(sim.beta_rad[pick], units.DEG),
        "delta_deg": _finite_series(sim.delta_rad[pick], units.DEG),
        "tau_local_days": _series(comparison.tau_local_s[pick], units.DAY),
        "fitted_tau_days": _days(comparison.tau_fit_s),
        "fitted_tau_averaged_days": _days(comparison.tau_fit_averaged_s),
        "tau_exponential_days": _days(comparison.tau_exponential_s),
        "max_relative_deviation": _finite_or_none(deviation),
        "invariant_drift": _finite_or_none(sim.invariant_drift),
        "beta0_initial_deg": _deg(beta0_rad(lam, omega0, omega_start)),
        "p0_initial_deg_s": _deg(p0_rad_s(lam, omega_start)),
        "synchronous_limit_days": _synchronous_limit_days(lam, omega0, sim.damper, omega_start),
        "applicability": _applicability_json(domain, omega0),
        "n_samples_run": int(sim.t_s.size),
        "nfev": sim.nfev,
        "nsteps": sim.nsteps,
        "success": sim.success,
        "message": sim.message,
        "warnings": warnings,
    }


@_guarded
def compute_simulation(request: SimulationRequest, settings: Settings) -> dict[str, Any]:
    """Integrate (1.1)–(1.2) and compare with the averaged law; JSON types in API units."""
    sim = run_simulation(request, settings)
    domain = _domain(sim.lam, sim.omega0_rad_s)
    return simulation_json(request, sim, domain)


def simulation_figures(request: SimulationRequest, result: dict[str, Any]) -> dict[str, Any]:
    return orientation_figures.simulation_figures(
        result, lam=request.lam, omega0_deg_s=request.omega0_deg_s
    )


def simulation_result(
    request: SimulationRequest, settings: Settings, *, figures: bool = False
) -> OrientationSimulationOut:
    result = compute_simulation(request, settings)
    if figures:
        result["figures"] = simulation_figures(request, result)
    return OrientationSimulationOut.model_validate(result)


# --- start-up --------------------------------------------------------------------------------


def _warm_up() -> None:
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


@lru_cache(maxsize=1)
def start_warm_up() -> threading.Thread:
    """Compile the satellite integrator in a background thread, once per process.

    The first call of the compiled DOP853 loop compiles (or loads from numba's cache) for
    10–17 s; doing it at start-up keeps that wait out of the first ``/simulate`` request
    without delaying the server's readiness.
    """
    thread = threading.Thread(target=_warm_up, name="orientation-warm-up", daemon=True)
    thread.start()
    return thread
