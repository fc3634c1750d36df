"""Damper identification as a use case: the damper parameter that reproduces a fitted τ.

Runs in a worker (:mod:`spinlab.tasks.identification`); the route reads a stored fit first.
From a stored fit the interval is refitted exactly as it was stored (its sigma and excluded
points) and identified by :func:`spinlab.fitting.damper_fit.identify_damper_from_fit`; from a
τ given with its interval, by the closed form of
:func:`spinlab.physics.damper_identification.identify_damper`.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from spinlab import units
from spinlab.errors import InputError, rename_field
from spinlab.fitting.damper_fit import identify_damper_from_fit
from spinlab.fitting.spin_decay import fit_interval
from spinlab.physics.damper_identification import DamperIdentification, identify_damper
from spinlab.physics.dampers import Damper, FluidDamper, fluid_damper, flywheel_damper
from spinlab.schemas.identification import (
    IdentifiedValueOut,
    IdentifyDamperIn,
    IdentifyOut,
    IdentifyRequest,
)
from spinlab.services.orientation.field_errors import api_fields

#: API name of a free parameter → its name in the numerics.
_NUMERICS = {
    "r22_plus_r33_over_a": "r22_plus_r33_over_a_s",
    "j_over_a": "j_over_a",
    "kappa1_per_s": "kappa1_per_s",
    "kappa2_per_s2": "kappa2_per_s2",
}
_FLYWHEEL = ("j_over_a", "kappa1_per_s", "kappa2_per_s2")
#: How a free parameter reads in a message.
_SYMBOLS = {"r22_plus_r33_over_a": "(R₂₂ + R₃₃)/A", "j_over_a": "ε = J/A",
            "kappa1_per_s": "κ₁", "kappa2_per_s2": "κ₂"}  # fmt: skip
#: A placeholder for the free parameter while the damper is built (its value is ignored).
_PLACEHOLDER = {"r22_plus_r33_over_a": 1.0, "j_over_a": 0.01, "kappa1_per_s": 0.01,
                "kappa2_per_s2": 0.0}  # fmt: skip


def _damper(spec: IdentifyDamperIn, free: str) -> Damper:
    if spec.type == "fluid":
        if free != "r22_plus_r33_over_a":
            raise InputError(
                "free_parameter: a fluid damper's free parameter is (R₂₂ + R₃₃)/A, "
                f"not {_SYMBOLS.get(free, free)}.",
                field="free_parameter",
            )
        with api_fields():
            return fluid_damper(_PLACEHOLDER[free])
    if free not in _FLYWHEEL:
        raise InputError(
            "free_parameter: a flywheel's free parameter is one of "
            f"{', '.join(_SYMBOLS[name] for name in _FLYWHEEL)}.",
            field="free_parameter",
        )
    values: dict[str, float] = {}
    for name in _FLYWHEEL:
        given = getattr(spec, name)
        if name == free:
            values[name] = _PLACEHOLDER[name]
        elif given is None:
            raise InputError(
                f"damper.{name}: give it (only {free} is left free).", field=f"damper.{name}"
            )
        else:
            values[name] = given
    if spec.axis is None:
        raise InputError("damper.axis: give the flywheel's axis.", field="damper.axis")
    with api_fields():
        return flywheel_damper(
            values["j_over_a"], values["kappa1_per_s"], values["kappa2_per_s2"], spec.axis
        )


def _damper_json(damper: Damper) -> dict[str, object]:
    if isinstance(damper, FluidDamper):
        return {"type": "fluid", "r22_plus_r33_over_a": damper.r22_plus_r33_over_a_s}
    return {
        "type": "flywheel",
        "j_over_a": damper.j_over_a,
        "kappa1_per_s": damper.kappa1_per_s,
        "kappa2_per_s2": damper.kappa2_per_s2,
        "axis": [float(x) for x in damper.axis],
    }


def _from_fit(
    request: IdentifyRequest, damper: Damper, free: str, fit: dict[str, Any]
) -> tuple[DamperIdentification, float, float]:
    intervals = fit["intervals"]
    chosen = intervals[0] if request.interval is None else None
    for iv in intervals:
        if iv["label"] == request.interval:
            chosen = iv
    if chosen is None:
        raise InputError(
            f"interval: the fit has no interval {request.interval!r}.", field="interval"
        )
    options = fit["options"]
    lam = request.lam if request.lam is not None else float(options["lambda"])
    omega0 = (
        request.omega0_deg_s if request.omega0_deg_s is not None else float(options["omega0_deg_s"])
    )
    t = np.asarray(chosen["t_days"], dtype=np.float64) * units.DAY
    omega = np.asarray(chosen["omega1_deg_s"], dtype=np.float64) * units.DEG
    sigma = options.get("sigma_deg_s")
    sigma_rad = None if sigma is None else sigma * units.DEG
    excluded = chosen.get("excluded")
    refit = fit_interval(
        t, omega, sigma_rad_s=sigma_rad, excluded=None if excluded is None else np.array(excluded)
    )
    with api_fields():
        result = identify_damper_from_fit(
            damper, free, t, refit, lam, omega0 * units.DEG, sigma_rad_s=sigma_rad,
            law=request.law,
        )  # fmt: skip
    return result, lam, omega0


def _given(
    request: IdentifyRequest, damper: Damper, free: str
) -> tuple[DamperIdentification, float, float]:
    for name in ("tau_days", "tau_ci95_days", "omega_range_deg_s", "lam", "omega0_deg_s"):
        if getattr(request, name) is None:
            field = "lambda" if name == "lam" else name
            raise InputError(
                f"{field}: without a stored fit, give τ and its 95% interval (days), the range "
                "of Ω the fit covers (deg/s), λ and ω₀ (deg/s).",
                field=field,
            )
    assert request.tau_days is not None and request.tau_ci95_days is not None
    assert request.omega_range_deg_s is not None
    assert request.lam is not None and request.omega0_deg_s is not None
    lo, hi = request.tau_ci95_days
    interval = (None if lo is None else lo * units.DAY, None if hi is None else hi * units.DAY)
    rates = tuple(r * units.DEG for r in request.omega_range_deg_s)
    fields = {
        "tau_s": "tau_days",
        "tau_interval_s": "tau_ci95_days",
        "omega_range_rad_s": "omega_range_deg_s",
    }
    try:
        with api_fields():
            result = identify_damper(
                damper, free, request.tau_days * units.DAY, interval, request.lam,
                request.omega0_deg_s * units.DEG, rates, law=request.law,
            )  # fmt: skip
    except InputError as exc:
        field = str(exc.extra.get("field"))
        for numerics, api in fields.items():
            field = field.replace(numerics, api)
        raise InputError(rename_field(exc, field).detail, field=field) from exc
    return result, request.lam, request.omega0_deg_s


def identify(request: IdentifyRequest, fit: dict[str, Any] | None) -> IdentifyOut:
    """The value (or two) of the free damper parameter that reproduces τ, with intervals."""
    damper = _damper(request.damper, request.free_parameter)
    free = _NUMERICS[request.free_parameter]
    if fit is not None:
        result, lam, omega0 = _from_fit(request, damper, free, fit)
    else:
        result, lam, omega0 = _given(request, damper, free)

    def days(value: float | None) -> float | None:
        return None if value is None else value / units.DAY

    return IdentifyOut(
        free_parameter=request.free_parameter,
        solutions=[
            IdentifiedValueOut(
                value=s.value,
                interval=list(s.interval),
                branch=s.branch,
                damper=_damper_json(s.damper),
            )
            for s in result.solutions
        ],
        confidence_set=[list(piece) for piece in result.confidence_set],
        tau_days=result.tau_s / units.DAY,
        tau_ci95_days=[days(v) for v in result.tau_interval_s],
        tau_reachable_days=[days(v) for v in result.tau_reachable_s],
        optimum=result.optimum,
        omega_range_deg_s=[r / units.DEG for r in result.omega_range_rad_s],
        lam=lam,
        omega0_deg_s=omega0,
        law=result.law,
        refined=fit is not None,
        success=result.success,
        message=result.message,
    )
