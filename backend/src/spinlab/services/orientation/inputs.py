"""Inputs and units of the orientation-regime use cases, shared by the routes and the jobs.

Requests speak deg, deg/s and days (damper constants in SI); :mod:`spinlab.physics` works in
rad, rad/s and seconds: the conversions here happen once, at the boundary, after the checks of
λ, ω₀, Ω(0) and the duration (:func:`checked_inputs`). The damper of a request is built in
:mod:`~spinlab.services.orientation.dampers`, and a rejection of the numerics is renamed to the
request field by :mod:`~spinlab.services.orientation.field_errors`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from spinlab import units
from spinlab.errors import ComputationFailed, ParameterError
from spinlab.json_numbers import finite_or_none
from spinlab.physics.averaged_decay import synchronous_limit_s
from spinlab.physics.conical_precession import existence_limit_rad_s
from spinlab.physics.dampers import Damper
from spinlab.physics.orientation_checks import validate_orientation_inputs
from spinlab.schemas.orientation import DecayRequest, SatelliteParameters
from spinlab.services.orientation.field_errors import api_fields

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
