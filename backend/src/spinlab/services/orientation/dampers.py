"""The damper of a request, checked: the flywheel or the viscous-fluid cavity, for the averaged
laws (:func:`damper_from`) and for the full equations (:func:`full_damper_from`)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from spinlab.errors import ParameterError
from spinlab.physics.dampers import (
    Damper,
    FluidCavityDamper,
    FlywheelDamper,
    fluid_cavity_damper,
    fluid_damper,
    flywheel_damper,
)
from spinlab.schemas.orientation import (
    MAX_KAPPA1_PER_S,
    MAX_KAPPA2_PER_S2,
    MAX_R22_PLUS_R33_OVER_A_S,
    FluidDamperIn,
    FlywheelDamperIn,
)
from spinlab.services.orientation.field_errors import api_fields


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
