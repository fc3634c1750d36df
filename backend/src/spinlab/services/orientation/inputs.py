"""Inputs and units of the orientation-regime use cases, shared by the routes and the jobs.

Requests speak deg, deg/s and days (damper constants in SI); :mod:`spinlab.physics` works in
rad, rad/s and seconds: the conversions here happen once, at the boundary. The numerics reject
impossible inputs with :class:`~spinlab.parameter_checks.ParameterValueError` naming
their own keyword (``lam``, ``axis``, ...); :func:`api_fields` renames it to the request field
(``lambda``, ``damper.axis``, ...) of the 422 answer.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from functools import wraps
from typing import Any, ParamSpec, TypeVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from spinlab import units
from spinlab.errors import ComputationFailed, ParameterError
from spinlab.json_numbers import finite_or_none
from spinlab.parameter_checks import ParameterValueError
from spinlab.physics.applicability import ApplicabilityDomain, applicability_domain
from spinlab.physics.averaged_decay import synchronous_limit_s
from spinlab.physics.conical_precession import existence_limit_rad_s
from spinlab.physics.dampers import (
    Damper,
    FluidCavityDamper,
    FlywheelDamper,
    fluid_cavity_damper,
    fluid_damper,
    flywheel_damper,
)
from spinlab.physics.orientation_checks import validate_orientation_inputs
from spinlab.physics.resonances import Resonance
from spinlab.schemas.orientation import (
    MAX_KAPPA1_PER_S,
    MAX_KAPPA2_PER_S2,
    MAX_R22_PLUS_R33_OVER_A_S,
    DecayRequest,
    FluidDamperIn,
    FlywheelDamperIn,
    SatelliteParameters,
)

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
    "r_over_a_s": "damper.r_over_a_s",
    "gamma0_rad": "gamma0_deg",
    "n_samples": "n_points",
    "state0": "omega_initial_deg_s",
}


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


def guarded(function: Callable[P, R]) -> Callable[P, R]:
    """Run a use case under :func:`api_fields`, so nothing the numerics raise becomes a 500."""

    @wraps(function)
    def run(*args: P.args, **kwargs: P.kwargs) -> R:
        with api_fields():
            return function(*args, **kwargs)

    return run


#: Smallest λ = A/C and ω₀ (deg/s) the numerics are asked to handle: below them β₀, P₀ and the
#: resonance polynomials underflow, and no spacecraft comes anywhere near.
MIN_LAMBDA = 1e-6
MIN_OMEGA0_DEG_S = 1e-6


def check_satellite(request: SatelliteParameters) -> None:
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


def deg(value_rad: float) -> float:
    return value_rad / units.DEG


def finite_series_json(values: ArrayLike, scale: float = 1.0) -> list[float]:
    array = np.asarray(values, dtype=np.float64) / scale
    if not np.all(np.isfinite(array)):
        raise ComputationFailed("The computation produced non-finite values.")
    out: list[float] = array.tolist()
    return out


def days(value_s: float | None) -> float | None:
    v = finite_or_none(value_s)
    return None if v is None else v / units.DAY


def domain_of(
    lam: float, omega0: float, cos2_min: float = 0.99, l_max: int = 8
) -> ApplicabilityDomain:
    with api_fields():
        return applicability_domain(lam, omega0, cos2_min=cos2_min, l_max=l_max)


def resonance_json(r: Resonance) -> dict[str, Any]:
    return {
        "l": r.l,
        "m": r.m,
        "omega_deg_s": deg(r.omega_rad_s),
        "omega_over_omega0": r.omega_over_omega0,
        "p0_deg_s": deg(r.p0_rad_s),
        "beta0_deg": deg(r.beta0_rad),
        "condition": r.condition,
        "kind": r.kind,
    }


def domain_warnings(
    domain: ApplicabilityDomain, omega_rad_s: NDArray[np.float64] | None = None
) -> list[str]:
    """What an answer that depends on the applicability domain must say about it: that it is
    empty, when no spin rate satisfies both of its conditions, or else that the run
    ``omega_rad_s`` (if given) starts or ends outside it."""
    if not domain.is_empty:
        if omega_rad_s is None or omega_rad_s.size == 0:
            return []
        start, end = abs(float(omega_rad_s[0])), abs(float(omega_rad_s[-1]))
        if domain.contains(start) and domain.contains(end):
            return []
        return [
            f"Ω leaves the applicability domain {deg(domain.omega_min_rad_s):.3f} ≤ |Ω| ≤ "
            f"{deg(domain.omega_max_rad_s):.3f} deg/s of the exponential law (4.1) during the "
            "run."
        ]
    return [
        "The applicability domain of the exponential decay law (4.1) is empty for these λ and "
        f"ω₀: its lower bound {deg(domain.omega_min_rad_s):.4g} deg/s "
        f"({domain.limited_by_min}) lies above its upper bound "
        f"{deg(domain.omega_max_rad_s):.4g} deg/s ({domain.limited_by_max}), so at no spin rate "
        "does Ω decay exponentially, and a τ of (4.2) describes nothing here."
    ]


def applicability_json(domain: ApplicabilityDomain, omega0: float) -> dict[str, Any]:
    return {
        "omega_min_deg_s": deg(domain.omega_min_rad_s),
        "omega_max_deg_s": deg(domain.omega_max_rad_s),
        "omega_min_over_omega0": domain.omega_min_rad_s / omega0,
        "omega_max_over_omega0": domain.omega_max_rad_s / omega0,
        "limited_by": {"min": domain.limited_by_min, "max": domain.limited_by_max},
        "is_empty": domain.is_empty,
        "cos2_min": domain.cos2_min,
        "existence_limit_deg_s": deg(domain.omega_existence_rad_s),
        "p0_at_min_deg_s": deg(domain.p0_at_min_rad_s),
        "resonances": [resonance_json(r) for r in domain.resonances],
        "warnings": domain_warnings(domain),
        "figures": None,
    }


def check_at_most(field: str, value: float, maximum: float, unit: str, why: str) -> None:
    if value > maximum:
        raise ParameterError(
            f"{field}: {value:.6g} {unit} is above {maximum:g} {unit} ({why})", field=field
        )


#: Relative disagreement allowed between ``r22_plus_r33_over_a`` and the tensor's R₂₂ + R₃₃.
R_SUM_TOLERANCE = 1e-9


def tensor_of(entries: list[float]) -> NDArray[np.float64]:
    """R/A as a 3×3 array from the six entries [R₁₁, R₂₂, R₃₃, R₁₂, R₁₃, R₂₃]/A of a request."""
    r11, r22, r33, r12, r13, r23 = entries
    return np.array([[r11, r12, r13], [r12, r22, r23], [r13, r23, r33]], dtype=np.float64)


def _fluid_r_sum(spec: FluidDamperIn) -> float:
    """(R₂₂ + R₃₃)/A of the request: from the tensor when given, which the sum must match."""
    if spec.r_over_a_s is None:
        if spec.r22_plus_r33_over_a is None:
            raise ParameterError(
                "damper.r22_plus_r33_over_a: give (R₂₂ + R₃₃)/A or the whole tensor "
                "damper.r_over_a_s",
                field="damper.r22_plus_r33_over_a",
            )
        return spec.r22_plus_r33_over_a
    total = spec.r_over_a_s[1] + spec.r_over_a_s[2]
    given = spec.r22_plus_r33_over_a
    if given is not None and abs(given - total) > R_SUM_TOLERANCE * max(abs(total), abs(given)):
        raise ParameterError(
            f"damper.r22_plus_r33_over_a: {given:.9g} s disagrees with R₂₂ + R₃₃ = "
            f"{total:.9g} s of damper.r_over_a_s (give one of them, or both equal)",
            field="damper.r22_plus_r33_over_a",
        )
    return total


def damper_from(spec: FlywheelDamperIn | FluidDamperIn) -> Damper:
    """The damper of the averaged laws: the flywheel, or the cavity's (R₂₂ + R₃₃)/A."""
    if isinstance(spec, FluidDamperIn):
        total = _fluid_r_sum(spec)
        check_at_most(
            "damper.r22_plus_r33_over_a",
            total,
            MAX_R22_PLUS_R33_OVER_A_S,
            "s",
            "a damping time of the spin below a microsecond",
        )
        if spec.r_over_a_s is not None:
            full_damper_from(spec)  # the tensor must be a possible one for the averages too
    else:
        check_at_most(
            "damper.kappa1_per_s",
            spec.kappa1_per_s,
            MAX_KAPPA1_PER_S,
            "1/s",
            "a friction time below 0.1 ms",
        )
        check_at_most(
            "damper.kappa2_per_s2",
            spec.kappa2_per_s2,
            MAX_KAPPA2_PER_S2,
            "1/s²",
            "a spring period below a millisecond",
        )
    with api_fields():
        if isinstance(spec, FluidDamperIn):
            return fluid_damper(total)
        return flywheel_damper(spec.j_over_a, spec.kappa1_per_s, spec.kappa2_per_s2, spec.axis)


def full_damper_from(spec: FlywheelDamperIn | FluidDamperIn) -> FlywheelDamper | FluidCavityDamper:
    """The damper of the full equations (1.1)–(1.2): the flywheel, or the cavity's tensor R/A."""
    if not isinstance(spec, FluidDamperIn):
        damper = damper_from(spec)
        assert isinstance(damper, FlywheelDamper)
        return damper
    if spec.r_over_a_s is None:
        raise ParameterError(
            "damper.r_over_a_s: the full equations (1.1)–(1.2) with the viscous-fluid damper "
            "need the whole tensor R/A, [R₁₁, R₂₂, R₃₃, R₁₂, R₁₃, R₂₃]/A in seconds "
            "((R₂₂ + R₃₃)/A alone fixes only the averaged law)",
            field="damper.r_over_a_s",
        )
    _fluid_r_sum(spec)
    with api_fields():
        return fluid_cavity_damper(tensor_of(spec.r_over_a_s))


def averaged_damper_of(damper: FlywheelDamper | FluidCavityDamper) -> Damper:
    """The damper of the averaged law (2.8) for that of the full equations."""
    return damper.averaged() if isinstance(damper, FluidCavityDamper) else damper


def checked_inputs(
    request: DecayRequest, damper: Damper, *, through_resonances: bool = False
) -> tuple[float, float, float, float]:
    """λ, ω₀ (rad/s), Ω(0) (rad/s) and the duration (s), after every physical check.

    ``through_resonances`` leaves out the synchronous limit (Ω above the largest resonance
    for the whole run), for the averaged evolution that crosses them.
    """
    check_satellite(request)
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
            f"i.e. |Ω| < {deg(limit):.6g} deg/s",
            field="omega_initial_deg_s",
        )
    with api_fields():
        validate_orientation_inputs(
            lam,
            omega0,
            damper=damper,
            omega_initial_rad_s=omega_initial,
            duration_s=None if through_resonances else duration,
        )
    return lam, omega0, omega_initial, duration


def synchronous_limit_days(
    lam: float, omega0: float, damper: Damper, omega_initial: float
) -> float | None:
    with api_fields():
        return days(synchronous_limit_s(lam, omega0, damper, omega_initial))
